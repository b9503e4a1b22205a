/// @file
/// Built-in hemisphere radiation setup.
#include "hydroflex/rankine/hemisphere_radiation.hpp"

#include <cmath>
#include <string>

#include "hydroflex/core/error.hpp"
#include "hydroflex/rankine/hemisphere_mesh.hpp"

namespace hydroflex::rankine {

void HemisphereRadiationSettings::validate() const {
  std::vector<core::InputProblem> problems;
  auto positive = [&](double value, const char* key) {
    if (!(value > 0.0))
      problems.push_back({"", 0, 0, key, "expected a number > 0, found " + std::to_string(value)});
  };
  positive(radius, "body.radius");
  positive(radial_size_ratio, "free_surface.radial_size_ratio");
  positive(time_step, "time_step");
  positive(duration, "duration");
  if (!(free_surface_radius > 2.0)) {
    problems.push_back({"", 0, 0, "free_surface.radius",
                        "expected > 2 body radii, found " + std::to_string(free_surface_radius)});
  }
  if (!(beach_start > 0.0 && beach_start < 1.0)) {
    problems.push_back({"", 0, 0, "free_surface.beach_start",
                        "expected a fraction in (0, 1), found " + std::to_string(beach_start)});
  }
  if (!problems.empty()) throw core::InputError(std::move(problems));
}

HemisphereRadiationSetup hemisphere_radiation_setup(const HemisphereRadiationSettings& settings,
                                                    double gravity) {
  settings.validate();
  const double a = settings.radius;
  const double time_scale = std::sqrt(a / gravity);
  HemisphereRadiationSetup setup;
  setup.body = hemisphere_panels(
      HemisphereMeshOptions{a, settings.num_azimuth, settings.num_polar, false, MeshPart::quarter});
  const PolarFreeSurfaceOptions fs{a, settings.free_surface_radius * a, settings.num_azimuth,
                                   settings.radial_size_ratio, MeshPart::quarter};
  setup.free_surface = polar_free_surface_panels(fs);
  auto& o = setup.options;
  o.gravity = gravity;
  o.time_step = settings.time_step * time_scale;
  o.duration = settings.duration * time_scale;
  const double outer = settings.free_surface_radius * a;
  o.beach = BeachOptions{settings.beach_start * outer, outer, settings.beach_strength / time_scale};
  // Echo of the graded grid (radial size = ratio·r·Δφ): a wave is resolved while the radial size is
  // below λ/5, i.e. to r_c = 2πg/(5 ratio Δφ ω²), and its reflection there returns after
  // 2 r_c/c_g = 8π/(5 ratio Δφ ω) with c_g = g/(2ω).
  const double dphi = 2.0 * core::kPi / settings.num_azimuth;
  o.echo_time_constant = 8.0 * core::kPi / (5.0 * settings.radial_size_ratio * dphi);
  // Grid layouts of the quarter meshes (rows: polar angle from the pole / rings from the waterline;
  // columns: azimuth from the plane y = 0 to the plane x = 0) for the B-spline basis.
  const int sectors = num_sectors(settings.num_azimuth, MeshPart::quarter);
  o.boundary.basis = settings.basis;
  o.boundary.body_grid = GridTopology{settings.num_polar, sectors,           GridEdge::open,
                                      GridEdge::open,     GridEdge::plane_y, GridEdge::plane_x};
  o.boundary.free_surface_grid = GridTopology{static_cast<int>(setup.free_surface.size()) / sectors,
                                              sectors,
                                              GridEdge::open,
                                              GridEdge::open,
                                              GridEdge::plane_y,
                                              GridEdge::plane_x};
  if (settings.filter_interval > 0) {
    o.filter_sectors = num_sectors(settings.num_azimuth, MeshPart::quarter);
    o.filter_rings = static_cast<int>(setup.free_surface.size()) / o.filter_sectors;
    o.filter_interval = settings.filter_interval;
  }
  return setup;
}

std::vector<double> default_hemisphere_frequencies(double radius, double gravity) {
  std::vector<double> omega;
  for (int i = 1; i <= 80; ++i) omega.push_back(std::sqrt(0.05 * i * gravity / radius));
  return omega;
}

}  // namespace hydroflex::rankine
