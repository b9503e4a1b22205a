/// @file
/// The instantaneous wetted surface (method.md §3.4): a posed hull mesh (rigid motion, optionally an
/// elastic deflection, applied with HullMesh::transformed / deformed) clipped against a surface
/// z = ζ(x, y), returning the wetted part of every panel with its area, normal and quadrature
/// points for pressure integration.
///
/// Clipping: s = z − ζ(x, y) is evaluated once per vertex; each panel polygon is clipped to s ≤ 0
/// (Sutherland–Hodgman, one half-space) with s interpolated linearly along the edges, which is exact
/// when ζ is a plane. The wetted polygon is fanned into triangles from its first vertex and each
/// triangle carries the 3-point interior rule (barycentric (2/3, 1/6, 1/6) and permutations, equal
/// weights), exact for polynomials of degree 2 over flat triangles.
///
/// A half hull (Symmetry::port_starboard) gives the wetted half; the integrals below mirror it, which
/// is right only for a surface ζ symmetric in y (head or following seas). Use `HullMesh::full()` for
/// oblique waves.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "hydroflex/geometry/hull_mesh.hpp"

namespace hydroflex::geometry {

struct QuadraturePoint {
  Vec3 position = Vec3::Zero();  ///< m
  double weight = 0.0;           ///< m² (the weights of a panel sum to its wetted area)
  /// Unit normal (into the hull) of the flat triangle holding the point: for a twisted
  /// quadrilateral it differs slightly from the panel's mean normal; integrating with it is exact
  /// for the triangulated surface (the one the hydrostatics integrate).
  Vec3 normal = Vec3::Zero();
};

/// The wetted part of one hull panel.
struct WettedPanel {
  std::size_t source_panel = 0;  ///< index in the hull mesh
  Vec3 centroid = Vec3::Zero();  ///< of the wetted part, m
  Vec3 normal = Vec3::Zero();    ///< unit, into the hull (method.md §1.5)
  double area = 0.0;             ///< wetted area, m²
  bool fully_wetted = false;     ///< no vertex above the surface
  std::size_t first_point = 0;   ///< into WettedSurface::points
  std::size_t num_points = 0;
};

/// Force and moment of a pressure field on the hull, F = ∬ p n dS, M = ∬ p (x − origin) × n dS,
/// with n into the hull (so a positive pressure pushes on the hull).
struct PressureResultant {
  Vec3 force = Vec3::Zero();   ///< N
  Vec3 moment = Vec3::Zero();  ///< N m, about the origin given
};

class WettedSurface {
 public:
  WettedSurface() = default;
  [[nodiscard]] const std::vector<WettedPanel>& panels() const { return panels_; }
  [[nodiscard]] const std::vector<QuadraturePoint>& points() const { return points_; }
  [[nodiscard]] Symmetry symmetry() const { return symmetry_; }
  /// Wetted area (doubled for a half hull), m².
  [[nodiscard]] double area() const;
  /// ∬ p(x) n dS summed over the quadrature points (vector result, doubled/mirrored for a half hull).
  template <typename Pressure>
  [[nodiscard]] PressureResultant integrate(Pressure&& pressure, const Vec3& origin = Vec3::Zero()) const {
    PressureResultant r;
    for (const WettedPanel& panel : panels_) {
      for (std::size_t q = panel.first_point; q < panel.first_point + panel.num_points; ++q) {
        const QuadraturePoint& point = points_[q];
        const Vec3 f = (pressure(point.position) * point.weight) * point.normal;
        r.force += f;
        r.moment += (point.position - origin).cross(f);
      }
    }
    if (symmetry_ == Symmetry::port_starboard) {
      // Mirror image about y = 0: (Fx, −Fy, Fz) and (−Mx, My, −Mz) for a symmetric pressure.
      r.force = Vec3(2.0 * r.force.x(), 0.0, 2.0 * r.force.z());
      r.moment = Vec3(0.0, 2.0 * r.moment.y(), 0.0);
    }
    return r;
  }

 private:
  friend class WettedSurfaceBuilder;
  std::vector<WettedPanel> panels_;
  std::vector<QuadraturePoint> points_;
  Symmetry symmetry_ = Symmetry::none;
};

/// Builds wetted surfaces; keeps its buffers between calls so that a time loop does not allocate.
class WettedSurfaceBuilder {
 public:
  /// Clip `hull` against z = elevation(x, y); `elevation` is called once per vertex.
  template <typename Elevation>
  const WettedSurface& clip(const HullMesh& hull, Elevation&& elevation) {
    const auto& vertices = hull.vertices();
    signed_height_.resize(vertices.size());
    for (std::size_t i = 0; i < vertices.size(); ++i)
      signed_height_[i] = vertices[i].z() - elevation(vertices[i].x(), vertices[i].y());
    build(hull);
    return surface_;
  }
  /// Clip `hull` to signed_height(vertex) ≤ 0, `signed_height` called once per vertex: e.g. the
  /// mesh kept in its body frame and s = z′ − ζ(x′, y′) of the posed vertex x′ = R x + t. Since a
  /// rigid transform is affine, the wetted part found in the body frame is the posed one's (the
  /// points and normals come back in the frame of `hull`), and no posed copy of the mesh is made.
  template <typename SignedHeight>
  const WettedSurface& clip_by_signed_height(const HullMesh& hull, SignedHeight&& signed_height) {
    const auto& vertices = hull.vertices();
    signed_height_.resize(vertices.size());
    for (std::size_t i = 0; i < vertices.size(); ++i) signed_height_[i] = signed_height(vertices[i]);
    build(hull);
    return surface_;
  }
  /// Clip against the calm water plane z = 0.
  const WettedSurface& clip_calm(const HullMesh& hull) {
    return clip(hull, [](double, double) { return 0.0; });
  }
  [[nodiscard]] const WettedSurface& surface() const { return surface_; }

 private:
  void build(const HullMesh& hull);
  std::vector<double> signed_height_;
  WettedSurface surface_;
};

/// Convenience: one clip without reusing buffers.
template <typename Elevation>
WettedSurface clip_wetted(const HullMesh& hull, Elevation&& elevation) {
  WettedSurfaceBuilder builder;
  return builder.clip(hull, std::forward<Elevation>(elevation));
}

/// Clip one planar polygon (up to 8 vertices) to s ≤ 0 with linear s along edges; returns the number
/// of output vertices (0 when dry). Exposed for tests.
std::size_t clip_polygon(const Vec3* vertices, const double* s, std::size_t n, std::array<Vec3, 12>& out);

}  // namespace hydroflex::geometry
