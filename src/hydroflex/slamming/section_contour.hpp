/// @file
/// SectionContour: the right half of a symmetric 2-D section, keel to deck edge, as a polyline in
/// body axes (y = half-breadth, z = height above the keel), prepared for the Generalized Wagner
/// Model: half-breadth non-decreasing with height (monotone envelope of re-entrant parts) and a
/// minimum deadrise on every segment (flat parts tilted), each substitution reported as a warning.
///
/// The wetted range of the GWM ends at `separation_half_width()`: the deck edge, the first knuckle
/// (slope change above `knuckle_angle`) or the first vertical segment (maximum breadth), where the
/// flow separates and the slamming event ends (docs/theory/slamming.md §6).
#pragma once

#include <string>
#include <vector>

#include "hydroflex/core/constants.hpp"

namespace hydroflex::slamming {

struct SectionContourOptions {
  /// Segments flatter than this are tilted to it (Wagner theory is singular at zero deadrise).
  double min_deadrise = core::deg_to_rad(3.0);
  /// A slope change at a vertex larger than this is a knuckle (flow separation).
  double knuckle_angle = core::deg_to_rad(30.0);
  /// Knuckles within this fraction of the girth from the keel are not separation points: a flat
  /// keel strip (tilted to min_deadrise) meeting a V side, or the V that closes a cut below a bulb,
  /// is not a chine, and taking it for one would end every entry before the flare above is wetted.
  /// 0: every knuckle separates (the 2-D sections of water_entry).
  double keel_strip_girth = 0.0;
};

class SectionContour {
 public:
  /// A segment with |dy/dz| at most this (within 0.06° of the vertical) is a vertical side: the flow
  /// separates at its lower end (maximum breadth).
  static constexpr double kVerticalSideSlope = 1e-3;
  /// Wedge of deadrise `deadrise` (radians, in (0, π/2)) up to `half_breadth` (the chine, where the
  /// flow separates).
  static SectionContour wedge(double deadrise, double half_breadth);
  /// Circle of `radius` from the keel up to the polar angle `max_angle` (π/2: maximum breadth),
  /// as a polyline of `num_segments` chords with vertices on the circle.
  static SectionContour circle(double radius, int num_segments = 128, double max_angle = core::kPi / 2.0);
  /// Offsets (y, z) from keel to deck edge. Throws core::InputError (key "offsets[i]") when the
  /// contour cannot be enveloped: fewer than 2 points, y < 0, non-finite values, height decreasing
  /// along the list (folded or self-intersecting contour), a first point off the centreline that
  /// is not the lowest. `substitutions` receives one line per substitution made (and each is warned).
  static SectionContour from_offsets(const std::vector<core::Vec2>& offsets,
                                     const SectionContourOptions& options,
                                     std::vector<std::string>* substitutions = nullptr);

  /// Vertices (y, z), keel (0, 0) first; y non-decreasing, z increasing.
  [[nodiscard]] const std::vector<core::Vec2>& vertices() const { return vertices_; }
  /// Index of the last vertex the GWM contact point may reach.
  [[nodiscard]] std::size_t separation_vertex() const { return separation_vertex_; }
  [[nodiscard]] double separation_half_width() const { return vertices_[separation_vertex_].x(); }
  /// "deck edge", "knuckle at z = …", "maximum breadth (vertical side)".
  [[nodiscard]] const std::string& separation_reason() const { return separation_reason_; }
  /// Height of the body surface at half-breadth y ≤ separation_half_width() (the function f).
  [[nodiscard]] double height_at(double y) const;
  /// Half-breadth where the body reaches height z (inverse of f on the wetted range); z above the
  /// separation vertex returns separation_half_width().
  [[nodiscard]] double half_width_at_height(double z) const;
  /// Slope angle (radians from horizontal) of the segment holding y; at a vertex the segment below.
  [[nodiscard]] double slope_angle_at(double y) const;
  /// Index s of the segment (vertices s, s+1) holding y: y_s < y ≤ y_{s+1} (s = 0 for y ≤ 0).
  [[nodiscard]] std::size_t segment_index(double y) const;
  /// Girth (arc length from the keel) of the point at half-breadth y.
  [[nodiscard]] double girth_at(double y) const;
  /// Total girth keel → deck edge, and the point at a girth.
  [[nodiscard]] double total_girth() const { return girth_.back(); }
  [[nodiscard]] core::Vec2 point_at_girth(double s) const;
  /// Area between the contour (both halves) and the level z = level, below that level (m²): the
  /// displaced area at penetration `level`.
  [[nodiscard]] double submerged_area(double level) const;

 private:
  SectionContour(std::vector<core::Vec2> vertices, const SectionContourOptions& options);
  std::vector<core::Vec2> vertices_;
  std::vector<double> girth_;
  std::size_t separation_vertex_ = 0;
  std::string separation_reason_;
};

}  // namespace hydroflex::slamming
