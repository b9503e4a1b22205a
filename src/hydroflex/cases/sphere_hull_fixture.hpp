/// @file
/// Test fixture shared by the ship-path tests: a closed sphere of radius 1 centred on the waterplane
/// as a hull mesh (latitude–longitude faces, poles as triangles), whose floating half is Hulme's
/// (1982) hemisphere.
#pragma once

#include <cmath>
#include <vector>

#include "hydroflex/cases/radiation_hull.hpp"
#include "hydroflex/core/constants.hpp"
#include "hydroflex/geometry/hull_mesh.hpp"

namespace hydroflex::cases {

/// Closed sphere of radius 1 centred on the waterplane, latitude–longitude faces (poles as triangles).
inline geometry::HullMesh sphere_hull(int num_polar, int num_azimuth) {
  std::vector<core::Vec3> vertices{core::Vec3(0, 0, -1)};
  for (int i = 1; i < num_polar; ++i) {
    const double theta = core::kPi * i / num_polar;
    for (int j = 0; j < num_azimuth; ++j) {
      const double phi = 2 * core::kPi * j / num_azimuth;
      vertices.emplace_back(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                            -std::cos(theta));
    }
  }
  vertices.emplace_back(0, 0, 1);
  const auto ring = [&](int i, int j) {
    return static_cast<std::size_t>(1 + (i - 1) * num_azimuth +
                                    ((j % num_azimuth) + num_azimuth) % num_azimuth);
  };
  std::vector<geometry::Face> faces;
  for (int j = 0; j < num_azimuth; ++j) {
    geometry::Face bottom;
    bottom.vertex = {0, ring(1, j + 1), ring(1, j), geometry::kNoVertex};
    faces.push_back(bottom);
    for (int i = 1; i + 1 < num_polar; ++i) {
      geometry::Face quad;
      quad.vertex = {ring(i, j), ring(i, j + 1), ring(i + 1, j + 1), ring(i + 1, j)};
      faces.push_back(quad);
    }
    geometry::Face top;
    top.vertex = {ring(num_polar - 1, j), ring(num_polar - 1, j + 1), vertices.size() - 1,
                  geometry::kNoVertex};
    faces.push_back(top);
  }
  return geometry::HullMesh(vertices, faces).oriented();
}

/// The ship-path settings of the sphere tests: 40 stations × 16 girth panels on the half sphere,
/// free surface to 20 L with a 10 L damping zone, 30 panels across (stretching 1.14).
inline HullRadiationSettings sphere_ship_path_settings() {
  HullRadiationSettings settings;
  settings.hull.num_stations = 40;
  settings.hull.num_girth = 16;
  settings.free_surface.panels_per_length = 20;
  settings.free_surface.num_side = 30;
  settings.free_surface.upstream_lengths = 20.0;
  settings.free_surface.downstream_lengths = 20.0;
  settings.free_surface.side_lengths = 20.0;
  settings.free_surface.damping_lengths = 10.0;
  settings.free_surface.stretching = 1.14;
  return settings;
}

}  // namespace hydroflex::cases
