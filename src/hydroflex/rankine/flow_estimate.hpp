/// @file
/// Cost model of a Rankine flow run for `hydroflex check` (core::RunEstimate; docs/performance.md
/// "Run estimates"): per parity group the influence matrices (kAssemblySecondsPerEntry per entry
/// over the body and free-surface unknowns) and the LU factorisations of the memory and the local
/// problems ((2/3)N³ flops at the measured product rate, kFactorisationEfficiency of it); per time
/// step kStepPasses passes over the group's dense operators (flow_operator_bytes) at the measured
/// read bandwidth; the weakly nonlinear loads per panel of the hull mesh and evaluation. The constants are
/// calibrated against the runs listed in docs/performance.md.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "hydroflex/core/run_estimate.hpp"
#include "hydroflex/rankine/diffraction_solver.hpp"

namespace hydroflex::rankine {

/// The shape of a flow run, as the cost model needs it.
struct FlowRunShape {
  std::size_t body_unknowns = 0;          ///< of the stored part (quarter or half body)
  std::size_t free_surface_unknowns = 0;  ///< likewise
  std::size_t groups = 1;                 ///< parity groups, each assembled and factorised once
  double steps = 0.0;                     ///< time steps over every group and run
  std::size_t groups_held = 1;            ///< groups whose operators are in memory at once
};

/// The parity groups of `dofs` and the time steps of the regular-wave runs at every frequency of
/// `options` in each (diffraction, motions in waves).
[[nodiscard]] FlowRunShape wave_run_shape(std::size_t body_unknowns, std::size_t free_surface_unknowns,
                                          const WaveRunOptions& options, const std::vector<RigidDof>& dofs);

/// Bytes one parity group's flow must read from memory per time step at least, the bandwidth floor
/// of a step (docs/performance.md): the N_f × N_f Dirichlet-to-Neumann matrix of the free surface
/// and the N_f free-surface response of every wave pattern (two per frequency or sea component).
/// Left out: the body's vectors, and at forward speed the two sparse solves with the factorised
/// advection steps (on a ship's free surface a few hundred entries per row, with the ∇⁴ of the
/// hyperviscosity: about half the matrix's own read at 3 200 panels).
/// `ships`: flows that share the one Dirichlet-to-Neumann matrix (rankine::ShipFlow::twin) and read it
/// once per step for all (ShipFlow::form_normal_derivatives), each its own wave-pattern responses.
[[nodiscard]] double step_stream_bytes(std::size_t free_surface_unknowns, std::size_t wave_patterns,
                                       std::size_t ships = 1);

/// Adds the set-up and the time stepping of `shape` to `estimate`, labelled `what`.
void add_flow_estimate(core::RunEstimate& estimate, const FlowRunShape& shape, const std::string& what);

/// Adds `evaluations` of the weakly nonlinear Froude–Krylov and restoring load on a hull mesh of
/// `hull_panels` (full hull up to the deck; NonlinearFroudeKrylov, kNonlinearSecondsPerPanel each).
void add_nonlinear_load_estimate(core::RunEstimate& estimate, std::size_t hull_panels, double evaluations);

}  // namespace hydroflex::rankine
