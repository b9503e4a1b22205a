/// @file
/// `case: diffraction` (docs/user/diffraction.md): exciting forces on a fixed built-in body in
/// regular waves by the time-domain Rankine panel method (rankine/diffraction_solver.hpp). Writes
/// results.nc with omega(omega), ka(omega), exciting_force_magnitude/_phase/_re/_im(omega, dof),
/// froude_krylov_magnitude(omega, dof) and the time series force_<dof> of the last frequency.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "hydroflex/cases/case_kind.hpp"
#include "hydroflex/io/results_writer.hpp"
#include "hydroflex/rankine/diffraction_solver.hpp"

namespace hydroflex::cases {

/// The kind's prepare function (case_kinds.cpp table).
std::unique_ptr<PreparedRun> prepare_diffraction(io::CaseDocument& doc, io::CaseNode root);

/// A dimensionless frequency axis written beside omega(omega): ka of the hemisphere, kL or λ/L of
/// a hull.
struct FrequencyAxis {
  std::string name;
  std::string long_name;
  std::vector<double> values;
};

/// omega, the axes, exciting_force_magnitude/_phase/_re/_im, froude_krylov_magnitude and the
/// force_<dof> series of the last frequency.
void write_diffraction_results(io::ResultsWriter& writer, const rankine::DiffractionResult& result,
                               const std::vector<FrequencyAxis>& axes);

/// `case: diffraction` and `case: motions` with a `hull:` block (hull_waves.cpp).
std::unique_ptr<PreparedRun> prepare_hull_diffraction(io::CaseDocument& doc, io::CaseNode root);
std::unique_ptr<PreparedRun> prepare_hull_motions(io::CaseDocument& doc, io::CaseNode root);

}  // namespace hydroflex::cases
