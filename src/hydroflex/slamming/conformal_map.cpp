#include "hydroflex/slamming/conformal_map.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <memory>
#include <mutex>

#include "hydroflex/core/error.hpp"

namespace hydroflex::slamming {

namespace {

constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
constexpr int kJacobiPoints = 10;
constexpr int kProfilePoints = 8;

/// One-sided Gauss–Jacobi rules (weight (1 + x)^μ), shared by all maps: the exponents of one
/// contour repeat from contact point to contact point.
const QuadratureRule* one_sided_rule(double exponent) {
  static std::mutex mutex;
  static std::map<double, std::unique_ptr<QuadratureRule>> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  auto& slot = cache[exponent];
  if (!slot) slot = std::make_unique<QuadratureRule>(gauss_jacobi(kJacobiPoints, 0.0, exponent));
  return slot.get();
}

/// Points of a Gauss–Legendre rule for an interval whose nearest singularity is r interval lengths
/// away: the error of an n-point rule decays like ρ^(−2n), ρ the Bernstein-ellipse parameter.
int legendre_points_for_ratio(double ratio) {
  const double x = 1.0 + 2.0 * ratio;
  const double rho = x + std::sqrt(x * x - 1.0);
  const int n = static_cast<int>(std::ceil(30.0 / (2.0 * std::log(rho))));  // error ~ 1e-15 relative
  return std::clamp(n, 3, 24);
}

/// S(g, h) = ∫_{-1}^{x_g} ℓ_h(x) dx for the Lagrange basis ℓ_h on the Gauss–Legendre nodes.
struct IntegrationMatrix {
  std::array<std::array<double, kProfilePoints>, kProfilePoints> s{};
  IntegrationMatrix() {
    const QuadratureRule& rule = gauss_legendre(kProfilePoints);
    auto legendre = [](int n, double x, std::vector<double>& p) {
      p.assign(static_cast<std::size_t>(n + 2), 0.0);
      p[0] = 1.0;
      if (n + 1 >= 1) p[1] = x;
      for (int k = 1; k <= n; ++k) {
        const auto kk = static_cast<double>(k);
        p[static_cast<std::size_t>(k + 1)] = ((2.0 * kk + 1.0) * x * p[static_cast<std::size_t>(k)] -
                                              kk * p[static_cast<std::size_t>(k - 1)]) /
                                             (kk + 1.0);
      }
    };
    std::vector<double> pg;
    std::vector<double> ph;
    for (std::size_t g = 0; g < kProfilePoints; ++g) {
      legendre(kProfilePoints, rule.nodes[g], pg);
      for (std::size_t h = 0; h < kProfilePoints; ++h) {
        legendre(kProfilePoints, rule.nodes[h], ph);
        double sum = (rule.nodes[g] + 1.0) * 0.5 * ph[0];  // n = 0: ∫ P0 = x + 1, times (0 + ½)
        for (std::size_t n = 1; n < kProfilePoints; ++n) {
          const double integral = (pg[n + 1] - pg[n - 1]) / (2.0 * static_cast<double>(n) + 1.0);
          sum += (static_cast<double>(n) + 0.5) * ph[n] * integral;
        }
        s[g][h] = rule.weights[h] * sum;
      }
    }
  }
};

}  // namespace

ConformalMap::ConformalMap(const SectionContour& contour, double contact_half_width,
                           const ConformalMap* warm_start)
    : contact_half_width_(contact_half_width) {
  const double c_max = contour.separation_half_width();
  HYDROFLEX_VERIFY(contact_half_width > 0.0 && contact_half_width <= c_max * (1.0 + 1e-12),
                   "contact half-width " << contact_half_width << " outside (0, " << c_max << "]");
  const double c = std::min(contact_half_width, c_max);
  contact_height_ = contour.height_at(c);
  const std::size_t s = contour.segment_index(c);
  const auto& v = contour.vertices();
  std::vector<core::Vec2> polygon(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(s + 1));
  polygon.emplace_back(c, contact_height_);
  // Merge vertices without a turn (they carry no singularity and would only add unknowns).
  vertices_.push_back(polygon.front());
  for (std::size_t i = 1; i < polygon.size(); ++i) {
    if (vertices_.size() >= 2 && i + 1 < polygon.size()) {
      const core::Vec2 a = vertices_.back() - vertices_[vertices_.size() - 2];
      const core::Vec2 b = polygon[i] - vertices_.back();
      if (std::abs(std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b))) < 1e-12) {
        vertices_.back() = polygon[i];
        continue;
      }
    }
    if ((polygon[i] - vertices_.back()).norm() <= 1e-14 * c) continue;
    vertices_.push_back(polygon[i]);
  }
  // A turnless vertex may have been kept as the previous one of the contact; merge it too.
  const std::size_t m = vertices_.size() - 1;
  HYDROFLEX_VERIFY(m >= 1, "degenerate wetted polygon at c = " << c);
  girths_.assign(m + 1, 0.0);
  for (std::size_t j = 0; j < m; ++j) {
    const core::Vec2 d = vertices_[j + 1] - vertices_[j];
    lengths_.push_back(d.norm());
    angles_.push_back(std::atan2(d.y(), d.x()));
    girths_[j + 1] = girths_[j] + lengths_.back();
  }
  exponents_.assign(m + 1, 0.0);
  exponents_[0] = 2.0 * angles_[0] / core::kPi;
  for (std::size_t j = 1; j < m; ++j) exponents_[j] = (angles_[j] - angles_[j - 1]) / core::kPi;
  exponents_[m] = -angles_[m - 1] / core::kPi;
  for (double mu : exponents_) rules_.push_back(one_sided_rule(mu));
  if (warm_start == nullptr) {
    solve_parameters(nullptr);
  } else {
    // The warm start's prevertices can lie outside the basin of the fixed-point iteration (a vertex
    // newly wetted far from where the guess puts it; seen on ship sections): start again from the
    // flat-plate guess before giving up.
    try {
      solve_parameters(warm_start);
    } catch (const core::NumericalError&) {
      solve_parameters(nullptr);
    }
  }
}

double ConformalMap::log_abs_derivative(double xi, std::size_t skip) const {
  double sum = skip == 0 ? 0.0 : exponents_[0] * std::log(std::abs(xi));
  for (std::size_t j = 1; j < prevertices_.size(); ++j) {
    const double pj = prevertices_[j];
    if (j == skip) {
      sum += exponents_[j] * std::log(std::abs(xi + pj));
    } else {
      sum += exponents_[j] * std::log(std::abs((xi - pj) * (xi + pj)));
    }
  }
  return sum;
}

double ConformalMap::abs_derivative(double xi) const {
  return scale_ * std::exp(log_abs_derivative(xi, kNone));
}

std::size_t ConformalMap::singular_index(double x) const {
  const auto it = std::lower_bound(prevertices_.begin(), prevertices_.end(), x);
  if (it != prevertices_.end() && *it == x) return static_cast<std::size_t>(it - prevertices_.begin());
  return kNone;
}

double ConformalMap::distance_to_other_singularity(double x, std::size_t skip) const {
  double d = std::numeric_limits<double>::infinity();
  const auto it = std::lower_bound(prevertices_.begin(), prevertices_.end(), x);
  const auto index = static_cast<std::size_t>(it - prevertices_.begin());
  for (std::size_t k = (index >= 2 ? index - 2 : 0); k < std::min(index + 2, prevertices_.size()); ++k) {
    if (k == skip) continue;
    d = std::min(d, std::abs(x - prevertices_[k]));
  }
  return d;
}

double ConformalMap::integrate_regular(double a, double b, int depth) const {
  const double d = std::min(distance_to_other_singularity(a, kNone), distance_to_other_singularity(b, kNone));
  const double length = b - a;
  if (length <= 0.0) return 0.0;
  const double ratio = d / length;
  if (ratio < 0.5 && depth < 200) {
    const double mid = 0.5 * (a + b);
    return integrate_regular(a, mid, depth + 1) + integrate_regular(mid, b, depth + 1);
  }
  const QuadratureRule& rule = gauss_legendre(legendre_points_for_ratio(ratio));
  double sum = 0.0;
  for (std::size_t k = 0; k < rule.nodes.size(); ++k) {
    const double x = a + 0.5 * length * (1.0 + rule.nodes[k]);
    sum += rule.weights[k] * std::exp(log_abs_derivative(x, kNone));
  }
  return 0.5 * length * sum;
}

double ConformalMap::integrate_from_singular(double p, std::size_t index, double q) const {
  const double total = std::abs(q - p);
  if (total <= 0.0) return 0.0;
  const double direction = q > p ? 1.0 : -1.0;
  const double d = distance_to_other_singularity(p, index);
  const double length = d >= 2.0 * total ? total : std::min(total, 0.5 * d);
  const double mu = exponents_[index];
  const QuadratureRule& rule = *rules_[index];
  double sum = 0.0;
  for (std::size_t k = 0; k < rule.nodes.size(); ++k) {
    const double x = p + direction * 0.5 * length * (1.0 + rule.nodes[k]);
    sum += rule.weights[k] * std::exp(log_abs_derivative(x, index));
  }
  double result = std::pow(0.5 * length, 1.0 + mu) * sum;
  if (length < total) {
    const double start = p + direction * length;
    result += direction > 0 ? integrate_regular(start, q, 0) : integrate_regular(q, start, 0);
  }
  return result;
}

double ConformalMap::integrate_segment(double a, double b) const {
  if (b <= a) return 0.0;
  const std::size_t ia = singular_index(a);
  const std::size_t ib = singular_index(b);
  if (ia == kNone && ib == kNone) return integrate_regular(a, b, 0);
  if (ia != kNone && ib != kNone) {
    const double mid = 0.5 * (a + b);
    return integrate_from_singular(a, ia, mid) + integrate_from_singular(b, ib, mid);
  }
  if (ia != kNone) return integrate_from_singular(a, ia, b);
  return integrate_from_singular(b, ib, a);
}

double ConformalMap::integrate_unscaled(double a, double b) const {
  if (b <= a) return 0.0;
  double result = 0.0;
  double start = a;
  auto it = std::upper_bound(prevertices_.begin(), prevertices_.end(), a);
  for (; it != prevertices_.end() && *it < b; ++it) {
    result += integrate_segment(start, *it);
    start = *it;
  }
  result += integrate_segment(start, b);
  return result;
}

double ConformalMap::integrate_abs_derivative(double a, double b) const {
  return scale_ * integrate_unscaled(a, b);
}

void ConformalMap::solve_parameters(const ConformalMap* warm_start) {
  const std::size_t m = lengths_.size();
  prevertices_.assign(m + 1, 0.0);
  prevertices_[m] = 1.0;
  // Initial guess: the flat-plate map ξ = y / c, or the warm start's prevertices if it has the
  // same vertices (the contact point moved along the same segment).
  bool warm = warm_start != nullptr && warm_start->prevertices_.size() == m + 1;
  for (std::size_t j = 1; j < m; ++j) {
    prevertices_[j] = warm ? warm_start->prevertices_[j] : vertices_[j].x() / contact_half_width_;
  }
  if (warm_start != nullptr && !warm && warm_start->prevertices_.size() == m) {
    // One vertex more than the warm start: the new one sits near the old contact point.
    for (std::size_t j = 1; j + 1 < m; ++j) prevertices_[j] = warm_start->prevertices_[j];
    prevertices_[m - 1] = 0.5 * (prevertices_[m - 2] + 1.0);
    warm = true;
  }
  const double total_length = girths_.back();
  constexpr int kMaxIterations = 100;
  constexpr double kTolerance = 2e-13;  // round-off floor of the side integrals is ~1e-14 × sides
  constexpr int kDepth = 8;
  const auto num = static_cast<Eigen::Index>(m);
  std::vector<double> l(m);
  // Unknowns: logarithms of the prevertex gaps (normalised so that ξ_m = 1). Fixed-point map: the
  // scaled Davis update (a side's image length grows like its gap to the power
  // 1 + μ_left + μ_right), accelerated by Anderson mixing of depth 8.
  Eigen::VectorXd u(num);
  for (std::size_t j = 0; j < m; ++j)
    u(static_cast<Eigen::Index>(j)) = std::log(prevertices_[j + 1] - prevertices_[j]);
  auto set_prevertices = [&](const Eigen::VectorXd& log_gaps) {
    const double shift = log_gaps.maxCoeff();
    double sum = 0.0;
    for (Eigen::Index j = 0; j < num; ++j) sum += std::exp(log_gaps(j) - shift);
    double x = 0.0;
    for (std::size_t j = 0; j + 1 < m; ++j) {
      x += std::exp(log_gaps(static_cast<Eigen::Index>(j)) - shift) / sum;
      prevertices_[j + 1] = x;
    }
  };
  std::vector<Eigen::VectorXd> history_u;
  std::vector<Eigen::VectorXd> history_r;
  // Last iterate whose side integrals were all finite and positive, and its update: an Anderson
  // step can overshoot so far that a prevertex gap next to ξ = 1 rounds to zero (a contact point
  // just past a vertex; seen on ship sections), and the side integrals turn to inf/NaN. Such a
  // trial is rejected: back to the last good iterate with a halved plain step and no history.
  Eigen::VectorXd good_u;
  Eigen::VectorXd good_r;
  double damping = 1.0;
  int rejections = 0;
  constexpr int kMaxRejections = 30;
  for (iterations_ = 0;; ++iterations_) {
    set_prevertices(u);
    double total = 0.0;
    bool finite = true;
    for (std::size_t j = 0; j < m; ++j) {
      l[j] = integrate_segment(prevertices_[j], prevertices_[j + 1]);
      finite = finite && std::isfinite(l[j]) && l[j] > 0.0;
      total += l[j];
    }
    scale_ = total_length / total;
    if (!finite || !std::isfinite(scale_)) {
      if (good_u.size() == 0 || ++rejections > kMaxRejections || iterations_ >= kMaxIterations) {
        throw core::NumericalError(
            "conformal map: Schwarz-Christoffel parameter problem has no finite iterate at c = " +
            std::to_string(contact_half_width_) + " (a prevertex gap rounds to zero)");
      }
      history_u.clear();
      history_r.clear();
      damping *= 0.5;
      u = good_u + damping * good_r;
      continue;
    }
    residual_ = 0.0;
    for (std::size_t j = 0; j < m; ++j)
      residual_ = std::max(residual_, std::abs(scale_ * l[j] / lengths_[j] - 1.0));
    if (m == 1 || residual_ < kTolerance) break;
    if (iterations_ >= kMaxIterations) {
      if (residual_ < 1e-8) break;  // Anderson stagnation on a plateau: sides still right to 1e-8
      throw core::NumericalError(
          "conformal map: Schwarz-Christoffel parameter problem did not converge at c = " +
          std::to_string(contact_half_width_) + " (residual " + std::to_string(residual_) + " after " +
          std::to_string(iterations_) + " iterations)");
    }
    Eigen::VectorXd r(num);
    for (std::size_t j = 0; j < m; ++j) {
      const double kappa = std::clamp(1.0 + exponents_[j] + exponents_[j + 1], 0.3, 3.0);
      r(static_cast<Eigen::Index>(j)) = std::log(lengths_[j] / (scale_ * l[j])) / kappa;
    }
    r.array() -= r.mean();  // a common shift of all log-gaps changes nothing
    good_u = u;
    good_r = r;
    history_u.push_back(u);
    history_r.push_back(r);
    if (history_u.size() > static_cast<std::size_t>(kDepth) + 1) {
      history_u.erase(history_u.begin());
      history_r.erase(history_r.begin());
    }
    const auto k = static_cast<Eigen::Index>(history_u.size()) - 1;
    if (k == 0) {
      u += r;
      continue;
    }
    Eigen::MatrixXd dr(num, k);
    Eigen::MatrixXd du(num, k);
    for (Eigen::Index i = 0; i < k; ++i) {
      dr.col(i) = history_r[static_cast<std::size_t>(i + 1)] - history_r[static_cast<std::size_t>(i)];
      du.col(i) = history_u[static_cast<std::size_t>(i + 1)] - history_u[static_cast<std::size_t>(i)];
    }
    const Eigen::VectorXd gamma = dr.colPivHouseholderQr().solve(r);
    u = u + r - (du + dr) * gamma;
  }
}

core::Vec2 ConformalMap::body_point(double xi) const {
  xi = std::clamp(xi, 0.0, 1.0);
  auto it = std::upper_bound(prevertices_.begin(), prevertices_.end(), xi);
  std::size_t j = it == prevertices_.end() ? prevertices_.size() - 2
                                           : static_cast<std::size_t>(it - prevertices_.begin()) - 1;
  j = std::min(j, lengths_.size() - 1);
  const double left = prevertices_[j];
  const double right = prevertices_[j + 1];
  double s = 0.0;
  if (xi - left <= right - xi) {
    s = scale_ * integrate_segment(left, xi);
  } else {
    s = lengths_[j] - scale_ * integrate_segment(xi, right);
  }
  return vertices_[j] + s * core::Vec2(std::cos(angles_[j]), std::sin(angles_[j]));
}

double ConformalMap::free_surface_abscissa(double xi) const {
  return contact_half_width_ + scale_ * integrate_unscaled(1.0, xi);
}

double ConformalMap::free_surface_velocity(double xi) const {
  return scale_ * xi / (std::sqrt((xi - 1.0) * (xi + 1.0)) * abs_derivative(xi)) - 1.0;
}

BodyTrace ConformalMap::body_trace(const std::vector<double>& xi_ascending) const {
  BodyTrace trace;
  const std::size_t n = xi_ascending.size();
  trace.girth.resize(n);
  trace.y.resize(n);
  trace.z.resize(n);
  trace.abs_derivative.resize(n);
  trace.angle.resize(n);
  std::size_t j = 0;      // segment
  double previous = 0.0;  // last breakpoint
  double s_local = 0.0;   // girth from vertex j
  for (std::size_t i = 0; i < n; ++i) {
    const double xi = xi_ascending[i];
    HYDROFLEX_VERIFY(xi > 0.0 && xi < 1.0 && xi >= previous,
                     "body_trace needs ascending preimages in (0, 1)");
    while (j + 1 < lengths_.size() && xi >= prevertices_[j + 1]) {
      ++j;
      previous = prevertices_[j];
      s_local = 0.0;
    }
    s_local += scale_ * integrate_segment(previous, xi);
    previous = xi;
    trace.girth[i] = girths_[j] + s_local;
    const core::Vec2 p = vertices_[j] + s_local * core::Vec2(std::cos(angles_[j]), std::sin(angles_[j]));
    trace.y[i] = p.x();
    trace.z[i] = p.y();
    trace.abs_derivative[i] = abs_derivative(xi);
    trace.angle[i] = angles_[j];
  }
  return trace;
}

FreeSurfaceProfile ConformalMap::free_surface_profile() const {
  static const IntegrationMatrix matrix;
  const QuadratureRule& rule = gauss_legendre(kProfilePoints);
  const double c = contact_half_width_;
  const double a_scale = scale_;
  const double mu = exponents_.back();
  FreeSurfaceProfile profile;
  profile.singular_exponent = (0.5 + mu) / (1.0 + mu);
  // Breakpoints in ξ: graded towards the contact singularity at ξ = 1, then geometric to far field.
  std::vector<double> xi{1.0};
  // Ratio 2^(1/3): cubic Hermite interpolation of G, H between breakpoints is then accurate to
  // ~1e-6 of the local variation (checked by the prototype regression and convergence tests).
  const double ratio = std::cbrt(2.0);
  for (double e = 1e-7; e < 1.0; e *= ratio) xi.push_back(1.0 + e);
  for (double x = 2.0; x < 1e4; x *= ratio) xi.push_back(x);
  const std::size_t n = xi.size();
  std::vector<double> x_at(n);
  std::vector<double> int2(n, 0.0);  // ∫ over interval [i-1, i] of a2 = Aξ/(√(ξ²−1) X²)
  std::vector<double> int3(n, 0.0);  // … of a3 = Aξ/(√(ξ²−1) X³)
  x_at[0] = c;
  // First interval: local expansion about ξ = 1, where X ≈ c and a2 ≈ A/(c²√2) (ξ−1)^(-1/2).
  x_at[1] = c + a_scale * integrate_unscaled(1.0, xi[1]);
  {
    const double eps = xi[1] - 1.0;
    const double x_mid = 0.5 * (c + x_at[1]);
    int2[1] = a_scale / (x_mid * x_mid * std::sqrt(2.0)) * 2.0 * std::sqrt(eps);
    int3[1] = int2[1] / x_mid;
  }
  std::array<double, kProfilePoints> f{};
  for (std::size_t i = 2; i < n; ++i) {
    const double a = xi[i - 1];
    const double b = xi[i];
    const double half = 0.5 * (b - a);
    for (std::size_t k = 0; k < kProfilePoints; ++k)
      f[k] = std::exp(log_abs_derivative(a + half * (1.0 + rule.nodes[k]), kNone));
    double sum2 = 0.0;
    double sum3 = 0.0;
    double increment = 0.0;
    for (std::size_t g = 0; g < kProfilePoints; ++g) {
      double integral = 0.0;
      for (std::size_t h = 0; h < kProfilePoints; ++h) integral += matrix.s[g][h] * f[h];
      const double x_g = x_at[i - 1] + a_scale * half * integral;
      const double xi_g = a + half * (1.0 + rule.nodes[g]);
      const double weight = a_scale * xi_g / std::sqrt((xi_g - 1.0) * (xi_g + 1.0));
      sum2 += rule.weights[g] * weight / (x_g * x_g);
      sum3 += rule.weights[g] * weight / (x_g * x_g * x_g);
      increment += rule.weights[g] * f[g];
    }
    x_at[i] = x_at[i - 1] + a_scale * half * increment;
    int2[i] = half * sum2;
    int3[i] = half * sum3;
  }
  profile.t.resize(n);
  profile.g.resize(n);
  profile.h.resize(n);
  profile.velocity.resize(n);
  double tail2 = 0.0;
  double tail3 = 0.0;
  const double x_max = x_at[n - 1];
  for (std::size_t i = n; i-- > 0;) {
    if (i + 1 < n) {
      tail2 += int2[i + 1];
      tail3 += int3[i + 1];
    }
    profile.t[i] = x_at[i] / c;
    profile.g[i] = c * (tail2 + 1.0 / x_max - 1.0 / x_at[i]);
    profile.h[i] = c * c * (tail3 + 0.5 / (x_max * x_max) - 0.5 / (x_at[i] * x_at[i]));
    profile.velocity[i] = i == 0 ? std::numeric_limits<double>::infinity() : free_surface_velocity(xi[i]);
  }
  return profile;
}

double FreeSurfaceProfile::evaluate(const std::vector<double>& values, double t_value, int power) const {
  HYDROFLEX_VERIFY(t_value >= 1.0 - 1e-12,
                   "free-surface profile evaluated inside the body (t = " << t_value << ")");
  if (t_value <= 1.0) return values[0];
  if (t_value >= t.back()) return values.back() * std::pow(t.back() / t_value, power + 1);
  const auto it = std::upper_bound(t.begin(), t.end(), t_value);
  const auto i = static_cast<std::size_t>(it - t.begin());  // t[i-1] <= t_value < t[i]
  if (i == 1) {
    // Singular first interval: G − G(1) ∝ (t − 1)^(1 − λ).
    const double u = std::pow((t_value - 1.0) / (t[1] - 1.0), 1.0 - singular_exponent);
    return values[0] + u * (values[1] - values[0]);
  }
  const double t0 = t[i - 1];
  const double t1 = t[i];
  const double d0 = -velocity[i - 1] / std::pow(t0, power);
  const double d1 = -velocity[i] / std::pow(t1, power);
  const double dt = t1 - t0;
  const double s = (t_value - t0) / dt;
  const double h00 = (1.0 + 2.0 * s) * (1.0 - s) * (1.0 - s);
  const double h10 = s * (1.0 - s) * (1.0 - s);
  const double h01 = s * s * (3.0 - 2.0 * s);
  const double h11 = s * s * (s - 1.0);
  return h00 * values[i - 1] + h10 * dt * d0 + h01 * values[i] + h11 * dt * d1;
}

double FreeSurfaceProfile::evaluate_g(double t_value) const { return evaluate(g, t_value, 2); }
double FreeSurfaceProfile::evaluate_h(double t_value) const { return evaluate(h, t_value, 3); }

}  // namespace hydroflex::slamming
