// Radiation through the ship path (hull mesh → section-cut mean wetted surface → free-surface
// patches with their damping zone → half-body radiation, constant panels), checked on a body
// whose answer is known: a sphere floating at half draft (the hemisphere of Hulme 1982).
#include "hydroflex/cases/radiation_hull.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "hydroflex/cases/sphere_hull_fixture.hpp"
#include "hydroflex/core/error.hpp"
#include "hydroflex/core/number_table.hpp"
#include "hydroflex/core/shared_data_skip.hpp"
#include "hydroflex/geometry/hydrostatics.hpp"
#include "hydroflex/rankine/motion_solver.hpp"
#include "hydroflex/rankine/rigid_modes.hpp"

namespace hydroflex::cases {
namespace {

using core::kGravity;
using core::kPi;

/// Hulme's value at ka from a reference table (exact grid point).
double table_value(const core::NumberTable& table, double ka, std::size_t column) {
  for (const auto& row : table.rows)
    if (std::abs(row[0] - ka) < 1e-9) return row[column];
  ADD_FAILURE() << "ka " << ka << " not in " << table.source;
  return std::nan("");
}

// Mesh: 40 stations × 16 girth panels on the half sphere (689 panels after the degenerate end faces
// are dropped), free surface to 20 L around it with a 10 L damping zone, 30 panels across
// (stretching 1.14), 3 060 half panels; Δt from the grid's stability estimate, T = 40 √(L/g).
// Measured (loaded machine, 28 s): A∞ surge 0.2730 (Hulme 0.2732), heave 0.4978 (0.5);
// heave μ33/λ33 within 0.9 % at ka 0.5, 1, 1.4; surge μ11 −2.0 … −3.3 %, λ11 −4.9 … −5.2 %.
// Tolerances: A∞ 1 % (as the built-in body); heave the 2 %; surge 6 % — the section-cut
// waterline panels and the rectangular free-surface grid resolve the waterline singularity of the
// surge local flow ∂N1/∂z more coarsely than the built-in body's polar grid (which meets 3 %,
// radiation_solver_test; docs/validation.md).
TEST(HullRadiation, FloatingSphereThroughTheShipPathMatchesHulme) {
  HYDROFLEX_SKIP_WITHOUT_SHARED_FILE("validation/hulme1982_hemisphere_heave.csv");
  const HullRadiationSettings settings = sphere_ship_path_settings();
  auto setup = hull_radiation_setup(sphere_hull(48, 64), settings);
  std::printf("sphere via the hull path: %zu body + %zu free-surface panels (half), L = %.4f m, dt %.4f s\n",
              setup.body.size(), setup.free_surface.size(), setup.waterline_length, setup.options.time_step);
  EXPECT_NEAR(setup.waterline_length, 2.0, 1e-4);  // end stations of the section cuts: 4e-6 m short
  setup.options.dofs = {rankine::RigidDof::surge, rankine::RigidDof::heave};
  const std::vector<double> ka{0.5, 1.0, 1.4};
  for (const double k : ka) setup.options.frequencies.push_back(std::sqrt(k * kGravity));
  const auto result = rankine::compute_radiation(setup.body, setup.free_surface, setup.options);
  const double rho_v = setup.options.density * 2.0 / 3.0 * kPi;
  EXPECT_NEAR(result.added_mass_infinite(0, 0) / rho_v, 0.2732, 0.01 * 0.2732);
  EXPECT_NEAR(result.added_mass_infinite(1, 1) / rho_v, 0.5, 0.01 * 0.5);
  const auto heave = core::read_number_table(std::string(HYDROFLEX_SHARED_DIR) +
                                             "/validation/hulme1982_hemisphere_heave.csv");
  const auto surge = core::read_number_table(std::string(HYDROFLEX_SHARED_DIR) +
                                             "/validation/hulme1982_hemisphere_surge_partial.csv");
  for (std::size_t w = 0; w < ka.size(); ++w) {
    const double omega = setup.options.frequencies[w];
    const double mu11 = result.added_mass[w](0, 0) / rho_v,
                 lambda11 = result.damping[w](0, 0) / (rho_v * omega);
    const double mu33 = result.added_mass[w](1, 1) / rho_v,
                 lambda33 = result.damping[w](1, 1) / (rho_v * omega);
    const double h_mu33 = table_value(heave, ka[w], 1), h_lambda33 = table_value(heave, ka[w], 2);
    const double h_mu11 = table_value(surge, ka[w], 1), h_lambda11 = table_value(surge, ka[w], 2);
    std::printf(
        "ka %.2f: mu11 %.4f (%+.2f %%) lambda11 %.4f (%+.2f %%) mu33 %.4f (%+.2f %%) lambda33 %.4f (%+.2f "
        "%%)\n",
        ka[w], mu11, 100 * (mu11 / h_mu11 - 1), lambda11, 100 * (lambda11 / h_lambda11 - 1), mu33,
        100 * (mu33 / h_mu33 - 1), lambda33, 100 * (lambda33 / h_lambda33 - 1));
    EXPECT_NEAR(mu33 / h_mu33, 1.0, 0.02) << "ka " << ka[w];
    EXPECT_NEAR(lambda33 / h_lambda33, 1.0, 0.02) << "ka " << ka[w];
    EXPECT_NEAR(mu11 / h_mu11, 1.0, 0.06) << "ka " << ka[w];
    EXPECT_NEAR(lambda11 / h_lambda11, 1.0, 0.06) << "ka " << ka[w];
  }
}

// The motions kind's closed-form restoring of the hemisphere (rankine::hemisphere_restoring) is the
// geometry module's hydrostatics of the same body: C33 = ρgA_wp, C55 = ρg(I_wp + ∇z_B) − mgz_G.
// On a 48 × 64 faceted sphere the waterplane and volume integrals carry the faceting error
// O((π/64)²) ≈ 0.24 %: bound 0.5 % (measured C33 −0.16 %, C55 −0.07 %).
TEST(HullRadiation, HemisphereRestoringMatchesTheGeometryModulesHydrostatics) {
  const double density = 1025.0, mass = density * 2.0 / 3.0 * kPi, zg = -0.1;
  geometry::HydrostaticsInput input;
  input.density = density;
  input.mass = mass;
  input.vcg = zg;
  input.reference_x = 0.0;
  const auto h = geometry::compute_hydrostatics(sphere_hull(48, 64), input);
  const auto c = rankine::hemisphere_restoring(1.0, density, kGravity, mass, zg);
  std::printf("hemisphere restoring: C33 %.6g (geometry %.6g), C55 %.6g (geometry %.6g)\n", c(2, 2), h.c33,
              c(4, 4), h.c55);
  EXPECT_NEAR(h.c33 / c(2, 2), 1.0, 0.005);
  EXPECT_NEAR(h.c55 / c(4, 4), 1.0, 0.005);
  ASSERT_TRUE(h.c44.has_value());
  EXPECT_NEAR(*h.c44 / c(3, 3), 1.0, 0.005);
}

TEST(HullRadiation, HullAboveTheWaterIsAnInputError) {
  EXPECT_THROW((void)hull_radiation_setup(sphere_hull(12, 16).translated(core::Vec3(0, 0, 2.0)), {}),
               core::InputError);
}

}  // namespace
}  // namespace hydroflex::cases
