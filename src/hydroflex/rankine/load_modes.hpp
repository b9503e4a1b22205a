/// @file
/// Generalised loads on load-only modes by force summation (docs/theory/hydroelastic.md §5): for a
/// load mode h_l (e.g. a hinge mode of a sectional-load cut, hydroelastic::section_cut_modes, whose
/// generalised force is the shear force or bending moment of the loads on the part of the hull
/// forward of the cut) the sum of every load on the body weighted by h_l,
///   G_l = F_l − (a0 q̈ + b0 q̇ + c0 q)_l − (C q)_l − (M q̈)_l,
/// F_l the flow's generalised force (ShipFlow::load_force: memory, exciting and linear
/// Froude–Krylov), a0, b0, c0 its local-flow rows (ShipFlow::load_added_mass_infinite …),
/// C the rows of the hydrostatic and gravity restoring (hydroelastic::generalized_restoring of the
/// load modes against the moving ones) and M those of the body's inertia (∫ h_l · φ_k dm). Shared by
/// the rigid motions (motion_solver.hpp, MotionOptions::load_modes) and the flexible ship
/// (hydroelastic::ModalShip::section_loads). Wave-induced part only: the still-water loads are not
/// in it (q = 0 in calm water gives G = 0).
#pragma once

#include "hydroflex/core/constants.hpp"

namespace hydroflex::rankine {

class ShipFlow;

/// The structural rows a load mode sees, load modes × moving modes (SI).
struct LoadModeRows {
  core::MatrixX restoring;  ///< C: hydrostatic and gravity restoring rows
  core::MatrixX inertia;    ///< M: ∫ h_l · φ_k dm over the body's mass
};

/// G (one entry per load mode of `flow`) at a state: `load_force` the flow's generalised force on
/// the load modes there, q, q̇, q̈ of the moving modes.
[[nodiscard]] core::VectorX load_mode_forces(const ShipFlow& flow, const LoadModeRows& rows,
                                             const core::VectorX& load_force, const core::VectorX& q,
                                             const core::VectorX& velocity,
                                             const core::VectorX& acceleration);

}  // namespace hydroflex::rankine
