/// @file
/// Low-pass filter of free-surface fields on a structured grid (Kring 1994 §3.1.4; method.md §3.3):
/// the 7-point stencil (1, −6, 15, 44, 15, −6, 1)/64, response 1 − sin⁶(kh/2), applied in each grid
/// direction. It passes 0.875 of a wave 4 panels long and 0.959 at 5 panels, and removes the 2h
/// saw-tooth. Near the ends of a grid line the stencil shrinks to the 5-point (−1, 4, 10, 4, −1)/16
/// and 3-point (1, 2, 1)/4 filters of the same family (responses 1 − sin⁴, 1 − sin²); the end
/// panels themselves are not filtered. Across a symmetry plane the line is continued by its mirror
/// image with the field's parity, so the full stencil applies there.
#pragma once

#include <vector>

#include "hydroflex/core/constants.hpp"
#include "hydroflex/rankine/symmetry.hpp"

namespace hydroflex::rankine {

/// A grid of rings × sectors stored ring by ring (index = ring·num_sectors + sector), as
/// polar_free_surface_panels() builds it. Parities give the mirror continuation at the first and
/// last sector (none: open end, like the radial direction).
struct StructuredGrid {
  int num_rings = 0;
  int num_sectors = 0;
  Parity first_sector_mirror = Parity::none;  ///< e.g. plane y = 0 for a quarter grid
  Parity last_sector_mirror = Parity::none;   ///< e.g. plane x = 0 for a quarter grid
  bool periodic_sectors = false;              ///< full circle
};

/// Filters `field` in place in both grid directions.
void low_pass_filter(const StructuredGrid& grid, core::VectorX& field);

/// One structured block of a free surface made of several (the patches around a ship): panels
/// first … first + rings·sectors − 1 of the field, laid out as StructuredGrid says.
struct FilterPatch {
  Eigen::Index first = 0;
  StructuredGrid grid;
};

/// Filters each patch of `field` in place (patch ends are open ends of the stencil).
void low_pass_filter(const std::vector<FilterPatch>& patches, core::VectorX& field);

}  // namespace hydroflex::rankine
