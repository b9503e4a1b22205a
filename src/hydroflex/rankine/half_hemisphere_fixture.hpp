/// @file
/// Test fixture: the floating hemisphere a = 1 m as a half body (y ≥ 0) with a polar free surface,
/// the smallest ship-like body of the half-body path (images about y = 0 only).
#pragma once

#include <cmath>
#include <memory>
#include <vector>

#include "hydroflex/rankine/basis_flow.hpp"
#include "hydroflex/rankine/diffraction_solver.hpp"
#include "hydroflex/rankine/hemisphere_mesh.hpp"
#include "hydroflex/rankine/panel.hpp"

namespace hydroflex::rankine {

struct HalfBody {
  std::vector<Panel> body;
  std::vector<Panel> free_surface;
};

/// `azimuth` panels around the full circle (body and free surface), `polar` from the keel to the
/// waterline, the free surface out to `outer_radius` (m).
inline HalfBody half_hemisphere(int azimuth, int polar, double outer_radius) {
  HemisphereMeshOptions mesh;
  mesh.num_azimuth = azimuth;
  mesh.num_polar = polar;
  mesh.part = MeshPart::half;
  PolarFreeSurfaceOptions fs;
  fs.num_azimuth = azimuth;
  fs.outer_radius = outer_radius;
  fs.part = MeshPart::half;
  return {hemisphere_panels(mesh), polar_free_surface_panels(fs)};
}

/// A head-sea run of the half body at `speed` (m/s; 0: none): Δt 0.05 s, the wave ω = √g of
/// amplitude 0.01 m, the beach from `beach_start` to `beach_end` (m) of strength 2/s.
inline WaveRunOptions half_hemisphere_head_sea(double speed, const HalfBody& hull, double beach_start,
                                               double beach_end) {
  WaveRunOptions o;
  o.time_step = 0.05;
  o.amplitude = 0.01;
  o.heading = core::kPi;
  o.frequencies = {std::sqrt(core::kGravity)};
  o.fore_aft_symmetric = false;
  o.beach.start_radius = beach_start;
  o.beach.end_radius = beach_end;
  o.beach.strength = 2.0;
  if (speed > 0.0) {
    BasisFlowOptions basis;
    basis.speed = speed;
    o.basis_flow = std::make_shared<const BasisFlow>(
        hull.body, Symmetry{Parity::none, Parity::even, Parity::none}, basis);
  }
  return o;
}

}  // namespace hydroflex::rankine
