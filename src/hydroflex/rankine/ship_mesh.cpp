/// @file
/// The ship path's meshes: the mean wetted half hull from section cuts and the free-surface patches
/// with their damping zone (moved here from cases/, where only the case keys are read).
#include "hydroflex/rankine/ship_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "hydroflex/core/error.hpp"

namespace hydroflex::rankine {

std::vector<Panel> rankine_panels(const geometry::HullMesh& mesh, std::vector<std::size_t>* kept,
                                  double snap) {
  if (kept != nullptr) kept->clear();
  std::vector<Panel> panels;
  panels.reserve(mesh.num_panels());
  const auto& vertices = mesh.vertices();
  const double extent = mesh.bounding_box().extent().norm();
  const double merge = 1e-9 * extent;  // coincident vertices (ends of station contours)
  for (std::size_t i = 0; i < mesh.num_panels(); ++i) {
    const auto& face = mesh.faces()[i];
    std::vector<core::Vec3> corners;
    for (std::size_t k = 0; k < face.size(); ++k) {
      core::Vec3 v = vertices[face.vertex[k]];
      if (snap > 0.0) {  // first snap, then merge the vertices that became coincident
        if (std::abs(v.z()) < snap) v.z() = 0.0;
        if (std::abs(v.y()) < 10.0 * snap) v.y() = 0.0;  // keel points of cut contours
      }
      if (corners.empty() || (v - corners.back()).norm() > merge) corners.push_back(v);
    }
    if (corners.size() > 3 && (corners.front() - corners.back()).norm() <= merge) corners.pop_back();
    if (corners.size() < 3) continue;
    // Faces of (almost) zero area carry nothing and would make the influence integrals singular.
    double twice_area = 0.0;
    for (std::size_t k = 1; k + 1 < corners.size(); ++k)
      twice_area += (corners[k] - corners[0]).cross(corners[k + 1] - corners[0]).norm();
    if (twice_area < 1e-10 * extent * extent) continue;
    Panel panel = Panel::from_vertices(corners);
    // Same convention (into the hull) in both modules: the vertex order must give the same normal.
    if (panel.normal.dot(mesh.panel(i).normal) < 0.0) {
      std::reverse(corners.begin(), corners.end());
      panel = Panel::from_vertices(corners);
    }
    double highest = -1e300;
    double lowest_y = 1e300;
    for (int k = 0; k < panel.num_vertices; ++k) {
      highest = std::max(highest, panel.vertices[static_cast<std::size_t>(k)].z());
      lowest_y = std::min(lowest_y, panel.vertices[static_cast<std::size_t>(k)].y());
    }
    if (snap > 0.0 && corners.size() == 4 && (highest > 0.0 || lowest_y < 0.0)) {
      // A warped quadrilateral projected onto its mean plane lifts a waterline vertex above z = 0
      // (or a keel vertex across y = 0): two planar triangles keep the vertices where they are.
      for (const auto& triangle : {std::vector<core::Vec3>{corners[0], corners[1], corners[2]},
                                   std::vector<core::Vec3>{corners[0], corners[2], corners[3]}}) {
        const double twice = (triangle[1] - triangle[0]).cross(triangle[2] - triangle[0]).norm();
        if (twice < 1e-10 * extent * extent) continue;
        panels.push_back(Panel::from_vertices(triangle));
        if (kept != nullptr) kept->push_back(i);
      }
      continue;
    }
    panels.push_back(panel);
    if (kept != nullptr) kept->push_back(i);
  }
  return panels;
}

ShipMesh ship_mesh(const geometry::HullMesh& placed_hull, const ShipMeshSettings& settings, double gravity) {
  ShipMesh setup;
  auto hull_options = settings.hull;
  hull_options.half = true;
  const geometry::PatchedMesh wetted = geometry::panel_mean_wetted_surface(placed_hull, hull_options);
  // Section cuts leave the waterline vertices within round-off of z = 0 (measured up to 3e-6 m on a
  // 2 m sphere) and the keel points within 2e-5 m of y = 0: snapped within 1e-5 (1e-4) of the hull
  // size onto the waterplane (centreplane).
  setup.body = rankine_panels(wetted.mesh, nullptr, 1e-5 * placed_hull.bounding_box().extent().norm());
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
  setup.speed = settings.froude_number >= 0.0
                    ? settings.froude_number * std::sqrt(gravity * setup.waterline_length)
                    : settings.speed;
  auto fs_options = settings.free_surface;
  fs_options.half = true;
  fs_options.speed = setup.speed;  // the stability estimate at speed (F_h = U/√(g h_x))
  fs_options.gravity = gravity;
  const geometry::FreeSurfaceGrid grid = geometry::make_free_surface_grid(wetted, fs_options);
  std::vector<std::size_t> fs_faces;
  setup.free_surface = rankine_panels(grid.mesh.mesh, &fs_faces);
  for (auto& p : setup.free_surface) {
    for (int k = 0; k < p.num_vertices; ++k) p.vertices[static_cast<std::size_t>(k)].z() = 0.0;
    p.centroid.z() = 0.0;
  }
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
  if (settings.filter_period > 0.0)
    o.filter_interval = static_cast<int>(std::max(1.0, std::round(settings.filter_period / o.time_step)));
  o.filter_rings = 0;  // one polar grid: not here; the patches are filtered one by one instead
  // Each free-surface patch is a structured block (panel (i, j) = first + i·num_v + j); a patch
  // whose faces were not all kept (degenerate faces dropped) is left unfiltered.
  std::vector<long long> rankine_index(grid.mesh.mesh.num_panels(), -1);
  for (std::size_t k = 0; k < fs_faces.size(); ++k) rankine_index[fs_faces[k]] = static_cast<long long>(k);
  for (const auto& patch : grid.mesh.patches) {
    const std::size_t count = patch.num_u * patch.num_v;
    if (count == 0 || patch.num_u < 3 || patch.num_v < 3) continue;
    const long long first = rankine_index[patch.first_panel];
    bool contiguous = first >= 0;
    for (std::size_t k = 1; contiguous && k < count; ++k)
      contiguous = rankine_index[patch.first_panel + k] == first + static_cast<long long>(k);
    if (!contiguous) continue;
    o.filter_patches.push_back(
        FilterPatch{first, StructuredGrid{static_cast<int>(patch.num_u), static_cast<int>(patch.num_v),
                                          Parity::none, Parity::none, false}});
  }
  o.echo_time_constant = 0.0;
  o.boundary.cache_directory = settings.cache_directory;
  return setup;
}

}  // namespace hydroflex::rankine
