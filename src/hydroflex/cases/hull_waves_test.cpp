// Diffraction and free motions through the ship path (hull mesh → section-cut mean wetted surface →
// free-surface patches → half-body wave runs, WaveRunOptions::fore_aft_symmetric = false), checked
// on the floating sphere, whose answers follow from Hulme's (1982) tables: the exciting force by the
// Haskind relation from his damping, the heave RAO from his A, B and that force. Measured errors:
// docs/validation.md.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "hydroflex/cases/radiation_hull.hpp"
#include "hydroflex/cases/sphere_hull_fixture.hpp"
#include "hydroflex/core/number_table.hpp"
#include "hydroflex/rankine/diffraction_solver.hpp"
#include "hydroflex/rankine/motion_solver.hpp"

namespace hydroflex::cases {
namespace {

using core::kGravity;
using core::kPi;

/// The radiation test's ship-path mesh of the sphere (radiation_hull_test.cpp).
HullRadiationSetup sphere_setup() {
  return hull_radiation_setup(sphere_hull(48, 64), sphere_ship_path_settings());
}

/// Hulme's heave μ33, λ33 (columns 1, 2) and surge (partial table) at ka, or NaN with a skip.
struct HulmeRow {
  double mu = std::nan("");
  double lambda = std::nan("");
};
HulmeRow hulme(const std::string& file, double ka) {
  const auto table = core::read_number_table(std::string(HYDROFLEX_SHARED_DIR) + "/validation/" + file);
  for (const auto& row : table.rows)
    if (std::abs(row[0] - ka) < 1e-9) return {row[1], row[2]};
  ADD_FAILURE() << "ka " << ka << " not in " << file;
  return {};
}

bool shared_data_present() {
  return std::filesystem::exists(std::string(HYDROFLEX_SHARED_DIR) +
                                 "/validation/hulme1982_hemisphere_heave.csv");
}

// Tolerances: heave 2 % (the hemisphere gate of the built-in body, which the ship path meets for
// B33); surge 6 % (the ship path's surge damping bound, radiation_hull_test: |X1| ∝ √B11 halves it,
// plus the diffraction solve).
TEST(HullWaves, FloatingSphereExcitingForceThroughTheShipPathMatchesHaskindOfHulme) {
  if (!shared_data_present()) GTEST_SKIP() << "missing ../shared/validation/hulme1982_hemisphere_heave.csv";
  auto setup = sphere_setup();
  rankine::DiffractionOptions options;
  static_cast<rankine::WaveRunOptions&>(options) = rankine::wave_run_options_from(setup.options);
  ASSERT_FALSE(options.fore_aft_symmetric);
  options.dofs = {rankine::RigidDof::surge, rankine::RigidDof::heave};
  options.amplitude = 0.01;
  options.heading = kPi;  // head seas: towards −x
  const std::vector<double> ka{0.5, 1.0};
  for (const double k : ka) options.frequencies.push_back(std::sqrt(k * kGravity));
  const auto result = rankine::compute_diffraction(setup.body, setup.free_surface, options);
  const double rho_v = options.density * 2.0 / 3.0 * kPi;
  for (std::size_t w = 0; w < ka.size(); ++w) {
    const double omega = options.frequencies[w];
    const auto heave = hulme("hulme1982_hemisphere_heave.csv", ka[w]);
    const auto surge = hulme("hulme1982_hemisphere_surge_partial.csv", ka[w]);
    const double x3 = rankine::haskind_exciting_force(rankine::RigidDof::heave, heave.lambda * rho_v * omega,
                                                      omega, options.density, kGravity);
    const double x1 = rankine::haskind_exciting_force(rankine::RigidDof::surge, surge.lambda * rho_v * omega,
                                                      omega, options.density, kGravity);
    const double got1 = std::abs(result.exciting_force[w][0]), got3 = std::abs(result.exciting_force[w][1]);
    std::printf(
        "sphere ship path ka %.2f: |X1| %.5g (Haskind-Hulme %.5g, %+.2f %%), |X3| %.5g (%.5g, %+.2f %%)\n",
        ka[w], got1, x1, 100 * (got1 / x1 - 1), got3, x3, 100 * (got3 / x3 - 1));
    EXPECT_NEAR(got3 / x3, 1.0, 0.02) << "ka " << ka[w];
    EXPECT_NEAR(got1 / x1, 1.0, 0.06) << "ka " << ka[w];
  }
}

// Heave RAO of the free sphere against the frequency-domain RAO from Hulme's A, B and the Haskind
// force: ξ = X/(C − ω²(m + A) + iωB). Tolerance 5 %, as for the built-in body against the same
// reference (motion_solver_test): 3 % for the start transient of the lightly damped heave mode
// within the fit window, plus the 2 % of the force.
TEST(HullWaves, FloatingSphereHeaveRaoThroughTheShipPathMatchesHulme) {
  if (!shared_data_present()) GTEST_SKIP() << "missing ../shared/validation/hulme1982_hemisphere_heave.csv";
  auto setup = sphere_setup();
  rankine::MotionOptions options;
  static_cast<rankine::WaveRunOptions&>(options) = rankine::wave_run_options_from(setup.options);
  options.dofs = {rankine::RigidDof::heave};
  options.amplitude = 0.01;
  options.heading = kPi;
  options.ramp_periods = 8.0;
  const double rho = options.density;
  const double mass = rho * 2.0 / 3.0 * kPi;
  options.body.mass = rankine::rigid_mass_matrix(mass, core::Vec3(0, 0, -0.375), core::Vec3(0.5, 0.5, 0.6));
  options.body.restoring = rankine::hemisphere_restoring(1.0, rho, kGravity, mass, -0.375);
  const std::vector<double> ka{0.7, 1.4};
  for (const double k : ka) options.frequencies.push_back(std::sqrt(k * kGravity));
  const auto result = rankine::compute_motions(setup.body, setup.free_surface, options);
  for (std::size_t w = 0; w < ka.size(); ++w) {
    const double omega = options.frequencies[w];
    const auto heave = hulme("hulme1982_hemisphere_heave.csv", ka[w]);
    const double a33 = heave.mu * mass, b33 = heave.lambda * mass * omega;
    const double x3 = rankine::haskind_exciting_force(rankine::RigidDof::heave, b33, omega, rho, kGravity);
    const std::complex<double> denominator(options.body.restoring(2, 2) - omega * omega * (mass + a33),
                                           omega * b33);
    const double expected = x3 / std::abs(denominator);
    const double got = std::abs(result.rao[w][0]);
    std::printf("sphere ship path ka %.2f: |heave RAO| %.5f (Hulme frequency domain %.5f, %+.2f %%)\n", ka[w],
                got, expected, 100 * (got / expected - 1));
    EXPECT_NEAR(got / expected, 1.0, 0.05) << "ka " << ka[w];
  }
}

}  // namespace
}  // namespace hydroflex::cases
