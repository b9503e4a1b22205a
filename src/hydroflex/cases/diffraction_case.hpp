/// @file
/// `case: diffraction` (docs/user/diffraction.md): exciting forces on a fixed built-in body in
/// regular waves by the time-domain Rankine panel method (rankine/diffraction_solver.hpp). Writes
/// results.nc with omega(omega), ka(omega), exciting_force_magnitude/_phase/_re/_im(omega, dof),
/// froude_krylov_magnitude(omega, dof) and the time series force_<dof> of the last frequency.
#pragma once

#include <memory>

#include "hydroflex/cases/case_kind.hpp"

namespace hydroflex::cases {

/// The kind's prepare function (case_kinds.cpp table).
std::unique_ptr<PreparedRun> prepare_diffraction(io::CaseDocument& doc, io::CaseNode root);

}  // namespace hydroflex::cases
