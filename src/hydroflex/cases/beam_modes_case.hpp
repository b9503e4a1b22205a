/// @file
/// `case: beam_modes` (docs/user/beam.md): dry modes of a hull-girder beam. Writes results.nc:
///
///   dimensions  mode, node, dof (7: u v w theta_x theta_y theta_z warping), family (4)
///   mode        string labels = the mode kind ("rigid_heave", "vertical_bending_2node", …)
///   mode_kind(mode)              the same kinds as a string variable of its own
///   dof         string labels of the nodal DOFs
///   natural_frequency(mode)      Hz
///   mode_shape(mode, node, dof)  mass-normalised (φᵀMφ = 1), zeros where not modelled/restrained
///   node_x(node)                 m
///   mode_energy_fraction(mode, family)  strain-energy share per family (0 for rigid modes)
/// plus modes.csv (mode, kind, frequency_hz) beside it, and global attributes with the stiffness
/// scale and Rayleigh coefficients.
#pragma once

#include <memory>

#include "hydroflex/cases/case_kind.hpp"

namespace hydroflex::cases {

/// The kind's prepare function (case_kinds.cpp table).
std::unique_ptr<PreparedRun> prepare_beam_modes(io::CaseDocument& doc, io::CaseNode root);

}  // namespace hydroflex::cases
