// Slow refinement and validation runs of the rankine module (labels: validation, slow; run by
// `make validation`, not by the default suite).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "hydroflex/rankine/cauchy_poisson_fixture.hpp"
#include "hydroflex/rankine/hemisphere_radiation.hpp"

namespace hydroflex::rankine {
namespace {

using testing::run_cauchy_poisson;

TEST(FreeSurfaceMarcherSlow, CauchyPoissonRefinementToEighthOfSigma) {
  const auto coarse = run_cauchy_poisson(0.25, 0.02);
  const auto fine = run_cauchy_poisson(0.125, 0.01);
  const double order = std::log2(coarse.max_error / fine.max_error);
  std::printf("Cauchy-Poisson max error/A: h=0.25 %.4e, h=0.125 %.4e, observed order %.2f\n",
              coarse.max_error, fine.max_error, order);
  EXPECT_LT(fine.max_error, 0.0065);  // measured 5.75e-3
  EXPECT_GT(order, 1.0);              // measured 1.18
}

// Time-step refinement of the default hemisphere radiation run (heave at ka = 1 and 3): the
// leap-frog scheme is second order, so successive differences must shrink by about 4 (order ≥ 1.5
// required; the free-surface filter every 20 steps filters at different physical times per Δt,
// which can lower the observed order).
TEST(HemisphereRadiationSlow, TimeStepRefinementShowsSecondOrder) {
  std::vector<std::vector<double>> values;  // per Δt: μ33(1), λ33(1), μ33(3), λ33(3)
  const double volume = 2.0 / 3.0 * core::kPi;
  // Δt = 0.125 (the default), 0.0625, 0.03125 √(a/g): the default mesh's limit is 0.226 √(a/g)
  // (B-splines, radial ratio 0.35), so 0.25 would be beyond it.
  for (const double dt : {0.125, 0.0625, 0.03125}) {
    HemisphereRadiationSettings settings;
    settings.time_step = dt;
    // Same filter period in time (20 steps at the default Δt).
    settings.filter_interval = static_cast<int>(std::lround(20 * 0.125 / dt));
    auto setup = hemisphere_radiation_setup(settings);
    setup.options.dofs = {RigidDof::heave};
    setup.options.density = 1000.0;
    setup.options.frequencies = {std::sqrt(1.0 * core::kGravity), std::sqrt(3.0 * core::kGravity)};
    const auto r = compute_radiation(setup.body, setup.free_surface, setup.options);
    std::vector<double> v;
    for (std::size_t w = 0; w < 2; ++w) {
      v.push_back(r.added_mass[w](0, 0) / (1000.0 * volume));
      v.push_back(r.damping[w](0, 0) / (1000.0 * volume * setup.options.frequencies[w]));
    }
    std::printf("dt = %.4f sqrt(a/g): mu33(1) %.5f lambda33(1) %.5f mu33(3) %.5f lambda33(3) %.5f\n", dt,
                v[0], v[1], v[2], v[3]);
    values.push_back(v);
  }
  for (std::size_t k = 0; k < 4; ++k) {
    const double d1 = std::abs(values[0][k] - values[1][k]);
    const double d2 = std::abs(values[1][k] - values[2][k]);
    const double order = std::log2(d1 / d2);
    std::printf("quantity %zu: differences %.3e %.3e, observed order %.2f\n", k, d1, d2, order);
    // Differences below 1e-4 are at the level of the record's noise: no order can be read.
    if (d1 > 1e-4) {
      EXPECT_GT(order, 1.5) << "quantity " << k;
    }
  }
}

}  // namespace
}  // namespace hydroflex::rankine
