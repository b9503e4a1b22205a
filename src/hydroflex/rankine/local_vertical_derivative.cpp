/// @file
/// ∂χ/∂z of a local potential on z = 0, with the waterline panels' dipole ramped to zero at the
/// waterline (local_vertical_derivative.hpp).
#include "hydroflex/rankine/local_vertical_derivative.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "hydroflex/core/error.hpp"

namespace hydroflex::rankine {

namespace {

using core::kPi;

/// A body panel with an edge on z = 0: the edge A → B (in the panel's vertex order) and the
/// opposite side D ← C (D = C for a triangle), so that P(t) = A + t(D − A), Q(t) = B + t(C − B)
/// sweep the panel from the waterline edge (t = 0) to the opposite side (t = 1).
struct WaterlinePanel {
  std::size_t index = 0;
  Vec3 a, b, c, d;
  bool triangle = false;
  double height = 0.0;  ///< largest distance of C, D from the line AB, m
};

std::optional<WaterlinePanel> waterline_panel(const Panel& panel, std::size_t index) {
  if (!(panel.centroid.z() < 0.0)) return std::nullopt;
  // Vertices snapped onto z = 0 (ship_mesh.cpp) stay within round-off of it, or, on a quadrilateral
  // projected onto its mean plane, within a small fraction of its size.
  const double tolerance = 1e-3 * panel.diameter;
  const int n = panel.num_vertices;
  for (int k = 0; k < n; ++k) {
    const Vec3& a = panel.vertices[static_cast<std::size_t>(k)];
    const Vec3& b = panel.vertices[static_cast<std::size_t>((k + 1) % n)];
    if (std::abs(a.z()) > tolerance || std::abs(b.z()) > tolerance) continue;
    WaterlinePanel w;
    w.index = index;
    w.a = a;
    w.b = b;
    w.c = panel.vertices[static_cast<std::size_t>((k + 2) % n)];
    w.triangle = n == 3;
    w.d = w.triangle ? w.c : panel.vertices[static_cast<std::size_t>((k + 3) % n)];
    const Vec3 along = (b - a).normalized();
    const auto off_line = [&](const Vec3& p) { return ((p - a) - (p - a).dot(along) * along).norm(); };
    w.height = std::max(off_line(w.c), off_line(w.d));
    return w;
  }
  return std::nullopt;
}

double distance_to_segment(const Vec3& point, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double s = std::clamp((point - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (point - (a + s * ab)).norm();
}

/// Strip nodes in t: 0, then geometric (4 per octave) from t_min to 1.
std::vector<double> strip_nodes(double t_min) {
  constexpr double kRatio = 1.189207115002721;  // 2^(1/4)
  std::vector<double> t{0.0};
  for (double s = t_min; s < 1.0 / std::sqrt(kRatio); s *= kRatio) t.push_back(s);
  t.push_back(1.0);
  return t;
}

/// Σ_k (τ_k/τ̄ − 1) D_k(point): the dipole influence of the ramped strength t/t̄ minus the constant
/// one, per unit panel value (images included).
double ramp_minus_constant_dipole(const WaterlinePanel& w, const Vec3& parent_normal, const Vec3& point,
                                  const std::vector<Symmetry::Image>& images,
                                  const PanelIntegralOptions& options) {
  const double d = distance_to_segment(point, w.a, w.b);
  const std::vector<double> t = strip_nodes(std::min(0.125, 0.25 * d / w.height));
  const auto p_at = [&](double s) { return Vec3(w.a + s * (w.d - w.a)); };
  const auto q_at = [&](double s) { return Vec3(w.b + s * (w.c - w.b)); };
  std::vector<double> dipole, mean_t, area;
  for (std::size_t k = 0; k + 1 < t.size(); ++k) {
    std::vector<Vec3> corners{p_at(t[k]), q_at(t[k])};
    if (w.triangle && k + 2 == t.size()) {
      corners.push_back(w.c);
    } else {
      corners.push_back(q_at(t[k + 1]));
      corners.push_back(p_at(t[k + 1]));
    }
    const Panel strip = Panel::from_vertices(corners);
    HYDROFLEX_VERIFY(strip.normal.dot(parent_normal) > 0.0, "waterline strip reverses its panel's normal");
    dipole.push_back(panel_influence(strip, point, images, options).dipole);
    mean_t.push_back(0.5 * (t[k] + t[k + 1]));
    area.push_back(strip.area);
  }
  double weighted = 0.0, total = 0.0;
  for (std::size_t k = 0; k < area.size(); ++k) {
    weighted += area[k] * mean_t[k];
    total += area[k];
  }
  const double t_mean = weighted / total;
  double sum = 0.0;
  for (std::size_t k = 0; k < area.size(); ++k) sum += (mean_t[k] / t_mean - 1.0) * dipole[k];
  return sum;
}

}  // namespace

LocalVerticalDerivative::LocalVerticalDerivative(const BoundaryProblem& local,
                                                 const std::vector<Vec3>& points, double vertical_step,
                                                 bool waterline_ramp)
    : local_(&local), points_(points), vertical_step_(vertical_step) {
  HYDROFLEX_VERIFY(vertical_step > 0.0, "vertical step " << vertical_step);
  for (auto& p : points_) p.z() = -vertical_step;
  const auto np = static_cast<Eigen::Index>(points_.size());
  ramp_correction_.resize(np, local.num_body());
  if (!waterline_ramp || local.body_basis().kind() != BasisKind::constant) return;
  std::vector<WaterlinePanel> waterline;
  for (std::size_t j = 0; j < local.body().size(); ++j)
    if (auto w = waterline_panel(local.body()[j], j)) waterline.push_back(*w);
  num_waterline_panels_ = waterline.size();
  for (const auto& w : waterline) ramped_waterline_length_ += (w.b - w.a).norm();
  if (waterline.empty()) return;
  // The difference is a strength of zero mean over the panel: beyond 10 diameters it falls off one
  // power of the distance faster than the panel's own dipole and is left out.
  constexpr double kReach = 10.0;
  const auto images = local.symmetry().images();
  const PanelIntegralOptions options;
  std::vector<Eigen::Triplet<double>> entries;
#pragma omp parallel
  {
    std::vector<Eigen::Triplet<double>> mine;
#pragma omp for schedule(dynamic, 16)
    for (Eigen::Index i = 0; i < np; ++i) {
      const Vec3& x = points_[static_cast<std::size_t>(i)];
      for (const auto& w : waterline) {
        const Panel& parent = local.body()[w.index];
        if ((x - parent.centroid).norm() > kReach * parent.diameter) continue;
        const double difference = ramp_minus_constant_dipole(w, parent.normal, x, images, options);
        // potential_at: 4πχ = −Σ χ_j D_j + …
        mine.emplace_back(i, static_cast<Eigen::Index>(w.index), -difference / (4.0 * kPi));
      }
    }
#pragma omp critical
    entries.insert(entries.end(), mine.begin(), mine.end());
  }
  ramp_correction_.setFromTriplets(entries.begin(), entries.end());
}

VectorX LocalVerticalDerivative::operator()(const VectorX& body_potential,
                                            const VectorX& body_normal_derivative) const {
  const auto np = static_cast<Eigen::Index>(points_.size());
  const VectorX correction = ramp_correction_ * body_potential;
  VectorX dz(np);
#pragma omp parallel for schedule(dynamic, 8)
  for (Eigen::Index i = 0; i < np; ++i) {
    const double chi = local_->potential_at(points_[static_cast<std::size_t>(i)], body_potential,
                                            body_normal_derivative, VectorX(), VectorX());
    dz[i] = -(chi + correction[i]) / vertical_step_;
  }
  return dz;
}

}  // namespace hydroflex::rankine
