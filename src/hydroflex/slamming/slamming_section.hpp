/// @file
/// SlammingSection: run-time GWM loads of one 2-D section from its ContactPointTable, with the
/// seed's offset rule and the event logic (entry, exit, flow separation / full submergence).
///
/// compute() is const and cheap (no allocation with a reused SectionLoads; ~1 µs): it may be
/// called many times per coupling iteration. commit() accepts a converged step and is the only
/// place where the event state (active, start penetration A) changes.
///
/// Pressure (theory §4, seed eq. 27): p_dyn = ρ ḣ² (Pv0 + N Pc) + ρ ḧ Pw, N = dc/dh from the
/// offset rule; only p⁺ = max(p_dyn, 0) acts; the impact part ρ ḣ² Pv and the added-mass part
/// ρ ḧ Pw are reported where p_dyn > 0 (they sum to p⁺); hydrostatic ρ g max(h − z, 0) is added.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "hydroflex/slamming/contact_point_table.hpp"

namespace hydroflex::slamming {

/// Relative vertical motion of a section: h = penetration of the keel below the undisturbed
/// free surface (m, > 0 when wetted), ḣ = entry velocity (m/s, > 0 entering), ḧ (m/s²).
struct SectionState {
  double penetration = 0.0;
  double velocity = 0.0;
  double acceleration = 0.0;
};

/// Pressure sensor at a girth position (arc length from the keel, m; same on both sides).
struct PressureSensor {
  std::string name;
  double girth = 0.0;
};
/// Force sensor over a girth interval [girth_start, girth_end] of one side: normal force (N/m).
struct ForceSensor {
  std::string name;
  double girth_start = 0.0;
  double girth_end = 0.0;
};

enum class SlammingPhase {
  dry,        ///< h ≤ 0
  entering,   ///< event active (or starting), ḣ > 0
  exiting,    ///< ḣ ≤ 0: no slamming pressure
  separated,  ///< contact reached the separation point (knuckle/deck edge) or full submergence
};
[[nodiscard]] std::string_view to_string(SlammingPhase phase);

/// Loads of one section for one state (per unit length, both sides).
struct SectionLoads {
  SlammingPhase phase = SlammingPhase::dry;
  double contact_half_width = 0.0;       ///< c (m)
  double contact_rate = 0.0;             ///< dc/dh (offset rule)
  double equivalent_penetration = 0.0;   ///< X of the offset rule (m)
  double event_start_penetration = 0.0;  ///< A (m)
  double vertical_force = 0.0;           ///< N/m, total (upward on the body)
  double vertical_force_impact = 0.0;
  double vertical_force_added_mass = 0.0;
  double vertical_force_hydrostatic = 0.0;
  double added_mass = 0.0;          ///< ρ ∫ Pw dy over the region p_dyn > 0, both sides (kg/m)
  double max_pressure = 0.0;        ///< Pa, peak of p⁺ + hydrostatic over the section
  double max_pressure_girth = 0.0;  ///< where (m from keel)
  std::vector<double> sensor_pressure, sensor_pressure_impact, sensor_pressure_added_mass,
      sensor_pressure_hydrostatic;
  std::vector<double> sensor_force, sensor_force_impact, sensor_force_added_mass, sensor_force_hydrostatic;
};

class SlammingSection {
 public:
  /// Throws core::InputError (key "sensors[i].girth" / "force_sensors[i]") for a sensor outside
  /// the section girth [0, total girth].
  SlammingSection(std::shared_ptr<const ContactPointTable> table, double density, double gravity,
                  std::vector<PressureSensor> pressure_sensors = {},
                  std::vector<ForceSensor> force_sensors = {});

  /// Loads for a trial state (pure). `loads` is reused (no allocation after the first call).
  void compute(const SectionState& state, SectionLoads& loads) const;
  [[nodiscard]] SectionLoads compute(const SectionState& state) const;
  /// Accept a converged step: start an event on entry (A = penetration of the last committed step,
  /// ≥ 0), end it on exit (ḣ ≤ 0) or separation.
  void commit(const SectionState& state);

  /// What commit() carries from one step to the next: with the motion state, a complete
  /// checkpoint of the section (the rest is built from the case).
  struct EventState {
    bool active = false;
    bool separated = false;
    double start_penetration = 0.0;     ///< A of the active event, m
    double previous_penetration = 0.0;  ///< h of the last committed step, m
  };
  [[nodiscard]] EventState event_state() const {
    return {active_, separated_, start_penetration_, previous_penetration_};
  }
  /// Continue from a checkpoint taken by event_state().
  void restore(const EventState& state) {
    active_ = state.active;
    separated_ = state.separated;
    start_penetration_ = state.start_penetration;
    previous_penetration_ = state.previous_penetration;
  }

  [[nodiscard]] bool event_active() const { return active_; }
  [[nodiscard]] double event_start_penetration() const { return start_penetration_; }
  [[nodiscard]] const ContactPointTable& table() const { return *table_; }
  [[nodiscard]] const std::vector<PressureSensor>& pressure_sensors() const { return pressure_sensors_; }
  [[nodiscard]] const std::vector<ForceSensor>& force_sensors() const { return force_sensors_; }
  /// Offset rule X + W(X) = C + W(C) − W(A): contact half-width for penetration C of an event that
  /// started at A, with dc/dC; returns false when the contact would pass the separation point.
  [[nodiscard]] bool offset_contact(double start, double penetration, double& contact, double& contact_rate,
                                    double& equivalent_penetration) const;

 private:
  void hydrostatics(const SectionState& state, SectionLoads& loads) const;
  std::shared_ptr<const ContactPointTable> table_;
  double density_;
  double gravity_;
  std::vector<PressureSensor> pressure_sensors_;
  std::vector<ForceSensor> force_sensors_;
  bool active_ = false;
  bool separated_ = false;
  double start_penetration_ = 0.0;
  double previous_penetration_ = 0.0;
  mutable NodeField field_;  ///< scratch (compute() is logically const; not thread-safe per object)
  mutable std::vector<double> p_dyn_;
};

}  // namespace hydroflex::slamming
