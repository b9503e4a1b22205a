/// @file
/// Constant and bi-quadratic B-spline bases of a boundary part.
#include "hydroflex/rankine/surface_basis.hpp"

#include <Eigen/SparseLU>

#include "hydroflex/core/error.hpp"

namespace hydroflex::rankine {

namespace {
using SparseLu = Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>>;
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

SurfaceBasis SurfaceBasis::bspline(const std::vector<Panel>& /*panels*/, const GridTopology& /*grid*/,
                                   const Symmetry& /*symmetry*/) {
  throw core::InternalError("SurfaceBasis::bspline is not implemented yet");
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
  throw core::InternalError("SurfaceBasis::panel_influences: B-splines not implemented yet");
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

double SurfaceBasis::value_on_panel(std::size_t panel, double u, double v, const VectorX& coefficients) const {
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

}  // namespace hydroflex::rankine
