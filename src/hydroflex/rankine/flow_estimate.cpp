#include "hydroflex/rankine/flow_estimate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "hydroflex/rankine/ship_mesh.hpp"

namespace hydroflex::rankine {
namespace {

/// Calibration (docs/performance.md "Run estimates").
constexpr double kAssemblySecondsPerEntry = 1.0e-7;
constexpr double kFactorisationEfficiency = 0.5;
constexpr double kStepPasses = 0.45;
constexpr double kNonlinearSecondsPerPanel = 0.3e-6;

}  // namespace

FlowRunShape wave_run_shape(std::size_t body_unknowns, std::size_t free_surface_unknowns,
                            const WaveRunOptions& options, const std::vector<RigidDof>& dofs) {
  FlowRunShape shape;
  shape.body_unknowns = body_unknowns;
  shape.free_surface_unknowns = free_surface_unknowns;
  shape.groups = std::max<std::size_t>(group_dofs_by_parity(dofs, options.fore_aft_symmetric).size(), 1);
  double per_group = 0.0;
  for (const double omega : options.frequencies)
    per_group += static_cast<double>(wave_run_steps(options, omega).steps);
  shape.steps = per_group * static_cast<double>(shape.groups);
  return shape;
}

void add_flow_estimate(core::RunEstimate& estimate, const FlowRunShape& shape, const std::string& what) {
  const auto& machine = core::machine_capacity();
  const auto nb = static_cast<double>(shape.body_unknowns);
  const auto n = nb + static_cast<double>(shape.free_surface_unknowns);
  const auto groups = static_cast<double>(shape.groups);
  const double assembly = groups * kAssemblySecondsPerEntry * n * n;
  const double factorisation =
      groups * (2.0 / 3.0) * (n * n * n + nb * nb * nb) / (kFactorisationEfficiency * machine.flop_rate);
  const double bytes = flow_operator_bytes(shape.body_unknowns, shape.free_surface_unknowns);
  const double stepping = shape.steps * kStepPasses * bytes / machine.bandwidth;
  estimate.add(fmt::format("{}: {} parity group(s) of {:.0f} unknowns, set-up {}, {:.3g} steps {}", what,
                           shape.groups, n, core::describe_duration(assembly + factorisation), shape.steps,
                           core::describe_duration(stepping)),
               assembly + factorisation + stepping, bytes * static_cast<double>(shape.groups_held));
}

double step_stream_bytes(std::size_t free_surface_unknowns, std::size_t wave_patterns, std::size_t ships) {
  const auto nf = static_cast<double>(free_surface_unknowns);
  return 8.0 * nf * (nf + static_cast<double>(ships) * static_cast<double>(wave_patterns));
}

void add_nonlinear_load_estimate(core::RunEstimate& estimate, std::size_t hull_panels, double evaluations) {
  const double seconds = evaluations * kNonlinearSecondsPerPanel * static_cast<double>(hull_panels);
  estimate.add(fmt::format("nonlinear loads on {} hull panels x {:.3g} evaluations {}", hull_panels,
                           evaluations, core::describe_duration(seconds)),
               seconds, 0.0);
}

}  // namespace hydroflex::rankine
