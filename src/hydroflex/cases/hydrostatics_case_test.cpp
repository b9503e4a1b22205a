// End-to-end tests of `case: hydrostatics`: case text → prepare → run → hydrostatics.json, and the
// bad-input messages (file, line, key).
#include "hydroflex/cases/hydrostatics_case.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "hydroflex/cases/case_kind.hpp"
#include "hydroflex/cases/mesh_export.hpp"
#include "hydroflex/core/error.hpp"
#include "hydroflex/core/shared_data_skip.hpp"

namespace hydroflex::cases {
namespace {

namespace fs = std::filesystem;
const fs::path kOut = fs::path(HYDROFLEX_TEST_BINARY_DIR) / "hydrostatics_case_test_out";
const std::string kDtc = "/usr/share/doc/openfoam-examples/examples/resources/geometry/DTC-scaled.stl.gz";
const std::string kShared = HYDROFLEX_SHARED_DIR;

/// Prepare and run a document into kOut/name; returns hydrostatics.json.
std::string run_document(io::CaseDocument& doc, const std::string& name) {
  auto prepared = prepare_case(doc);
  const fs::path dir = kOut / name;
  fs::create_directories(dir);
  RunContext context;
  context.output_directory = dir;
  (void)prepared->run(context);
  std::ifstream in(dir / "hydrostatics.json");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string run_case(const std::string& text, const std::string& name) {
  auto doc = io::CaseDocument::parse(text, name + ".yaml", kOut);
  return run_document(doc, name);
}

double json_number(const std::string& json, const std::string& key) {
  const auto pos = json.find("\"" + key + "\": ");
  if (pos == std::string::npos) return std::nan("");
  return std::stod(json.substr(pos + key.size() + 4));
}

std::string input_error(const std::string& text) {
  try {
    auto doc = io::CaseDocument::parse(text, "bad.yaml", kOut);
    auto prepared = prepare_case(doc);
    fs::create_directories(kOut / "bad");
    RunContext context;
    context.output_directory = kOut / "bad";
    (void)prepared->run(context);
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

// A box written as an offsets table: 2 stations, rectangle 1 m half-breadth... exact integrals.
fs::path box_offsets() {
  fs::create_directories(kOut);
  const fs::path path = kOut / "box.csv";
  std::ofstream(path) << "section,x,y,z\n1,0,0.5,1\n1,0,0.5,0\n1,0,0,0\n2,4,0.5,1\n2,4,0.5,0\n2,4,0,0\n";
  return path;
}

TEST(HydrostaticsCase, BoxFromOffsetsWritesExactlyTheIssueKeys) {
  const std::string json = run_case("case: hydrostatics\nhull: {file: " + box_offsets().string() +
                                        "}\ncondition: {draft: 0.25, vcg: 0.5}\nwater: {density: 1000.0}\n",
                                    "box");
  // Box L 4, B 1, T 0.25 (flat faces: exact to round-off, 1e-9 allows the 12-digit JSON).
  EXPECT_NEAR(json_number(json, "displaced_volume"), 1.0, 1e-9);
  EXPECT_NEAR(json_number(json, "displacement_mass"), 1000.0, 1e-6);
  EXPECT_NEAR(json_number(json, "wetted_area"), 4.0 + 2 * 4 * 0.25 + 2 * 0.25, 1e-9);
  EXPECT_NEAR(json_number(json, "waterplane_area"), 4.0, 1e-9);
  EXPECT_NEAR(json_number(json, "lcb"), 2.0, 1e-9);    // file frame: x from the first station
  EXPECT_NEAR(json_number(json, "vcb"), 0.125, 1e-9);  // file frame: z from the base
  EXPECT_NEAR(json_number(json, "lcf"), 2.0, 1e-9);
  EXPECT_NEAR(json_number(json, "bm_t"), 1.0 / (12 * 0.25), 1e-9);
  EXPECT_NEAR(json_number(json, "bm_l"), 16.0 / (12 * 0.25), 1e-9);
  EXPECT_NEAR(json_number(json, "gm_t"), 0.125 + 1.0 / 3.0 - 0.5, 1e-9);
  for (const char* key : {"c33", "c35", "c55", "gm_l", "c44"})
    EXPECT_FALSE(std::isnan(json_number(json, key))) << key;
  EXPECT_EQ(json.find("equilibrium"), std::string::npos);
}

TEST(HydrostaticsCase, MassGivesTheEquilibrium) {
  const std::string json =
      run_case("case: hydrostatics\nhull: {file: " + box_offsets().string() +
                   "}\ncondition: {mass: 1200.0, lcg: 2.0, vcg: 0.4}\nwater: {density: 1000.0}\n",
               "box_mass");
  // Level box: draft m/(ρ L B) = 0.3 m.
  EXPECT_NEAR(json_number(json, "displaced_volume"), 1.2, 1e-7);
  EXPECT_NE(json.find("\"converged\": true"), std::string::npos) << json;
  EXPECT_NEAR(json_number(json, "draft"), 0.3, 1e-7);
  EXPECT_NEAR(json_number(json, "trim_deg"), 0.0, 1e-6);
}

TEST(HydrostaticsCase, DtcExampleAtDesignDraught) {
  const std::string json =
      run_case("case: hydrostatics\nhull: {file: " + kDtc +
                   ", format: stl, scale: 1.0}\ncondition: {draft: 0.244, trim_deg: 0.0}\n"
                   "water: {density: 1000.0}\n",
               "dtc");
  // references.md §7 (R): ∇ = 173 467 m³ / 59.407³ (1 %, a recalled value).
  EXPECT_NEAR(json_number(json, "displaced_volume") / (173467.0 / std::pow(59.407, 3)), 1.0, 0.01);
}

TEST(HydrostaticsCase, BadInputIsReportedWithFileLineAndKey) {
  const std::string box = box_offsets().string();
  EXPECT_NE(
      input_error("case: hydrostatics\nhull: {file: missing.stl}\ncondition: {draft: 1}\n").find("hull.file"),
      std::string::npos);
  EXPECT_NE(input_error("case: hydrostatics\nhull: {file: " + box + ", format: obj}\ncondition: {draft: 1}\n")
                .find("hull.format"),
            std::string::npos);
  const std::string both =
      input_error("case: hydrostatics\nhull: {file: " + box + "}\ncondition: {draft: 0.2, mass: 3}\n");
  EXPECT_NE(both.find("bad.yaml:3"), std::string::npos) << both;
  EXPECT_NE(both.find("not both"), std::string::npos) << both;
  const std::string deep =
      input_error("case: hydrostatics\nhull: {file: " + box + "}\ncondition: {draft: 1.5}\n");
  EXPECT_NE(deep.find("bad.yaml:3: condition.draft: draft 1.5 m is beyond the depth"), std::string::npos)
      << deep;
  const std::string above =
      input_error("case: hydrostatics\nhull: {file: " + box + "}\ncondition: {draft: 0.5, base_z: -1.0}\n");
  EXPECT_NE(above.find("the hull is above the water"), std::string::npos) << above;
  const std::string sinks = input_error("case: hydrostatics\nhull: {file: " + box +
                                        "}\ncondition: {mass: 5000, lcg: 2, vcg: 0.4}\n");
  EXPECT_NE(sinks.find("it sinks"), std::string::npos) << sinks;
  const std::string typo =
      input_error("case: hydrostatics\nhull: {file: " + box + ", scael: 2}\ncondition: {draft: 0.2}\n");
  EXPECT_NE(typo.find("did you mean 'scale'"), std::string::npos) << typo;
  const fs::path bad_csv = kOut / "bad_offsets.csv";
  std::ofstream(bad_csv) << "section,x,y,z\n1,0,0.5,1\n1,0,oops,0\n";
  const std::string malformed =
      input_error("case: hydrostatics\nhull: {file: " + bad_csv.string() + "}\ncondition: {draft: 0.2}\n");
  EXPECT_NE(malformed.find("bad_offsets.csv:3"), std::string::npos) << malformed;
}

TEST(HydrostaticsCase, AnalyticWigleyHull) {
  const std::string json = run_case(
      "case: hydrostatics\nhull: {wigley: {form: classic, length: 1.0, beam: 0.1, draft: 0.0625, stations: "
      "64, "
      "rows: 16}}\ncondition: {draft: 0.0625}\nwater: {density: 1000.0}\n",
      "wigley");
  // 4LBT/9; 64 cosine-spaced stations × 16 rows: O(h²) with the mid-ship spacing π/2 × uniform,
  // about 2.5 × the 0.12 % of the uniform 64 × 16 mesh: 0.5 %.
  EXPECT_NEAR(json_number(json, "displaced_volume") / (4.0 * 0.1 * 0.0625 / 9.0), 1.0, 5e-3);
  EXPECT_NEAR(json_number(json, "vcb"), -3.0 * 0.0625 / 8.0, 0.005 * 0.0625);
  // Symmetric fore and aft, but each quad is split along one diagonal, which breaks the symmetry
  // by O(h²) for these twisted panels: 1e-3 L.
  EXPECT_NEAR(json_number(json, "lcb"), 0.0, 1e-3);
  EXPECT_NE(input_error("case: hydrostatics\nhull: {wigley: {form: journee_5}}\ncondition: {draft: 0.1}\n")
                .find("hull.wigley.form"),
            std::string::npos);
}

TEST(HydrostaticsCase, Issc6750TeuExampleFloatsAtItsMass) {
  HYDROFLEX_SKIP_WITHOUT_SHARED_FILE("hulls/issc2021_6750teu/surface_mesh_mode_scale.hst");
  auto doc = io::CaseDocument::load(fs::path(HYDROFLEX_SOURCE_DIR) / "examples/hydrostatics_6750teu.yaml");
  const std::string json = run_document(doc, "example_6750teu");
  EXPECT_NE(json.find("\"converged\": true"), std::string::npos) << json;
  // Equilibrium: ρ∇ = 312.61 kg (Newton tolerance 1e-9 relative) and B under G (LCB = LCG = 2.13 m
  // within the lever tolerance 1e-9 L, plus the tiny trim's effect of VCB ≠ VCG on x: < 1e-3 m).
  EXPECT_NEAR(json_number(json, "displacement_mass"), 312.61, 1e-6);
  EXPECT_NEAR(json_number(json, "lcb"), 2.13, 1e-3);
  // The mesh displaces 311.0 kg at its z = 0 waterline: 1.6 kg more sinks it by about
  // 1.6 kg / (ρ A_wp ≈ 2.17 m²) ≈ 0.7 mm beyond the lowest point's 0.1846 m; accept ±2 mm.
  EXPECT_NEAR(json_number(json, "draft"), 0.18462 + 0.0016 / 2.17, 2e-3);
}

TEST(MeshExport, WritesEveryMeshWithNormalsAndAreas) {
  const std::string text = "case: hydrostatics\nhull: {file: " + box_offsets().string() +
                           "}\ncondition: {draft: 0.25}\nwater: {density: 1000.0}\n"
                           "mesh: {stations: 8, girth: 4}\nfree_surface: {side_panels: 5, speed: 1.0}\n"
                           "sections: {x: [1.0, 2.0, 3.0]}\n";
  auto doc = io::CaseDocument::parse(text, "mesh.yaml", kOut);
  const fs::path dir = kOut / "mesh_export";
  const core::RunSummary summary = export_meshes(doc, dir);
  for (const char* name : {"full_hull.vtu", "mean_wetted_hull.vtu", "free_surface.vtu", "sections.vtu",
                           "hydrostatics.json", "free_surface_report.csv"})
    EXPECT_TRUE(fs::exists(dir / name)) << name;
  std::ifstream in(dir / "mean_wetted_hull.vtu");
  std::stringstream s;
  s << in.rdbuf();
  // 8 × 4 hull panels + a 2 × 4 transom patch (the box's flat stern is immersed).
  EXPECT_NE(s.str().find("NumberOfCells=\"40\""), std::string::npos);
  EXPECT_NE(s.str().find("Name=\"normal\""), std::string::npos);
  EXPECT_NE(s.str().find("Name=\"area\""), std::string::npos);
  std::ifstream sec(dir / "sections.vtu");
  std::stringstream t;
  t << sec.rdbuf();
  EXPECT_NE(t.str().find("NumberOfCells=\"3\""), std::string::npos);
  EXPECT_FALSE(summary.notes.empty());
  // A typo in a mesh block is reported with its key path.
  auto bad = io::CaseDocument::parse(
      "hull: {file: " + box_offsets().string() + "}\ncondition: {draft: 0.2}\nmesh: {statons: 3}\n",
      "bad_mesh.yaml", kOut);
  try {
    (void)export_meshes(bad, kOut / "bad_mesh");
    ADD_FAILURE() << "expected an InputError";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("mesh.statons"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hydroflex::cases
