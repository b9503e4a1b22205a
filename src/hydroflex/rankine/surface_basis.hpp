/// @file
/// Boundary-element basis of one part of the boundary (the body or the free surface): how the
/// unknown coefficients of a field (potential, its normal derivative, the elevation) give its
/// values on the panels.
///
///  - constant: one coefficient per panel, value 1 on its panel (the classic low-order method).
///  - bspline: the bi-quadratic B-spline of the seed (Kring 1994 eq. 3.3; method.md §3.2) on a
///    structured grid of rows × cols panels. Coefficient (r, c) carries the tensor basis
///    b(u − c) b(v − r) in the grid's parameter space (u along columns, v along rows, one unit per
///    panel); on panel (r, c) the field is Σ_{a,b ∈ {−1,0,1}} b_a(u) b_b(v) f_{r+b, c+a} with the
///    three pieces b_{−1}(u) = (½ − u)²/2, b_0(u) = ¾ − u², b_{+1}(u) = (u + ½)²/2, u, v ∈ [−½, ½].
///    Coefficients beyond a grid edge (ghosts) are eliminated by the edge's end condition, so there
///    are exactly as many coefficients as panels and the collocation system (one point per panel
///    centroid) stays square.
///
/// Coefficient c belongs to panel c (same index) in both kinds; for the constant basis the
/// coefficient is the panel value.
#pragma once

#include <Eigen/SparseCore>
#include <array>
#include <cstddef>
#include <memory>
#include <utility>
#include <vector>

#include "hydroflex/core/constants.hpp"
#include "hydroflex/rankine/panel.hpp"
#include "hydroflex/rankine/panel_integrals.hpp"
#include "hydroflex/rankine/symmetry.hpp"

namespace hydroflex::rankine {

using core::MatrixX;
using core::VectorX;

enum class BasisKind { constant, bspline };

/// End condition of a structured grid at one of its four edges.
enum class GridEdge {
  open,      ///< free edge: ghost by linear extrapolation, f₋₁ = 2f₀ − f₁ (zero second difference)
  periodic,  ///< the grid closes on itself (full circle): ghost = coefficient of the other end
  plane_x,   ///< the edge lies on the symmetry plane x = 0: ghost = ±f₀ with the parity of Symmetry
  plane_y,   ///< the edge lies on the symmetry plane y = 0: ghost = ±f₀ with the parity of Symmetry
};

/// Layout of a structured grid of panels: panel index = row · cols + col. Rows run along v,
/// columns along u. Within panel (row, col) the parameter u runs from the edge shared with column
/// col − 1 to the edge shared with col + 1 and v likewise across rows; the panel's vertices are
/// (u, v) = (−½, −½), (−½, +½)… as documented at SurfaceBasis::bspline.
struct GridTopology {
  int rows = 0;
  int cols = 0;
  GridEdge first_row = GridEdge::open;  ///< edge v = −½ of row 0
  GridEdge last_row = GridEdge::open;   ///< edge v = +½ of row rows − 1
  GridEdge first_col = GridEdge::open;  ///< edge u = −½ of column 0
  GridEdge last_col = GridEdge::open;   ///< edge u = +½ of column cols − 1
};

/// Influence of one coefficient's basis function (restricted to one panel) at a field point:
/// S = ∬_panel B_c G dS and D = ∬_panel B_c ∂G/∂n' dS, images included.
struct CoefficientInfluence {
  Eigen::Index coefficient = 0;
  double source = 0.0;
  double dipole = 0.0;
};

class SurfaceBasis {
 public:
  SurfaceBasis() = default;

  /// One coefficient per panel.
  [[nodiscard]] static SurfaceBasis constant(const std::vector<Panel>& panels);
  /// Bi-quadratic B-splines on a structured grid (panels.size() == rows · cols). Vertex order of
  /// every panel as built by hemisphere_panels() / polar_free_surface_panels(): vertex 0 at
  /// (u, v) = (−½, −½), vertex 1 at (−½, +½), vertex 2 at (+½, +½), vertex 3 at (+½, −½) — i.e.
  /// the first edge runs along v (rows), the last along u (columns). A triangle (P, A, B) is taken
  /// as the quadrilateral (P, A, B, P) whose edge v = −½ is collapsed to P (the pole triangles).
  /// Mirror edges take their sign from `symmetry` (plane_x from x_plane, plane_y from y_plane).
  /// Throws core::InputError when the grid does not match the panels.
  [[nodiscard]] static SurfaceBasis bspline(const std::vector<Panel>& panels, const GridTopology& grid,
                                            const Symmetry& symmetry);

  [[nodiscard]] BasisKind kind() const { return kind_; }
  [[nodiscard]] Eigen::Index num_coefficients() const { return num_coefficients_; }
  [[nodiscard]] const std::vector<Panel>& panels() const { return panels_; }

  /// Influences of every coefficient carried by panel `panel` at `point` (images of Symmetry
  /// included, as panel_influence() does for constant panels). Appends to `out` (cleared first).
  void panel_influences(std::size_t panel, const Vec3& point, const std::vector<Symmetry::Image>& images,
                        const PanelIntegralOptions& options, std::vector<CoefficientInfluence>& out) const;

  /// Smallest and largest coefficient index carried by a panel (cheap; for block-wise assembly).
  [[nodiscard]] std::pair<Eigen::Index, Eigen::Index> coefficient_range(std::size_t panel) const;

  /// Collocation matrix C: field values at the panel centroids = C · coefficients (identity for
  /// constant panels; 9-point stencil, 9/16 · 3/32 · 1/64 weights, for B-splines).
  [[nodiscard]] const Eigen::SparseMatrix<double>& collocation() const { return collocation_; }
  /// C · coefficients.
  [[nodiscard]] VectorX values_at_centroids(const VectorX& coefficients) const;
  /// Coefficients whose centroid values are `values` (C⁻¹ · values, sparse LU factorised once).
  [[nodiscard]] VectorX coefficients_from_values(const VectorX& values) const;
  /// Weights w with Σ_c w_c f_c = ∬ g f dS over the part, g a constant per panel
  /// (`panel_factor`, one value per panel; e.g. a component of the normal): w_c = Σ_p g_p ∬_p B_c dS.
  [[nodiscard]] VectorX integration_weights(const VectorX& panel_factor) const;
  /// Field value at parameter point (u, v) ∈ [−½, ½]² of a panel (constant: the coefficient).
  [[nodiscard]] double value_on_panel(std::size_t panel, double u, double v,
                                      const VectorX& coefficients) const;
  /// Physical point of parameter (u, v) of a panel (bilinear map of its vertices).
  [[nodiscard]] Vec3 point_on_panel(std::size_t panel, double u, double v) const;

 private:
  /// One coefficient carried by a panel with the weights of the panel's 9 local pieces
  /// (piece index 3·(b + 1) + (a + 1) for b_a(u) b_b(v)); constant panels use piece 4 only.
  /// The quadrature members are filled for B-splines only.
  struct PanelCoefficient {
    Eigen::Index coefficient = 0;
    std::array<double, 9> piece_weight{};
    double integral = 0.0;        ///< ∬_panel B_c dS (the far-field monopole strength)
    Vec3 moment = Vec3::Zero();   ///< ∬_panel B_c (x' − centroid) dS (far-field dipole correction)
    double centroid_value = 0.0;  ///< B_c at the centroid's parameter point (subtracted near the panel)
    std::array<double, 9> coarse_weight{};  ///< 3×3 Gauss: w_q J_q B_c(q) at coarse_points
    std::array<double, 36> fine_weight{};  ///< 6×6 Gauss: w_q J_q (B_c(q) − centroid_value) at fine_points
  };
  /// Bilinear map x(u, v) = origin + u·along_u + v·along_v + u·v·twist of a B-spline panel and its
  /// precomputed quadrature points (constant panels leave it empty).
  struct PanelGeometry {
    Vec3 origin = Vec3::Zero();
    Vec3 along_u = Vec3::Zero();
    Vec3 along_v = Vec3::Zero();
    Vec3 twist = Vec3::Zero();
    double centroid_u = 0.0;       ///< parameter point of panel.centroid (≈ 0 for parallelograms)
    double centroid_v = 0.0;       ///< (1/6 for a pole triangle)
    double bounding_radius = 0.0;  ///< largest vertex distance from the centroid, m
    std::array<Vec3, 9> coarse_points{};
    std::array<Vec3, 36> fine_points{};

    [[nodiscard]] Vec3 point(double u, double v) const {
      return origin + u * along_u + v * along_v + u * v * twist;
    }
    [[nodiscard]] Vec3 d_du(double v) const { return along_u + v * twist; }
    [[nodiscard]] Vec3 d_dv(double u) const { return along_v + u * twist; }
    [[nodiscard]] double jacobian(double u, double v) const { return d_du(v).cross(d_dv(u)).norm(); }
    /// Parameter point (clamped to the panel) of the point of the panel's plane closest to x.
    [[nodiscard]] std::array<double, 2> parameter_of(const Vec3& x) const;
  };
  /// Near-field S_c, D_c of one panel at x (no images; `height` = n·(x − centroid), 0 in the plane)
  /// by singularity subtraction: the constant part B_c(u0, v0) with the exact integral, the regular
  /// rest by the split, graded quadrature around `nearest` = (u0, v0), the closest parameter point.
  void near_singular_influences(std::size_t panel, const Vec3& x, double height,
                                const std::array<double, 2>& nearest, std::array<double, 9>& source,
                                std::array<double, 9>& dipole) const;
  /// Shape values B_c(u, v) of every coefficient of a panel.
  void shape_values(std::size_t panel, double u, double v, std::array<double, 9>& values) const;

  BasisKind kind_ = BasisKind::constant;
  Eigen::Index num_coefficients_ = 0;
  std::vector<Panel> panels_;
  std::vector<std::vector<PanelCoefficient>> panel_coefficients_;
  std::vector<PanelGeometry> geometry_;  ///< B-splines only, one per panel
  Eigen::SparseMatrix<double> collocation_;
  std::shared_ptr<const void> collocation_lu_;  ///< Eigen::SparseLU, type-erased (kept out of the header)
};

}  // namespace hydroflex::rankine
