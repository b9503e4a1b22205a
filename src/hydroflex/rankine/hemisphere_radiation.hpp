/// @file
/// The floating hemisphere as a built-in radiation body: meshes and time-domain settings scaled
/// with the radius a, chosen so that the default run matches Hulme (1982) (docs/validation.md) and
/// finishes within a minute on 2 cores. All lengths ∝ a, times ∝ √(a/g).
#pragma once

#include <vector>

#include "hydroflex/rankine/radiation_solver.hpp"

namespace hydroflex::rankine {

struct HemisphereRadiationSettings {
  double radius = 1.0;                   ///< a, m
  int num_azimuth = 64;                  ///< body and free-surface panels around the full circle
  int num_polar = 40;                    ///< body panels from the keel to the waterline
  double free_surface_radius = 200.0;    ///< × a: outer radius of the free surface
  double radial_size_ratio = 0.35;       ///< free-surface radial panel size / azimuthal size
  double beach_start = 0.4;              ///< × free-surface radius: where the beach begins
  double beach_strength = 0.48;          ///< ν_max × √(a/g)
  double time_step = 0.125;              ///< × √(a/g)  (0.04 s for a = 1 m)
  double duration = 125.0;               ///< × √(a/g)  (40 s for a = 1 m)
  int filter_interval = 20;              ///< steps between two low-pass filters (0: none)
  BasisKind basis = BasisKind::bspline;  ///< bi-quadratic B-splines (the seed's basis) or constant panels

  void validate() const;
};

/// Quarter meshes and RadiationOptions of the settings (frequencies, dofs, density set by the caller).
struct HemisphereRadiationSetup {
  std::vector<Panel> body;
  std::vector<Panel> free_surface;
  RadiationOptions options;
};
[[nodiscard]] HemisphereRadiationSetup hemisphere_radiation_setup(const HemisphereRadiationSettings& settings,
                                                                  double gravity = core::kGravity);

/// Default frequencies: ka = 0.05, 0.10, …, 4.00 (80 values) as ω = √(ka·g/a).
[[nodiscard]] std::vector<double> default_hemisphere_frequencies(double radius,
                                                                 double gravity = core::kGravity);

}  // namespace hydroflex::rankine
