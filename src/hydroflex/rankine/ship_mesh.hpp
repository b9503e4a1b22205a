/// @file
/// The ship path's meshes for the half-body Rankine solvers: the mean wetted surface of a hull
/// panelled by section cuts (geometry/mean_wetted_surface.hpp), the free-surface patches around it
/// with their damping zone (geometry/free_surface_grid.hpp), both as half meshes (y ≥ 0, images about
/// y = 0 only), the free-surface stability estimate of the grid (at forward speed too, method.md
/// §3.3) and the default time step. Constant panels (the B-spline basis needs a single structured
/// grid per part). Lengths scale with the waterline length L, times with √(L/g).
#pragma once

#include <filesystem>
#include <vector>

#include "hydroflex/geometry/free_surface_grid.hpp"
#include "hydroflex/geometry/hull_mesh.hpp"
#include "hydroflex/geometry/mean_wetted_surface.hpp"
#include "hydroflex/rankine/basis_flow.hpp"
#include "hydroflex/rankine/radiation_solver.hpp"

namespace hydroflex::rankine {

struct ShipMeshSettings {
  geometry::MeanWettedSurfaceOptions hull;    ///< stations × girth of the half hull
  geometry::FreeSurfaceOptions free_surface;  ///< extents in ship lengths, panels, damping zone
  double beach_strength = 2.0;  ///< ν_max × √(L/g) at the outer boundary (ramped in by the zone profile)
  double time_step = 0.0;       ///< s; 0: 0.8 × the free-surface stability estimate, at most 0.04 √(L/g)
  double duration = 0.0;        ///< s; 0: 40 √(L/g)
  /// Time between two passes of the free-surface low-pass filter, s; 0: every 20 time steps. A
  /// period in seconds keeps the filter's dissipation per unit time when the time step changes.
  double filter_period = 0.0;
  /// Forward speed: `speed` (m/s) or, when ≥ 0, `froude_number` U/√(gL) with L the waterline length
  /// of the mean wetted hull (one of them; both 0 at zero speed).
  double speed = 0.0;
  double froude_number = -1.0;
  BasisFlowKind basis_flow = BasisFlowKind::double_body;
  /// Directory of the on-disk cache of the flow operators (flow_operator_cache.hpp; empty: none):
  /// runs of the same mesh read the LU and Dirichlet-to-Neumann matrix instead of forming them.
  std::filesystem::path cache_directory;
};

/// The meshes and free-surface settings of a ship (frequencies and dofs set by the caller).
struct ShipMesh {
  std::vector<Panel> body;          ///< half hull, y ≥ 0, normals into the hull
  std::vector<Panel> free_surface;  ///< half free surface, z = 0, normals +z
  RadiationOptions options;
  double waterline_length = 0.0;            ///< L, m
  double speed = 0.0;                       ///< U, m/s (resolved from the Froude number if given)
  double estimated_stable_time_step = 0.0;  ///< s, from the free-surface grid report (method.md §3.3)
  std::vector<geometry::FreeSurfacePatchReport> free_surface_report;
};

/// Rankine panels of a geometry mesh (same vertex order and normal convention), one per face;
/// faces with fewer than three distinct vertices or no area are dropped (`kept`, if given,
/// receives the face index of every panel). With `snap` > 0 (m), vertices within snap of z = 0
/// (10 snap of y = 0) are moved onto those planes, and a warped quadrilateral whose projection
/// onto its mean plane would rise above z = 0 (or cross y = 0) becomes two triangles.
[[nodiscard]] std::vector<Panel> rankine_panels(const geometry::HullMesh& mesh,
                                                std::vector<std::size_t>* kept = nullptr, double snap = 0.0);

/// Memory of one parity group's dense flow operators (bytes): the memory problem's LU over body and
/// free-surface unknowns, its Dirichlet-to-Neumann matrix on the free surface and the local
/// problem's LU on the body (8 bytes a number) — the part that grows as N², for `hydroflex check`.
[[nodiscard]] inline double flow_operator_bytes(std::size_t body_panels, std::size_t free_surface_panels) {
  const auto nb = static_cast<double>(body_panels);
  const auto nf = static_cast<double>(free_surface_panels);
  return 8.0 * ((nb + nf) * (nb + nf) + nf * nf + nb * nb);
}

/// `placed_hull`: earth frame, calm waterplane z = 0, port–starboard symmetric about y = 0.
/// Throws core::InputError when the hull does not cross the waterplane or is not symmetric.
[[nodiscard]] ShipMesh ship_mesh(const geometry::HullMesh& placed_hull, const ShipMeshSettings& settings,
                                 double gravity = core::kGravity);

}  // namespace hydroflex::rankine
