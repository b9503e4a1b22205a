// The hydroflex CLI end to end: exit codes and the messages users see.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "cli_runner.hpp"

namespace {

using hydroflex::testing::CommandResult;

CommandResult run_cli(const std::string& arguments) {
  return hydroflex::testing::run_command(std::string(HYDROFLEX_CLI) + " " + arguments);
}

std::filesystem::path write_case(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "hydroflex_cli_test";
  std::filesystem::create_directories(dir);
  const auto path = dir / name;
  std::ofstream(path) << text;
  return path;
}

TEST(Cli, VersionPrintsVersionAndGitHash) {
  const auto r = run_cli("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.output.find("hydroflex 0."), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("git "), std::string::npos) << r.output;
}

TEST(Cli, MissingCaseFileIsAnInputError) {
  const auto r = run_cli("check /nonexistent/case.yaml");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("/nonexistent/case.yaml"), std::string::npos) << r.output;
}

TEST(Cli, UnknownCaseKindIsAnInputErrorNamingTheLine) {
  const auto path = write_case("unknown_kind.yaml", "# comment\ncase: no_such_kind\n");
  const auto r = run_cli("check " + path.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("unknown_kind.yaml:2:7: case: unknown value"), std::string::npos) << r.output;
}

TEST(Cli, MalformedYamlIsAnInputError) {
  const auto path = write_case("malformed.yaml", "case: [water_entry\n");
  const auto r = run_cli("run " + path.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("malformed YAML"), std::string::npos) << r.output;
}

TEST(Cli, InternalErrorExitsWithOne) {
  const auto r = run_cli("--fault-injection internal check x.yaml");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("internal error"), std::string::npos) << r.output;
}

TEST(Cli, NumericalFailureExitsWithThree) {
  const auto r = run_cli("--fault-injection numerical check x.yaml");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("numerical failure"), std::string::npos) << r.output;
}

// The acceptance check: a case file with three different mistakes gets all three
// reported, each with its line, and exit code 2.
TEST(Cli, CheckReportsThreeMistakesWithLineNumbers) {
  const auto path = write_case("three_mistakes.yaml",
                               "case: water_entry\n"
                               "water: {density: 1025.0}\n"
                               "section: {shape: wedge, deadrise_deg: 95, half_breadth: 0.5}\n"
                               "motion:\n"
                               "  type: constant_velocity\n"
                               "  velocity: fast\n"
                               "  duration: 0.05\n"
                               "outptu: here\n");
  const auto r = run_cli("check " + path.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("3 input problem(s)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("three_mistakes.yaml:3:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("section.deadrise_deg"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("found 95"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("three_mistakes.yaml:6:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("motion.velocity: wrong type"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("three_mistakes.yaml:8:1: outptu: unknown key"), std::string::npos) << r.output;
}

TEST(Cli, CheckPrintsTheResolvedCaseWithDefaults) {
  const auto path = write_case("valid.yaml",
                               "case: water_entry\n"
                               "section: {shape: wedge, deadrise_deg: 30, half_breadth: 0.5}\n"
                               "motion: {type: constant_velocity, velocity: 1.0, duration: 0.05}\n");
  const auto r = run_cli("check " + path.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("density: 1025"), std::string::npos) << r.output;  // default filled in
  EXPECT_NE(r.output.find("is valid"), std::string::npos) << r.output;
}

TEST(Cli, RunWritesACompleteResultsFileAndSummary) {
  const auto path = write_case("run.yaml",
                               "case: water_entry\n"
                               "section: {shape: wedge, deadrise_deg: 30, half_breadth: 0.5}\n"
                               "motion: {type: constant_velocity, velocity: 1.0, duration: 0.02}\n");
  const auto out = path.parent_path() / "run_out";
  std::filesystem::remove_all(out);
  const auto r = run_cli("run " + path.string() + " -o " + out.string() + " -q");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(out / "results.nc"));
  EXPECT_TRUE(std::filesystem::exists(out / "time_series.csv"));
  EXPECT_TRUE(std::filesystem::exists(out / "case.resolved.yaml"));
  EXPECT_NE(r.output.find("water_entry run: complete"), std::string::npos) << r.output;
}

// The run estimate (issue 11): `check` prints the memory and the wall time; a run whose memory
// exceeds the machine's (here a machine of 1 MB, HYDROFLEX_MACHINE_MEMORY_GB) is an input error in
// `check` and in `run`, before anything is written, unless --force.
TEST(Cli, ARunBeyondTheMachinesMemoryIsRefusedUnlessForced) {
  const auto path = write_case("estimate.yaml",
                               "case: diffraction\nbody: {shape: hemisphere, radius: 1.0}\ndofs: [heave]\n"
                               "panels: {azimuth: 16, polar: 4}\nfree_surface: {outer_radius: 10.0}\n"
                               "waves: {amplitude: 0.02, ka: [0.5], ramp_periods: 2, fit_periods: 2}\n");
  const auto checked = run_cli("check " + path.string());
  EXPECT_EQ(checked.exit_code, 0) << checked.output;
  EXPECT_NE(checked.output.find("estimate: memory about"), std::string::npos) << checked.output;
  EXPECT_NE(checked.output.find("wall time about"), std::string::npos) << checked.output;
  const std::string small_machine = "HYDROFLEX_MACHINE_MEMORY_GB=0.000001 ";
  const auto refused =
      hydroflex::testing::run_command(small_machine + HYDROFLEX_CLI + " check " + path.string());
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_NE(refused.output.find("case: expected a run that fits this machine's"), std::string::npos)
      << refused.output;
  EXPECT_NE(refused.output.find("--force"), std::string::npos) << refused.output;
  const auto forced =
      hydroflex::testing::run_command(small_machine + HYDROFLEX_CLI + " check --force " + path.string());
  EXPECT_EQ(forced.exit_code, 0) << forced.output;
  const auto out = path.parent_path() / "estimate_out";
  std::filesystem::remove_all(out);
  const auto run = hydroflex::testing::run_command(small_machine + HYDROFLEX_CLI + " run " + path.string() +
                                                   " -o " + out.string());
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_FALSE(std::filesystem::exists(out / "results.nc"));
}

// `hydroflex mesh` end to end on an analytic hull: every mesh as .vtu plus the hydrostatics report.
TEST(Cli, MeshWritesVtuFilesAndHydrostatics) {
  const auto path = write_case("mesh_wigley.yaml",
                               "case: hydrostatics\n"
                               "hull: {wigley: {form: classic, length: 1.0, beam: 0.1, draft: 0.0625}}\n"
                               "condition: {draft: 0.0625}\n"
                               "water: {density: 1000.0}\n"
                               "mesh: {stations: 20, girth: 6}\n");
  const auto out = path.parent_path() / "mesh_out";
  std::filesystem::remove_all(out);
  const auto r = run_cli("mesh " + path.string() + " -o " + out.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  std::size_t vtu_files = 0;
  if (std::filesystem::exists(out)) {
    for (const auto& entry : std::filesystem::directory_iterator(out))
      vtu_files += entry.path().extension() == ".vtu";
  }
  EXPECT_GE(vtu_files, 2U) << r.output;
  EXPECT_TRUE(std::filesystem::exists(out / "hydrostatics.json")) << r.output;
}

// ---- case: radiation (issue 6): `check` reports the stability estimate; bad input end to end ----

std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto pos = text.find(what); pos != std::string::npos; pos = text.find(what, pos + 1)) ++n;
  return n;
}

// A coarse hemisphere (16 × 4 body panels, 10 m free surface) that runs in a second.
const std::string kCoarseRadiation =
    "case: radiation\n"
    "body: {shape: hemisphere, radius: 1.0}\n"
    "dofs: [heave]\n"
    "panels: {azimuth: 16, polar: 4}\n";

TEST(Cli, CheckReportsTheRadiationStabilityEstimate) {
  const auto path =
      write_case("radiation_default.yaml",
                 "case: radiation\nbody: {shape: hemisphere, radius: 1.0}\ndofs: [surge, heave]\n");
  const auto r = run_cli("check " + path.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("free-surface stability estimate dt_max ~ c(alpha) sqrt(h/g)"), std::string::npos)
      << r.output;
  // Default Δt = 0.125·√(a/g) = 0.03991 s for a = 1 m (docs/user/radiation.md).
  EXPECT_NE(r.output.find("time.time_step = 0.03991 s"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("warning:"), std::string::npos) << r.output;
  EXPECT_LT(r.output.find("stability estimate"), r.output.find("is valid")) << r.output;
}

TEST(Cli, CheckWarnsOfATimeStepBeyondTheEstimateNamingKeyValueAndLimit) {
  const auto path = write_case("radiation_big_step.yaml", kCoarseRadiation + "time: {time_step: 0.5}\n");
  const auto r = run_cli("check " + path.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;  // a warning: the exact limit is known only at run time
  EXPECT_NE(r.output.find("warning: time.time_step = 0.5 s is beyond the estimated stability limit"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("unless time.allow_unstable_time_step: true"), std::string::npos) << r.output;
}

TEST(Cli, RadiationTimeStepBeyondTheLimitStopsWithKeyValueAndLimit) {
  const auto path = write_case("radiation_unstable.yaml", kCoarseRadiation +
                                                              "free_surface: {outer_radius: 10.0}\n"
                                                              "time: {time_step: 0.5, duration: 10.0}\n");
  const auto out = path.parent_path() / "radiation_unstable_out";
  const auto r = run_cli("run " + path.string() + " -q -o " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("radiation_unstable.yaml: time.time_step: time step 0.500000 s is beyond the "
                          "stability limit"),
            std::string::npos)
      << r.output;
}

TEST(Cli, RadiationForcedUnstableTimeStepWarnsWithTheLimit) {
  const auto path = write_case("radiation_forced.yaml", kCoarseRadiation +
                                                            "free_surface: {outer_radius: 10.0}\n"
                                                            "time: {time_step: 0.5, duration: 5.5, "
                                                            "allow_unstable_time_step: true}\n"
                                                            "frequencies: [2.0]\n");
  const auto out = path.parent_path() / "radiation_forced_out";
  const auto r = run_cli("run " + path.string() + " -o " + out.string());
  EXPECT_NE(r.output.find("is beyond the stability limit"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("(forced: expect growth of the saw-tooth mode)"), std::string::npos) << r.output;
}

TEST(Cli, RadiationFreeSurfaceTooSmallForTheLongestWaveWarns) {
  // ω = 1 rad/s: λ = 2πg/ω² = 61.6 m against a beach of 0.6 × 20 m = 12 m.
  const auto path =
      write_case("radiation_small_fs.yaml", kCoarseRadiation +
                                                "free_surface: {outer_radius: 20.0}\n"
                                                "time: {duration: 2.0}\nfrequencies: [1.0, 3.0]\n");
  const auto out = path.parent_path() / "radiation_small_fs_out";
  const auto r = run_cli("run " + path.string() + " -o " + out.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("the longest wave (omega = 1 rad/s, wavelength 61.64 m) exceeds 1.5 x the beach "
                          "width 12 m"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("free_surface.outer_radius"), std::string::npos) << r.output;
}

TEST(Cli, RadiationWritesFreeSurfaceSnapshotsAsAPvdSeries) {
  const auto path = write_case("radiation_snapshots.yaml", kCoarseRadiation +
                                                               "free_surface: {outer_radius: 10.0}\n"
                                                               "time: {time_step: 0.05, duration: 1.0}\n"
                                                               "frequencies: [2.0]\n"
                                                               "output: {snapshot_interval: 0.25}\n");
  const auto out = path.parent_path() / "radiation_snapshots_out";
  std::filesystem::remove_all(out);
  const auto r = run_cli("run " + path.string() + " -q -o " + out.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(out / "free_surface" / "free_surface.pvd");
  const std::string pvd((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // t = 0, 0.25, …, 1.0: 5 snapshots of the heave impulse response.
  EXPECT_EQ(count_of(pvd, "<DataSet"), 5U) << pvd;
  EXPECT_NE(pvd.find("timestep=\"0.25\" group=\"\" part=\"0\" file=\"free_surface_000001.vtu\""),
            std::string::npos)
      << pvd;
  EXPECT_TRUE(std::filesystem::exists(out / "free_surface" / "free_surface_000004.vtu"));
  std::ifstream vtu(out / "free_surface" / "free_surface_000000.vtu");
  const std::string first((std::istreambuf_iterator<char>(vtu)), std::istreambuf_iterator<char>());
  EXPECT_NE(first.find("Name=\"elevation\""), std::string::npos);
}

TEST(Cli, PlotOfMissingResultsIsAnInputError) {
  const auto r = run_cli("plot /nonexistent/results.nc");
  EXPECT_EQ(r.exit_code, 2) << r.output;
}

}  // namespace
