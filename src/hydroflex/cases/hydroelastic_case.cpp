/// @file
/// `case: hydroelastic`: `structure.model: modes` (Variant B: rigid dofs + the beam's vertical bending
/// modes, hydroelastic::ModalShip) or `beam` (Variant A: the beam's nodal DOFs, hydroelastic::BeamShip).
#include "hydroflex/cases/hydroelastic_case.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <functional>
#include <initializer_list>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "hydroflex/cases/beam_input.hpp"
#include "hydroflex/cases/hydroelastic_snapshots.hpp"
#include "hydroflex/cases/radiation_case.hpp"
#include "hydroflex/cases/radiation_hull.hpp"
#include "hydroflex/cases/rankine_case_input.hpp"
#include "hydroflex/cases/sea_input.hpp"
#include "hydroflex/cases/sea_statistics.hpp"
#include "hydroflex/core/error.hpp"
#include "hydroflex/core/log.hpp"
#include "hydroflex/core/memory_stream.hpp"
#include "hydroflex/core/run_summary.hpp"
#include "hydroflex/core/state_buffer.hpp"
#include "hydroflex/hydroelastic/beam_ship.hpp"
#include "hydroflex/hydroelastic/modal_ship.hpp"
#include "hydroflex/hydroelastic/modal_slamming.hpp"
#include "hydroflex/io/results_writer.hpp"
#include "hydroflex/rankine/flow_estimate.hpp"
#include "hydroflex/slamming/ship_slamming_sections.hpp"
#include "hydroflex/waves/airy_wave.hpp"
#include "hydroflex/waves/irregular_wave.hpp"
#include "hydroflex/waves/ramped_wave.hpp"

namespace hydroflex::cases {

namespace {

using core::Vec3;

struct RegularWaveInput {
  double height = 0.0;  ///< m
  double period = 0.0;  ///< s
  double heading = core::kPi;
  double ramp_periods = 3.0;
};

struct InitialModeInput {
  std::string mode;
  double value = 0.0;
};

/// The `slamming:` block (x in the hull file frame).
struct SlammingInput {
  std::string model = "gwm";  ///< gwm | wagner | none
  slamming::ShipSlammingSectionsOptions options;
  [[nodiscard]] bool active() const { return model != "none"; }
};

struct HydroelasticInput {
  HullRankineInput rankine;
  BeamInput beam;
  std::vector<rankine::RigidDof> dofs;
  std::size_t elastic_modes = 3;
  double damping_ratio = 0.02;
  /// `structure.integrator`: verlet | abm4 (ModalShipOptions::integrator)
  hydroelastic::StructureIntegrator integrator = hydroelastic::StructureIntegrator::verlet;
  std::optional<RegularWaveInput> waves;
  std::optional<SeaInput> sea;    ///< an irregular sea instead of the regular wave
  StatisticsSettings statistics;  ///< `statistics:` of an irregular sea
  std::optional<InitialModeInput> initial;
  std::vector<double> cuts_x;       ///< hull file frame
  Vec3 beam_offset = Vec3::Zero();  ///< beam frame origin in the hull file frame (`beam_offset: {x, z}`)
  std::vector<std::pair<rankine::RigidDof, double>> springs;
  std::optional<SlammingInput> slamming;
  NonlinearInput nonlinear;  ///< weakly nonlinear FK and restoring on the deformed hull
  bool split_whipping = false;
  int coupling_iterations = 0;  ///< 0: 1 for the impact part alone, 20 when the load depends on q̈
  double coupling_tolerance = 1e-8;
  bool elastic_wave_radiation = true;               ///< `elastic_wave_radiation` (ModalShipOptions)
  bool antisymmetric_elastic_local_damping = true;  ///< `elastic_local_damping` (ModalShipOptions)
  bool beam_model = false;                          ///< `structure.model: beam` (Variant A)
  std::string case_file;
  std::string case_text;
  int beam_line = 0;
  SnapshotOptions snapshots;  ///< output.paraview (hydroelastic_snapshots.hpp)
};

/// The hull file frame → the flow frame (earth frame shifted to the reference point): a translation
/// (the beam and the cuts move with the hull; a trimmed or heeled placement is refused).
struct FrameShift {
  Vec3 offset = Vec3::Zero();
  [[nodiscard]] double x(double file_x) const { return file_x + offset.x(); }
  [[nodiscard]] double z(double file_z) const { return file_z + offset.z(); }
};

FrameShift frame_shift(const PlacedHullFlow& flow, const std::string& case_file, int line) {
  const auto& f = flow.floating;
  // The beam, the cuts, the slamming range and the sensors are in the hull file frame, in metres: a
  // scaled hull file would need every one of them scaled (and the masses and stiffnesses of another
  // scale); refused by name rather than as a "rotation".
  if (f.hull.transform.scale != 1.0 || f.hull.transform.flip_x)
    throw core::InputError(
        case_file, 0, f.hull.transform.scale != 1.0 ? "hull.scale" : "hull.flip_x",
        fmt::format(
            "expected a hull file in metres with the bow at +x for `case: hydroelastic` (its beam, cuts, "
            "slamming range and sensors are positions in the hull file frame), found {}: write a "
            "transformed copy of the hull file first (e.g. validation/dtc_table1/make_full_scale_hull.py)",
            f.hull.transform.scale != 1.0 ? fmt::format("scale {:.6g}", f.hull.transform.scale)
                                          : std::string("flip_x")));
  const auto earth = [&](const Vec3& p) {
    return f.placement.transform().apply(f.hull.transform.to_body_frame(p));
  };
  const Vec3 a = earth(Vec3::Zero()), b = earth(Vec3(1.0, 0.0, 0.0)), c = earth(Vec3(0.0, 0.0, 1.0));
  // A small equilibrium trim is ignored in the beam's frame (an error of the trim angle times the
  // lever arm in its positions); more, or an axis change, is refused.
  const double rotation =
      std::max((b - a - Vec3(1.0, 0.0, 0.0)).norm(), (c - a - Vec3(0.0, 0.0, 1.0)).norm());
  if (rotation > 0.01)
    throw core::InputError(
        case_file, line, "beam",
        fmt::format("the beam needs a hull placed by a translation (trim and heel below 0.01 "
                    "rad, no axis change between the hull file and the earth frame), found a "
                    "rotation of {:.3g} rad",
                    rotation));
  return {a - Vec3(flow.reference_x, 0.0, 0.0)};
}

void shift_beam(structure::BeamDefinition& d, const FrameShift& s) {
  d.x_aft = s.x(d.x_aft);
  for (auto& row : d.sections) {
    row.x_start = s.x(row.x_start);
    if (!std::isnan(row.x_end)) row.x_end = s.x(row.x_end);
    row.properties.neutral_axis_z = s.z(row.properties.neutral_axis_z);
    row.properties.shear_centre_z = s.z(row.properties.shear_centre_z);
    row.properties.mass_centre_z = s.z(row.properties.mass_centre_z);
  }
  for (auto& m : d.point_masses) {
    m.x = s.x(m.x);
    m.z = s.z(m.z);
  }
  for (auto& k : d.springs) k.x = s.x(k.x);
  for (auto& x : d.required_nodes) x = s.x(x);
}

/// The `sensors:` list (hull file frame): `{name, position: [x, y, z]}` for a pressure gauge, with
/// `size: [length_x, girth]` (m) or `area` (m², a square panel) for a force panel.
std::vector<slamming::ShipSensor> read_sensors(io::CaseNode& root) {
  std::vector<slamming::ShipSensor> sensors;
  for (auto& item : root.section_list("sensors")) {
    slamming::ShipSensor sensor;
    sensor.name = item.required_text("name");
    const auto p = item.number_list("position", io::NumberRange::any(), 3, true);
    if (p.size() == 3) {
      sensor.position = Vec3(p[0], p[1], p[2]);
    } else if (!p.empty()) {
      item.problem("position",
                   fmt::format("expected [x, y, z] (m, hull file frame), found {} numbers", p.size()));
    }
    if (item.has("size") && item.has("area")) item.problem("area", "expected `size` or `area`, not both");
    if (item.has("size")) {
      const auto size = item.number_list("size", io::NumberRange::positive(), 2, true);
      if (size.size() == 2) {
        sensor.length = size[0];
        sensor.girth = size[1];
      } else if (!size.empty()) {
        item.problem("size", fmt::format("expected [length_x, girth] (m), found {} numbers", size.size()));
      }
    } else if (item.has("area")) {
      sensor.length = sensor.girth =
          std::sqrt(item.required_number("area", io::NumberRange::positive(), "m2"));
    }
    item.finish();
    sensors.push_back(std::move(sensor));
  }
  return sensors;
}

/// The sensors' results: coordinates, their time series (incremental, one record per step) and, at
/// the end, the mean of the three largest peaks (theory §10.5).
class SensorOutput {
 public:
  SensorOutput(io::ResultsWriter& writer, const slamming::ShipSlammingSections& sections, const Vec3& offset)
      : sensors_(sections.options().sensors) {
    const auto& placed = sections.sensor_placements();
    std::vector<std::string> names, kinds;
    std::vector<double> x, y, z, girth, section, area;
    for (std::size_t k = 0; k < sensors_.size(); ++k) {
      const auto& s = sensors_[k];
      names.push_back(s.name);
      kinds.emplace_back(s.is_force_sensor() ? "force" : "pressure");
      x.push_back(s.position.x() - offset.x());
      y.push_back(s.position.y());
      z.push_back(s.position.z() - offset.z());
      girth.push_back(placed[k].girth);
      section.push_back(static_cast<double>(placed[k].section));
      area.push_back(s.area());
    }
    writer.add_dimension("sensor", sensors_.size());
    writer.add_labels("sensor", names);
    writer.add_string_variable({"sensor_kind", {"sensor"}, "", "force (a panel) or pressure (a gauge)"},
                               kinds);
    writer.add_variable({"sensor_x", {"sensor"}, "m", "sensor x (hull file frame)"}, x);
    writer.add_variable({"sensor_y", {"sensor"}, "m", "sensor y (hull file frame)"}, y);
    writer.add_variable({"sensor_z", {"sensor"}, "m", "sensor z (hull file frame)"}, z);
    writer.add_variable({"sensor_girth", {"sensor"}, "m", "girth from the keel of the GWM section read"},
                        girth);
    writer.add_variable({"sensor_section", {"sensor"}, "1", "index of the slamming section read"}, section);
    writer.add_variable({"sensor_area", {"sensor"}, "m2", "force panel area (0: pressure sensor)"}, area);
    const std::array<std::string, 4> suffix{"", "_impact", "_added_mass", "_hydrostatic"};
    const std::array<std::string, 4> part{"total", "impact part (rho hdot^2 Pv)",
                                          "added-mass part (rho hddot Pw)", "hydrostatic part"};
    for (std::size_t i = 0; i < 4; ++i) {
      pressure_[i] = writer.add_time_series({"sensor_pressure" + suffix[i],
                                             {"time", "sensor"},
                                             "Pa",
                                             "GWM pressure at the sensor, " + part[i]});
      force_[i] =
          writer.add_time_series({"sensor_force" + suffix[i],
                                  {"time", "sensor"},
                                  "N",
                                  "GWM normal force on the panel (NaN: pressure sensor), " + part[i]});
    }
    history_.resize(sensors_.size());
    impact_history_.resize(sensors_.size());
  }

  /// A resumed run: the peak series of the `steps` records loaded from the earlier results.nc.
  void reload(const io::ResultsWriter& writer, std::size_t steps) {
    for (std::size_t k = 0; k < sensors_.size(); ++k) {
      const bool force = sensors_[k].is_force_sensor();
      history_[k].clear();
      impact_history_[k].clear();
      for (std::size_t step = 0; step < steps; ++step) {
        history_[k].push_back(writer.recorded_value(force ? force_[0] : pressure_[0], step, k));
        impact_history_[k].push_back(writer.recorded_value(force ? force_[1] : pressure_[1], step, k));
      }
    }
  }

  void record(io::ResultsWriter& writer, const slamming::ShipSensorLoads& l) {
    const std::array<const std::vector<double>*, 4> p{&l.pressure, &l.pressure_impact, &l.pressure_added_mass,
                                                      &l.pressure_hydrostatic};
    const std::array<const std::vector<double>*, 4> f{&l.force, &l.force_impact, &l.force_added_mass,
                                                      &l.force_hydrostatic};
    for (std::size_t i = 0; i < 4; ++i) {
      writer.set(pressure_[i], *p[i]);
      writer.set(force_[i], *f[i]);
    }
    for (std::size_t k = 0; k < sensors_.size(); ++k) {
      const bool force = sensors_[k].is_force_sensor();
      history_[k].push_back(force ? l.force[k] : l.pressure[k]);
      impact_history_[k].push_back(force ? l.force_impact[k] : l.pressure_impact[k]);
    }
  }

  /// The recorded load of every sensor (force panels: N; gauges: Pa) at every step from t = 0.
  [[nodiscard]] const std::vector<std::vector<double>>& history() const { return history_; }
  [[nodiscard]] std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& s : sensors_) out.push_back(s.name);
    return out;
  }

  /// Writes sensor_peak_mean3 and returns a note for the summary.
  std::string finish(io::ResultsWriter& writer) const {
    std::vector<double> peaks, impact_peaks;
    std::string note = "sensor peaks (mean of the 3 largest):";
    for (std::size_t k = 0; k < sensors_.size(); ++k) {
      peaks.push_back(slamming::mean_of_largest_peaks(history_[k], 3));
      impact_peaks.push_back(slamming::mean_of_largest_peaks(impact_history_[k], 3));
      note += fmt::format(" {} {:.4g} {}", sensors_[k].name, peaks.back(),
                          sensors_[k].is_force_sensor() ? "N" : "Pa");
    }
    writer.add_variable({"sensor_peak_mean3",
                         {"sensor"},
                         "N or Pa",
                         "mean of the three largest peaks of sensor_force (force sensors, N) or of "
                         "sensor_pressure (pressure sensors, Pa), see sensor_kind"},
                        peaks);
    writer.add_variable({"sensor_peak_mean3_impact",
                         {"sensor"},
                         "N or Pa",
                         "mean of the three largest peaks of the impact part (of sensor_force_impact or "
                         "sensor_pressure_impact, as sensor_peak_mean3)"},
                        impact_peaks);
    return note;
  }

 private:
  std::vector<slamming::ShipSensor> sensors_;
  std::array<io::ResultsWriter::VariableId, 4> pressure_{}, force_{};
  std::vector<std::vector<double>> history_;         ///< the peak series of each sensor, one value per record
  std::vector<std::vector<double>> impact_history_;  ///< its impact part
};

// What the run writes of either ship in the modes of `modal_coordinate` (rigid dofs, elastic modes):
// ModalShip's coordinates are those modes; BeamShip projects its nodal DOFs on them.
core::VectorX output_coordinates(const hydroelastic::ModalShip&, const core::VectorX& x) { return x; }
core::VectorX output_coordinates(const hydroelastic::BeamShip& ship, const core::VectorX& x) {
  return ship.modal_coordinates(x);
}
core::VectorX output_force(const hydroelastic::ModalShip&, const core::VectorX& f) { return f; }
core::VectorX output_force(const hydroelastic::BeamShip& ship, const core::VectorX& f) {
  return ship.modal_force(f);
}
core::MatrixX output_added_mass(const hydroelastic::ModalShip& ship) {
  return ship.flow().added_mass_infinite();
}
core::MatrixX output_added_mass(const hydroelastic::BeamShip& ship) { return ship.modal_added_mass(); }
// The slamming sections driven by the ship's coordinates (BeamShip: its nodal DOFs, no rigid ones).
std::unique_ptr<hydroelastic::ModalSlamming> ship_slamming(std::unique_ptr<slamming::ShipSlammingSections> s,
                                                           const hydroelastic::ModalShip& ship,
                                                           const structure::TimoshenkoBeam& beam,
                                                           const std::vector<rankine::RigidDof>& dofs,
                                                           const waves::IncidentWave* wave) {
  return std::make_unique<hydroelastic::ModalSlamming>(std::move(s), ship, beam, dofs, wave);
}
std::unique_ptr<hydroelastic::ModalSlamming> ship_slamming(std::unique_ptr<slamming::ShipSlammingSections> s,
                                                           const hydroelastic::BeamShip& ship,
                                                           const structure::TimoshenkoBeam& beam,
                                                           const std::vector<rankine::RigidDof>&,
                                                           const waves::IncidentWave* wave) {
  return std::make_unique<hydroelastic::ModalSlamming>(std::move(s), ship.nodal_modes(), ship.cut_modes(),
                                                       beam, std::vector<rankine::RigidDof>{}, wave);
}

class HydroelasticRun final : public PreparedRun {
 public:
  explicit HydroelasticRun(HydroelasticInput input) : input_(std::move(input)) {}

  core::RunSummary run(const RunContext& context) override {
    const auto start = std::chrono::steady_clock::now();
    const PlacedHullFlow flow = place_hull_flow(input_.rankine);
    const double gravity = input_.rankine.water.gravity;
    const double length = flow.setup.waterline_length;
    const FrameShift shift = frame_shift(flow, input_.case_file, input_.beam_line);
    BeamInput beam_input = beam_in_flow_frame(shift);
    std::vector<double> cuts;  // flow frame
    for (const double x : input_.cuts_x) cuts.push_back(shift.x(x));
    const structure::TimoshenkoBeam beam = build_beam(beam_input);
    check_mass(beam, flow);
    const structure::DryModes dry =
        structure::compute_dry_modes(beam, std::min<std::size_t>(beam.num_elements(), 40));

    rankine::WaveRunOptions options = rankine::wave_run_options_from(flow.setup.options);
    options.basis_flow = flow.basis_flow;
    apply_flow_forms(flow, options);
    double omega = 0.0;
    std::optional<RealisedSea> sea;
    if (input_.sea) {
      sea = realise_sea(*input_.sea, gravity);
      check_sea_for_run(*sea, *input_.sea,
                        static_cast<double>(run_steps(flow)) * flow.setup.options.time_step,
                        resolved_wavelength(input_.rankine, length), gravity, "hydroelastic");
      spdlog::info("hydroelastic: {}", sea->describe());
      options.heading = input_.sea->heading;
      options.components = sea->sea.components;
      options.sea_ramp_time = sea->ramp_time;
    }
    if (input_.waves) {
      omega = 2.0 * core::kPi / input_.waves->period;
      options.amplitude = 0.5 * input_.waves->height;
      options.heading = input_.waves->heading;
      options.frequencies = {omega};
      options.ramp_periods = input_.waves->ramp_periods;
    }
    hydroelastic::ModalShipOptions ship_options;
    ship_options.rigid_dofs = input_.dofs;
    ship_options.elastic_modes = input_.elastic_modes;
    ship_options.damping_ratio = input_.damping_ratio;
    ship_options.integrator = input_.integrator;
    ship_options.cuts_x = cuts;
    const bool acceleration_dependent =
        input_.slamming && input_.slamming->active() &&
        input_.slamming->options.applied_force != slamming::AppliedSlammingForce::impact;
    if (input_.slamming && input_.slamming->active() &&
        input_.slamming->options.applied_force == slamming::AppliedSlammingForce::total) {
      // The GWM's hydrostatic part ρgA(h), h from each section's keel, holds the sections' whole
      // still-water buoyancy (which the weight balances at the calm equilibrium) and its change in
      // waves (which C q, or the nonlinear restoring, holds): both counted twice (docs/validation.md).
      core::warn(
          "hydroelastic: slamming.applied_force total adds the GWM's hydrostatic part rho g A(h) to the "
          "structure: the sections' still-water buoyancy, already balanced by the weight, and the restoring "
          "that the flow's C q (or the nonlinear loads) already holds are counted twice, which lifts and "
          "trims the bow and weakens its slams. Use impact (the default) or dynamic");
    }
    ship_options.coupling_iterations =
        input_.coupling_iterations > 0 ? input_.coupling_iterations : (acceleration_dependent ? 20 : 1);
    ship_options.coupling_tolerance = input_.coupling_tolerance;
    ship_options.elastic_wave_radiation = input_.elastic_wave_radiation;
    ship_options.antisymmetric_elastic_local_damping = input_.antisymmetric_elastic_local_damping;
    if (!input_.springs.empty()) {
      ship_options.springs = core::MatrixX::Zero(6, 6);
      for (const auto& [dof, k] : input_.springs)
        ship_options.springs(static_cast<Eigen::Index>(dof), static_cast<Eigen::Index>(dof)) = k;
    }
    if (input_.beam_model) {
      hydroelastic::BeamShipOptions beam_options;
      beam_options.rigid_dofs = ship_options.rigid_dofs;
      beam_options.elastic_modes = ship_options.elastic_modes;
      beam_options.damping_ratio = ship_options.damping_ratio;
      beam_options.springs = ship_options.springs;
      beam_options.cuts_x = cuts;
      beam_options.coupling_iterations = input_.coupling_iterations > 0 ? input_.coupling_iterations : 20;
      beam_options.coupling_tolerance = input_.coupling_tolerance;
      beam_options.elastic_wave_radiation = input_.elastic_wave_radiation;
      beam_options.antisymmetric_elastic_local_damping = input_.antisymmetric_elastic_local_damping;
      return drive<hydroelastic::BeamShip>(
          context,
          {start, flow, shift, cuts, beam, options, omega, sea, beam_options.coupling_iterations,
           beam_options.coupling_tolerance, false},
          [&](const rankine::ShipFlow* shared_flow) {
            return std::make_unique<hydroelastic::BeamShip>(flow.setup.body, flow.setup.free_surface, options,
                                                            beam, dry, beam_options, shared_flow);
          });
    }
    return drive<hydroelastic::ModalShip>(
        context,
        {start, flow, shift, cuts, beam, options, omega, sea, ship_options.coupling_iterations,
         ship_options.coupling_tolerance, ship_options.integrator == hydroelastic::StructureIntegrator::abm4},
        [&](const rankine::ShipFlow* shared_flow) {
          return std::make_unique<hydroelastic::ModalShip>(flow.setup.body, flow.setup.free_surface, options,
                                                           beam, dry, ship_options, shared_flow);
        });
  }

  /// What run() sets up before the ship (lent to drive()).
  struct RunSetup {
    std::chrono::steady_clock::time_point start;
    const PlacedHullFlow& flow;
    const FrameShift& shift;
    const std::vector<double>& cuts;  ///< flow frame
    const structure::TimoshenkoBeam& beam;
    const rankine::WaveRunOptions& options;
    double omega = 0.0;
    const std::optional<RealisedSea>& sea;
    int coupling_iterations = 1;  ///< the fixed-point iterations' limit and tolerance
    double coupling_tolerance = 0.0;
    bool abm4 = false;  ///< the modal ship steps with ABM4 (structure.integrator)
  };

  /// The run of one kind of ship (hydroelastic::ModalShip or BeamShip) made by `make_ship`.
  template <class Ship>
  core::RunSummary drive(const RunContext& context, const RunSetup& setup,
                         const std::function<std::unique_ptr<Ship>(const rankine::ShipFlow*)>& make_ship) {
    constexpr bool kModalModel = std::is_same_v<Ship, hydroelastic::ModalShip>;
    const auto start = setup.start;
    const PlacedHullFlow& flow = setup.flow;
    const double gravity = input_.rankine.water.gravity;
    const double length = flow.setup.waterline_length;
    const FrameShift& shift = setup.shift;
    const std::vector<double>& cuts = setup.cuts;
    const structure::TimoshenkoBeam& beam = setup.beam;
    const rankine::WaveRunOptions& options = setup.options;
    const double omega = setup.omega;
    const std::optional<RealisedSea>& sea = setup.sea;
    const bool has_waves = input_.waves || sea;
    std::unique_ptr<Ship> ship;
    try {
      ship = make_ship(nullptr);
    } catch (const core::InputError& e) {
      throw_on_case_keys(e, input_.case_file);
    }
    const auto& modes = ship->modes();
    const auto n = static_cast<Eigen::Index>(modes.size());
    // The incident wave as the flow sees it (ramped over ramp_periods encounter periods).
    const double encounter_omega = input_.waves ? std::abs(options.encounter_frequency(omega)) : 1.0;
    std::unique_ptr<waves::IncidentWave> base_wave;
    if (sea) {
      base_wave = std::make_unique<waves::IrregularWave>(sea->sea.components, options.speed(), gravity);
    } else {
      base_wave = std::make_unique<waves::AiryWave>(
          waves::AiryWaveOptions{input_.waves ? options.amplitude : 0.0, input_.waves ? omega : 1.0,
                                 options.heading, 0.0, options.speed(), gravity});
    }
    const double wave_ramp_time =
        sea ? sea->ramp_time
            : (input_.waves ? input_.waves->ramp_periods * 2.0 * core::kPi / encounter_omega : 0.0);
    const waves::RampedWave ramped_wave(*base_wave, wave_ramp_time);
    std::unique_ptr<hydroelastic::ModalSlamming> slam;
    std::unique_ptr<Ship> unslammed;  // split_whipping: the same ship without slamming
    if (input_.slamming && input_.slamming->active()) {
      const auto so = slamming_options(shift, options.speed());
      try {
        auto sections = std::make_unique<slamming::ShipSlammingSections>(
            flow.floating.placed.translated(Vec3(-flow.reference_x, 0.0, 0.0)), so);
        slam = ship_slamming(std::move(sections), *ship, beam, input_.dofs, &ramped_wave);
      } catch (const core::InputError& e) {
        throw_on_case_keys(e, input_.case_file);
      }
      const auto& pre = slam->sections().preprocessing();
      spdlog::info(
          "slamming: {} sections, tables {} computed, {} loaded from the cache, {} shared ({:.2f} s)",
          slam->sections().num_sections(), pre.computed, pre.loaded, pre.shared, pre.seconds);
      // The same flow set-up (LU, Dirichlet-to-Neumann matrix, advection factors), shared.
      if (input_.split_whipping) unslammed = make_ship(&ship->flow());
    }
    use_nonlinear<Ship>(flow, {ship.get(), unslammed.get()}, has_waves ? &ramped_wave : nullptr);
    const auto steps = run_steps(flow);

    std::vector<double> wet(static_cast<std::size_t>(n), 0.0);
    for (Eigen::Index i = 0; i < n; ++i)
      wet[static_cast<std::size_t>(i)] = ship->wet_frequencies()[i] / (2.0 * core::kPi);

    io::ResultsWriter writer(
        context.output_directory,
        {"hydroelastic", input_.case_file, input_.case_text,
         "hydroelastic: flexible ship, Rankine flow and hull-girder modes", input_files()},
        {.resume = context.resume});
    std::vector<std::string> names;
    names.reserve(modes.size());
    for (const auto& mode : modes) names.push_back(mode.name());
    writer.add_dimension("mode", modes.size());
    writer.add_labels("mode", names);
    std::vector<double> dry_hz(static_cast<std::size_t>(n), 0.0);
    for (std::size_t e = 0; e < ship->num_elastic(); ++e)
      dry_hz[ship->num_rigid() + e] =
          ship->dry_frequencies()[static_cast<Eigen::Index>(e)] / (2.0 * core::kPi);
    writer.add_variable({"dry_frequency", {"mode"}, "Hz", "dry natural frequency of the mode (0: rigid dof)"},
                        dry_hz);
    writer.add_variable({"wet_frequency_estimate",
                         {"mode"},
                         "Hz",
                         "wet natural frequency with the infinite-frequency added mass, eig(K + C, M + a0), "
                         "of the eigenvector dominated by the mode"},
                        wet);
    {
      std::vector<double> a0(static_cast<std::size_t>(n * n));
      const core::MatrixX added_mass = output_added_mass(*ship);
      for (Eigen::Index i = 0; i < n; ++i)
        for (Eigen::Index j = 0; j < n; ++j) a0[static_cast<std::size_t>(i * n + j)] = added_mass(i, j);
      writer.add_dimension("mode_j", modes.size());
      writer.add_variable({"added_mass_infinite",
                           {"mode", "mode_j"},
                           "SI",
                           "infinite-frequency added mass a0 (i force, j motion)"},
                          a0);
    }
    std::vector<std::size_t> cut_nodes;
    if (!cuts.empty()) {
      writer.add_dimension("cut", cuts.size());
      std::vector<std::string> cut_labels;
      for (const double x : input_.cuts_x) cut_labels.push_back(fmt::format("x = {:.6g} m", x));
      writer.add_labels("cut", cut_labels);
      for (const double x : cuts) cut_nodes.push_back(beam.nearest_node(x));
      writer.add_variable({"cut_x", {"cut"}, "m", "x of the sectional-load cuts (hull file frame)"},
                          input_.cuts_x);
    }
    {
      // Every mode's vertical deflection at the beam nodes, so that w(x, t) = Σ q_k(t) w_k(x) can be
      // rebuilt from modal_coordinate (the sign of an elastic mode is the run's own).
      const auto& nodes = beam.node_x();
      writer.add_dimension("beam_node", nodes.size());
      std::vector<double> x_file, deflection;
      x_file.reserve(nodes.size());
      deflection.reserve(modes.size() * nodes.size());
      for (const double x : nodes) x_file.push_back(x - shift.offset.x());
      for (std::size_t k = 0; k < modes.size(); ++k)
        for (const double x : nodes) deflection.push_back(ship->mode_deflection(k, x));
      writer.add_variable({"beam_node_x", {"beam_node"}, "m", "x of the beam nodes (hull file frame)"},
                          x_file);
      writer.add_variable({"mode_deflection",
                           {"mode", "beam_node"},
                           "SI",
                           "vertical displacement (upward) of each mode at the beam nodes per unit modal "
                           "coordinate: heave 1, "
                           "pitch -(x - x_ref) (m/rad, bow down positive), elastic modes m per kg^0.5 m"},
                          deflection);
    }
    write_hull_scalars(writer, flow, {});
    const auto id_q =
        writer.add_time_series({"modal_coordinate",
                                {"time", "mode"},
                                "SI",
                                "modal coordinate (rigid: m, rad; elastic: kg^0.5 m, mass-normalised)"});
    const auto id_v =
        writer.add_time_series({"modal_velocity", {"time", "mode"}, "SI", "modal velocity dq/dt"});
    const auto id_iterations = writer.add_time_series(
        {"coupling_iterations",
         {"time"},
         "1",
         "evaluations of the slamming load in the step (1: explicit; abm4: force calls of the step)"});
    int iterations_now = 0, iterations_max = 0, unconverged = 0;
    std::optional<SensorOutput> sensor_output;
    std::optional<io::ResultsWriter::VariableId> id_slam_modal, id_slam, id_slam_impact, id_slam_added,
        id_slam_static, id_penetration, id_vbm_free, id_vbm_whip, id_vsf_free;
    if (slam) {
      const std::size_t ns = slam->sections().num_sections();
      writer.add_dimension("section", ns);
      std::vector<double> sx;
      for (std::size_t i = 0; i < ns; ++i) sx.push_back(slam->sections().section(i).x - shift.offset.x());
      writer.add_variable({"section_x", {"section"}, "m", "x of the slamming sections (hull file frame)"},
                          sx);
      id_slam_modal = writer.add_time_series({"modal_slamming_force",
                                              {"time", "mode"},
                                              "SI",
                                              "generalised slamming force on each mode (the applied part)"});
      id_slam = writer.add_time_series(
          {"slamming_force", {"time", "section"}, "N m-1", "GWM vertical force per length, total (upward)"});
      id_slam_impact = writer.add_time_series(
          {"slamming_force_impact", {"time", "section"}, "N m-1", "impact part (rho hdot^2 Pv)"});
      id_slam_added = writer.add_time_series(
          {"slamming_force_added_mass", {"time", "section"}, "N m-1", "added-mass part (rho hddot Pw)"});
      id_slam_static = writer.add_time_series(
          {"slamming_force_hydrostatic", {"time", "section"}, "N m-1", "hydrostatic part"});
      id_penetration = writer.add_time_series(
          {"section_penetration", {"time", "section"}, "m", "relative penetration h of each section"});
      if (!slam->sections().options().sensors.empty())
        sensor_output.emplace(writer, slam->sections(), shift.offset);
      if (unslammed && !cuts.empty()) {
        id_vbm_free = writer.add_time_series({"vertical_bending_moment_without_slamming",
                                              {"time", "cut"},
                                              "N m",
                                              "VBM of the same ship without slamming (split_whipping)"});
        id_vbm_whip = writer.add_time_series({"whipping_vertical_bending_moment",
                                              {"time", "cut"},
                                              "N m",
                                              "VBM with slamming minus VBM without (split_whipping)"});
        id_vsf_free = writer.add_time_series({"vertical_shear_force_without_slamming",
                                              {"time", "cut"},
                                              "N",
                                              "VSF of the same ship without slamming (split_whipping)"});
      }
    }
    std::vector<io::ResultsWriter::VariableId> id_rigid;
    for (const auto d : input_.dofs) {
      id_rigid.push_back(writer.add_time_series(
          {std::string("motion_") + std::string(rankine::dof_name(d)),
           {"time"},
           d == rankine::RigidDof::roll || d == rankine::RigidDof::pitch || d == rankine::RigidDof::yaw
               ? "rad"
               : "m",
           fmt::format("rigid {} about the reference point", rankine::dof_name(d))}));
    }
    std::optional<hydroelastic::ModalSlamming::Result> slam_now;  // the slamming of the step being taken
    double vbm_max = 0.0, vbm_min = 0.0;                          // first cut, force summation
    std::optional<io::ResultsWriter::VariableId> id_vbm, id_vsf, id_vbm_modal;
    if (!cuts.empty()) {
      id_vbm = writer.add_time_series({"vertical_bending_moment",
                                       {"time", "cut"},
                                       "N m",
                                       "vertical bending moment, force summation (hogging +)"});
      id_vsf = writer.add_time_series({"vertical_shear_force",
                                       {"time", "cut"},
                                       "N",
                                       "vertical shear force, force summation (fore part on aft part)"});
      id_vbm_modal = writer.add_time_series({"vertical_bending_moment_modal",
                                             {"time", "cut"},
                                             "N m",
                                             "vertical bending moment, modal superposition (hogging +)"});
    }
    // Sectional loads of a ship state (force summation), with the slamming's share when it is on.
    const auto cut_loads = [&](const Ship& which, const typename Ship::State& s, bool with_slamming) {
      return which.section_loads(s, with_slamming && slam_now ? slam_now->cut_force : core::VectorX());
    };
    std::optional<io::ResultsWriter::VariableId> id_wave;
    if (has_waves) {
      id_wave = writer.add_time_series(
          {"wave_elevation", {"time"}, "m", "incident wave at the reference point (ramped)"});
    }

    core::VectorX q0;
    if (input_.initial) {
      q0 = core::VectorX::Zero(n);
      bool found = false;
      for (Eigen::Index i = 0; i < n; ++i) {
        if (modes[static_cast<std::size_t>(i)].name() == input_.initial->mode) {
          q0[i] = input_.initial->value;
          found = true;
        }
      }
      if (!found)
        throw core::InputError(input_.case_file, 0, "initial.mode",
                               fmt::format("expected one of the run's modes ({}), found '{}'",
                                           fmt::join(names, ", "), input_.initial->mode));
    }
    spdlog::info(
        "hydroelastic: hull {}, L = {:.4g} m, {} body + {} free-surface panels (half), {} rigid + {} elastic "
        "modes, dt = {:.4g} s, {} steps",
        flow.floating.hull.mesh.name(), length, flow.setup.body.size(), flow.setup.free_surface.size(),
        ship->num_rigid(), ship->num_elastic(), options.time_step, steps);
    for (auto* s : {ship.get(), unslammed.get()}) {
      if (s == nullptr) continue;
      if (sea) {
        s->start_sea(q0);
      } else {
        s->start(input_.waves ? 0 : -1, q0);
      }
    }
    hydroelastic::ModalLoad slam_load;
    if (slam) {
      slam_load = [&](double t, const core::VectorX& q, const core::VectorX& v, const core::VectorX& a) {
        slam_now = slam->compute(t, q, v, a);
        return slam_now->modal_force;
      };
      slam_now =
          slam->compute(0.0, ship->state().displacement, ship->state().velocity, ship->state().acceleration);
    }
    // The checkpoint: the summary's running values, then each steppable part's committed state.
    constexpr double kCheckpointVersion = 1.0;
    const auto checkpoint = [&]() {
      core::StateWriter out;
      out.put(kCheckpointVersion);
      out.put(vbm_max);
      out.put(vbm_min);
      out.put(iterations_max);
      out.put(unconverged);
      ship->append_state(out);
      if (unslammed) unslammed->append_state(out);
      if (slam) slam->append_state(out);
      return out.release();
    };
    const auto restore = [&](const std::vector<double>& state) {
      core::StateReader in(state, writer.path().string());
      if (in.get() != kCheckpointVersion)
        throw core::InputError(writer.path().string(), 0, "checkpoint",
                               "expected a hydroelastic checkpoint of this version: run without --resume");
      vbm_max = in.get();
      vbm_min = in.get();
      iterations_max = static_cast<int>(in.get());
      unconverged = static_cast<int>(in.get());
      ship->restore_state(in);
      if (unslammed) unslammed->restore_state(in);
      if (slam) slam->restore_state(in);
      in.finish();
    };
    // An irregular sea: the VBM and VSF series of every cut, with and without slamming, and the sensor
    // loads, for the statistics after the run (their dimensions now, before the first record). The peaks are
    // at most one per period of the fastest response: the highest mode's wet frequency or the fastest
    // encounter.
    std::vector<std::vector<double>> vbm_history, vbm_free_history, vsf_history, vsf_free_history;
    std::optional<SeaStatisticsOutput> vbm_statistics;
    if (sea) write_sea_components(writer, *sea);
    if (sea && (id_vbm || sensor_output)) {
      double fastest = 0.0;  // Hz
      for (const double f : wet) fastest = std::max(fastest, f);
      for (const auto& c : sea->sea.components)
        fastest = std::max(
            fastest, std::abs(options.encounter_frequency(c.frequency, c.direction)) / (2.0 * core::kPi));
      const double after_ramp =
          std::max(0.0, static_cast<double>(steps) * options.time_step - sea->ramp_time);
      const auto first = static_cast<std::size_t>(std::ceil(sea->ramp_time / options.time_step - 1e-9));
      vbm_statistics.emplace(writer, steps + 1 > first ? steps + 1 - first : 0, options.time_step,
                             static_cast<std::size_t>(std::ceil(1.5 * after_ramp * fastest)) + 4,
                             input_.statistics);
    }
    const auto record = [&](const typename Ship::State& s) {
      writer.begin_step(s.time);
      const core::VectorX q = output_coordinates(*ship, s.displacement);
      const core::VectorX v = output_coordinates(*ship, s.velocity);
      writer.set(id_q, std::span<const double>(q.data(), static_cast<std::size_t>(n)));
      writer.set(id_v, std::span<const double>(v.data(), static_cast<std::size_t>(n)));
      writer.set(id_iterations, static_cast<double>(iterations_now));
      for (std::size_t r = 0; r < id_rigid.size(); ++r)
        writer.set(id_rigid[r], q[static_cast<Eigen::Index>(r)]);
      const std::vector<hydroelastic::CutLoads> with_slamming =
          id_vbm ? cut_loads(*ship, s, true) : std::vector<hydroelastic::CutLoads>();
      if (id_vbm) {
        std::vector<double> vbm, vsf, modal;
        for (const auto& l : with_slamming) {
          vbm.push_back(l.vertical_bending_moment);
          vsf.push_back(l.vertical_shear_force);
        }
        for (const auto node : cut_nodes)
          modal.push_back(ship->vertical_bending_moment(s.displacement, node));
        writer.set(*id_vbm, vbm);
        writer.set(*id_vsf, vsf);
        if (sea) {
          vbm_history.resize(vbm.size());
          vsf_history.resize(vsf.size());
          for (std::size_t c = 0; c < vbm.size(); ++c) {
            vbm_history[c].push_back(vbm[c]);
            vsf_history[c].push_back(vsf[c]);
          }
        }
        writer.set(*id_vbm_modal, modal);
        if (!vbm.empty()) {
          vbm_max = std::max(vbm_max, vbm.front());
          vbm_min = std::min(vbm_min, vbm.front());
        }
      }
      if (id_wave) writer.set(*id_wave, ramped_wave.elevation(0.0, 0.0, s.time));
      if (slam && slam_now) {
        const auto& r = *slam_now;
        const core::VectorX modal_force = output_force(*ship, r.modal_force);
        writer.set(*id_slam_modal, std::span<const double>(modal_force.data(), static_cast<std::size_t>(n)));
        std::vector<double> total, impact, added, hydrostatic, h;
        for (std::size_t i = 0; i < r.loads.sections.size(); ++i) {
          total.push_back(r.loads.sections[i].vertical_force);
          impact.push_back(r.loads.sections[i].vertical_force_impact);
          added.push_back(r.loads.sections[i].vertical_force_added_mass);
          hydrostatic.push_back(r.loads.sections[i].vertical_force_hydrostatic);
          h.push_back(r.states[i].penetration);
        }
        writer.set(*id_slam, total);
        writer.set(*id_slam_impact, impact);
        writer.set(*id_slam_added, added);
        writer.set(*id_slam_static, hydrostatic);
        writer.set(*id_penetration, h);
        if (sensor_output) sensor_output->record(writer, r.loads.sensors);
      }
      if (id_vbm_free) {
        std::vector<double> free, whip, free_vsf;
        const auto without = cut_loads(*unslammed, unslammed->state(), false);
        for (std::size_t c = 0; c < with_slamming.size(); ++c) {
          free.push_back(without[c].vertical_bending_moment);
          whip.push_back(with_slamming[c].vertical_bending_moment - free.back());
          free_vsf.push_back(without[c].vertical_shear_force);
        }
        writer.set(*id_vbm_free, free);
        writer.set(*id_vbm_whip, whip);
        writer.set(*id_vsf_free, free_vsf);
        if (sea) {
          vbm_free_history.resize(free.size());
          vsf_free_history.resize(free.size());
          for (std::size_t c = 0; c < free.size(); ++c) {
            vbm_free_history[c].push_back(free[c]);
            vsf_free_history[c].push_back(free_vsf[c]);
          }
        }
      }
      // The state after this step, for `run --resume`: built when the record is about to be
      // flushed (and at t = 0, so that the file always holds one).
      if (writer.steps() == 0 || writer.flush_due()) writer.set_checkpoint(checkpoint());
      writer.end_step();
    };
    // `run --resume`: the records of the earlier results.nc up to its last checkpoint, and the state
    // there; the loop continues with the next step (bitwise the uninterrupted run).
    std::size_t first_step = 1;
    bool resumed = false;
    if (context.resume) {
      const std::size_t loaded = writer.resume_from_existing();
      if (loaded > 0) {
        if (writer.resumed_checkpoint().empty())
          throw core::InputError(
              writer.path().string(), 0, "checkpoint",
              "expected a checkpoint with the records: run without --resume to start over");
        restore(writer.resumed_checkpoint());
        if (sensor_output) sensor_output->reload(writer, loaded);
        if (sea && id_vbm) {
          // The statistics need the whole record: the steps before the checkpoint, as recorded.
          vbm_history.assign(cuts.size(), {});
          vsf_history.assign(cuts.size(), {});
          if (id_vbm_free) {
            vbm_free_history.assign(cuts.size(), {});
            vsf_free_history.assign(cuts.size(), {});
          }
          for (std::size_t step = 0; step < loaded; ++step) {
            for (std::size_t c = 0; c < cuts.size(); ++c) {
              vbm_history[c].push_back(writer.recorded_value(*id_vbm, step, c));
              vsf_history[c].push_back(writer.recorded_value(*id_vsf, step, c));
              if (id_vbm_free) {
                vbm_free_history[c].push_back(writer.recorded_value(*id_vbm_free, step, c));
                vsf_free_history[c].push_back(writer.recorded_value(*id_vsf_free, step, c));
              }
            }
          }
        }
        first_step = loaded;
        resumed = true;
      }
    }
    if (!resumed) record(ship->state());
    std::unique_ptr<HydroelasticSnapshots> snapshots;
    if (input_.snapshots.every > 0) {
      snapshots = std::make_unique<HydroelasticSnapshots>(
          context.output_directory, input_.snapshots, flow.setup.body, flow.setup.free_surface, *ship,
          ramped_wave, input_.rankine.water.density, input_.rankine.water.gravity);
    }
    core::ProgressReporter progress(steps, "hydroelastic");
    const auto loop_start = std::chrono::steady_clock::now();
    for (std::size_t step = first_step; step <= steps; ++step) {
      auto pair = hydroelastic::compute_ship_pair(*ship, slam_load, unslammed.get());
      auto& next = pair.first;
      iterations_now = next.iterations;
      iterations_max = std::max(iterations_max, next.iterations);
      const bool iterated = setup.coupling_iterations > 1 || setup.abm4;
      if (iterated && next.residual > setup.coupling_tolerance) {
        if (!(next.residual < 1.0)) {
          throw core::NumericalError(
              fmt::format("hydroelastic: the coupling iteration diverged at t = {:.4g} s, step {} (relative "
                          "change of the acceleration {:.3g} after {} iterations)",
                          next.state.time, step, next.residual, next.iterations));
        }
        if (unconverged++ == 0) {
          core::warn(
              "hydroelastic: the coupling iteration did not converge at t = {:.4g} s, step {}: relative "
              "change {:.3g} after {} iterations (coupling.iterations, coupling.tolerance)",
              next.state.time, step, next.residual, next.iterations);
        }
      }
      ship->commit(std::move(next));
      if (snapshots) snapshots->record(step);
      if (slam) slam->commit(*slam_now);
      if (unslammed) unslammed->commit(std::move(*pair.second));
      record(ship->state());
      progress.update(step);
    }
    progress.finish();
    const double loop_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - loop_start).count();

    core::RunSummary summary;
    summary.case_kind = "hydroelastic";
    summary.steps = steps;
    summary.notes.push_back(
        fmt::format("hull {}: L = {:.4g} m, beam mass {:.6g} kg ({:+.2f} % of the displacement); {} rigid "
                    "dofs + {} vertical "
                    "bending modes",
                    flow.floating.hull.mesh.name(), length, beam.total_mass(),
                    100.0 * (beam.total_mass() / flow.floating.hydrostatics.displacement_mass - 1.0),
                    ship->num_rigid(), ship->num_elastic()));
    for (std::size_t e = 0; e < ship->num_elastic(); ++e) {
      const std::size_t i = ship->num_rigid() + e;
      std::string line = fmt::format("{}: dry {:.4g} Hz, wet (a0) {:.4g} Hz", names[i], dry_hz[i], wet[i]);
      if (options.speed() != 0.0) {
        line += fmt::format("; computed forward-speed local damping b0 as a damping ratio {:.3g} ({})",
                            ship->local_damping_ratios()[static_cast<Eigen::Index>(i)],
                            input_.antisymmetric_elastic_local_damping
                                ? "its symmetric part dropped: elastic_local_damping antisymmetric"
                                : "applied: elastic_local_damping computed");
      }
      summary.notes.push_back(std::move(line));
    }
    if (!cut_nodes.empty())
      summary.notes.push_back(
          fmt::format("VBM at x = {:.4g} m: hogging peak {:.4g} N m, sagging peak {:.4g} N m",
                      input_.cuts_x.front(), vbm_max, vbm_min));
    if (slam && kModalModel) {
      summary.notes.push_back(
          fmt::format("coupling: up to {} evaluations of the slamming load per step ({}); {} "
                      "steps not converged",
                      iterations_max,
                      setup.abm4 ? "ABM4: force calls of the two evaluations, each an Aitken fixed point"
                                 : (setup.coupling_iterations > 1 ? "Aitken fixed point" : "explicit"),
                      unconverged));
    }
    if constexpr (!kModalModel) {
      summary.notes.push_back(fmt::format(
          "coupling (model: beam, {} nodal coordinates, Newmark): up to {} evaluations of the flow and "
          "loads per step (Aitken fixed point, tolerance {:.3g}); {} steps not converged",
          ship->num_coordinates(), iterations_max, setup.coupling_tolerance, unconverged));
    }
    if (sensor_output) summary.notes.push_back(sensor_output->finish(writer));
    if (sea) {
      summary.notes.push_back(sea->describe());
      if (vbm_statistics) {
        std::vector<std::string> labels;
        for (const double x : input_.cuts_x) labels.push_back(fmt::format("x = {:.6g} m", x));
        for (auto& line :
             vbm_statistics->write(writer, vbm_history, id_vbm_free ? &vbm_free_history : nullptr,
                                   options.time_step, sea->ramp_time, labels))
          summary.notes.push_back(std::move(line));
        for (auto& line : vbm_statistics->write(writer, vsf_quantity(), vsf_history,
                                                id_vsf_free ? &vsf_free_history : nullptr, options.time_step,
                                                sea->ramp_time, labels))
          summary.notes.push_back(std::move(line));
        if (sensor_output)
          for (auto& line :
               vbm_statistics->write(writer, sensor_load_quantity(), sensor_output->history(), nullptr,
                                     options.time_step, sea->ramp_time, sensor_output->names()))
            summary.notes.push_back(std::move(line));
      }
    }
    if (snapshots) {
      summary.notes.push_back(fmt::format("ParaView series: {} ({} snapshots) and free_surface.pvd beside it",
                                          snapshots->hull_path().string(), snapshots->size()));
    }
    if (input_.nonlinear.active()) summary.notes.push_back(nonlinear_line(flow));
    summary.notes.push_back(fmt::format("time step {:.4g} s, {} steps; flow setup {:.2f} s",
                                        options.time_step, steps, ship->flow().setup_seconds()));
    if (steps >= first_step) {
      // The bandwidth floor of a step: one read of the dense flow operators of every parity group
      // (rankine::step_stream_bytes; the ship without slamming shares the ship's), timed on this
      // machine now.
      const double bytes =
          static_cast<double>(ship->flow().groups().size()) *
          rankine::step_stream_bytes(flow.setup.free_surface.size(),
                                     2 * (options.frequencies.size() + options.components.size()),
                                     unslammed ? 2 : 1);
      const double floor = core::best_stream_seconds(static_cast<std::size_t>(bytes / 8.0), 5);
      const double per_step = loop_seconds / static_cast<double>(steps + 1 - first_step);
      summary.notes.push_back(fmt::format(
          "time loop {:.3g} s, {:.3g} ms per step; bandwidth floor {:.3g} ms per step ({:.3g} MB of flow "
          "operators read once), {:.2g} x the floor",
          loop_seconds, 1e3 * per_step, 1e3 * floor, 1e-6 * bytes, per_step / floor));
    }
    return finish_run(writer, std::move(summary), start);
  }

  void check_inputs() const override {
    (void)float_hull(input_.rankine.hull, input_.rankine.condition, input_.rankine.water);
  }
  [[nodiscard]] bool can_resume() const override { return true; }

  /// The `slamming:` options in the flow frame (stations, sensors), with the water and the speed.
  [[nodiscard]] slamming::ShipSlammingSectionsOptions slamming_options(const FrameShift& shift,
                                                                       double speed) const {
    auto so = input_.slamming->options;
    for (auto& x : so.x_range) x = shift.x(x);
    for (auto& r : so.regions)
      for (auto& x : r.x_range) x = shift.x(x);
    so.density = input_.rankine.water.density;
    so.gravity = input_.rankine.water.gravity;
    so.forward_speed = speed;
    so.pitch_reference_x = 0.0;
    so.message_offset = shift.offset;
    for (auto& sensor : so.sensors) sensor.position += shift.offset;
    return so;
  }

  /// The flow's cost model for the steps of the run (the ship, and the ship without slamming of
  /// `split_whipping`, which shares the ship's flow set-up), the GWM tables, and the nonlinear loads.
  [[nodiscard]] std::optional<core::RunEstimate> estimate() const override {
    const PlacedHullFlow flow = place_hull_flow(input_.rankine, false);
    const bool twin = input_.split_whipping && input_.slamming && input_.slamming->active();
    rankine::FlowRunShape shape;
    shape.body_unknowns = flow.setup.body.size();
    shape.free_surface_unknowns = flow.setup.free_surface.size();
    shape.groups = 1;  // the ship without slamming shares the ship's set-up (rankine::ShipFlow::twin)
    shape.groups_held = 1;
    // `model: beam`: a flow step per fixed-point iteration, about 3 per step (docs/validation.md).
    // The ship without slamming reads the shared operator in the same pass as the ship
    // (rankine::ShipFlow::form_normal_derivatives): one pass per step for both.
    shape.steps = static_cast<double>(run_steps(flow)) * (input_.beam_model ? 3.0 : 1.0);
    core::RunEstimate e;
    rankine::add_flow_estimate(e, shape, twin ? "ship and ship without slamming" : "ship");
    if (input_.slamming && input_.slamming->active()) {
      int sections = 0;
      for (const auto& r : input_.slamming->options.resolved_regions()) sections += r.num_sections;
      slamming::add_table_estimate(
          e, static_cast<std::size_t>(sections),
          static_cast<std::size_t>(input_.slamming->options.table.num_contact_points));
    }
    if (input_.nonlinear.active())
      rankine::add_nonlinear_load_estimate(
          e, nonlinear_hull_mesh(input_.nonlinear, flow.floating.placed).full().num_panels(), shape.steps);
    return e;
  }

  /// The grid and its free-surface stability estimate, the time-step limits of the modes retained
  /// (from the dry frequencies: the wet ones are lower, so the limits are conservative), the slamming
  /// sections and a memory estimate. No solve.
  std::vector<std::string> check_report() const override {
    const PlacedHullFlow flow = place_hull_flow(input_.rankine, false);
    const auto& setup = flow.setup;
    std::vector<std::string> lines;
    lines.push_back(
        fmt::format("ship path: {} body + {} free-surface panels (half), L = {:.4g} m; free-surface "
                    "stability estimate dt <= {:.4g} s; time step {:.4g} s",
                    setup.body.size(), setup.free_surface.size(), setup.waterline_length,
                    setup.estimated_stable_time_step, setup.options.time_step));
    if (auto cache = flow_cache_check_line(input_.rankine, flow)) lines.push_back(*cache);
    BeamInput beam_input = beam_in_flow_frame(frame_shift(flow, input_.case_file, input_.beam_line));
    const structure::TimoshenkoBeam beam = build_beam(beam_input);
    const structure::DryModes dry =
        structure::compute_dry_modes(beam, std::min<std::size_t>(beam.num_elements(), 40));
    const auto elastic = hydroelastic::vertical_bending_modes(dry, input_.elastic_modes);
    if (!elastic.empty() && input_.beam_model) {
      const double omega = dry.angular_frequencies[static_cast<Eigen::Index>(elastic.back())];
      lines.push_back(fmt::format(
          "structure: model beam (Newmark on the beam's vertical-plane nodal DOFs, unconditionally stable); "
          "outputs in {} rigid + {} vertical bending modes, the highest {} at {:.4g} Hz dry: 20 steps per "
          "period dt <= {:.4g} s",
          input_.dofs.size(), elastic.size(), dry.kinds[elastic.back()], omega / (2.0 * core::kPi),
          2.0 * core::kPi / (20.0 * omega)));
    } else if (!elastic.empty()) {
      const double omega = dry.angular_frequencies[static_cast<Eigen::Index>(elastic.back())];
      if (input_.integrator == hydroelastic::StructureIntegrator::abm4) {
        lines.push_back(fmt::format(
            "modes: {} rigid + {} vertical bending, the highest {} at {:.4g} Hz dry: ABM4 (PECE; stable on "
            "the real axis for dt lambda > -1.285, weakly unstable on the imaginary one) refuses a growth "
            "above {:.2g} % per step, dt < {:.4g} s undamped; dt omega <= {}: dt <= {:.4g} s",
            input_.dofs.size(), elastic.size(), dry.kinds[elastic.back()], omega / (2.0 * core::kPi),
            100.0 * (hydroelastic::kAbm4GrowthLimit - 1.0), hydroelastic::abm4_undamped_step_limit() / omega,
            hydroelastic::kAbm4RecommendedStep, hydroelastic::kAbm4RecommendedStep / omega));
      } else {
        lines.push_back(
            fmt::format("modes: {} rigid + {} vertical bending, the highest {} at {:.4g} Hz dry: the "
                        "explicit scheme needs dt < {:.4g} s, 20 steps per period dt <= {:.4g} s",
                        input_.dofs.size(), elastic.size(), dry.kinds[elastic.back()],
                        omega / (2.0 * core::kPi), 2.0 / omega, 2.0 * core::kPi / (20.0 * omega)));
      }
    }
    if (input_.slamming && input_.slamming->active()) {
      int sections = 0;
      for (const auto& r : input_.slamming->options.resolved_regions()) sections += r.num_sections;
      lines.push_back(
          fmt::format("slamming: {} GWM sections x {} contact points (tables preprocessed once{})", sections,
                      input_.slamming->options.table.num_contact_points,
                      input_.slamming->options.cache_directory.empty() ? "" : ", cached on disk"));
      // The stations and the sensors as the run places them (no tables): a bad one exits 2 here.
      const auto so = slamming_options(frame_shift(flow, input_.case_file, input_.beam_line), 0.0);
      try {
        slamming::ShipSlammingSections::check(
            flow.floating.placed.translated(Vec3(-flow.reference_x, 0.0, 0.0)), so);
      } catch (const core::InputError& e) {
        throw_on_case_keys(e, input_.case_file);
      }
      const auto& sensors = input_.slamming->options.sensors;
      if (!sensors.empty()) {
        const auto panels = std::count_if(sensors.begin(), sensors.end(),
                                          [](const slamming::ShipSensor& s) { return s.is_force_sensor(); });
        lines.push_back(
            fmt::format("sensors: {} force panels, {} pressure gauges, each on the hull and on a "
                        "section",
                        panels, static_cast<std::ptrdiff_t>(sensors.size()) - panels));
      }
    }
    if (input_.nonlinear.active()) lines.push_back(nonlinear_line(flow));
    if (input_.sea) {
      // The realised sea and its checks against the run (repeat period, resolved peak wave).
      const auto sea = realise_sea(*input_.sea, input_.rankine.water.gravity);
      check_sea_for_run(sea, *input_.sea, static_cast<double>(run_steps(flow)) * setup.options.time_step,
                        resolved_wavelength(input_.rankine, setup.waterline_length),
                        input_.rankine.water.gravity, "hydroelastic");
      lines.push_back(sea.describe());
    }
    // The dense operators of one parity group (shared by the two ships of split_whipping).
    const double bytes = rankine::flow_operator_bytes(setup.body.size(), setup.free_surface.size());
    lines.push_back(fmt::format("memory: about {:.3g} GB for the flow operators", bytes / 1e9));
    return lines;
  }

 private:
  /// The `nonlinear:` block: the weakly nonlinear FK and restoring on the deformed hull up to the
  /// deck replace C q and the linear FK in every ship of the run (docs/theory/hydroelastic.md §6).
  template <class Ship>
  void use_nonlinear(const PlacedHullFlow& flow, std::initializer_list<Ship*> ships,
                     const waves::IncidentWave* wave) const {
    if (!input_.nonlinear.active()) return;
    const auto hull = nonlinear_hull_mesh(input_.nonlinear, flow.floating.placed)
                          .translated(Vec3(-flow.reference_x, 0.0, 0.0));
    for (auto* s : ships)
      if (s != nullptr) s->use_nonlinear_loads(hull, wave, input_.nonlinear.stretching);
  }
  /// Steps of the run: the given duration, or the ramp plus 10 encounter periods (calm water: the
  /// flow's default, 40 √(L/g)).
  [[nodiscard]] std::size_t run_steps(const PlacedHullFlow& flow) const {
    double duration = input_.rankine.settings.duration;
    if (!(duration > 0.0)) {
      if (input_.waves) {
        // ω_e from the set-up's speed (`check` places the flow without its basis flow).
        const double omega = 2.0 * core::kPi / input_.waves->period;
        const double encounter = std::abs(omega - omega * omega / input_.rankine.water.gravity *
                                                      flow.setup.speed * std::cos(input_.waves->heading));
        duration = (input_.waves->ramp_periods + 10.0) * 2.0 * core::kPi / encounter;
      } else {
        duration = flow.setup.options.duration;
      }
    }
    return static_cast<std::size_t>(std::llround(duration / flow.setup.options.time_step));
  }

  [[nodiscard]] std::string nonlinear_line(const PlacedHullFlow& flow) const {
    return fmt::format(
        "nonlinear: Froude-Krylov and restoring on the deformed hull up to the deck ({} panels, full), {} "
        "crest stretching, in place of C q and the linear Froude-Krylov force",
        nonlinear_hull_mesh(input_.nonlinear, flow.floating.placed).full().num_panels(),
        input_.nonlinear.stretching == rankine::CrestStretching::wheeler ? "Wheeler" : "linear");
  }

  /// The beam input moved to the flow frame (the hull's placement and `beam_offset`), with the cuts
  /// as nodes.
  [[nodiscard]] BeamInput beam_in_flow_frame(const FrameShift& shift) const {
    BeamInput beam_input = input_.beam;
    FrameShift beam_shift = shift;
    beam_shift.offset += input_.beam_offset;
    shift_beam(beam_input.definition, beam_shift);
    for (const double x : input_.cuts_x) beam_input.definition.required_nodes.push_back(shift.x(x));
    return beam_input;
  }

  /// The beam carries the ship's mass: its total within 1 % of the displacement and its centre of
  /// gravity within 1 % of L of the centre of buoyancy (hydrostatic equilibrium).
  void check_mass(const structure::TimoshenkoBeam& beam, const PlacedHullFlow& flow) const {
    const auto& hs = flow.floating.hydrostatics;
    double mass = 0.0, moment = 0.0;
    for (const auto& p : hydroelastic::beam_mass_points(beam)) {
      mass += p.mass;
      moment += p.mass * p.position.x();
    }
    std::vector<core::InputProblem> problems;
    if (std::abs(mass / hs.displacement_mass - 1.0) > 0.01)
      problems.push_back(
          {input_.case_file, input_.beam_line, 0, "beam",
           fmt::format("expected the beam to carry the displacement {:.6g} kg within 1 % (hydrostatic "
                       "equilibrium), found {:.6g} kg",
                       hs.displacement_mass, mass)});
    const double lcb = hs.centre_of_buoyancy.x() - flow.reference_x;
    if (mass > 0.0 && std::abs(moment / mass - lcb) > 0.01 * flow.setup.waterline_length)
      problems.push_back(
          {input_.case_file, input_.beam_line, 0, "beam",
           fmt::format("expected the beam's centre of gravity above the centre of buoyancy within 1 % "
                       "of L, found {:+.3g} m from it",
                       moment / mass - lcb)});
    if (!problems.empty()) throw core::InputError(std::move(problems));
  }

  HydroelasticInput input_;
};

}  // namespace

std::unique_ptr<PreparedRun> prepare_hydroelastic(io::CaseDocument& doc, io::CaseNode root) {
  HydroelasticInput in;
  in.case_file = doc.display_name();
  if (!root.has("hull")) root.problem("hull", "expected a `hull:` block (the coupled run needs a ship hull)");
  in.rankine = read_hull_rankine_input(doc, root);
  in.dofs = read_rankine_dofs(root, {rankine::RigidDof::heave, rankine::RigidDof::pitch});
  {
    auto structure = root.required_section("structure");
    in.beam_model = structure.choice("model", {"modes", "beam"}, "modes") == "beam";
    auto beam = structure.required_section("beam");
    in.beam_line = beam.line();
    in.beam = read_beam_input(doc, beam);
    in.elastic_modes = static_cast<std::size_t>(structure.number(
        "elastic_modes", 3.0, io::NumberRange::at_least(0.0), "elastic vertical bending modes"));
    in.damping_ratio =
        structure.number("damping_ratio", 0.02, io::NumberRange::non_negative(), "of critical");
    in.integrator = structure.choice("integrator", {"verlet", "abm4"}, "verlet") == "abm4"
                        ? hydroelastic::StructureIntegrator::abm4
                        : hydroelastic::StructureIntegrator::verlet;
    if (in.beam_model && in.integrator == hydroelastic::StructureIntegrator::abm4) {
      structure.problem("integrator",
                        "expected `integrator` with `model: modes` only: `model: beam` (Variant A) steps the "
                        "beam's nodes with Newmark-beta");
    }
    if (auto offset = structure.optional_section("beam_offset")) {
      in.beam_offset.x() = offset->number("x", 0.0, io::NumberRange::any(), "m");
      in.beam_offset.z() = offset->number("z", 0.0, io::NumberRange::any(), "m");
      offset->finish();
    }
    structure.finish();
  }
  in.springs = read_springs(root);
  auto waves = root.optional_section("waves");
  if (waves && is_irregular_sea(*waves)) {
    in.sea = read_sea(*waves, in.case_file);
    waves->finish();
    if (!(in.rankine.settings.duration > 0.0))
      root.problem("time", "an irregular sea needs `time.duration` (s): the length of the record to compute");
    in.statistics = read_statistics_settings(root);
  } else if (waves) {
    RegularWaveInput w;
    w.height = waves->number("height", 0.0, io::NumberRange::positive(), "m (crest to trough)");
    w.period = waves->number("period", 0.0, io::NumberRange::positive(), "s");
    w.heading = waves->angle_deg("heading_deg", 180.0);
    w.ramp_periods = waves->number("ramp_periods", 3.0, io::NumberRange::non_negative(), "encounter periods");
    if (!waves->has("height") || !waves->has("period"))
      waves->problem("period", "expected a regular wave: `height` (m) and `period` (s)");
    waves->finish();
    in.waves = w;
  }
  if (auto initial = root.optional_section("initial")) {
    InitialModeInput i;
    i.mode = initial->text("mode", "");
    i.value = initial->number("value", 0.0, io::NumberRange::any(), "modal coordinate");
    if (i.mode.empty()) initial->problem("mode", "expected the name of a mode (e.g. vertical_bending_2node)");
    initial->finish();
    in.initial = i;
  }
  if (auto loads = root.optional_section("sectional_loads")) {
    in.cuts_x = loads->number_list("cuts_x", io::NumberRange::any(), 1);
    loads->finish();
  }
  if (auto block = root.optional_section("slamming")) {
    SlammingInput sl;
    sl.model = block->choice("model", {"gwm", "wagner", "none"}, "gwm");
    auto& o = sl.options;
    o.table.contact_condition =
        sl.model == "wagner" ? slamming::ContactCondition::wagner : slamming::ContactCondition::generalized;
    o.num_sections =
        static_cast<int>(block->number("sections", 41.0, io::NumberRange::at_least(1.0), "sections"));
    o.table.num_contact_points =
        static_cast<int>(block->number("contact_points", 100.0,
                                       io::NumberRange::at_least(static_cast<double>(
                                           slamming::ShipSlammingSectionsOptions::kMinContactPoints)),
                                       "contact points per section table"));
    const bool has_regions = block->has("regions");
    if (block->has("x_range")) {
      const auto r = block->number_list("x_range", io::NumberRange::any(), 2);
      if (r.size() == 2) {
        o.x_range = {r[0], r[1]};
      } else {
        block->problem("x_range", "expected [x_aft, x_fore] (m, hull file frame)");
      }
    } else if (!has_regions && sl.active()) {
      block->problem("x_range",
                     "expected the slamming range [x_aft, x_fore] (m, hull file frame) or `regions`");
    }
    for (auto& item : block->section_list("regions")) {
      slamming::SlammingRegion region;
      const auto r = item.number_list("x_range", io::NumberRange::any(), 2);
      if (r.size() == 2) {
        region.x_range = {r[0], r[1]};
      } else {
        item.problem("x_range", "expected [x_aft, x_fore] (m, hull file frame)");
      }
      region.num_sections =
          static_cast<int>(item.number("sections", 21.0, io::NumberRange::at_least(1.0), "sections"));
      item.finish();
      o.regions.push_back(region);
    }
    const auto velocity =
        block->choice("relative_velocity", {"ship_fixed", "earth_fixed_strip"}, "ship_fixed");
    o.relative_velocity = slamming::relative_velocity_from_string(velocity).value_or(o.relative_velocity);
    const auto applied = block->choice("applied_force", {"impact", "dynamic", "total"}, "impact");
    o.applied_force = slamming::applied_slamming_force_from_string(applied).value_or(o.applied_force);
    // The tables' directory, or the case's `cache_directory` (the flow operators' too).
    if (block->has("cache_directory")) {
      o.cache_directory = block->path_value("cache_directory", "");
    } else {
      o.cache_directory = in.rankine.settings.cache_directory;
    }
    block->finish();
    in.slamming = sl;
  }
  if (root.has("sensors")) {
    auto sensors = read_sensors(root);
    if (!(in.slamming && in.slamming->active())) {
      root.problem("sensors",
                   "expected a `slamming:` block: the sensors read the GWM pressure of its sections");
    } else {
      in.slamming->options.sensors = std::move(sensors);
    }
  }
  if (auto coupling = root.optional_section("coupling")) {
    in.coupling_iterations = static_cast<int>(coupling->number(
        "iterations", 0.0, io::NumberRange::at_least(0.0), "fixed-point iterations per step (0: automatic)"));
    in.coupling_tolerance = coupling->number("tolerance", 1e-8, io::NumberRange::positive(),
                                             "relative change of the acceleration");
    coupling->finish();
  }
  in.nonlinear = read_nonlinear_input(root);
  in.split_whipping = root.boolean("split_whipping", false);
  in.elastic_wave_radiation = root.boolean("elastic_wave_radiation", true);
  in.antisymmetric_elastic_local_damping =
      root.choice("elastic_local_damping", {"antisymmetric", "computed"}, "antisymmetric") == "antisymmetric";
  if (in.split_whipping && !(in.slamming && in.slamming->active()))
    root.problem("split_whipping", "expected a `slamming:` block: whipping is what slamming adds");
  in.snapshots = read_snapshot_options(root);
  in.case_text = doc.resolved_text();
  if (!doc.ok()) return nullptr;
  return std::make_unique<HydroelasticRun>(std::move(in));
}

}  // namespace hydroflex::cases
