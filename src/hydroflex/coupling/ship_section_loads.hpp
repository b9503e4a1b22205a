/// @file
/// Glue of the rigid ship step's load models (issue 10 items 4–5): the per-panel pressure loads of
/// rankine::NonlinearFroudeKrylov as structure::PointLoad for the sectional loads by force
/// summation, and the post-processing of a sectional-load time series (mean, first harmonic,
/// hogging and sagging peaks). Lives in coupling/ because it joins rankine/ and structure/
/// (docs/developer/overview.md: coupling holds the load models of the coupled ship step).
///
/// Sign convention (structure/sectional_loads.hpp): vertical bending M_y > 0 is **hogging** (deck
/// in tension), M_y < 0 is **sagging**. Peaks are reported signed: hogging_peak = max M_y,
/// sagging_peak = min M_y (negative when the section sags).
#pragma once

#include <complex>
#include <vector>

#include "hydroflex/core/constants.hpp"
#include "hydroflex/rankine/nonlinear_froude_krylov.hpp"
#include "hydroflex/structure/sectional_loads.hpp"

namespace hydroflex::coupling {

/// The wetted panels' pressure loads as point loads at their wetted centroids (`out` is cleared and
/// refilled; its capacity is kept).
void to_point_loads(const rankine::NonlinearFroudeKrylovLoads& loads, std::vector<structure::PointLoad>& out);

/// Statistics of one sectional-load component (e.g. the VBM at a cut) over a window of a regular-
/// wave run sampled every `time_step` from t = 0.
struct SectionLoadStatistics {
  double mean = 0.0;  ///< over the window (N or N m)
  /// First harmonic X at the encounter frequency, the harmonic part being Re[X e^{iω_e t}]
  /// (rankine::harmonic_amplitude: least-squares with a mean and a linear drift).
  std::complex<double> first_harmonic{};
  double hogging_peak = 0.0;  ///< max over the window (M_y > 0: hogging)
  double sagging_peak = 0.0;  ///< min over the window (M_y < 0: sagging)
};

/// @throws core::InputError when the window [first, last] is not inside the series or holds fewer
/// than 5 samples, or the frequency is not positive.
[[nodiscard]] SectionLoadStatistics analyse_section_load(const core::VectorX& series, double time_step,
                                                         double encounter_frequency, Eigen::Index first,
                                                         Eigen::Index last);

}  // namespace hydroflex::coupling
