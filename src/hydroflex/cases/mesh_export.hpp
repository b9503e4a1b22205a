/// @file
/// `hydroflex mesh CASE.yaml -o DIR`: every mesh of a case as VTK XML unstructured grids (.vtu,
/// ASCII) for ParaView, with panel normals (into the hull, +z on the free surface) and areas, plus
/// the hydrostatics report:
///   full_hull.vtu          the hull up to the deck in the floating position (earth frame)
///   mean_wetted_hull.vtu   the structured mean wetted surface panels (cell data `patch`)
///   free_surface.vtu       the free-surface patches (cell data `patch`, `damping`)
///   sections.vtu           slamming section contours, keel → deck edge (point data: deadrise,
///                          flare, knuckle; the deck edge is the last point of each line)
///   hydrostatics.json      as `case: hydrostatics`
///   free_surface_report.csv  per patch: panels, aspect ratios, h_x range, F_h, largest stable Δt
/// Keys read (besides hull/condition/water, docs/user/hydrostatics.md): `mesh:`, `free_surface:`
/// and `sections:`; other top-level keys belong to the case kind and are not checked here.
///
/// A case of a Rankine kind (`case: radiation | diffraction | motions`) is read with that kind's
/// own keys and defaults (`panels:`, `free_surface:` as the run reads them), and the files hold
/// exactly the panels the run uses: mean_wetted_hull.vtu the half hull (or the quarter hemisphere)
/// after the waterline snap and the dropped degenerate faces, free_surface.vtu its free-surface
/// panels with the beach damping ν (1/s) per panel; plus full_hull.vtu and hydrostatics.json for
/// hulls.
#pragma once

#include <filesystem>

#include "hydroflex/core/run_summary.hpp"
#include "hydroflex/io/case_reader.hpp"

namespace hydroflex::cases {

/// Read the blocks, build the meshes and write them into out_dir (created if needed).
/// @throws core::InputError with every problem of the blocks read.
core::RunSummary export_meshes(io::CaseDocument& doc, const std::filesystem::path& out_dir);

}  // namespace hydroflex::cases
