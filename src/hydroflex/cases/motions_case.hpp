/// @file
/// `case: motions` (docs/user/motions.md): the built-in floating body free in regular waves (RAOs
/// from runs at several frequencies) or in free decay, by the time-domain Rankine panel method
/// directly coupled with the rigid-body equations (rankine/motion_solver.hpp). Writes results.nc
/// with omega, ka, rao_magnitude/_phase/_re/_im(omega, dof) (waves) and the time series
/// motion_<dof>, velocity_<dof> (the decay, or the last frequency).
#pragma once

#include <memory>

#include "hydroflex/cases/case_kind.hpp"

namespace hydroflex::cases {

/// The kind's prepare function (case_kinds.cpp table).
std::unique_ptr<PreparedRun> prepare_motions(io::CaseDocument& doc, io::CaseNode root);

}  // namespace hydroflex::cases
