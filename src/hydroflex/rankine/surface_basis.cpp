/// @file
/// Constant and bi-quadratic B-spline bases of a boundary part.
#include "hydroflex/rankine/surface_basis.hpp"

#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <iterator>
#include <string>

#include "hydroflex/core/error.hpp"
#include "hydroflex/geometry/gauss_legendre.hpp"

namespace hydroflex::rankine {

namespace {
using SparseLu = Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>>;

// Where panel_influences switches rule, besides PanelIntegralOptions' monopole and Gauss distances:
// closer than kSingularDistance panel diameters from the panel (its nearest parameter point) the
// regular part of the subtraction is integrated by the split, graded rule; farther away the 6×6
// tensor rule is accurate: the nearest singularity of 1/r is then ≥ 0.5 d from a panel of half-size
// ≈ 0.35 d, so Gauss–Legendre converges like ρ^(−2n) with ρ ≈ 4.6, i.e. ~1e-8 for n = 6.
constexpr double kSingularDistance = 0.5;
// Gauss points per direction on each piece of the split rule (Duffy triangles and strips).
constexpr int kSplitOrder = 6;
// Smallest radial grading step (fraction of a Duffy triangle) for off-plane points very close to the
// panel; closer than that the point counts as on the panel (no grading): the regular integrand then
// differs from the on-panel one only within σ < 1e-6, i.e. by < 1e-6 of the panel's scale.
constexpr double kFinestGrading = 1e-6;
// "On the plane" as in exact_panel_integral: |height| ≤ 1e-12 · diameter.
constexpr double kInPlane = 1e-12;

// B-spline pieces b_{−1}, b_0, b_{+1} at s ∈ [−½, ½].
std::array<double, 3> pieces(double s) {
  return {0.5 * (0.5 - s) * (0.5 - s), 0.75 - s * s, 0.5 * (s + 0.5) * (s + 0.5)};
}

double shape(const std::array<double, 9>& piece_weight, const std::array<double, 3>& bu,
             const std::array<double, 3>& bv) {
  double value = 0.0;
  for (std::size_t b = 0; b < 3; ++b) {
    value += bv[b] * (piece_weight[3 * b] * bu[0] + piece_weight[3 * b + 1] * bu[1] +
                      piece_weight[3 * b + 2] * bu[2]);
  }
  return value;
}

// Gauss–Legendre rule on [0, 1].
struct UnitRule {
  std::vector<double> nodes;
  std::vector<double> weights;
};

const UnitRule& unit_rule(int n) {
  static const std::array<UnitRule, 9> rules = [] {
    std::array<UnitRule, 9> result;
    for (std::size_t k = 1; k < result.size(); ++k) {
      const auto rule = geometry::gauss_legendre_rule(static_cast<int>(k));
      for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
        result[k].nodes.push_back(0.5 * (rule.nodes[i] + 1.0));
        result[k].weights.push_back(0.5 * rule.weights[i]);
      }
    }
    return result;
  }();
  return rules[static_cast<std::size_t>(n)];
}

// A real coefficient standing (with a weight) for a 1-D grid index.
struct Term {
  int index = 0;
  double weight = 0.0;
};

// Real coefficients of 1-D index k ∈ [−1, n] of a direction with n cells (ghosts at −1 and n).
std::vector<Term> eliminate(int k, int n, GridEdge low, GridEdge high, double low_parity,
                            double high_parity) {
  if (k >= 0 && k < n) return {{k, 1.0}};
  const bool below = k < 0;
  const int first = below ? 0 : n - 1;
  const int second = below ? 1 : n - 2;
  switch (below ? low : high) {
    case GridEdge::open:
      return {{first, 2.0}, {second, -1.0}};
    case GridEdge::periodic:
      return {{below ? n - 1 : 0, 1.0}};
    case GridEdge::plane_x:
    case GridEdge::plane_y:
      return {{first, below ? low_parity : high_parity}};
  }
  return {};
}

double edge_parity(GridEdge edge, const Symmetry& symmetry, const char* name) {
  if (edge != GridEdge::plane_x && edge != GridEdge::plane_y) return 0.0;
  const Parity parity = edge == GridEdge::plane_x ? symmetry.x_plane : symmetry.y_plane;
  if (parity == Parity::none) {
    throw core::InputError("", 0, std::string("grid.") + name,
                           std::string("the edge lies on the symmetry plane ") +
                               (edge == GridEdge::plane_x ? "x = 0" : "y = 0") +
                               " but that plane's parity is none (expected even or odd)");
  }
  return static_cast<double>(static_cast<int>(parity));
}

void check_direction(int n, GridEdge low, GridEdge high, const char* what) {
  if ((low == GridEdge::periodic) != (high == GridEdge::periodic)) {
    throw core::InputError("", 0, std::string("grid.") + what,
                           "periodic end condition on one edge only (expected both or neither)");
  }
  if ((low == GridEdge::open || high == GridEdge::open) && n < 2) {
    throw core::InputError(
        "", 0, std::string("grid.") + what,
        "an open edge needs at least 2 panels across the grid, found " + std::to_string(n));
  }
}

}  // namespace

SurfaceBasis SurfaceBasis::constant(const std::vector<Panel>& panels) {
  SurfaceBasis basis;
  basis.kind_ = BasisKind::constant;
  basis.panels_ = panels;
  const auto n = static_cast<Eigen::Index>(panels.size());
  basis.num_coefficients_ = n;
  basis.panel_coefficients_.resize(panels.size());
  for (std::size_t p = 0; p < panels.size(); ++p) {
    PanelCoefficient pc;
    pc.coefficient = static_cast<Eigen::Index>(p);
    pc.piece_weight[4] = 1.0;
    pc.integral = panels[p].area;
    basis.panel_coefficients_[p].push_back(pc);
  }
  basis.collocation_.resize(n, n);
  basis.collocation_.setIdentity();
  return basis;
}

std::array<double, 2> SurfaceBasis::PanelGeometry::parameter_of(const Vec3& x) const {
  // Gauss–Newton on |x(u, v) − x|² (x(u, v) lies in the panel's plane, so this finds the
  // projection); iterates kept in a box around the panel, result clamped to it.
  auto solve = [&](double& u, double& v, bool fix_u, bool fix_v) {
    for (int iteration = 0; iteration < 30; ++iteration) {
      const Vec3 f = point(u, v) - x;
      const Vec3 xu = d_du(v);
      const Vec3 xv = d_dv(u);
      double du = 0.0;
      double dv = 0.0;
      if (fix_u) {
        dv = -xv.dot(f) / std::max(xv.squaredNorm(), 1e-300);
      } else if (fix_v) {
        du = -xu.dot(f) / std::max(xu.squaredNorm(), 1e-300);
      } else {
        const double a = xu.squaredNorm();
        const double b = xu.dot(xv);
        const double c = xv.squaredNorm();
        const double det = a * c - b * b;
        if (!(det > 1e-14 * a * c)) break;  // degenerate (collapsed pole edge): keep the iterate
        const double gu = -xu.dot(f);
        const double gv = -xv.dot(f);
        du = (c * gu - b * gv) / det;
        dv = (a * gv - b * gu) / det;
      }
      u = std::clamp(u + du, fix_v || fix_u ? -0.5 : -1.5, fix_v || fix_u ? 0.5 : 1.5);
      v = std::clamp(v + dv, fix_v || fix_u ? -0.5 : -1.5, fix_v || fix_u ? 0.5 : 1.5);
      if (std::abs(du) + std::abs(dv) < 1e-14) break;
    }
  };
  double u = 0.0;
  double v = 0.0;
  solve(u, v, false, false);
  const bool clamp_u = std::abs(u) > 0.5;
  const bool clamp_v = std::abs(v) > 0.5;
  u = std::clamp(u, -0.5, 0.5);
  v = std::clamp(v, -0.5, 0.5);
  // Outside across one edge only: the closest point along that edge.
  if (clamp_u && !clamp_v) solve(u, v, true, false);
  if (clamp_v && !clamp_u) solve(u, v, false, true);
  return {u, v};
}

SurfaceBasis SurfaceBasis::bspline(const std::vector<Panel>& panels, const GridTopology& grid,
                                   const Symmetry& symmetry) {
  if (grid.rows < 1 || grid.cols < 1 ||
      static_cast<std::size_t>(grid.rows) * static_cast<std::size_t>(grid.cols) != panels.size()) {
    throw core::InputError("", 0, "grid",
                           "a grid of " + std::to_string(grid.rows) + " × " + std::to_string(grid.cols) +
                               " panels does not match the " + std::to_string(panels.size()) + " panels");
  }
  check_direction(grid.rows, grid.first_row, grid.last_row, "rows");
  check_direction(grid.cols, grid.first_col, grid.last_col, "cols");
  const double p_first_row = edge_parity(grid.first_row, symmetry, "first_row");
  const double p_last_row = edge_parity(grid.last_row, symmetry, "last_row");
  const double p_first_col = edge_parity(grid.first_col, symmetry, "first_col");
  const double p_last_col = edge_parity(grid.last_col, symmetry, "last_col");
  auto vertex = [&](const Panel& p, std::size_t k) -> const Vec3& {
    return (k == 3 && p.num_vertices == 3) ? p.vertices[0] : p.vertices[k];
  };
  auto index = [&](int r, int c) { return static_cast<std::size_t>(r * grid.cols + c); };
  // Neighbours must share their edges (catches a wrong vertex order or a transposed grid; the
  // tolerance allows for the projection of warped quads onto their mean plane).
  for (int r = 0; r < grid.rows; ++r) {
    for (int c = 0; c < grid.cols; ++c) {
      const Panel& p = panels[index(r, c)];
      auto check = [&](const Panel& q, std::size_t pa, std::size_t pb, std::size_t qa, std::size_t qb) {
        const double tolerance = 0.05 * std::min(p.diameter, q.diameter);
        if ((vertex(p, pa) - vertex(q, qa)).norm() > tolerance ||
            (vertex(p, pb) - vertex(q, qb)).norm() > tolerance) {
          throw core::InputError("", 0, "grid",
                                 "panel " + std::to_string(index(r, c)) + " (row " + std::to_string(r) +
                                     ", col " + std::to_string(c) +
                                     ") does not share its edge with its grid neighbour: the vertex order or "
                                     "the rows × cols layout does not match");
        }
      };
      if (r + 1 < grid.rows || grid.last_row == GridEdge::periodic) {
        check(panels[index((r + 1) % grid.rows, c)], 1, 2, 0, 3);  // edge v = +½ ↔ v = −½
      }
      if (c + 1 < grid.cols || grid.last_col == GridEdge::periodic) {
        check(panels[index(r, (c + 1) % grid.cols)], 3, 2, 0, 1);  // edge u = +½ ↔ u = −½
      }
    }
  }

  SurfaceBasis basis;
  basis.kind_ = BasisKind::bspline;
  basis.panels_ = panels;
  const auto n = static_cast<Eigen::Index>(panels.size());
  basis.num_coefficients_ = n;
  basis.panel_coefficients_.resize(panels.size());
  basis.geometry_.resize(panels.size());
  const UnitRule& exact_rule = unit_rule(4);  // ∬ B_c dS, ∬ B_c x dS: degree ≤ 4 per direction
  const UnitRule& coarse_rule = unit_rule(3);
  const UnitRule& fine_rule = unit_rule(6);
  std::vector<Eigen::Triplet<double>> triplets;
  for (int r = 0; r < grid.rows; ++r) {
    for (int c = 0; c < grid.cols; ++c) {
      const std::size_t p = index(r, c);
      const Panel& panel = panels[p];
      auto& coefficients = basis.panel_coefficients_[p];
      for (int b = -1; b <= 1; ++b) {
        const auto row_terms =
            eliminate(r + b, grid.rows, grid.first_row, grid.last_row, p_first_row, p_last_row);
        for (int a = -1; a <= 1; ++a) {
          const auto col_terms =
              eliminate(c + a, grid.cols, grid.first_col, grid.last_col, p_first_col, p_last_col);
          const auto piece = static_cast<std::size_t>(3 * (b + 1) + (a + 1));
          for (const Term& rt : row_terms) {
            for (const Term& ct : col_terms) {
              const auto id = static_cast<Eigen::Index>(rt.index * grid.cols + ct.index);
              auto it = std::find_if(coefficients.begin(), coefficients.end(),
                                     [&](const PanelCoefficient& pc) { return pc.coefficient == id; });
              if (it == coefficients.end()) {
                coefficients.push_back(PanelCoefficient{});
                coefficients.back().coefficient = id;
                it = std::prev(coefficients.end());
              }
              it->piece_weight[piece] += rt.weight * ct.weight;
            }
          }
        }
      }
      std::erase_if(coefficients, [](const PanelCoefficient& pc) {
        return std::all_of(pc.piece_weight.begin(), pc.piece_weight.end(), [](double w) { return w == 0.0; });
      });
      HYDROFLEX_VERIFY(coefficients.size() <= 9, "panel " << p << " carries " << coefficients.size());

      PanelGeometry& g = basis.geometry_[p];
      const Vec3& v0 = vertex(panel, 0);
      const Vec3& v1 = vertex(panel, 1);
      const Vec3& v2 = vertex(panel, 2);
      const Vec3& v3 = vertex(panel, 3);
      g.origin = 0.25 * (v0 + v1 + v2 + v3);
      g.along_u = 0.5 * (v3 + v2 - v0 - v1);
      g.along_v = 0.5 * (v1 + v2 - v0 - v3);
      g.twist = v0 - v1 + v2 - v3;
      for (int k = 0; k < panel.num_vertices; ++k)
        g.bounding_radius = std::max(g.bounding_radius,
                                     (panel.vertices[static_cast<std::size_t>(k)] - panel.centroid).norm());
      const auto centroid_parameter = g.parameter_of(panel.centroid);
      g.centroid_u = centroid_parameter[0];
      g.centroid_v = centroid_parameter[1];
      const auto bu_c = pieces(g.centroid_u);
      const auto bv_c = pieces(g.centroid_v);
      for (auto& pc : coefficients) {
        pc.centroid_value = shape(pc.piece_weight, bu_c, bv_c);
        triplets.emplace_back(static_cast<Eigen::Index>(p), pc.coefficient, pc.centroid_value);
      }
      // Integrals and first moments (exact: the integrand is a polynomial of degree ≤ 4 per direction).
      for (std::size_t i = 0; i < exact_rule.nodes.size(); ++i) {
        for (std::size_t j = 0; j < exact_rule.nodes.size(); ++j) {
          const double u = exact_rule.nodes[i] - 0.5;
          const double v = exact_rule.nodes[j] - 0.5;
          const double w = exact_rule.weights[i] * exact_rule.weights[j] * g.jacobian(u, v);
          const Vec3 offset = g.point(u, v) - panel.centroid;
          const auto bu = pieces(u);
          const auto bv = pieces(v);
          for (auto& pc : coefficients) {
            const double bw = w * shape(pc.piece_weight, bu, bv);
            pc.integral += bw;
            pc.moment += bw * offset;
          }
        }
      }
      auto tensor_points = [&](const UnitRule& rule, auto& points, auto weight_of) {
        const std::size_t m = rule.nodes.size();
        for (std::size_t i = 0; i < m; ++i) {
          for (std::size_t j = 0; j < m; ++j) {
            const double u = rule.nodes[i] - 0.5;
            const double v = rule.nodes[j] - 0.5;
            const std::size_t q = i * m + j;
            points[q] = g.point(u, v);
            const double w = rule.weights[i] * rule.weights[j] * g.jacobian(u, v);
            const auto bu = pieces(u);
            const auto bv = pieces(v);
            for (auto& pc : coefficients) weight_of(pc)[q] = w * shape(pc.piece_weight, bu, bv);
          }
        }
      };
      tensor_points(
          coarse_rule, g.coarse_points, [](PanelCoefficient & pc) -> auto& { return pc.coarse_weight; });
      tensor_points(
          fine_rule, g.fine_points, [](PanelCoefficient & pc) -> auto& { return pc.fine_weight; });
      // fine weights carry B_c − B_c(centroid); the subtracted part goes with the exact integral.
      for (std::size_t i = 0; i < fine_rule.nodes.size(); ++i) {
        for (std::size_t j = 0; j < fine_rule.nodes.size(); ++j) {
          const double w = fine_rule.weights[i] * fine_rule.weights[j] *
                           g.jacobian(fine_rule.nodes[i] - 0.5, fine_rule.nodes[j] - 0.5);
          for (auto& pc : coefficients)
            pc.fine_weight[i * fine_rule.nodes.size() + j] -= w * pc.centroid_value;
        }
      }
    }
  }
  basis.collocation_.resize(n, n);
  basis.collocation_.setFromTriplets(triplets.begin(), triplets.end());
  basis.collocation_.makeCompressed();
  auto lu = std::make_shared<SparseLu>();
  lu->compute(basis.collocation_);
  if (lu->info() != Eigen::Success) {
    throw core::NumericalError("B-spline collocation matrix is singular: " + lu->lastErrorMessage());
  }
  basis.collocation_lu_ = std::shared_ptr<const void>(std::move(lu));
  return basis;
}

void SurfaceBasis::shape_values(std::size_t panel, double u, double v, std::array<double, 9>& values) const {
  const auto bu = pieces(u);
  const auto bv = pieces(v);
  const auto& coefficients = panel_coefficients_[panel];
  for (std::size_t k = 0; k < coefficients.size(); ++k)
    values[k] = shape(coefficients[k].piece_weight, bu, bv);
}

void SurfaceBasis::near_singular_influences(std::size_t panel, const Vec3& x, double height,
                                            const std::array<double, 2>& nearest,
                                            std::array<double, 9>& source,
                                            std::array<double, 9>& dipole) const {
  const Panel& p = panels_[panel];
  const PanelGeometry& g = geometry_[panel];
  const auto& coefficients = panel_coefficients_[panel];
  const std::size_t m = coefficients.size();
  const double u0 = nearest[0];
  const double v0 = nearest[1];
  std::array<double, 9> b0{};
  shape_values(panel, u0, v0, b0);
  // Constant part B_c(u0, v0) with the exact integrals.
  const PanelIntegral exact = exact_panel_integral(p, x);
  const double exact_dipole = height == 0.0 ? 0.0 : -p.normal.dot(exact.gradient);
  for (std::size_t k = 0; k < m; ++k) {
    source[k] = b0[k] * exact.potential;
    dipole[k] = b0[k] * exact_dipole;
  }
  // Regular part ∬ (B_c − B_c(u0, v0)) K dS' on the 4 sub-rectangles around (u0, v0), the kink of
  // the integrand at their common corner.
  const double distance = (g.point(u0, v0) - x).norm();  // to the nearest point of the panel
  const double length_u = g.d_du(v0).norm();
  const double length_v = g.d_dv(u0).norm();
  const UnitRule& rule = unit_rule(kSplitOrder);
  auto add = [&](double u, double v, double w) {
    const auto bu = pieces(u);
    const auto bv = pieces(v);
    const Vec3 r = x - g.point(u, v);
    const double inv = 1.0 / r.norm();
    const double ws = w * g.jacobian(u, v) * inv;
    const double wd = ws * height * inv * inv;
    for (std::size_t k = 0; k < m; ++k) {
      const double regular = shape(coefficients[k].piece_weight, bu, bv) - b0[k];
      source[k] += regular * ws;
      dipole[k] += regular * wd;
    }
  };
  // Tensor rule on [ua, ub] × [va, vb].
  auto tensor = [&](double ua, double ub, double va, double vb) {
    for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
      for (std::size_t j = 0; j < rule.nodes.size(); ++j) {
        add(ua + (ub - ua) * rule.nodes[i], va + (vb - va) * rule.nodes[j],
            std::abs((ub - ua) * (vb - va)) * rule.weights[i] * rule.weights[j]);
      }
    }
  };
  // Duffy triangle (corner, corner + e1, corner + e1 + e2): σ from the corner, graded towards it
  // at the scale of the field point's distance.
  auto duffy = [&](double e1u, double e1v, double e2u, double e2v, double size) {
    const double area = std::abs(e1u * e2v - e1v * e2u);
    double low = 0.0;
    // A point on the panel (distance ≈ 0) needs no grading: in Duffy coordinates the regular
    // integrand is then polynomial in σ.
    const double eta = distance / size;
    double high = eta < kFinestGrading ? 1.0 : std::min(1.0, eta);
    while (low < 1.0) {
      for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
        const double sigma = low + (high - low) * rule.nodes[i];
        for (std::size_t j = 0; j < rule.nodes.size(); ++j) {
          const double tau = rule.nodes[j];
          add(u0 + sigma * (e1u + tau * e2u), v0 + sigma * (e1v + tau * e2v),
              area * sigma * (high - low) * rule.weights[i] * rule.weights[j]);
        }
      }
      low = high;
      high = std::min(1.0, 2.0 * high);
    }
  };
  // Rectangle with the singular corner (u0, v0) and the opposite corner (u0 + du, v0 + dv):
  // a square-ish part at the corner by two Duffy triangles, the rest as strips whose length grows
  // with their distance from the corner (each strip sees a smooth integrand).
  auto corner_rectangle = [&](double du, double dv) {
    const double lu = std::abs(du) * length_u;
    const double lv = std::abs(dv) * length_v;
    double su = du;
    double sv = dv;
    if (lu > 2.0 * lv) su = du * lv / lu;
    if (lv > 2.0 * lu) sv = dv * lu / lv;
    const double size = std::max(std::abs(su) * length_u, std::abs(sv) * length_v);
    duffy(su, 0.0, 0.0, sv, size);
    duffy(su, sv, -su, 0.0, size);
    // Strips beyond the square part, doubling in extent.
    if (su != du) {
      double a = su;
      while (std::abs(a) < std::abs(du)) {
        const double b = std::abs(2.0 * a) < std::abs(du) ? 2.0 * a : du;
        tensor(u0 + a, u0 + b, v0, v0 + dv);
        a = b;
      }
    }
    if (sv != dv) {
      double a = sv;
      while (std::abs(a) < std::abs(dv)) {
        const double b = std::abs(2.0 * a) < std::abs(dv) ? 2.0 * a : dv;
        tensor(u0, u0 + du, v0 + a, v0 + b);
        a = b;
      }
    }
  };
  constexpr double kThin = 1e-12;  // sub-rectangles thinner than this (parameter units) are empty
  for (const double du : {-0.5 - u0, 0.5 - u0}) {
    if (std::abs(du) < kThin) continue;
    for (const double dv : {-0.5 - v0, 0.5 - v0}) {
      if (std::abs(dv) < kThin) continue;
      corner_rectangle(du, dv);
    }
  }
}

void SurfaceBasis::panel_influences(std::size_t panel, const Vec3& point,
                                    const std::vector<Symmetry::Image>& images,
                                    const PanelIntegralOptions& options,
                                    std::vector<CoefficientInfluence>& out) const {
  out.clear();
  const Panel& p = panels_[panel];
  if (kind_ == BasisKind::constant) {
    CoefficientInfluence influence{panel_coefficients_[panel].front().coefficient, 0.0, 0.0};
    for (const auto& image : images) {
      // Image panel seen from x = panel seen from the mirrored point (symmetry.hpp).
      const PanelIntegral integral = panel_integral(p, point.cwiseProduct(image.reflection), options);
      influence.source += image.sign * integral.potential;
      influence.dipole -= image.sign * p.normal.dot(integral.gradient);
    }
    out.push_back(influence);
    return;
  }
  const PanelGeometry& g = geometry_[panel];
  const auto& coefficients = panel_coefficients_[panel];
  const std::size_t m = coefficients.size();
  std::array<double, 9> total_source{};
  std::array<double, 9> total_dipole{};
  std::array<double, 9> source{};
  std::array<double, 9> dipole{};
  for (const auto& image : images) {
    const Vec3 x = point.cwiseProduct(image.reflection);
    const Vec3 offset = x - p.centroid;
    const double distance = offset.norm();
    // Height above the panel's plane: n·(x − x') is the same for every x' of the flat panel.
    double height = p.normal.dot(offset);
    if (std::abs(height) <= kInPlane * p.diameter) height = 0.0;
    if (distance > options.monopole_distance * p.diameter) {
      // Monopole plus the dipole correction of each coefficient's first moment about the centroid:
      // 1/|x − x'| ≈ 1/R + (x − x_c)·ξ/R³ with ξ = x' − x_c in the panel's plane.
      const double inv = 1.0 / distance;
      const double inv3 = inv * inv * inv;
      for (std::size_t k = 0; k < m; ++k) {
        const double first = offset.dot(coefficients[k].moment);
        source[k] = coefficients[k].integral * inv + first * inv3;
        dipole[k] = height * inv3 * (coefficients[k].integral + 3.0 * first * inv * inv);
      }
    } else if (distance > options.gauss_distance * p.diameter) {
      std::array<double, 9> kernel_s{};
      std::array<double, 9> kernel_d{};
      for (std::size_t q = 0; q < kernel_s.size(); ++q) {
        const double inv = 1.0 / (x - g.coarse_points[q]).norm();
        kernel_s[q] = inv;
        kernel_d[q] = height * inv * inv * inv;
      }
      for (std::size_t k = 0; k < m; ++k) {
        double s = 0.0;
        double d = 0.0;
        for (std::size_t q = 0; q < kernel_s.size(); ++q) {
          s += coefficients[k].coarse_weight[q] * kernel_s[q];
          d += coefficients[k].coarse_weight[q] * kernel_d[q];
        }
        source[k] = s;
        dipole[k] = d;
      }
    } else {
      // Near: the nearest parameter point decides between the 6×6 rule and the split rule.
      bool smooth = distance - g.bounding_radius > kSingularDistance * p.diameter;
      std::array<double, 2> nearest{};
      if (!smooth) {
        nearest = g.parameter_of(x);
        smooth = (g.point(nearest[0], nearest[1]) - x).norm() > kSingularDistance * p.diameter;
      }
      if (!smooth) {
        near_singular_influences(panel, x, height, nearest, source, dipole);
      } else {
        const PanelIntegral exact = exact_panel_integral(p, x);
        const double exact_dipole = height == 0.0 ? 0.0 : -p.normal.dot(exact.gradient);
        std::array<double, 36> kernel_s{};
        std::array<double, 36> kernel_d{};
        for (std::size_t q = 0; q < kernel_s.size(); ++q) {
          const double inv = 1.0 / (x - g.fine_points[q]).norm();
          kernel_s[q] = inv;
          kernel_d[q] = height * inv * inv * inv;
        }
        for (std::size_t k = 0; k < m; ++k) {
          double s = coefficients[k].centroid_value * exact.potential;
          double d = coefficients[k].centroid_value * exact_dipole;
          for (std::size_t q = 0; q < kernel_s.size(); ++q) {
            s += coefficients[k].fine_weight[q] * kernel_s[q];
            d += coefficients[k].fine_weight[q] * kernel_d[q];
          }
          source[k] = s;
          dipole[k] = d;
        }
      }
    }
    for (std::size_t k = 0; k < m; ++k) {
      total_source[k] += image.sign * source[k];
      total_dipole[k] += image.sign * dipole[k];
    }
  }
  for (std::size_t k = 0; k < m; ++k)
    out.push_back({coefficients[k].coefficient, total_source[k], total_dipole[k]});
}

VectorX SurfaceBasis::values_at_centroids(const VectorX& coefficients) const {
  HYDROFLEX_VERIFY(coefficients.size() == num_coefficients_, "coefficients of size " << coefficients.size());
  if (kind_ == BasisKind::constant) return coefficients;
  return collocation_ * coefficients;
}

VectorX SurfaceBasis::coefficients_from_values(const VectorX& values) const {
  HYDROFLEX_VERIFY(values.size() == num_coefficients_, "values of size " << values.size());
  if (kind_ == BasisKind::constant) return values;
  const auto* lu = static_cast<const SparseLu*>(collocation_lu_.get());
  HYDROFLEX_VERIFY(lu != nullptr, "B-spline collocation matrix not factorised");
  return lu->solve(values);
}

VectorX SurfaceBasis::integration_weights(const VectorX& panel_factor) const {
  HYDROFLEX_VERIFY(panel_factor.size() == static_cast<Eigen::Index>(panels_.size()),
                   "panel factor of size " << panel_factor.size());
  VectorX w = VectorX::Zero(num_coefficients_);
  for (std::size_t p = 0; p < panels_.size(); ++p) {
    for (const auto& pc : panel_coefficients_[p])
      w[pc.coefficient] += panel_factor[static_cast<Eigen::Index>(p)] * pc.integral;
  }
  return w;
}

double SurfaceBasis::value_on_panel(std::size_t panel, double u, double v,
                                    const VectorX& coefficients) const {
  // Pieces b_{-1}, b_0, b_{+1} at u and v.
  auto pieces = [](double s) {
    return std::array<double, 3>{0.5 * (0.5 - s) * (0.5 - s), 0.75 - s * s, 0.5 * (s + 0.5) * (s + 0.5)};
  };
  const auto bu = pieces(u);
  const auto bv = pieces(v);
  double value = 0.0;
  for (const auto& pc : panel_coefficients_[panel]) {
    if (kind_ == BasisKind::constant) {
      value += coefficients[pc.coefficient];
      continue;
    }
    double shape = 0.0;
    for (std::size_t b = 0; b < 3; ++b) {
      for (std::size_t a = 0; a < 3; ++a) shape += pc.piece_weight[3 * b + a] * bu[a] * bv[b];
    }
    value += shape * coefficients[pc.coefficient];
  }
  return value;
}

Vec3 SurfaceBasis::point_on_panel(std::size_t panel, double u, double v) const {
  const Panel& p = panels_[panel];
  const Vec3& v0 = p.vertices[0];
  const Vec3& v1 = p.vertices[1];
  const Vec3& v2 = p.vertices[2];
  const Vec3& v3 = p.num_vertices == 4 ? p.vertices[3] : p.vertices[0];
  const double s = u + 0.5;
  const double t = v + 0.5;
  // v0 (u−, v−), v1 (u−, v+), v2 (u+, v+), v3 (u+, v−).
  return (1.0 - s) * (1.0 - t) * v0 + (1.0 - s) * t * v1 + s * t * v2 + s * (1.0 - t) * v3;
}

std::pair<Eigen::Index, Eigen::Index> SurfaceBasis::coefficient_range(std::size_t panel) const {
  Eigen::Index lo = num_coefficients_;
  Eigen::Index hi = -1;
  for (const auto& pc : panel_coefficients_[panel]) {
    lo = std::min(lo, pc.coefficient);
    hi = std::max(hi, pc.coefficient);
  }
  return {lo, hi};
}

}  // namespace hydroflex::rankine
