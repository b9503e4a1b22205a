/// @file
/// Pressure loads to point loads; sectional-load statistics.
#include "hydroflex/coupling/ship_section_loads.hpp"

#include <fmt/format.h>

#include "hydroflex/core/error.hpp"
#include "hydroflex/rankine/diffraction_solver.hpp"

namespace hydroflex::coupling {

void to_point_loads(const rankine::NonlinearFroudeKrylovLoads& loads,
                    std::vector<structure::PointLoad>& out) {
  out.clear();
  for (const rankine::PanelPressureLoad& p : loads.panels) out.push_back({p.centroid, p.force, p.moment});
}

SectionLoadStatistics analyse_section_load(const core::VectorX& series, double time_step,
                                           double encounter_frequency, Eigen::Index first,
                                           Eigen::Index last) {
  if (first < 0 || last >= series.size() || last - first < 4 || !(time_step > 0.0) ||
      !(encounter_frequency > 0.0))
    throw core::InputError(
        "", 0, "sectional_loads",
        fmt::format("expected a window of at least 5 samples inside the {} samples, a positive time step and "
                    "frequency, found window [{}, {}], Δt = {} s, ω_e = {} rad/s",
                    series.size(), first, last, time_step, encounter_frequency));
  SectionLoadStatistics s;
  const auto window = series.segment(first, last - first + 1);
  s.mean = window.mean();
  s.hogging_peak = window.maxCoeff();
  s.sagging_peak = window.minCoeff();
  s.first_harmonic = rankine::harmonic_amplitude(series, time_step, encounter_frequency, first, last);
  return s;
}

}  // namespace hydroflex::coupling
