// The waterline junction of the local flow's ∂χ/∂z (local_vertical_derivative.hpp), checked with a
// known answer: the representation formula of a field harmonic inside the closed surface (body plus
// its odd z image) vanishes outside it, so the boundary values of χ = z (odd in z, like the heave
// local potential) on a box hull must give ∂χ/∂z = 0 on the free surface, at any distance from the
// waterline.
#include "hydroflex/rankine/local_vertical_derivative.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace hydroflex::rankine {
namespace {

/// Half (y ≥ 0) of a box hull x ∈ [−a, a], y ∈ [−b, b], z ∈ [−t, 0] in constant panels, normals
/// into the hull; `rows` panels down the side, 2·`rows` along it.
std::vector<Panel> half_box(double a, double b, double t, int rows) {
  std::vector<Panel> panels;
  const Vec3 inside(0.0, 0.0, -0.5 * t);
  const auto add = [&](const Vec3& p0, const Vec3& p1, const Vec3& p2, const Vec3& p3) {
    Panel p = Panel::from_vertices({p0, p1, p2, p3});
    if (p.normal.dot(p.centroid - inside) > 0.0) p = Panel::from_vertices({p3, p2, p1, p0});
    panels.push_back(p);
  };
  const int along = 2 * rows;
  const int across = std::max(2, rows / 2);
  const auto xs = [&](int i) { return -a + 2.0 * a * i / along; };
  const auto zs = [&](int k) { return -t * k / rows; };
  const auto ys = [&](int j) { return b * j / across; };
  for (int i = 0; i < along; ++i)
    for (int k = 0; k < rows; ++k)  // side wall y = b
      add({xs(i), b, zs(k)}, {xs(i + 1), b, zs(k)}, {xs(i + 1), b, zs(k + 1)}, {xs(i), b, zs(k + 1)});
  for (int i = 0; i < along; ++i)
    for (int j = 0; j < across; ++j)  // bottom z = −t
      add({xs(i), ys(j), -t}, {xs(i + 1), ys(j), -t}, {xs(i + 1), ys(j + 1), -t}, {xs(i), ys(j + 1), -t});
  for (const double x : {-a, a})
    for (int j = 0; j < across; ++j)
      for (int k = 0; k < rows; ++k)  // ends x = ±a
        add({x, ys(j), zs(k)}, {x, ys(j + 1), zs(k)}, {x, ys(j + 1), zs(k + 1)}, {x, ys(j), zs(k + 1)});
  return panels;
}

// Box 2 × 1 × 0.5 m, 8 rows down the side (top panel h = 0.0625 m); free-surface points abeam
// the middle at d = h/2 … h/512 from the waterline. Known answer 0 (in units of ∂χ/∂z = 1 inside).
// With the panel value carried up to the waterline the discrete answer is the line vortex of the
// jump 2χ_j = −h, h/(2πd). With the ramp what is left is the constant panels' error below the top
// row, O(1/12) of a panel's jump at a panel's distance: bound 0.05 at every d.
TEST(LocalVerticalDerivative, HarmonicFieldInsideTheBodyGivesNoVerticalVelocityAtTheWaterline) {
  const double a = 1.0, b = 0.5, t = 0.5;
  const int rows = 8;
  const double h = t / rows;
  const std::vector<Panel> body = half_box(a, b, t, rows);
  BoundaryProblemOptions options;
  options.body_normal_data = true;
  const BoundaryProblem local(body, {}, Symmetry{Parity::none, Parity::even, Parity::odd}, options);
  VectorX chi(local.num_body()), dchi_dn(local.num_body());
  for (Eigen::Index j = 0; j < local.num_body(); ++j) {
    chi[j] = body[static_cast<std::size_t>(j)].centroid.z();    // χ = z
    dchi_dn[j] = body[static_cast<std::size_t>(j)].normal.z();  // ∂χ/∂n = n_z
  }
  std::vector<Vec3> points;
  for (double d = 0.5 * h; d > h / 600.0; d /= 4.0) points.emplace_back(0.01, b + d, 0.0);
  const LocalVerticalDerivative ramped(local, points, 1e-5 * h, true);
  const LocalVerticalDerivative constant(local, points, 1e-5 * h, false);
  EXPECT_EQ(ramped.num_waterline_panels(), static_cast<std::size_t>(2 * rows + 2 * std::max(2, rows / 2)));
  // The stored half of the waterline: the side (2a) and the two half ends (2 · b).
  EXPECT_NEAR(ramped.ramped_waterline_length(), 2.0 * a + 2.0 * b, 1e-12);
  const VectorX with_ramp = ramped(chi, dchi_dn);
  const VectorX without = constant(chi, dchi_dn);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double d = points[i].y() - b;
    std::printf("d/h %.5f: dchi/dz with the ramp %+.4f, constant panels %+.4f (line vortex %.4f)\n", d / h,
                with_ramp[static_cast<Eigen::Index>(i)], without[static_cast<Eigen::Index>(i)],
                h / (2.0 * core::kPi * d));
    EXPECT_LT(std::abs(with_ramp[static_cast<Eigen::Index>(i)]), 0.05) << "d/h " << d / h;
  }
  // The constant treatment fails the same check next to the waterline (the defect this guards).
  EXPECT_GT(std::abs(without[static_cast<Eigen::Index>(points.size() - 1)]), 1.0);
}

}  // namespace
}  // namespace hydroflex::rankine
