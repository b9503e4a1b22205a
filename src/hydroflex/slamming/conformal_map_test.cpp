// Tests of the numerical Schwarz–Christoffel map of the GWM flow region (conformal_map.hpp).
#include "hydroflex/slamming/conformal_map.hpp"

#include <gtest/gtest.h>

#include <boost/math/special_functions/beta.hpp>
#include <cmath>
#include <cstdio>
#include <vector>

#include "hydroflex/core/constants.hpp"
#include "hydroflex/slamming/gauss_quadrature.hpp"

namespace hydroflex::slamming {
namespace {

using core::kPi;

TEST(GaussJacobi, IntegratesWeightedMonomialsExactly) {
  // ∫_{-1}^{1} (1+x)^b x² dx for b = −0.3, against the closed form via the beta function.
  const double b = -0.3;
  const QuadratureRule rule = gauss_jacobi(6, 0.0, b);
  double sum = 0.0;
  for (std::size_t k = 0; k < rule.nodes.size(); ++k) sum += rule.weights[k] * rule.nodes[k] * rule.nodes[k];
  // Substitute u = 1 + x: ∫_0^2 u^b (u − 1)² du = 2^{b+3}/(b+3) − 2·2^{b+2}/(b+2) + 2^{b+1}/(b+1).
  const double exact =
      std::pow(2.0, b + 3) / (b + 3) - 2.0 * std::pow(2.0, b + 2) / (b + 2) + std::pow(2.0, b + 1) / (b + 1);
  EXPECT_NEAR(sum, exact, 1e-13);  // exact for polynomials of degree ≤ 2n − 1; round-off only
}

/// Closed-form wedge map (method.md §4.3, references.md §1.4): y(ξ) = c I_{ξ²}(a, b) with
/// a = 1/2 + β/π, b = 1 − β/π, and A = 2c / (cos β B(a, b)).
struct WedgeClosedForm {
  double beta;
  double c;
  [[nodiscard]] double a() const { return 0.5 + beta / kPi; }
  [[nodiscard]] double b() const { return 1.0 - beta / kPi; }
  [[nodiscard]] double scale() const { return 2.0 * c / (std::cos(beta) * boost::math::beta(a(), b())); }
  [[nodiscard]] double y(double xi) const { return c * boost::math::ibeta(a(), b(), xi * xi); }
};

TEST(ConformalMap, ReproducesTheExactWedgeSchwarzChristoffelMap) {
  for (double beta_deg : {5.0, 10.0, 20.0, 30.0, 45.0, 60.0, 80.0}) {
    const double beta = core::deg_to_rad(beta_deg);
    const auto contour = SectionContour::wedge(beta, 1.0);
    const double c = 0.37;
    const ConformalMap map(contour, c);
    const WedgeClosedForm exact{beta, c};
    // Tolerance 1e-8 relative is the requirement; the Gauss–Jacobi rules integrate the
    // wedge's (ξ²)^(β/π)(1 − ξ²)^(−β/π) to round-off, so the bound has four digits of margin.
    EXPECT_NEAR(map.scale() / exact.scale(), 1.0, 1e-8) << "beta " << beta_deg;
    double worst = 0.0;
    for (double xi : {0.01, 0.1, 0.3, 0.5, 0.7, 0.9, 0.99, 0.9999}) {
      const core::Vec2 p = map.body_point(xi);
      worst = std::max(worst, std::abs(p.x() - exact.y(xi)) / c);
      EXPECT_NEAR(p.y(), p.x() * std::tan(beta), 1e-12 * c);  // the image lies on the wedge side
    }
    EXPECT_LT(worst, 1e-8) << "beta " << beta_deg;
    // Free surface: the image of ξ > 1 is horizontal and starts at the contact point.
    EXPECT_NEAR(map.free_surface_abscissa(1.0), c, 1e-14);
  }
}

TEST(ConformalMap, FlatPlateLimitGivesTheIdentityMapAndWagnerFreeSurfaceVelocity) {
  // Deadrise 0.01°: F(ζ) → c ζ and the free-surface velocity → x/√(x² − c²) − 1 (method.md §4.4).
  const auto contour = SectionContour::wedge(core::deg_to_rad(0.01), 1.0);
  const double c = 0.5;
  const ConformalMap map(contour, c);
  EXPECT_NEAR(map.scale() / c, 1.0, 5e-4);  // A/c − 1 = O(β) with β = 1.7e-4 rad
  for (double xi : {1.5, 3.0}) {
    const double x = map.free_surface_abscissa(xi);
    const double wagner = x / std::sqrt(x * x - c * c) - 1.0;
    EXPECT_NEAR(map.free_surface_velocity(xi), wagner, 2e-3 * (1.0 + wagner));  // O(β log) deviation
  }
}

TEST(ConformalMap, PolylineParameterProblemConvergesAndReproducesSideLengths) {
  // Circle as 64 chords: the wetted polygon at c = 0.8 R has about 19 vertices.
  const auto contour = SectionContour::circle(1.0, 64);
  const ConformalMap map(contour, 0.8);
  EXPECT_LT(map.residual(), 1e-12);
  std::printf("circle c=0.8R: %zu prevertices, %d iterations, residual %.2e\n", map.prevertices().size(),
              map.iterations(), map.residual());
  // Every prevertex maps to its polygon vertex: check by integrating |F'| independently.
  const auto& xi = map.prevertices();
  for (std::size_t j = 1; j + 1 < xi.size(); ++j) {
    const core::Vec2 p = map.body_point(xi[j]);
    const double r = std::hypot(p.x(), p.y() - 1.0);
    EXPECT_NEAR(r, 1.0, 1e-10) << "vertex " << j;  // polygon vertices lie on the circle
  }
  const core::Vec2 contact = map.body_point(1.0);
  EXPECT_NEAR(contact.x(), 0.8, 1e-11);
}

/// The first vertices of an ISSC 6750 TEU bow section (x = 4.0 m from AP; ship_slamming_sections),
/// heights above the keel, m.
SectionContour bow_section_start() {
  const std::vector<core::Vec2> offsets{{0.0, 0.0},
                                        {0.00522688762, 0.000273929573},
                                        {0.0248634196, 0.0156777241},
                                        {0.0397915159, 0.0310627241},
                                        {0.0518092843, 0.0464467241},
                                        {0.0612353839, 0.0618317241}};
  SectionContourOptions options;
  options.keel_strip_girth = 0.5;  // the keel strip is not a chine (the full contour's first 5 %)
  return SectionContour::from_offsets(offsets, options);
}

TEST(ConformalMap, AWarmStartThatOvershootsIsRecovered) {
  // The contact point 0.1 % of c past a vertex: the prevertex of that vertex is 1.7e-4 from ξ = 1.
  // Warm-started from the map at c, the accelerated iteration for c(1 + 5e-7) once overshot until
  // that gap rounded to zero, and the scale came out NaN without an error (a NaN Pc in the GWM
  // table). The scale A(c) is smooth in c: the maps at c(1 + ε) must lie on the line through those
  // at c and c(1 + 1e-7), up to the round-off of the side integrals (residual ≤ 1e-12) and the
  // curvature term A'' (εc)² ≈ 1e-12 A.
  const auto contour = bow_section_start();
  const double c = 0.0248925384548;
  const ConformalMap before(contour, 0.0235096196518);
  const ConformalMap at(contour, c, &before);
  const ConformalMap near(contour, c * (1.0 + 1e-7), &at);
  const double slope = (near.scale() - at.scale()) / 1e-7;
  for (const double step : {5e-7, 1e-6}) {
    const ConformalMap warm(contour, c * (1.0 + step), &at);
    ASSERT_TRUE(std::isfinite(warm.scale())) << "relative step " << step;
    EXPECT_NEAR(warm.scale(), at.scale() + slope * step, 1e-10 * at.scale()) << "relative step " << step;
    EXPECT_LT(warm.residual(), 1e-12);
  }
}

}  // namespace
}  // namespace hydroflex::slamming
