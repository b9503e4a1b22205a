/// @file
/// Sectional loads of a rigid ship by force summation (issue 10 item 5; docs/theory/hydroelastic.md
/// §5): the hinge modes of the cuts (section_cut_modes) as load-only modes of the rigid motions
/// (rankine::MotionOptions::load_modes) with their structural rows against the six rigid dofs,
/// from a mass distribution of rigid elements (geometry/mass_distribution.hpp) and the mean wetted
/// hull. With them rankine::load_mode_forces gives, per cut, the vertical shear force and the
/// vertical bending moment that the part forward of the cut exerts on the part aft of it
/// (structure/sectional_loads.hpp: M_y > 0 hogging), the same sum as ModalShip::section_loads with
/// the beam's mass model.
///
/// The elements are lumped at their centres of gravity for the side of the cut (the fore part holds
/// the elements with x_G > x_c, as MassDistribution::forward_of), with their own inertia tensors:
///   M_l,k = u_lᵀ M_P T_k,
/// M_P the 6 × 6 mass matrix of the fore part about the cut point P = (x_c, 0, z_ref), u_l the
/// hinge mode as a rigid motion about P (shear: heave, bending: pitch) and T_k rigid dof k about P
/// (a rotation θ about the origin is the rotation θ about P with the translation θ × P). The
/// restoring rows are generalized_restoring of the hinge modes against the rigid dofs with the
/// elements as mass points (and RigidCutLoadModes::rigid_restoring that of the dofs themselves).
#pragma once

#include <vector>

#include "hydroflex/geometry/mass_distribution.hpp"
#include "hydroflex/rankine/load_modes.hpp"
#include "hydroflex/rankine/panel.hpp"
#include "hydroflex/rankine/rigid_modes.hpp"

namespace hydroflex::hydroelastic {

struct RigidCutLoadModes {
  std::vector<rankine::BodyMode> modes;  ///< two per cut: shear, bending (section_cut_modes)
  rankine::LoadModeRows rows;            ///< modes × 6 (surge…yaw about the origin)
  /// The rigid dofs' own restoring by the same panel integral (6 × 6): the motion equations must
  /// use it for the loads to close at the ends of the ship (a cut aft of the whole hull carries no
  /// load). Another discretisation of C (e.g. geometry::compute_hydrostatics on the hull file's
  /// mesh) differs from it at O(h²), and a VBM is a small difference of large terms.
  core::MatrixX rigid_restoring;
};

/// `body_half`: the mean wetted half hull; `cuts_x`, `z_reference` and `masses` in its frame
/// (origin of the rigid dofs).
[[nodiscard]] RigidCutLoadModes rigid_section_cut_modes(const std::vector<rankine::Panel>& body_half,
                                                        const std::vector<double>& cuts_x, double z_reference,
                                                        const geometry::MassDistribution& masses,
                                                        double density, double gravity);

}  // namespace hydroflex::hydroelastic
