/// @file
/// Motions of a 2-D water-entry run: constant velocity, prescribed h(t) or ḣ(t) (cubic spline,
/// derivatives of the spline), and free fall coupled to the slamming force, with the GWM
/// added-mass term moved to the left-hand side: (M + m_a) ḧ = M g − F_impact − F_hydrostatic,
/// m_a = ρ ∫ Pw over the region p > 0 (iterated to consistency), advanced by classical RK4.
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include "hydroflex/core/run_estimate.hpp"
#include "hydroflex/slamming/slamming_section.hpp"

namespace hydroflex::slamming {

/// Natural cubic spline through (t_i, y_i), t strictly increasing; value and first two derivatives.
class CubicSpline {
 public:
  /// Throws core::InputError (key "row i", i 1-based) when t is not strictly increasing.
  CubicSpline(std::vector<double> t, std::vector<double> y);
  [[nodiscard]] double value(double t) const;
  [[nodiscard]] double derivative(double t) const;
  [[nodiscard]] double second_derivative(double t) const;
  /// ∫_{t_0}^{t} y dt (exact for the spline).
  [[nodiscard]] double integral(double t) const;
  [[nodiscard]] double front() const { return t_.front(); }
  [[nodiscard]] double back() const { return t_.back(); }

 private:
  [[nodiscard]] std::size_t interval(double t) const;
  std::vector<double> t_, y_, m_;  ///< m: second derivatives at the knots
  std::vector<double> cumulative_;
};

enum class MotionType { constant_velocity, prescribed_penetration, prescribed_velocity, free_fall };

struct WaterEntryMotion {
  MotionType type = MotionType::constant_velocity;
  double velocity = 1.0;              ///< constant_velocity (m/s); free_fall: entry velocity
  double duration = 0.05;             ///< s
  double time_step = 1e-4;            ///< s
  double initial_penetration = 0.0;   ///< h at t = 0 (m)
  double mass_per_length = 0.0;       ///< free_fall (kg/m)
  double gravity = 9.81;              ///< free_fall body weight (m/s²); 0 switches gravity off
  std::vector<double> samples_time;   ///< prescribed: t (s)
  std::vector<double> samples_value;  ///< prescribed: h (m) or ḣ (m/s)
};

struct WaterEntrySample {
  std::size_t step = 0;
  double time = 0.0;
  SectionState state;
  const SectionLoads* loads = nullptr;
};

/// Where a resumed run continues: after step `step` (0 = the initial state), whose committed state
/// was `state`, with the section's event state after that step's commit.
struct WaterEntryCheckpoint {
  std::size_t step = 0;
  SectionState state;
  SlammingSection::EventState event;
};

/// Runs a motion through a section: calls `record` at t = 0 and after every committed step (sample
/// `step` = the step index). Returns the number of steps. Throws core::NumericalError on a
/// non-finite state. With `resume_from`, the section is restored and the run continues after the
/// checkpoint's step (record is not called for it again): the samples are bitwise those of an
/// uninterrupted run.
std::size_t run_water_entry(SlammingSection& section, const WaterEntryMotion& motion,
                            const std::function<void(const WaterEntrySample&)>& record,
                            const std::optional<WaterEntryCheckpoint>& resume_from = std::nullopt);

/// Adds the time loop of a water-entry run of `steps` steps to `estimate` (the section's load, its
/// sensors and one recorded step with CSV copies, kSecondsPerStep each; docs/performance.md "Run
/// estimates").
void add_water_entry_estimate(core::RunEstimate& estimate, double steps);

}  // namespace hydroflex::slamming
