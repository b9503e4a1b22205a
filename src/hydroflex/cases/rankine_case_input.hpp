/// @file
/// Keys shared by the Rankine wave case kinds `diffraction` and `motions` (docs/user/diffraction.md,
/// docs/user/motions.md): the built-in body, water, panels, free surface, time and waves, with the
/// keys and defaults of `case: radiation` (radiation_case.cpp) for body, panels, free surface and
/// time.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hydroflex/core/run_summary.hpp"
#include "hydroflex/io/case_reader.hpp"
#include "hydroflex/rankine/diffraction_solver.hpp"
#include "hydroflex/rankine/hemisphere_radiation.hpp"

namespace hydroflex::cases {

struct RankineCaseInput {
  rankine::HemisphereRadiationSettings settings;
  double density = core::kSeawaterDensity;
  double gravity = core::kGravity;
  std::optional<double> time_step;  ///< s; default from the settings
  std::optional<double> duration;   ///< s (motions decay only)
  std::optional<double> beach_strength;
  bool allow_unstable_time_step = false;
};

/// Reads `body`, `water`, `panels`, `free_surface` and `time` (problems recorded on the nodes;
/// `kind` names the case kind in messages). The defaults that scale with √(a/g) (time step, beach
/// strength and, when `uses_duration`, the duration) are written into the resolved tree.
[[nodiscard]] RankineCaseInput read_rankine_case_input(io::CaseNode& root, const char* kind,
                                                       bool uses_duration);

/// Reads `dofs` (names; `defaults` when the key is absent).
[[nodiscard]] std::vector<rankine::RigidDof> read_rankine_dofs(
    io::CaseNode& root, const std::vector<rankine::RigidDof>& defaults);

/// The `waves` section: amplitude, heading_deg, frequencies (rad/s) or ka (ω²a/g), ramp_periods,
/// fit_periods.
struct WavesInput {
  double amplitude = 0.01;
  double heading = 0.0;  ///< rad
  std::vector<double> frequencies;
  double ramp_periods = 3.0;
  double fit_periods = 4.0;
};
[[nodiscard]] WavesInput read_waves(io::CaseNode& waves, double radius, double gravity,
                                    const std::vector<double>& default_ka, double default_ramp_periods,
                                    double default_fit_periods);

/// Quarter meshes and the wave-run options of the input (time step, beach, filter, echo check).
struct RankineCaseSetup {
  rankine::HemisphereRadiationSetup hemisphere;
  rankine::WaveRunOptions wave;
};
[[nodiscard]] RankineCaseSetup make_rankine_setup(const RankineCaseInput& input);

/// A solver progress callback (done, total steps) that shows `progress` (created at the first call,
/// when the total is known) with the label given.
[[nodiscard]] std::function<void(long long, long long)> progress_callback(
    std::unique_ptr<core::ProgressReporter>& progress, std::string label);

/// ω² a / g of each frequency.
[[nodiscard]] std::vector<double> ka_of(const std::vector<double>& omega, double radius, double gravity);

}  // namespace hydroflex::cases
