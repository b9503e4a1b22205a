/// @file
/// Hull meshes and free-surface patches for the half-body radiation path.
#include "hydroflex/cases/radiation_hull.hpp"

#include <algorithm>
#include <cmath>

#include "hydroflex/core/error.hpp"

namespace hydroflex::cases {

std::vector<rankine::Panel> rankine_panels(const geometry::HullMesh& mesh, std::vector<std::size_t>* kept) {
  if (kept != nullptr) kept->clear();
  std::vector<rankine::Panel> panels;
  panels.reserve(mesh.num_panels());
  const auto& vertices = mesh.vertices();
  const double extent = mesh.bounding_box().extent().norm();
  const double merge = 1e-9 * extent;  // coincident vertices (ends of station contours)
  for (std::size_t i = 0; i < mesh.num_panels(); ++i) {
    const auto& face = mesh.faces()[i];
    std::vector<core::Vec3> corners;
    for (std::size_t k = 0; k < face.size(); ++k) {
      const core::Vec3& v = vertices[face.vertex[k]];
      if (corners.empty() || (v - corners.back()).norm() > merge) corners.push_back(v);
    }
    if (corners.size() > 3 && (corners.front() - corners.back()).norm() <= merge) corners.pop_back();
    if (corners.size() < 3) continue;
    // Faces of (almost) zero area carry nothing and would make the influence integrals singular.
    double twice_area = 0.0;
    for (std::size_t k = 1; k + 1 < corners.size(); ++k)
      twice_area += (corners[k] - corners[0]).cross(corners[k + 1] - corners[0]).norm();
    if (twice_area < 1e-10 * extent * extent) continue;
    rankine::Panel panel = rankine::Panel::from_vertices(corners);
    // Same convention (into the hull) in both modules: the vertex order must give the same normal.
    if (panel.normal.dot(mesh.panel(i).normal) < 0.0) {
      std::reverse(corners.begin(), corners.end());
      panel = rankine::Panel::from_vertices(corners);
    }
    panels.push_back(panel);
    if (kept != nullptr) kept->push_back(i);
  }
  return panels;
}

HullRadiationSetup hull_radiation_setup(const geometry::HullMesh& placed_hull,
                                        const HullRadiationSettings& settings, double gravity) {
  HullRadiationSetup setup;
  auto hull_options = settings.hull;
  hull_options.half = true;
  const geometry::PatchedMesh wetted = geometry::panel_mean_wetted_surface(placed_hull, hull_options);
  auto fs_options = settings.free_surface;
  fs_options.half = true;
  fs_options.speed = 0.0;
  fs_options.gravity = gravity;
  const geometry::FreeSurfaceGrid grid = geometry::make_free_surface_grid(wetted, fs_options);
  setup.body = rankine_panels(wetted.mesh);
  // Section cuts leave the waterline vertices within round-off of z = 0 (measured up to 3e-6 m on a
  // 2 m sphere) and the keel points within 2e-5 m of y = 0: snap |z| < 1e-5 and |y| < 1e-4 of the
  // hull size onto the waterplane and the centreplane. A warped quadrilateral is
  // projected onto its mean plane by Panel::from_vertices, which would lift a waterline vertex above
  // z = 0: such panels are split into two (planar) triangles.
  const auto box = placed_hull.bounding_box();
  const double snap = 1e-5 * box.extent().norm();
  std::vector<rankine::Panel> body;
  for (const auto& p : setup.body) {
    std::vector<core::Vec3> corners(p.vertices.begin(), p.vertices.begin() + p.num_vertices);
    bool moved = false;
    for (auto& v : corners) {
      if (std::abs(v.z()) < snap && v.z() != 0.0) {
        v.z() = 0.0;
        moved = true;
      }
      if (std::abs(v.y()) < 10.0 * snap && v.y() != 0.0) {  // keel points of the cut contours
        v.y() = 0.0;
        moved = true;
      }
    }
    rankine::Panel panel = moved ? rankine::Panel::from_vertices(corners) : p;
    double highest = -1e300;
    for (int k = 0; k < panel.num_vertices; ++k)
      highest = std::max(highest, panel.vertices[static_cast<std::size_t>(k)].z());
    if (corners.size() == 4 && highest > 0.0) {
      for (const auto& triangle : {std::vector<core::Vec3>{corners[0], corners[1], corners[2]},
                                   std::vector<core::Vec3>{corners[0], corners[2], corners[3]}}) {
        const double twice_area = (triangle[1] - triangle[0]).cross(triangle[2] - triangle[0]).norm();
        if (twice_area > 1e-12 * p.area) body.push_back(rankine::Panel::from_vertices(triangle));
      }
    } else {
      body.push_back(panel);
    }
  }
  setup.body = std::move(body);
  std::vector<std::size_t> fs_faces;
  setup.free_surface = rankine_panels(grid.mesh.mesh, &fs_faces);
  for (auto& p : setup.free_surface) {
    for (int k = 0; k < p.num_vertices; ++k) p.vertices[static_cast<std::size_t>(k)].z() = 0.0;
    p.centroid.z() = 0.0;
  }
  // Waterline length from the body's highest vertices.
  double x_min = 1e300, x_max = -1e300;
  for (const auto& p : setup.body) {
    for (int k = 0; k < p.num_vertices; ++k) {
      const auto& v = p.vertices[static_cast<std::size_t>(k)];
      if (v.z() > -1e-9) {
        x_min = std::min(x_min, v.x());
        x_max = std::max(x_max, v.x());
      }
    }
  }
  if (!(x_max > x_min)) throw core::InputError("", 0, "hull", "the hull has no waterline at z = 0");
  setup.waterline_length = x_max - x_min;
  const double time_scale = std::sqrt(setup.waterline_length / gravity);
  setup.free_surface_report = grid.report;
  double stable = 1e300;
  for (const auto& r : grid.report) stable = std::min(stable, r.max_stable_time_step);
  setup.estimated_stable_time_step = stable;

  auto& o = setup.options;
  o.gravity = gravity;
  o.fore_aft_symmetric = false;
  o.time_step = settings.time_step > 0.0 ? settings.time_step : std::min(0.8 * stable, 0.04 * time_scale);
  o.duration = settings.duration > 0.0 ? settings.duration : 40.0 * time_scale;
  o.beach_damping = core::VectorX(static_cast<Eigen::Index>(fs_faces.size()));
  const double nu_max = settings.beach_strength / time_scale;
  for (std::size_t i = 0; i < fs_faces.size(); ++i)
    o.beach_damping[static_cast<Eigen::Index>(i)] = nu_max * grid.damping[fs_faces[i]];
  o.filter_rings = 0;  // the low-pass filter needs one structured grid (patches here): off
  o.echo_time_constant = 0.0;
  return setup;
}

}  // namespace hydroflex::cases
