// Checks of the bi-quadratic B-spline basis (method.md §3.2, surface_basis.hpp): partition of unity,
// reproduction of linear functions, the 9/16 · 3/32 · 1/64 collocation stencil, the integrals of the
// basis, the influence integrals S_c, D_c against an independent brute-force quadrature (near, self,
// intermediate and far field, flat grid and curved hemisphere grid) and the interpolation order.
#include "hydroflex/rankine/surface_basis.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <vector>

#include "hydroflex/core/error.hpp"
#include "hydroflex/geometry/gauss_legendre.hpp"
#include "hydroflex/rankine/hemisphere_mesh.hpp"

namespace hydroflex::rankine {
namespace {

// n × m flat grid of panels of size h in z = 0, rows along x, columns along y (vertex order of
// surface_basis.hpp, normal +z), index = row · m + col.
std::vector<Panel> flat_grid(int rows, int cols, double h) {
  std::vector<Panel> panels;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const double x0 = r * h, y0 = c * h;
      panels.push_back(Panel::from_vertices(
          {Vec3(x0, y0, 0), Vec3(x0 + h, y0, 0), Vec3(x0 + h, y0 + h, 0), Vec3(x0, y0 + h, 0)}));
    }
  }
  return panels;
}

GridTopology open_grid(int rows, int cols) { return GridTopology{rows, cols}; }

struct Hemisphere {
  std::vector<Panel> panels;
  GridTopology grid;
};

// Quarter hemisphere (x ≥ 0, y ≥ 0): rows from the pole to the waterline, columns from y = 0 to x = 0.
Hemisphere quarter_hemisphere(int num_polar) {
  HemisphereMeshOptions options;
  options.num_polar = num_polar;
  options.num_azimuth = 4 * num_polar;
  options.part = MeshPart::quarter;
  return {hemisphere_panels(options), GridTopology{num_polar, num_polar, GridEdge::open, GridEdge::open,
                                                   GridEdge::plane_y, GridEdge::plane_x}};
}

const Symmetry kEvenEven{Parity::even, Parity::even, Parity::none};

double total_area(const std::vector<Panel>& panels) {
  double area = 0.0;
  for (const auto& p : panels) area += p.area;
  return area;
}

// ---------------------------------------------------------------------------------------------
// Exact reproduction properties (round-off tolerances: the checks are exact algebraic identities,
// 1e-12 allows for the sparse LU and sums of ~10 terms).

TEST(SurfaceBasis, PartitionOfUnityOnOpenPeriodicAndEvenMirrorGrids) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> uniform(-0.5, 0.5);
  struct Case {
    std::vector<Panel> panels;
    GridTopology grid;
    Symmetry symmetry;
  };
  PolarFreeSurfaceOptions fs;
  fs.num_azimuth = 16;
  fs.outer_radius = 4.0;
  const auto ring = polar_free_surface_panels(fs);
  const int rings = static_cast<int>(ring.size()) / 16;
  const auto hemi = quarter_hemisphere(6);
  const std::vector<Case> cases{
      {flat_grid(5, 7, 0.3), open_grid(5, 7), Symmetry{}},
      {ring, GridTopology{rings, 16, GridEdge::open, GridEdge::open, GridEdge::periodic, GridEdge::periodic},
       Symmetry{}},
      {hemi.panels, hemi.grid, kEvenEven},
  };
  for (const auto& c : cases) {
    const auto basis = SurfaceBasis::bspline(c.panels, c.grid, c.symmetry);
    const VectorX ones = VectorX::Ones(basis.num_coefficients());
    EXPECT_LT((basis.values_at_centroids(ones) - ones).cwiseAbs().maxCoeff(), 1e-13);
    for (std::size_t p = 0; p < c.panels.size(); ++p) {
      EXPECT_NEAR(basis.value_on_panel(p, uniform(rng), uniform(rng), ones), 1.0, 1e-13);
    }
    EXPECT_LT((basis.coefficients_from_values(ones) - ones).cwiseAbs().maxCoeff(), 1e-12);
    // ∬ Σ B_c dS = area (the 4×4 rule is exact for the degree-≤3 integrand).
    EXPECT_NEAR(basis.integration_weights(VectorX::Ones(basis.num_coefficients())).sum(),
                total_area(c.panels), 1e-12 * total_area(c.panels));
  }
}

TEST(SurfaceBasis, OddMirrorMakesTheFieldVanishOnThePlane) {
  // Ghost = −f₀ at the plane x = 0 (first row): with all coefficients 1 the centroid values of
  // row 0 are 3/4 − 1/8 + 1/8·(−1)… = (−1/8 + 3/4 + 1/8) = 3/4 along the rows, and the field on the
  // plane (v = −½ of row 0) is ½(f₋₁ + f₀) = 0.
  const int n = 5;
  const auto panels = flat_grid(n, n, 1.0);
  const GridTopology grid{n, n, GridEdge::plane_x, GridEdge::open, GridEdge::open, GridEdge::open};
  const auto basis = SurfaceBasis::bspline(panels, grid, Symmetry{Parity::odd, Parity::none, Parity::none});
  const VectorX ones = VectorX::Ones(n * n);
  const VectorX values = basis.values_at_centroids(ones);
  for (int c = 0; c < n; ++c) {
    EXPECT_NEAR(values[c], 0.75, 1e-14);
    EXPECT_NEAR(basis.value_on_panel(static_cast<std::size_t>(c), 0.1, -0.5, ones), 0.0, 1e-14);
    EXPECT_NEAR(values[n + c], 1.0, 1e-14);
  }
}

TEST(SurfaceBasis, OpenEdgesReproduceLinearFunctions) {
  const int rows = 6, cols = 5;
  const auto panels = flat_grid(rows, cols, 0.5);
  const auto basis = SurfaceBasis::bspline(panels, open_grid(rows, cols), Symmetry{});
  VectorX row_index(rows * cols);
  VectorX col_index(rows * cols);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      row_index[r * cols + c] = r;
      col_index[r * cols + c] = c;
    }
  }
  // f = row index: the coefficients equal the values on a uniform grid, including the edges.
  EXPECT_LT((basis.values_at_centroids(row_index) - row_index).cwiseAbs().maxCoeff(), 1e-13);
  EXPECT_LT((basis.coefficients_from_values(row_index) - row_index).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((basis.coefficients_from_values(col_index) - col_index).cwiseAbs().maxCoeff(), 1e-12);
  for (int r = 0; r < rows; ++r) {
    for (const double v : {-0.5, -0.2, 0.35, 0.5}) {
      EXPECT_NEAR(basis.value_on_panel(static_cast<std::size_t>(r * cols + 2), 0.3, v, row_index), r + v,
                  1e-13);
    }
  }
}

TEST(SurfaceBasis, CollocationStencilAndInverse) {
  const int n = 6;
  const auto panels = flat_grid(n, n, 1.0);
  const auto basis = SurfaceBasis::bspline(panels, open_grid(n, n), Symmetry{});
  const MatrixX c = MatrixX(basis.collocation());
  const std::array<double, 3> w{1.0 / 8.0, 3.0 / 4.0, 1.0 / 8.0};
  const int r0 = 2, c0 = 3;
  double row_sum = 0.0;
  for (int b = -1; b <= 1; ++b) {
    for (int a = -1; a <= 1; ++a) {
      EXPECT_NEAR(c(r0 * n + c0, (r0 + b) * n + c0 + a),
                  w[static_cast<std::size_t>(b + 1)] * w[static_cast<std::size_t>(a + 1)], 1e-15);
      row_sum += c(r0 * n + c0, (r0 + b) * n + c0 + a);
    }
  }
  EXPECT_NEAR(c(r0 * n + c0, r0 * n + c0), 9.0 / 16.0, 1e-15);
  EXPECT_NEAR(c(r0 * n + c0, (r0 + 1) * n + c0), 3.0 / 32.0, 1e-15);
  EXPECT_NEAR(c(r0 * n + c0, (r0 + 1) * n + c0 + 1), 1.0 / 64.0, 1e-15);
  EXPECT_NEAR(c.row(r0 * n + c0).sum(), row_sum, 1e-15);  // nothing outside the 3×3 stencil
  std::mt19937 rng(5);
  std::normal_distribution<double> normal;
  VectorX f(n * n);
  for (auto& x : f) x = normal(rng);
  EXPECT_LT((basis.coefficients_from_values(basis.values_at_centroids(f)) - f).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(SurfaceBasis, PoleTriangleCentroidParameter) {
  // The pole triangle (P, A, B) is the quad (P, A, B, P): its area centroid (P + A + B)/3 has
  // parameter (u, v) = (0, 1/6); the collocation row must be the spline at that point.
  const auto hemi = quarter_hemisphere(6);
  const auto basis = SurfaceBasis::bspline(hemi.panels, hemi.grid, kEvenEven);
  const Vec3 x = basis.point_on_panel(2, 0.0, 1.0 / 6.0);
  EXPECT_LT((x - hemi.panels[2].centroid).norm(), 1e-14);
  std::mt19937 rng(9);
  std::normal_distribution<double> normal;
  VectorX f(basis.num_coefficients());
  for (auto& v : f) v = normal(rng);
  EXPECT_NEAR(basis.values_at_centroids(f)[2], basis.value_on_panel(2, 0.0, 1.0 / 6.0, f), 1e-13);
}

TEST(SurfaceBasis, RejectsBadGrids) {
  const auto panels = flat_grid(4, 3, 1.0);
  EXPECT_THROW((void)SurfaceBasis::bspline(panels, open_grid(3, 4), Symmetry{}),
               core::InputError);  // transposed
  EXPECT_THROW((void)SurfaceBasis::bspline(panels, open_grid(4, 4), Symmetry{}), core::InputError);  // size
  const GridTopology mirrored{4, 3, GridEdge::plane_x, GridEdge::open, GridEdge::open, GridEdge::open};
  EXPECT_THROW((void)SurfaceBasis::bspline(panels, mirrored, Symmetry{}), core::InputError);  // parity none
  const GridTopology half_periodic{4, 3, GridEdge::open, GridEdge::open, GridEdge::periodic, GridEdge::open};
  EXPECT_THROW((void)SurfaceBasis::bspline(panels, half_periodic, Symmetry{}), core::InputError);
}

// ---------------------------------------------------------------------------------------------
// Influence integrals against an independent brute-force quadrature.

// Brute-force S_c and D_c of every coefficient of a panel at x: the constant part B_c(u*, v*)
// with the exact integral, the rest integrated over the 4 rectangles around (u*, v*), each refined
// by 12×12 Gauss rules on a geometric 2×2 refinement towards (u*, v*) (40 levels, every piece cut
// to aspect ≤ 2). (u*, v*) is the nearest parameter point found by a 401 × 401 search.
// Independent of the library's Duffy / strip rule.
struct Reference {
  std::vector<double> source;
  std::vector<double> dipole;
};

Reference brute_force(const SurfaceBasis& basis, std::size_t panel, const Vec3& x, int order = 12) {
  const Panel& p = basis.panels()[panel];
  std::vector<CoefficientInfluence> layout;
  basis.panel_influences(panel, x, {Symmetry::Image{}}, PanelIntegralOptions{}, layout);
  const std::size_t m = layout.size();
  std::vector<VectorX> unit(m, VectorX::Zero(basis.num_coefficients()));
  for (std::size_t k = 0; k < m; ++k) unit[k][layout[k].coefficient] = 1.0;
  double best = 1e300, us = 0.0, vs = 0.0;
  for (int i = 0; i <= 400; ++i) {
    for (int j = 0; j <= 400; ++j) {
      const double u = -0.5 + i / 400.0, v = -0.5 + j / 400.0;
      const double d = (basis.point_on_panel(panel, u, v) - x).norm();
      if (d < best) best = d, us = u, vs = v;
    }
  }
  std::vector<double> b0(m);
  for (std::size_t k = 0; k < m; ++k) b0[k] = basis.value_on_panel(panel, us, vs, unit[k]);
  const auto rule = geometry::gauss_legendre_rule(order);
  // n·(x − x') is the height of x above the flat panel for every x' (exactly 0 in the plane: the
  // round-off of n·(x − x') there would make the adaptive rule chase a spurious 1/r² term).
  double height = p.normal.dot(x - p.centroid);
  if (std::abs(height) <= 1e-12 * p.diameter) height = 0.0;
  Reference ref{std::vector<double>(m, 0.0), std::vector<double>(m, 0.0)};
  auto tensor = [&](double ua, double ub, double va, double vb) {
    for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
      for (std::size_t j = 0; j < rule.nodes.size(); ++j) {
        const double u = ua + 0.5 * (ub - ua) * (rule.nodes[i] + 1.0);
        const double v = va + 0.5 * (vb - va) * (rule.nodes[j] + 1.0);
        const double w = 0.25 * std::abs((ub - ua) * (vb - va)) * rule.weights[i] * rule.weights[j];
        const double e = 0.5;  // x(u, v) is linear in each argument: central differences are exact
        const Vec3 xu =
            (basis.point_on_panel(panel, u + e, v) - basis.point_on_panel(panel, u - e, v)) / (2 * e);
        const Vec3 xv =
            (basis.point_on_panel(panel, u, v + e) - basis.point_on_panel(panel, u, v - e)) / (2 * e);
        const Vec3 r = x - basis.point_on_panel(panel, u, v);
        const double dist = r.norm();
        const double ws = w * xu.cross(xv).norm() / dist;
        const double wd = ws * height / (dist * dist);
        for (std::size_t k = 0; k < m; ++k) {
          const double regular = basis.value_on_panel(panel, u, v, unit[k]) - b0[k];
          ref.source[k] += regular * ws;
          ref.dipole[k] += regular * wd;
        }
      }
    }
  };
  // Rectangles cut into pieces of aspect ≤ 2 (in parameter units), each with its own rule.
  std::function<void(double, double, double, double)> pieces = [&](double ua, double ub, double va,
                                                                   double vb) {
    const double wu = std::abs(ub - ua), wv = std::abs(vb - va);
    if (wu > 2.0 * wv) {
      const int k = static_cast<int>(std::ceil(wu / wv));
      for (int i = 0; i < k; ++i) pieces(ua + (ub - ua) * i / k, ua + (ub - ua) * (i + 1) / k, va, vb);
    } else if (wv > 2.0 * wu) {
      const int k = static_cast<int>(std::ceil(wv / wu));
      for (int i = 0; i < k; ++i) pieces(ua, ub, va + (vb - va) * i / k, va + (vb - va) * (i + 1) / k);
    } else {
      tensor(ua, ub, va, vb);
    }
  };
  // Each of the 4 rectangles around (u*, v*): 40 levels of 2×2 splits towards (u*, v*), the 3 outer
  // quarters of every level integrated, the last corner piece (2^-40 of the panel) dropped.
  for (const double ue : {-0.5, 0.5}) {
    for (const double ve : {-0.5, 0.5}) {
      double du = ue - us, dv = ve - vs;
      if (std::abs(du) < 1e-14 || std::abs(dv) < 1e-14) continue;
      for (int level = 0; level < 40; ++level) {
        pieces(us + 0.5 * du, us + du, vs, vs + 0.5 * dv);
        pieces(us + 0.5 * du, us + du, vs + 0.5 * dv, vs + dv);
        pieces(us, us + 0.5 * du, vs + 0.5 * dv, vs + dv);
        du *= 0.5;
        dv *= 0.5;
      }
    }
  }
  const PanelIntegral exact = exact_panel_integral(p, x);
  const double exact_dipole =
      std::abs(p.normal.dot(x - p.centroid)) <= 1e-12 * p.diameter ? 0.0 : -p.normal.dot(exact.gradient);
  for (std::size_t k = 0; k < m; ++k) {
    ref.source[k] += b0[k] * exact.potential;
    ref.dipole[k] += b0[k] * exact_dipole;
  }
  return ref;
}

struct ErrorPair {
  double source = 0.0;  ///< max |S_c − ref| / (A/d)
  double dipole = 0.0;  ///< max |D_c − ref| / (A/d²)
};

ErrorPair influence_error(const SurfaceBasis& basis, std::size_t panel, const Vec3& x) {
  const Panel& p = basis.panels()[panel];
  std::vector<CoefficientInfluence> out;
  basis.panel_influences(panel, x, {Symmetry::Image{}}, PanelIntegralOptions{}, out);
  const Reference ref = brute_force(basis, panel, x);
  ErrorPair e;
  for (std::size_t k = 0; k < out.size(); ++k) {
    e.source = std::max(e.source, std::abs(out[k].source - ref.source[k]) / (p.area / p.diameter));
    e.dipole =
        std::max(e.dipole, std::abs(out[k].dipole - ref.dipole[k]) / (p.area / (p.diameter * p.diameter)));
  }
  return e;
}

// Near field and self term: 1e-5 of the panel scale, the task's aim. Measured: ≤ 2e-9 on flat
// panels in the plane, ≤ 1e-7 just off it (0.001–0.05 d), ≤ 4e-7 (S) and 1.3e-6 (D) on the pole
// triangles of the hemisphere (collapsed parameter map), ≤ 3e-8 on its quads.
constexpr double kNearTolerance = 1e-5;
// Intermediate field (3×3 Gauss beyond 4 diameters): the 1/r expansion error of a degree-5 rule,
// ~ (0.35/4)^6 ≈ 5e-7 relative to A/R; 2e-6 of A/d.
constexpr double kIntermediateTolerance = 2e-6;
// Far field (monopole + first moment beyond 7 diameters): the quadrupole term, ≈ A s²/(12 R³) for
// the constant panel and at most that for each coefficient: 1.2e-4 of A/d at R = 7 d.
constexpr double kFarTolerance = 1.5e-4;

void check_points(const SurfaceBasis& basis, std::size_t panel, const std::vector<Vec3>& points,
                  double tolerance, const char* what) {
  for (const auto& x : points) {
    const ErrorPair e = influence_error(basis, panel, x);
    std::printf("  %-14s panel %3zu at (%+.3f %+.3f %+.3f): S error %.2e, D error %.2e (of A/d, A/d²)\n",
                what, panel, x.x(), x.y(), x.z(), e.source, e.dipole);
    EXPECT_LT(e.source, tolerance) << what;
    EXPECT_LT(e.dipole, tolerance) << what;
  }
}

TEST(SurfaceBasisInfluence, FlatGridMatchesBruteForce) {
  const int n = 6;
  const auto panels = flat_grid(n, n, 1.0);
  const auto basis = SurfaceBasis::bspline(panels, open_grid(n, n), Symmetry{});
  for (const std::size_t panel : {std::size_t{0}, std::size_t{2 * n + 3}, std::size_t{n + 5}}) {
    const Panel& p = panels[panel];
    const Vec3 z = p.normal;
    const double d = p.diameter;
    check_points(
        basis, panel,
        {p.centroid, basis.point_on_panel(panel, 0.3, -0.2), basis.point_on_panel(panel, 0.49, 0.45)},
        kNearTolerance, "self/in-plane");
    check_points(basis, panel,
                 {p.centroid + 0.05 * z, p.centroid - 1e-3 * z,
                  basis.point_on_panel(panel, 0.4, 0.1) + 0.01 * z, p.centroid + Vec3(1.0, 0.0, 0.0),
                  p.centroid + Vec3(0.7, 0.9, 0.3), p.centroid + Vec3(0, 0, 2.0 * d)},
                 kNearTolerance, "near");
    check_points(basis, panel,
                 {p.centroid + Vec3(3.0 * d, 2.0 * d, 1.0 * d), p.centroid + Vec3(0, 0, 5.0 * d)},
                 kIntermediateTolerance, "intermediate");
    check_points(basis, panel,
                 {p.centroid + Vec3(6.0 * d, 4.0 * d, 1.0 * d), p.centroid + Vec3(0, 0, 7.5 * d)},
                 kFarTolerance, "far");
  }
}

TEST(SurfaceBasisInfluence, HemisphereGridMatchesBruteForce) {
  const auto hemi = quarter_hemisphere(6);
  const auto basis = SurfaceBasis::bspline(hemi.panels, hemi.grid, kEvenEven);
  const int cols = hemi.grid.cols;
  // A pole triangle, a mid-latitude quad, a waterline quad: self and the neighbours' centroids
  // (off the panel's plane on the curved hull), the pole.
  for (const int index : {1, 3 * cols + 2, 5 * cols + 4}) {
    const auto panel = static_cast<std::size_t>(index);
    const Panel& p = hemi.panels[panel];
    check_points(basis, panel, {p.centroid}, kNearTolerance, "self");
    std::vector<Vec3> neighbours{Vec3(0, 0, -1)};
    const int r = static_cast<int>(panel) / cols, c = static_cast<int>(panel) % cols;
    for (int dr = -1; dr <= 1; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) {
        if ((dr == 0 && dc == 0) || r + dr < 0 || r + dr >= hemi.grid.rows || c + dc < 0 || c + dc >= cols)
          continue;
        neighbours.push_back(hemi.panels[static_cast<std::size_t>((r + dr) * cols + c + dc)].centroid);
      }
    }
    neighbours.push_back(p.centroid - 0.01 * p.normal);  // just outside the hull
    check_points(basis, panel, neighbours, kNearTolerance, "near");
  }
}

TEST(SurfaceBasisInfluence, ConstantFieldEqualsConstantPanel) {
  // All coefficients 1 (open edges, partition of unity): Σ_c S_c = I and Σ_c D_c = −n·∇I of the
  // exact constant-panel integral to round-off within 4 diameters (subtraction), to the 3×3
  // quadrature error between 4 and 7, and Σ equals the constant panel's monopole beyond 7.
  const auto hemi = quarter_hemisphere(6);
  const auto spline = SurfaceBasis::bspline(hemi.panels, hemi.grid, kEvenEven);
  const auto constant = SurfaceBasis::constant(hemi.panels);
  const std::vector<Symmetry::Image> identity{Symmetry::Image{}};
  std::vector<CoefficientInfluence> a;
  std::vector<CoefficientInfluence> b;
  struct Point {
    Vec3 x;
    double tolerance;  ///< of A/d (S) and A/d² (D)
    bool against_exact;
  };
  for (std::size_t panel = 0; panel < hemi.panels.size(); ++panel) {
    const Panel& p = hemi.panels[panel];
    const double d = p.diameter;
    for (const Point& point :
         std::vector<Point>{{p.centroid, 1e-12, true},
                            {hemi.panels[(panel + 1) % hemi.panels.size()].centroid, 1e-12, true},
                            {p.centroid - 0.3 * d * p.normal, 1e-12, true},
                            {p.centroid + 2.0 * d * Vec3(0.6, 0.0, 0.8), 1e-12, true},
                            {p.centroid + 5.0 * d * Vec3(0.6, 0.0, 0.8), kIntermediateTolerance, true},
                            {p.centroid + 9.0 * d * Vec3(0.0, 0.6, -0.8), 1e-12, false}}) {
      spline.panel_influences(panel, point.x, identity, PanelIntegralOptions{}, a);
      double s = 0.0, dd = 0.0;
      for (const auto& i : a) s += i.source, dd += i.dipole;
      double s_ref = 0.0, d_ref = 0.0;
      if (point.against_exact) {
        const PanelIntegral exact = exact_panel_integral(p, point.x);
        s_ref = exact.potential;
        d_ref = -p.normal.dot(exact.gradient);
      } else {
        constant.panel_influences(panel, point.x, identity, PanelIntegralOptions{}, b);
        s_ref = b[0].source, d_ref = b[0].dipole;
      }
      EXPECT_NEAR(s, s_ref, point.tolerance * p.area / d) << panel;
      EXPECT_NEAR(dd, d_ref, point.tolerance * p.area / (d * d)) << panel;
      if (point.x == p.centroid) {
        for (const auto& i : a) EXPECT_EQ(i.dipole, 0.0);  // self term of a flat panel
      }
    }
  }
}

TEST(SurfaceBasisInfluence, ImagesAreTheMirroredPoints) {
  // panel_influences with images = Σ sign · (the panel seen from the mirrored point), to round-off.
  const auto hemi = quarter_hemisphere(6);
  const auto spline = SurfaceBasis::bspline(hemi.panels, hemi.grid, kEvenEven);
  const auto images = Symmetry{Parity::even, Parity::odd, Parity::odd}.images();
  std::vector<CoefficientInfluence> all;
  std::vector<CoefficientInfluence> one;
  for (std::size_t panel = 0; panel < hemi.panels.size(); panel += 3) {
    const Vec3 x = hemi.panels[(panel + 4) % hemi.panels.size()].centroid;
    spline.panel_influences(panel, x, images, PanelIntegralOptions{}, all);
    std::vector<double> s(all.size(), 0.0), d(all.size(), 0.0);
    for (const auto& image : images) {
      spline.panel_influences(panel, x.cwiseProduct(image.reflection), {Symmetry::Image{}},
                              PanelIntegralOptions{}, one);
      ASSERT_EQ(one.size(), all.size());
      for (std::size_t k = 0; k < one.size(); ++k) {
        ASSERT_EQ(one[k].coefficient, all[k].coefficient);
        s[k] += image.sign * one[k].source;
        d[k] += image.sign * one[k].dipole;
      }
    }
    for (std::size_t k = 0; k < all.size(); ++k) {
      EXPECT_NEAR(all[k].source, s[k], 1e-14);
      EXPECT_NEAR(all[k].dipole, d[k], 1e-14);
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Interpolation order: coefficients from the centroid values of a smooth function, error at
// off-centroid points under refinement.

struct InterpolationError {
  double all = 0.0;       ///< max over every panel
  double interior = 0.0;  ///< max over the middle half of the grid (open directions)
};

InterpolationError interpolation_error(const std::vector<Panel>& panels, const GridTopology& grid,
                                       const Symmetry& symmetry,
                                       const std::function<double(const Vec3&)>& f) {
  const auto basis = SurfaceBasis::bspline(panels, grid, symmetry);
  VectorX values(basis.num_coefficients());
  for (std::size_t p = 0; p < panels.size(); ++p)
    values[static_cast<Eigen::Index>(p)] = f(panels[p].centroid);
  const VectorX coefficients = basis.coefficients_from_values(values);
  InterpolationError e;
  const std::array<std::array<double, 2>, 5> samples{
      {{0.35, 0.35}, {-0.4, 0.2}, {0.25, -0.45}, {-0.3, -0.3}, {0.5, 0.0}}};
  for (int r = 0; r < grid.rows; ++r) {
    for (int c = 0; c < grid.cols; ++c) {
      const auto p = static_cast<std::size_t>(r * grid.cols + c);
      for (const auto& s : samples) {
        const double err = std::abs(basis.value_on_panel(p, s[0], s[1], coefficients) -
                                    f(basis.point_on_panel(p, s[0], s[1])));
        e.all = std::max(e.all, err);
        // Interior: the middle half of the grid away from open edges (the end condition's O(h²)
        // error decays by the factor 3 − 2√2 ≈ 0.17 per panel into the grid).
        const bool near_open = (grid.first_row == GridEdge::open && 4 * r < grid.rows) ||
                               (grid.last_row == GridEdge::open && 4 * r >= 3 * grid.rows) ||
                               (grid.first_col == GridEdge::open && 4 * c < grid.cols) ||
                               (grid.last_col == GridEdge::open && 4 * c >= 3 * grid.cols);
        if (!near_open) e.interior = std::max(e.interior, err);
      }
    }
  }
  return e;
}

void report_orders(const char* what, const std::vector<int>& n, const std::vector<InterpolationError>& errors,
                   double min_order, double min_interior_order = 0.0) {
  for (std::size_t k = 0; k < n.size(); ++k) {
    std::printf("  %s n = %3d: max error %.3e (interior %.3e)", what, n[k], errors[k].all,
                errors[k].interior);
    if (k > 0) {
      const double ratio = std::log(static_cast<double>(n[k]) / n[k - 1]);
      std::printf("  order %.2f (interior %.2f)", std::log(errors[k - 1].all / errors[k].all) / ratio,
                  std::log(errors[k - 1].interior / errors[k].interior) / ratio);
    }
    std::printf("\n");
  }
  const double ratio = std::log(static_cast<double>(n.back()) / n[n.size() - 2]);
  EXPECT_GE(std::log(errors[errors.size() - 2].all / errors.back().all) / ratio, min_order) << what;
  EXPECT_GE(std::log(errors[errors.size() - 2].interior / errors.back().interior) / ratio, min_interior_order)
      << what;
}

TEST(SurfaceBasisInterpolation, FlatGridConvergesAtThirdOrderInside) {
  // Uniform flat grid (smooth parameter map): 3rd order for centre interpolation by quadratic
  // splines inside, 2nd order overall (the open end condition); asserted ≥ 2.7 inside, ≥ 1.8 overall.
  auto f = [](const Vec3& x) { return std::sin(1.3 * x.x() + 0.4) * std::exp(0.5 * x.y()); };
  const std::vector<int> n{8, 16, 32, 64};
  std::vector<InterpolationError> errors;
  for (const int k : n)
    errors.push_back(interpolation_error(flat_grid(k, k, 2.0 / k), open_grid(k, k), Symmetry{}, f));
  report_orders("flat grid", n, errors, 1.8, 2.7);
}

TEST(SurfaceBasisInterpolation, HemisphereConvergesAtSecondOrder) {
  // f = cos(x) e^z is even in x and y (the even mirror edges). Expected: 3 in the interior of a
  // smooth parametrisation, 2 near the open (zero second difference) edges and because the flat
  // panels meet at O(h²) kinks; asserted ≥ 1.8 (the second-order bound with a margin for the
  // pre-asymptotic range).
  auto f = [](const Vec3& x) { return std::cos(x.x()) * std::exp(x.z()); };
  const std::vector<int> n{6, 12, 24, 48};
  std::vector<InterpolationError> errors;
  for (const int k : n) {
    const auto hemi = quarter_hemisphere(k);
    errors.push_back(interpolation_error(hemi.panels, hemi.grid, kEvenEven, f));
  }
  report_orders("hemisphere", n, errors, 1.8);
}

TEST(SurfaceBasisInterpolation, PolarFreeSurfaceConvergesAtSecondOrder) {
  // Gaussian hump centred off the body on the full polar grid (periodic columns, open rings).
  auto f = [](const Vec3& x) { return std::exp(-((x.x() - 2.0) * (x.x() - 2.0) + x.y() * x.y()) / 2.0); };
  const std::vector<int> n{16, 32, 64, 128};
  std::vector<InterpolationError> errors;
  for (const int k : n) {
    PolarFreeSurfaceOptions options;
    options.num_azimuth = k;
    options.outer_radius = 6.0;
    const auto panels = polar_free_surface_panels(options);
    const int rings = static_cast<int>(panels.size()) / k;
    const GridTopology grid{rings, k, GridEdge::open, GridEdge::open, GridEdge::periodic, GridEdge::periodic};
    errors.push_back(interpolation_error(panels, grid, Symmetry{}, f));
  }
  report_orders("free surface", n, errors, 1.8);
}

// ---------------------------------------------------------------------------------------------
// Cost of panel_influences per call (printed, not asserted: performance targets belong to the
// benchmarks). Run with --gtest_also_run_disabled_tests.
TEST(SurfaceBasisTiming, DISABLED_PanelInfluences) {
  const auto hemi = quarter_hemisphere(24);
  const auto spline = SurfaceBasis::bspline(hemi.panels, hemi.grid, kEvenEven);
  const auto constant = SurfaceBasis::constant(hemi.panels);
  const std::vector<Symmetry::Image> identity{Symmetry::Image{}};
  std::vector<CoefficientInfluence> out;
  auto time = [&](const SurfaceBasis& basis, double distance, const char* what) {
    const std::size_t panel = 10 * 24 + 7;
    const Panel& p = hemi.panels[panel];
    const Vec3 x = p.centroid - distance * p.diameter * p.normal;
    const int calls = distance < 1.0 ? 20000 : 200000;
    double sink = 0.0;
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < calls; ++i) {
      basis.panel_influences(panel, x + Vec3(1e-9 * (i % 7), 0, 0), identity, PanelIntegralOptions{}, out);
      sink += out[0].source;
    }
    const double ns =
        std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count() / calls;
    std::printf("  %-9s %-28s %8.0f ns/call (%g)\n",
                basis.kind() == BasisKind::bspline ? "bspline" : "constant", what, ns, sink);
  };
  for (const auto* basis : {&spline, &constant}) {
    time(*basis, 10.0, "far (10 d)");
    time(*basis, 5.0, "intermediate (5 d)");
    time(*basis, 2.0, "near (2 d)");
    time(*basis, 0.2, "near singular (0.2 d)");
    time(*basis, 0.0, "self");
  }
}

}  // namespace
}  // namespace hydroflex::rankine
