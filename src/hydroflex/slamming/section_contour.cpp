#include "hydroflex/slamming/section_contour.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "hydroflex/core/error.hpp"
#include "hydroflex/core/log.hpp"

namespace hydroflex::slamming {

namespace {

core::InputError offsets_error(std::size_t index, const std::string& message) {
  return core::InputError("", 0, fmt::format("offsets[{}]", index), message);
}

}  // namespace

SectionContour::SectionContour(std::vector<core::Vec2> vertices, const SectionContourOptions& options)
    : vertices_(std::move(vertices)) {
  HYDROFLEX_VERIFY(vertices_.size() >= 2, "a section contour needs two vertices");
  girth_.assign(vertices_.size(), 0.0);
  for (std::size_t i = 1; i < vertices_.size(); ++i)
    girth_[i] = girth_[i - 1] + (vertices_[i] - vertices_[i - 1]).norm();
  const double scale = girth_.back();
  separation_vertex_ = vertices_.size() - 1;
  separation_reason_ =
      fmt::format("deck edge at y = {:.4g} m, z = {:.4g} m", vertices_.back().x(), vertices_.back().y());
  double previous_angle = 0.0;
  for (std::size_t j = 0; j + 1 < vertices_.size(); ++j) {
    const core::Vec2 d = vertices_[j + 1] - vertices_[j];
    // Vertical: a side within kVerticalSideSlope (dy/dz) of the vertical is the envelope's vertical
    // side moved by the round-off of a cut; the contact point would climb it with dc/dh below
    // that slope, which a table uniform in c cannot resolve (Pc ∝ tan of the slope angle).
    if (d.x() <= 1e-9 * scale || d.x() <= kVerticalSideSlope * d.y()) {
      separation_vertex_ = j;
      separation_reason_ = fmt::format("maximum breadth (vertical side) at y = {:.4g} m, z = {:.4g} m",
                                       vertices_[j].x(), vertices_[j].y());
      break;
    }
    const double angle = std::atan2(d.y(), d.x());
    if (j > 0 && angle - previous_angle > options.knuckle_angle &&
        girth_[j] > options.keel_strip_girth * scale) {
      separation_vertex_ = j;
      separation_reason_ =
          fmt::format("knuckle of {:.1f} deg at y = {:.4g} m, z = {:.4g} m",
                      core::rad_to_deg(angle - previous_angle), vertices_[j].x(), vertices_[j].y());
      break;
    }
    previous_angle = angle;
  }
  HYDROFLEX_VERIFY(separation_vertex_ >= 1, "the first segment of a section contour cannot be vertical");
}

SectionContour SectionContour::wedge(double deadrise, double half_breadth) {
  HYDROFLEX_VERIFY(deadrise > 0.0 && deadrise < core::kPi / 2.0 && half_breadth > 0.0,
                   "wedge: deadrise " << deadrise << " rad, half breadth " << half_breadth);
  SectionContourOptions options;
  options.min_deadrise = 0.0;
  return SectionContour({core::Vec2(0.0, 0.0), core::Vec2(half_breadth, half_breadth * std::tan(deadrise))},
                        options);
}

SectionContour SectionContour::circle(double radius, int num_segments, double max_angle) {
  HYDROFLEX_VERIFY(radius > 0.0 && num_segments >= 2,
                   "circle: radius " << radius << ", segments " << num_segments);
  std::vector<core::Vec2> vertices;
  for (int i = 0; i <= num_segments; ++i) {
    const double phi = max_angle * static_cast<double>(i) / static_cast<double>(num_segments);
    vertices.emplace_back(radius * std::sin(phi), radius * (1.0 - std::cos(phi)));
  }
  SectionContourOptions options;
  options.min_deadrise = 0.0;
  options.knuckle_angle = core::kPi;
  return SectionContour(std::move(vertices), options);
}

SectionContour SectionContour::from_offsets(const std::vector<core::Vec2>& offsets,
                                            const SectionContourOptions& options,
                                            std::vector<std::string>* substitutions) {
  auto substitute = [&](const std::string& what) {
    core::warn("section contour: {}", what);
    if (substitutions != nullptr) substitutions->push_back(what);
  };
  if (offsets.size() < 2)
    throw offsets_error(0, fmt::format("need at least 2 offset points, found {}", offsets.size()));
  for (std::size_t i = 0; i < offsets.size(); ++i) {
    if (!std::isfinite(offsets[i].x()) || !std::isfinite(offsets[i].y())) {
      throw offsets_error(i, "offset is not a finite number");
    }
    if (offsets[i].x() < 0.0) {
      throw offsets_error(
          i, fmt::format("half-breadth y = {} is negative (give the right half, y >= 0)", offsets[i].x()));
    }
    if (i > 0 && offsets[i].y() < offsets[i - 1].y()) {
      throw offsets_error(
          i, fmt::format("height z = {} is below the previous point's z = {}: the contour folds back "
                         "(self-intersecting or not ordered keel to deck) and cannot be enveloped",
                         offsets[i].y(), offsets[i - 1].y()));
    }
  }
  std::vector<core::Vec2> points;
  if (offsets.front().x() > 0.0) points.emplace_back(0.0, offsets.front().y());
  for (const auto& p : offsets) {
    if (!points.empty() && (p - points.back()).norm() <= 1e-12 * (1.0 + p.norm())) continue;
    points.push_back(p);
  }
  if (points.size() < 2) throw offsets_error(0, "the offsets describe a single point");
  const double z_keel = points.front().y();
  for (auto& p : points) p.y() -= z_keel;
  if (points.back().y() <= 0.0)
    throw offsets_error(offsets.size() - 1, "the contour has no height (all z equal)");

  // Monotone envelope: half-breadth may not decrease with height (bulb waists are filled).
  double running_max = 0.0;
  std::size_t first_reentrant = points.size();
  std::size_t last_reentrant = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (points[i].x() < running_max) {
      first_reentrant = std::min(first_reentrant, i);
      last_reentrant = i;
      points[i].x() = running_max;
    }
    running_max = std::max(running_max, points[i].x());
  }
  if (first_reentrant < points.size()) {
    substitute(
        fmt::format("re-entrant contour (half-breadth decreasing with height) between z = {:.4g} m and "
                    "z = {:.4g} m replaced by its monotone envelope (vertical side at y = {:.4g} m)",
                    points[first_reentrant].y(), points[last_reentrant].y(), points[first_reentrant].x()));
  }
  // Remove vertices left collinear/duplicate by the envelope.
  std::vector<core::Vec2> cleaned;
  for (const auto& p : points) {
    if (!cleaned.empty() && (p - cleaned.back()).norm() <= 1e-12 * (1.0 + p.norm())) continue;
    if (cleaned.size() >= 2) {
      const core::Vec2 a = cleaned[cleaned.size() - 1] - cleaned[cleaned.size() - 2];
      const core::Vec2 b = p - cleaned.back();
      if (std::abs(a.x() * b.y() - a.y() * b.x()) <= 1e-14 * a.norm() * b.norm() && a.dot(b) > 0.0) {
        cleaned.back() = p;
        continue;
      }
    }
    cleaned.push_back(p);
  }
  points = std::move(cleaned);

  // Minimum deadrise: lower the vertices below any segment flatter than min_deadrise.
  const double min_slope = std::tan(options.min_deadrise);
  double max_change = 0.0;
  int tilted = 0;
  for (std::size_t k = points.size() - 1; k-- > 0;) {
    const double dy = points[k + 1].x() - points[k].x();
    const double needed = points[k + 1].y() - dy * min_slope;
    if (points[k].y() > needed + 1e-15) {
      max_change = std::max(max_change, points[k].y() - needed);
      points[k].y() = needed;
      ++tilted;
    }
  }
  if (tilted > 0) {
    const double z0 = points.front().y();
    for (auto& p : points) p.y() -= z0;
    substitute(
        fmt::format("{} flat or nearly flat segment(s) given the minimum deadrise of {:.2f} deg "
                    "(keel lowered by {:.4g} m; largest vertex shift {:.4g} m)",
                    tilted, core::rad_to_deg(options.min_deadrise), -z0, max_change));
  }
  return SectionContour(std::move(points), options);
}

std::size_t SectionContour::segment_index(double y) const {
  // Search only the wetted range (vertices 0 … separation_vertex_).
  const auto begin = vertices_.begin();
  const auto end = vertices_.begin() + static_cast<std::ptrdiff_t>(separation_vertex_ + 1);
  auto it =
      std::lower_bound(begin + 1, end, y, [](const core::Vec2& v, double value) { return v.x() < value; });
  if (it == end) return separation_vertex_ - 1;
  return static_cast<std::size_t>(it - begin) - 1;
}

double SectionContour::height_at(double y) const {
  if (y <= 0.0) return 0.0;
  const std::size_t s = segment_index(y);
  const core::Vec2& a = vertices_[s];
  const core::Vec2& b = vertices_[s + 1];
  const double t = std::min((y - a.x()) / (b.x() - a.x()), 1.0);
  return a.y() + t * (b.y() - a.y());
}

double SectionContour::half_width_at_height(double z) const {
  if (z <= 0.0) return 0.0;
  if (z >= vertices_[separation_vertex_].y()) return vertices_[separation_vertex_].x();
  std::size_t s = 0;
  while (vertices_[s + 1].y() < z) ++s;
  const core::Vec2& a = vertices_[s];
  const core::Vec2& b = vertices_[s + 1];
  return a.x() + (z - a.y()) / (b.y() - a.y()) * (b.x() - a.x());
}

double SectionContour::slope_angle_at(double y) const {
  const std::size_t s = segment_index(y);
  const core::Vec2 d = vertices_[s + 1] - vertices_[s];
  return std::atan2(d.y(), d.x());
}

double SectionContour::girth_at(double y) const {
  if (y <= 0.0) return 0.0;
  const std::size_t s = segment_index(y);
  const core::Vec2& a = vertices_[s];
  const core::Vec2& b = vertices_[s + 1];
  const double t = (y - a.x()) / (b.x() - a.x());
  return girth_[s] + t * (girth_[s + 1] - girth_[s]);
}

core::Vec2 SectionContour::point_at_girth(double s) const {
  if (s <= 0.0) return vertices_.front();
  if (s >= girth_.back()) return vertices_.back();
  const auto it = std::upper_bound(girth_.begin(), girth_.end(), s);
  const auto i = static_cast<std::size_t>(it - girth_.begin()) - 1;
  const double t = (s - girth_[i]) / (girth_[i + 1] - girth_[i]);
  return vertices_[i] + t * (vertices_[i + 1] - vertices_[i]);
}

double SectionContour::submerged_area(double level) const {
  if (level <= 0.0) return 0.0;
  double area = 0.0;  // one half: ∫ (level − z) dy over the part of the contour below the level
  for (std::size_t i = 0; i + 1 < vertices_.size(); ++i) {
    const core::Vec2& a = vertices_[i];
    const core::Vec2& b = vertices_[i + 1];
    if (a.y() >= level) break;
    const double dy = b.x() - a.x();
    if (b.y() <= level) {
      area += dy * (level - 0.5 * (a.y() + b.y()));
    } else {
      const double t = (level - a.y()) / (b.y() - a.y());
      area += t * dy * 0.5 * (level - a.y());
    }
  }
  return 2.0 * area;
}

}  // namespace hydroflex::slamming
