// The bad-input catalogue (issue #11, item 7): malformed case files and hull / table files of
// every kind and format, each run through the real CLI with its expected exit code and a fragment
// of the message the user must see. Every entry uses `hydroflex check` (which reads every
// referenced file as `run` does, without solving) or a `run` that fails before its solver starts,
// so the catalogue stays fast. The files are written at run time into a scratch folder.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "cli_runner.hpp"

namespace {

namespace fs = std::filesystem;
using hydroflex::testing::run_command;

/// One catalogue entry: the files of a scratch folder, the CLI arguments ({dir} is replaced by the
/// folder), the expected exit code and a fragment of the expected message.
struct BadInput {
  std::string name;
  std::map<std::string, std::string> files;  // file name → content ("@fifo" makes a FIFO)
  std::string arguments;
  int exit_code = 2;
  std::string fragment;
};

// ------------------------------------------------------------------------------------ hull texts

/// Box [0, 2] × [−0.5, 0.5] × [0, 1]: corners and its 6 quadrilateral faces.
const std::array<std::array<double, 3>, 8> kBoxCorners = {{{0, -0.5, 0},
                                                           {2, -0.5, 0},
                                                           {2, 0.5, 0},
                                                           {0, 0.5, 0},
                                                           {0, -0.5, 1},
                                                           {2, -0.5, 1},
                                                           {2, 0.5, 1},
                                                           {0, 0.5, 1}}};
const std::array<std::array<int, 4>, 6> kBoxFaces = {
    {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}}};

std::string point_text(int i) {
  const auto& p = kBoxCorners[static_cast<std::size_t>(i)];
  return std::to_string(p[0]) + " " + std::to_string(p[1]) + " " + std::to_string(p[2]);
}

std::string box_stl() {
  std::string s = "solid box\n";
  for (const auto& f : kBoxFaces)
    for (const auto& tri : {std::array<int, 3>{f[0], f[1], f[2]}, std::array<int, 3>{f[0], f[2], f[3]}}) {
      s += " facet normal 0 0 0\n  outer loop\n";
      for (int v : tri) s += "   vertex " + point_text(v) + "\n";
      s += "  endloop\n endfacet\n";
    }
  return s + "endsolid box\n";
}

/// Binary STL of `count` declared triangles with the given records (50 bytes each).
std::string binary_stl(std::uint32_t count, const std::vector<std::array<float, 9>>& triangles) {
  std::string s(80, ' ');
  s.append(reinterpret_cast<const char*>(&count), 4);  // NOLINT(*-reinterpret-cast)
  for (const auto& t : triangles) {
    const std::array<float, 3> normal{0, 0, 0};
    s.append(reinterpret_cast<const char*>(normal.data()), 12);  // NOLINT(*-reinterpret-cast)
    s.append(reinterpret_cast<const char*>(t.data()), 36);       // NOLINT(*-reinterpret-cast)
    s.append(2, '\0');
  }
  return s;
}

std::string box_vtk_points() {
  std::string s = "POINTS 8 float\n";
  for (int i = 0; i < 8; ++i) s += point_text(i) + "\n";
  return s;
}

std::string vtk_header(const std::string& dataset = "POLYDATA") {
  return "# vtk DataFile Version 3.0\nbox\nASCII\nDATASET " + dataset + "\n";
}

std::string box_polygons() {
  std::string s = "POLYGONS 6 30\n";
  for (const auto& f : kBoxFaces) {
    s += "4 " + std::to_string(f[0]) + " " + std::to_string(f[1]) + " " + std::to_string(f[2]) + " " +
         std::to_string(f[3]) + "\n";
  }
  return s;
}

std::string box_gdf(const std::string& npan = "6") {
  std::string s = "box\n1.0 9.81\n0 0\n" + npan + "\n";
  for (const auto& f : kBoxFaces) {
    for (int v : f) s += point_text(v) + " ";
    s += "\n";
  }
  return s;
}

std::string hst_coordinates() {
  std::string s = "COORDINATES\n";
  for (int i = 0; i < 8; ++i) s += std::to_string(i + 1) + " " + point_text(i) + "\n";
  return s + "ENDCOORDINATES\n";
}

std::string hst_panels(const std::string& extra = "") {
  std::string s = "PANEL TYPE 0\n";
  for (const auto& f : kBoxFaces) {
    s += std::to_string(f[0] + 1) + " " + std::to_string(f[1] + 1) + " " + std::to_string(f[2] + 1) + " " +
         std::to_string(f[3] + 1) + "\n";
  }
  return s + extra + "ENDPANEL\n";
}

/// Offsets of a box-like barge: x, y, z rows of three stations.
std::string barge_offsets() {
  std::string s = "x,y,z\n";
  for (const char* x : {"0", "1", "2"}) {
    s += std::string(x) + ",0,0\n";
    s += std::string(x) + ",0.5,0\n";
    s += std::string(x) + ",0.5,1\n";
  }
  return s;
}

std::string hull_case(const std::string& hull_file, const std::string& extra_hull = "") {
  return "case: hydrostatics\nhull: {file: " + hull_file + extra_hull + "}\ncondition: {draft: 0.5}\n";
}

// ------------------------------------------------------------------------------------ case texts

const char* const kWedge =
    "case: water_entry\nsection: {shape: wedge, deadrise_deg: 30, half_breadth: 0.5}\n"
    "motion: {type: constant_velocity, velocity: 1.0, duration: 0.05}\n";
const char* const kHemisphere = "body: {shape: hemisphere, radius: 1.0}\n";
const char* const kBeam =
    "case: beam_modes\nbeam:\n  length: 10.0\n  elements: 40\n  ends: free\n"
    "  sections: [{x: 0.0, mass_per_length: 100.0, bending_stiffness_vertical: 1.0e6,\n"
    "              shear_stiffness_vertical: 1.0e8, rotary_inertia_vertical: 0.5}]\n";

std::string repeated(const std::string& text, int times) {
  std::string out;
  for (int i = 0; i < times; ++i) out += text;
  return out;
}

/// Aliases that would expand to 10⁹ values ("billion laughs").
std::string alias_bomb() {
  std::string s = "case: water_entry\na0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i < 9; ++i) {
    s += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
    for (int k = 0; k < 10; ++k) s += std::string(k > 0 ? ", " : "") + "*a" + std::to_string(i - 1);
    s += "]\n";
  }
  return s;
}

std::vector<BadInput> catalogue() {
  const std::string check_case = "check {dir}/case.yaml";
  std::vector<BadInput> c;
  auto hull = [&](const std::string& name, const std::string& file, const std::string& content,
                  const std::string& fragment) {
    c.push_back({name, {{file, content}, {"case.yaml", hull_case(file)}}, check_case, 2, fragment});
  };
  auto yaml = [&](const std::string& name, const std::string& text, const std::string& fragment,
                  int exit_code = 2) {
    c.push_back({name, {{"case.yaml", text}}, check_case, exit_code, fragment});
  };

  // --- files that are not regular files, missing, empty or of unknown format
  c.push_back({"case_file_missing", {}, check_case, 2, "case file not found"});
  c.push_back({"case_file_is_a_directory",
               {{"case.yaml/x", "case: water_entry\n"}},
               check_case,
               2,
               "found a directory"});
  c.push_back({"case_file_is_dev_zero", {}, "check /dev/zero", 2, "found a character device"});
  c.push_back({"case_file_is_a_fifo", {{"case.yaml", "@fifo"}}, check_case, 2, "found a FIFO"});
  c.push_back(
      {"hull_file_missing", {{"case.yaml", hull_case("nothing.stl")}}, check_case, 2, "file not found"});
  c.push_back({"hull_file_is_dev_zero",
               {{"case.yaml", hull_case("/dev/zero", ", format: stl")}},
               check_case,
               2,
               "not a regular file"});
  c.push_back({"hull_file_is_a_fifo",
               {{"hull.stl", "@fifo"}, {"case.yaml", hull_case("hull.stl")}},
               check_case,
               2,
               "not a regular file"});
  c.push_back({"hull_file_is_a_directory",
               {{"hull.stl/x", "solid\n"}, {"case.yaml", hull_case("hull.stl")}},
               check_case,
               2,
               "a directory"});
  hull("hull_unknown_extension", "hull.xyz", box_stl(), "cannot tell the hull format from the extension");
  hull("stl_empty_file", "hull.stl", "", "not an STL file");

  // --- gzip
  c.push_back({"gzip_trailer_claims_4_GiB",
               {{"plain.stl", box_stl()}, {"case.yaml", hull_case("hull.stl.gz")}},
               "@gzip-fake-trailer " + check_case,
               2,
               "gzip data"});
  c.push_back({"gzip_truncated",
               {{"plain.stl", box_stl()}, {"case.yaml", hull_case("hull.stl.gz")}},
               "@gzip-truncate " + check_case,
               2,
               "truncated gzip data"});
  hull("gzip_corrupt", "hull.stl.gz",
       std::string("\x1f\x8b\x08\x00\x00\x00\x00\x00\x00\x03garbage garbage", 26), "gzip data");

  // --- STL
  {
    std::string four = box_stl();
    four.insert(four.find("  endloop"), "   vertex 1 1 1\n");
    hull("stl_facet_with_4_vertices", "hull.stl", four, "a facet needs 3 vertices");
    // The box with the first vertex's x coordinate ("0.000000") replaced.
    const auto with_first_x = [](const std::string& x) {
      std::string text = box_stl();
      text.replace(text.find("vertex ") + 7, 8, x);
      return text;
    };
    hull("stl_vertex_not_a_number", "hull.stl", with_first_x("abc"), "expected a number for vertex x");
    hull("stl_vertex_nan", "hull.stl", with_first_x("nan"), "expected a number for vertex x, found 'nan'");
    hull("stl_vertex_overflows", "hull.stl", with_first_x("1e400"),
         "expected a number for vertex x, found '1e400'");
    hull("stl_coordinate_beyond_limit", "hull.stl", with_first_x("1e12"), "magnitude at most 1e9");
    const std::string cut = box_stl().substr(0, box_stl().find("  endloop"));
    hull("stl_ends_inside_a_facet", "hull.stl", cut, "file ends inside a facet");
    hull("stl_unexpected_keyword", "hull.stl", "solid x\n facet normal 0 0 1\n  outer loop\n  wobble\n",
         "unexpected STL line '  wobble'");
    hull("stl_binary_count_mismatch", "hull.stl", binary_stl(5, {{0, 0, 0, 1, 0, 0, 0, 1, 0}}),
         "not an STL file");
    hull("stl_binary_nan_vertex", "hull.stl",
         binary_stl(1, {{0, 0, 0, 1, 0, 0, 0, std::numeric_limits<float>::quiet_NaN(), 0}}),
         "non-finite vertex");
    hull("stl_binary_degenerate_only", "hull.stl", binary_stl(1, {{0, 0, 0, 0, 0, 0, 1, 1, 1}}),
         "holds no panels");
  }

  // --- GDF
  hull("gdf_npan_1e12", "hull.gdf", box_gdf("1000000000000"), "expected NPAN in [1, 10000000]");
  hull("gdf_npan_negative", "hull.gdf", box_gdf("-1"), "expected NPAN in [1, 10000000], found -1");
  hull("gdf_npan_beyond_data", "hull.gdf", box_gdf("500"),
       "expected 500 panels of 4 vertices, the file ends after 6");
  hull("gdf_fewer_panels_than_npan", "hull.gdf", box_gdf("7"), "the file ends after 6 panels");
  hull("gdf_ends_before_isx", "hull.gdf", "box\n1.0 9.81\n", "file ends before the ISX ISY line");
  // Found by fuzz_gdf: a coordinate of −5.5·10²² overflowed the vertex-merging grid (UBSan).
  hull("gdf_coordinate_beyond_limit_before_merging", "hull.gdf",
       std::string(box_gdf()).replace(box_gdf().rfind("2.000000"), 8, "-55555555555555555555550.5"),
       "magnitude at most 1e9");
  hull("gdf_ulen_not_a_number", "hull.gdf", "box\nx 9.81\n0 0\n1\n", "expected a number for ULEN");
  {
    std::string word = box_gdf();
    word.replace(word.rfind('\n', word.size() - 2) + 1, 1, "q");
    hull("gdf_vertex_not_a_number", "hull.gdf", word, "expected a number for a vertex coordinate");
  }

  // --- HST
  hull("hst_unknown_node", "hull.hst", hst_coordinates() + hst_panels("1 2 3 99\n"),
       "panel refers to node 99, not in COORDINATES");
  hull("hst_node_defined_twice", "hull.hst", "COORDINATES\n1 0 0 0\n1 1 0 0\nENDCOORDINATES\n",
       "node id 1 defined twice");
  hull("hst_missing_endpanel", "hull.hst", hst_coordinates() + "PANEL TYPE 0\n1 2 3 4\n",
       "file ends inside a block");
  hull("hst_panel_type_2", "hull.hst", hst_coordinates() + "PANEL TYPE 2\nENDPANEL\n",
       "PANEL TYPE 2 is not supported");
  hull("hst_panels_before_coordinates", "hull.hst", hst_panels(), "PANEL block before COORDINATES");
  hull("hst_short_coordinate_line", "hull.hst", "COORDINATES\n1 0 0\nENDCOORDINATES\n",
       "expected 'id x y z' in COORDINATES");
  hull("hst_node_id_not_integer", "hull.hst", "COORDINATES\n1.5 0 0 0\nENDCOORDINATES\n",
       "expected an integer for the node id");

  // --- VTK
  hull("vtk_not_vtk", "hull.vtk", "hello\n", "not a legacy VTK file");
  hull("vtk_binary", "hull.vtk", "# vtk DataFile Version 3.0\nbox\nBINARY\n", "only ASCII legacy VTK");
  hull("vtk_points_1e12", "hull.vtk", vtk_header() + "POINTS 1000000000000 float\n0 0 0\n",
       "expected the POINTS count in [1, 10000000]");
  hull("vtk_points_beyond_data", "hull.vtk", vtk_header() + "POINTS 1000 float\n0 0 0\n",
       "file ends while reading POINTS (3 of 3000 values)");
  hull("vtk_cell_of_size_minus_1", "hull.vtk", vtk_header() + box_vtk_points() + "POLYGONS 1 4\n-1 0 1 2\n",
       "expected POLYGONS values in [0, 50000000], found -1");
  hull("vtk_cell_refers_to_missing_point", "hull.vtk",
       vtk_header() + box_vtk_points() + "POLYGONS 1 4\n3 0 1 99\n", "refers to point 99 of 8");
  hull("vtk_cell_types_shorter_than_cells", "hull.vtk",
       vtk_header("UNSTRUCTURED_GRID") + box_vtk_points() + "CELLS 2 8\n3 0 1 2\n3 0 2 3\nCELL_TYPES 1\n5\n",
       "expected as many CELL_TYPES as cells (2), found 1");
  hull("vtk_polydata_cell_types_shorter", "hull.vtk",
       vtk_header() + box_vtk_points() + box_polygons() + "CELL_TYPES 1\n9\n", "expected as many CELL_TYPES");
  hull("vtk_unstructured_without_cell_types", "hull.vtk",
       vtk_header("UNSTRUCTURED_GRID") + box_vtk_points() + "CELLS 1 4\n3 0 1 2\n",
       "expected as many CELL_TYPES as cells (1), found 0");
  hull("vtk_cell_type_tetra", "hull.vtk",
       vtk_header("UNSTRUCTURED_GRID") + box_vtk_points() + "CELLS 1 5\n4 0 1 2 4\nCELL_TYPES 1\n10\n",
       "has VTK type 10");
  hull("vtk_cell_with_5_vertices", "hull.vtk",
       vtk_header() + box_vtk_points() + "POLYGONS 1 6\n5 0 1 2 3 4\n", "has 5 vertices (3 or 4 expected)");
  hull("vtk_list_size_inconsistent", "hull.vtk",
       vtk_header() + box_vtk_points() + "POLYGONS 1 6\n3 0 1 2 3 4\n", "cells use 4 values");
  hull("vtk_cell_runs_past_the_list", "hull.vtk", vtk_header() + box_vtk_points() + "POLYGONS 1 4\n9 0 1 2\n",
       "runs past the end of the list");
  hull("vtk_cell_id_not_integer", "hull.vtk", vtk_header() + box_vtk_points() + "POLYGONS 1 4\n3 0 1 2.5\n",
       "expected an integer for POLYGONS, found '2.5'");
  hull("vtk_dataset_structured_points", "hull.vtk", vtk_header("STRUCTURED_POINTS"),
       "DATASET STRUCTURED_POINTS is not supported");
  hull("vtk_no_cells", "hull.vtk", vtk_header() + box_vtk_points(), "no POLYGONS or CELLS section");
  hull("vtk_lines", "hull.vtk", vtk_header() + box_vtk_points() + "LINES 1 3\n2 0 1\n",
       "LINES are not supported");
  hull("vtk_file_ends_in_points", "hull.vtk",
       vtk_header() + "POINTS 2 float\n0.000 0.000 0.000 1.000 1.000\n",
       "file ends while reading POINTS (5 of 6 values)");

  // --- offsets
  hull("offsets_station_points_coincide", "hull.csv", barge_offsets() + "3,0,0\n3,0,0\n3,0,0\n",
       "found all its points at one place (zero girth)");
  hull("offsets_negative_half_breadth", "hull.csv", "x,y,z\n0,0,0\n0,-1,1\n", "half-breadth must be ≥ 0");
  hull("offsets_single_station", "hull.csv", "x,y,z\n0,0,0\n0,1,1\n", "at least 2 stations");
  hull("offsets_station_with_one_point", "hull.csv", barge_offsets() + "3,0.5,0.5\n", "fewer than 2 points");
  hull("offsets_wrong_column_count", "hull.csv", "x,y,z\n0,0,0\n1,2\n", "expected 3 values (x, y, z)");
  hull("offsets_not_a_number", "hull.csv", "x,y,z\n0,0,0\n0,zero,1\n",
       "expected a number for the half-breadth");
  hull("offsets_section_with_two_x", "hull.csv", "s,x,y,z\n1,0,0,0\n1,5,1,1\n", "has two x values");
  hull("offsets_coordinate_beyond_limit", "hull.csv", "x,y,z\n0,0,0\n0,1,1e10\n", "magnitude at most 1e9");

  // --- hull block and condition: `check` reads the hull and checks the draft against it
  c.push_back({"hydrostatics_draft_beyond_hull_depth",
               {{"hull.stl", box_stl()},
                {"case.yaml", "case: hydrostatics\nhull: {file: hull.stl}\ncondition: {draft: 3.0}\n"}},
               check_case,
               2,
               "is beyond the depth of the hull"});
  yaml("hydrostatics_negative_draft", "case: hydrostatics\nhull: {wigley: {}}\ncondition: {draft: -1}\n",
       "condition.draft: value out of range");
  yaml("hydrostatics_draft_and_mass",
       "case: hydrostatics\nhull: {wigley: {}}\ncondition: {draft: 0.05, mass: 3}\n", "not both");

  // --- YAML structure
  yaml("yaml_duplicate_top_level_key", std::string(kWedge) + "case: radiation\n", "duplicate key 'case'");
  yaml("yaml_duplicate_nested_key",
       "case: water_entry\nsection: {shape: wedge, deadrise_deg: 30, deadrise_deg: 20, half_breadth: 0.5}\n"
       "motion: {type: constant_velocity, velocity: 1.0, duration: 0.05}\n",
       "section.deadrise_deg: duplicate key 'deadrise_deg'");
  yaml("yaml_malformed", "case: [water_entry\n", "malformed YAML");
  yaml("yaml_nested_too_deep", "case: " + repeated("[", 5000) + repeated("]", 5000) + "\n", "malformed YAML");
  yaml("yaml_empty_file", "", "expected a mapping of keys");
  yaml("yaml_top_level_list", "- case: water_entry\n", "expected a mapping of keys");
  yaml("yaml_alias_bomb", alias_bomb(), "(aliases expanded)");
  yaml("yaml_unknown_case_kind", "case: wave_entry\n", "did you mean 'water_entry'");

  // --- water_entry
  yaml("water_entry_time_step_beyond_duration",
       std::string(kWedge).replace(std::string(kWedge).find("duration: 0.05"), 14,
                                   "duration: 0.05, time_step: 0.1"),
       "motion.time_step: expected a time step no larger than the duration");
  yaml("water_entry_1e12_steps",
       std::string(kWedge).replace(std::string(kWedge).find("duration: 0.05"), 14,
                                   "duration: 1.0e6, time_step: 1.0e-6"),
       "expected at most 1e+09 steps");
  yaml("water_entry_deadrise_out_of_range",
       "case: water_entry\nsection: {shape: wedge, deadrise_deg: 95, half_breadth: 0.5}\n"
       "motion: {type: constant_velocity, velocity: 1.0, duration: 0.05}\n",
       "section.deadrise_deg: value out of range");
  yaml("water_entry_unknown_key", std::string(kWedge) + "sensorz: []\n", "unknown key 'sensorz'");
  yaml("water_entry_velocity_not_a_number",
       "case: water_entry\nsection: {shape: wedge, deadrise_deg: 30, half_breadth: 0.5}\n"
       "motion: {type: constant_velocity, velocity: fast, duration: 0.05}\n",
       "motion.velocity: wrong type");
  yaml("water_entry_free_fall_drop_and_velocity",
       "case: water_entry\nsection: {shape: wedge, deadrise_deg: 30, half_breadth: 0.5}\n"
       "motion: {type: free_fall, drop_height: 0.5, entry_velocity: 3, mass_per_length: 100, duration: "
       "0.05}\n",
       "give drop_height or entry_velocity, not both");
  const std::string prescribed =
      "case: water_entry\nsection: {shape: wedge, deadrise_deg: 30, half_breadth: 0.5}\n"
      "motion: {type: prescribed, quantity: penetration, file: motion.csv}\n";
  c.push_back(
      {"water_entry_motion_file_missing", {{"case.yaml", prescribed}}, check_case, 2, "file not found"});
  c.push_back({"water_entry_motion_time_not_increasing",
               {{"case.yaml", prescribed}, {"motion.csv", "t,h\n0,0\n0.01,0.001\n0.005,0.002\n"}},
               check_case,
               2,
               "must increase strictly"});
  c.push_back({"water_entry_motion_file_not_numbers",
               {{"case.yaml", prescribed}, {"motion.csv", "t,h\n0,0\n0.01,abc\n"}},
               check_case,
               2,
               "expected two numbers"});
  c.push_back({"water_entry_motion_file_is_a_fifo",
               {{"case.yaml", prescribed}, {"motion.csv", "@fifo"}},
               check_case,
               2,
               "not a regular file"});

  // --- radiation, diffraction, motions (the built-in hemisphere)
  c.push_back(
      {"cache_directory_is_a_file",
       {{"cache_file", "not a folder\n"},
        {"case.yaml",
         "case: radiation\nhull: {wigley: {}}\ncondition: {draft: 0.05}\ncache_directory: cache_file\n"}},
       check_case,
       2,
       "expected a folder (created when missing), found the file"});
  yaml("radiation_empty_frequencies", "case: radiation\n" + std::string(kHemisphere) + "frequencies: []\n",
       "frequencies: expected a list of at least 1 number(s), found 0");
  yaml("radiation_time_step_beyond_duration",
       "case: radiation\n" + std::string(kHemisphere) + "time: {time_step: 5.0, duration: 1.0}\n",
       "time.time_step: expected a time step no larger than the duration");
  yaml("radiation_negative_radius", "case: radiation\nbody: {shape: hemisphere, radius: -1.0}\n",
       "body.radius: value out of range");
  yaml("radiation_unknown_dof", "case: radiation\n" + std::string(kHemisphere) + "dofs: [surge, bounce]\n",
       "bounce");
  yaml("radiation_hull_empty_frequencies",
       "case: radiation\nhull: {wigley: {}}\ncondition: {draft: 0.0625}\nfrequencies: []\n",
       "frequencies: expected a list of at least 1 number(s), found 0");
  yaml("diffraction_empty_frequencies",
       "case: diffraction\n" + std::string(kHemisphere) + "waves: {frequencies: []}\n",
       "waves.frequencies: expected a list of at least 1 number(s), found 0");
  yaml("diffraction_ka_and_frequencies",
       "case: diffraction\n" + std::string(kHemisphere) + "waves: {frequencies: [1.0], ka: [0.5]}\n",
       "found both");
  yaml("motions_decay_larger_than_the_body",
       "case: motions\n" + std::string(kHemisphere) + "dofs: [heave]\ndecay: {dof: heave, initial: 5.0}\n",
       "decay.initial: value out of range: expected |initial| < 1 m (the body radius), found 5");
  yaml("motions_decay_dof_not_listed",
       "case: motions\n" + std::string(kHemisphere) + "dofs: [heave]\ndecay: {dof: surge, initial: 0.05}\n",
       "expected one of the listed `dofs`");
  yaml(
      "motions_decay_and_waves",
      "case: motions\n" + std::string(kHemisphere) + "decay: {dof: heave, initial: 0.05}\nwaves: {ka: [1]}\n",
      "expected either `decay` or `waves`, found both");
  yaml("diffraction_sea_without_duration",
       "case: diffraction\n" + std::string(kHemisphere) + "waves: {spectrum: jonswap, hs: 0.02, tp: 3.0}\n",
       "time: an irregular sea needs `time.duration`");
  yaml("motions_sea_peak_wave_unresolved",
       "case: motions\n" + std::string(kHemisphere) +
           "dofs: [heave]\nwaves: {spectrum: jonswap, hs: 0.02, tp: 0.8}\ntime: {duration: 10}\n",
       "waves.tp: the peak wave (Tp = 0.8 s)");

  // --- beam_modes
  c.push_back({"beam_point_mass_file_missing_column",
               {{"case.yaml", std::string(kBeam) + "  point_masses_file: masses.csv\n"},
                {"masses.csv", "segment,mass_kg,x_cog_m\nA,10,1\n"}},
               check_case,
               2,
               "the header has no column 'z_cog_m'"});
  c.push_back({"beam_point_mass_not_a_number",
               {{"case.yaml", std::string(kBeam) + "  point_masses_file: masses.csv\n"},
                {"masses.csv", "segment,mass_kg,x_cog_m,z_cog_m\nA,10,1x,0\n"}},
               check_case,
               2,
               "column 'x_cog_m' is not a number: '1x'"});
  c.push_back({"beam_point_mass_file_is_a_directory",
               {{"case.yaml", std::string(kBeam) + "  point_masses_file: masses\n"}, {"masses/x", ""}},
               check_case,
               2,
               "not a regular file"});
  yaml("beam_zero_elements",
       std::string(kBeam).replace(std::string(kBeam).find("elements: 40"), 12, "elements: 0"),
       "beam.elements: value out of range");

  // --- a real numerical failure (exit 3), found within the first step
  c.push_back({"water_entry_free_fall_body_thrown_above_its_drop_height",
               {{"case.yaml",
                 "case: water_entry\nsection: {shape: wedge, deadrise_deg: 30, half_breadth: 0.25}\n"
                 "motion: {type: free_fall, drop_height: 0.5, mass_per_length: 1.0e-6, duration: 0.04, "
                 "time_step: 2.0e-4}\n"}},
               "run {dir}/case.yaml -q -o {dir}/out",
               3,
               "thrown above its drop height"});

  // --- command line and output folder
  c.push_back({"threads_negative",
               {{"case.yaml", kWedge}},
               "run {dir}/case.yaml --threads -3 -o {dir}/out",
               2,
               "--threads"});
  c.push_back({"output_folder_under_a_file",
               {{"case.yaml", kWedge}, {"blocker", "a file, not a folder"}},
               "run {dir}/case.yaml -o {dir}/blocker/out",
               2,
               "cannot create the output directory"});
  return c;
}

/// gtest prints a failing entry by its name (not as bytes).
void PrintTo(const BadInput& entry, std::ostream* out) { *out << entry.name; }

class BadInputCatalogue : public ::testing::TestWithParam<BadInput> {};

std::string replace_all(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

/// Gzip `plain` (with the system's gzip) into `gz`; then, for the trailer case, claim 4 GiB − 1
/// decompressed bytes, or for the truncated case cut the compressed stream in half.
void make_gzip(const fs::path& plain, const fs::path& gz, const std::string& how) {
  ASSERT_EQ(std::system(("gzip -c " + plain.string() + " > " + gz.string()).c_str()), 0);
  std::ifstream in(gz, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  if (how == "fake-trailer") {
    for (std::size_t k = bytes.size() - 4; k < bytes.size(); ++k) bytes[k] = '\xff';
  } else {
    bytes.resize(bytes.size() / 2);
  }
  std::ofstream(gz, std::ios::binary) << bytes;
}

TEST_P(BadInputCatalogue, ExitCodeAndMessage) {
  const BadInput& entry = GetParam();
  const fs::path dir =
      fs::temp_directory_path() / ("hydroflex_bad_inputs_" + std::to_string(::getpid())) / entry.name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const auto& [name, content] : entry.files) {
    const fs::path path = dir / name;
    fs::create_directories(path.parent_path());
    if (content == "@fifo") {
      ASSERT_EQ(::mkfifo(path.c_str(), 0600), 0) << path;
    } else {
      std::ofstream(path, std::ios::binary) << content;
    }
  }
  std::string arguments = entry.arguments;
  for (const char* how : {"fake-trailer", "truncate"}) {
    const std::string tag = std::string("@gzip-") + how + " ";
    if (arguments.starts_with(tag)) {
      make_gzip(dir / "plain.stl", dir / "hull.stl.gz", how);
      arguments = arguments.substr(tag.size());
    }
  }
  const auto r =
      run_command(std::string(HYDROFLEX_CLI) + " " + replace_all(arguments, "{dir}", dir.string()));
  EXPECT_EQ(r.exit_code, entry.exit_code) << r.output;
  EXPECT_NE(r.output.find(entry.fragment), std::string::npos) << "expected '" << entry.fragment << "' in:\n"
                                                              << r.output;
  EXPECT_EQ(r.output.find("internal error"), std::string::npos) << r.output;
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Catalogue, BadInputCatalogue, ::testing::ValuesIn(catalogue()),
                         [](const ::testing::TestParamInfo<BadInput>& entry) { return entry.param.name; });

TEST(BadInputCatalogueSize, HoldsAtLeastSixtyEntries) { EXPECT_GE(catalogue().size(), 60U); }

}  // namespace
