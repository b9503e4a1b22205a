/// @file
/// `case: motions` (docs/user/motions.md): the built-in floating body free in regular waves (RAOs
/// from runs at several frequencies) or in free decay, by the time-domain Rankine panel method
/// directly coupled with the rigid-body equations (rankine/motion_solver.hpp). Writes results.nc
/// with omega, ka, rao_magnitude/_phase/_re/_im(omega, dof) (waves) and the time series
/// motion_<dof>, velocity_<dof> (the decay, or the last frequency).
#pragma once

#include <memory>
#include <vector>

#include "hydroflex/cases/case_kind.hpp"
#include "hydroflex/cases/diffraction_case.hpp"
#include "hydroflex/rankine/motion_solver.hpp"

namespace hydroflex::cases {

/// The kind's prepare function (case_kinds.cpp table).
std::unique_ptr<PreparedRun> prepare_motions(io::CaseDocument& doc, io::CaseNode root);

/// dof labels; for wave runs omega, the axes, rao_magnitude/_phase/_re/_im; added_mass_inf; the
/// motion_<dof> and velocity_<dof> series of the decay or the last frequency.
void write_motion_results(io::ResultsWriter& writer, const rankine::MotionResult& result,
                          const std::vector<FrequencyAxis>& axes);

}  // namespace hydroflex::cases
