// The sweep file's expansion (product, zip, key paths, bad keys) and a sequential sweep of tiny
// water-entry cases: failures recorded, the summary table, restart skipping finished cases.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "hydroflex/core/error.hpp"
#include "hydroflex/io/results_writer.hpp"
#include "hydroflex/sweep/parallel_session.hpp"
#include "hydroflex/sweep/sweep_plan.hpp"
#include "hydroflex/sweep/sweep_runner.hpp"

namespace {

namespace fs = std::filesystem;
using hydroflex::sweep::Mode;
using hydroflex::sweep::parse_sweep;
using hydroflex::sweep::Reduction;

constexpr const char* kBase =
    "case: water_entry\n"
    "section: {shape: wedge, deadrise_deg: 30, half_breadth: 0.5}\n"
    "gwm: {contact_points: 20, body_nodes: 16}\n"
    "motion: {type: constant_velocity, velocity: 1.0, duration: 0.01, time_step: 0.001}\n";

fs::path test_directory(const std::string& name) {
  auto dir = fs::temp_directory_path() / "hydroflex_sweep_test" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void write(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

std::string message_of(const std::string& text, const fs::path& dir) {
  try {
    (void)parse_sweep(text, "sweep.yaml", dir);
  } catch (const hydroflex::core::InputError& e) {
    std::string all;
    for (const auto& p : e.problems()) all += p.to_string() + "\n";
    return all;
  }
  return "";
}

TEST(SweepPlan, ProductExpandsEveryCombinationWithTheFirstParameterSlowest) {
  const auto dir = test_directory("product");
  write(dir / "base.yaml", kBase);
  const auto plan = parse_sweep(
      "base: base.yaml\nparameters:\n  section.deadrise_deg: [10, 20, 30]\n  motion.velocity: [1.0, 2.0]\n",
      "sweep.yaml", dir);
  EXPECT_EQ(plan.mode, Mode::product);
  ASSERT_EQ(plan.cases.size(), 6U);
  EXPECT_EQ(plan.cases[0].id, "case_000");
  EXPECT_EQ(plan.cases[5].id, "case_005");
  EXPECT_EQ(plan.cases[1].values, (std::vector<std::string>{"10", "2.0"}));
  EXPECT_EQ(plan.cases[4].values, (std::vector<std::string>{"30", "1.0"}));
  const YAML::Node c4 = YAML::Load(plan.cases[4].text);
  EXPECT_EQ(c4["section"]["deadrise_deg"].as<double>(), 30.0);
  EXPECT_EQ(c4["motion"]["velocity"].as<double>(), 1.0);
  EXPECT_EQ(c4["section"]["half_breadth"].as<double>(), 0.5);  // the rest of the base is kept
}

TEST(SweepPlan, ZipTakesTheIthValueOfEveryList) {
  const auto dir = test_directory("zip");
  write(dir / "base.yaml", kBase);
  const auto plan = parse_sweep(
      "base: base.yaml\nmode: zip\nparameters:\n  section.deadrise_deg: [10, 20]\n  motion.velocity: [1.5, "
      "2.5]\n",
      "sweep.yaml", dir);
  ASSERT_EQ(plan.cases.size(), 2U);
  EXPECT_EQ(plan.cases[1].values, (std::vector<std::string>{"20", "2.5"}));
  const auto message = message_of(
      "base: base.yaml\nmode: zip\nparameters:\n  section.deadrise_deg: [10, 20]\n  motion.velocity: [1.5]\n",
      dir);
  EXPECT_NE(message.find("mode zip: expected lists of equal length"), std::string::npos) << message;
}

// A key the base leaves at its default is a key of the resolved case: it may be swept.
TEST(SweepPlan, AKeyLeftAtItsDefaultMayBeSwept) {
  const auto dir = test_directory("default_key");
  write(dir / "base.yaml", kBase);
  const auto plan =
      parse_sweep("base: base.yaml\nparameters:\n  water.density: [1000, 1025]\n", "sweep.yaml", dir);
  ASSERT_EQ(plan.cases.size(), 2U);
  EXPECT_EQ(YAML::Load(plan.cases[0].text)["water"]["density"].as<double>(), 1000.0);
}

TEST(SweepPlan, AParameterThatIsNotAKeyOfTheBaseCaseIsAnInputErrorNamingIt) {
  const auto dir = test_directory("bad_key");
  write(dir / "base.yaml", kBase);
  const auto message = message_of(
      "base: base.yaml\nparameters:\n  motion.velocity: [1.0]\n  section.deadrise: [10, 20]\n", dir);
  EXPECT_NE(message.find("sweep.yaml:4:3: parameters.section.deadrise: sweep parameter 'section.deadrise' is "
                         "not a key of the base case"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("did you mean 'section.deadrise_deg'?"), std::string::npos) << message;
}

TEST(SweepPlan, MalformedSweepFilesAreInputErrors) {
  const auto dir = test_directory("malformed");
  write(dir / "base.yaml", kBase);
  EXPECT_NE(message_of("base: base.yaml\nparameters:\n  motion.velocity: 2.0\n", dir).find("a single value"),
            std::string::npos);
  EXPECT_NE(
      message_of("base: missing.yaml\nparameters: {motion.velocity: [1.0]}\n", dir).find("file not found"),
      std::string::npos);
  EXPECT_NE(message_of("base: base.yaml\nparameters: {motion.velocity: [1.0]}\nsummary: [{variable: x, "
                       "reduction: maximum}]\n",
                       dir)
                .find("summary[0].reduction"),
            std::string::npos);
  EXPECT_NE(message_of("base: base.yaml\nparamters: {motion.velocity: [1.0]}\n", dir).find("unknown key"),
            std::string::npos);
  EXPECT_NE(message_of("base: base.yaml\nparameters: {'motion..velocity': [1.0]}\n", dir).find("key path"),
            std::string::npos);
}

TEST(SweepPlan, RelativeFilesOfTheBaseBecomeAbsoluteInTheCaseTexts) {
  const auto dir = test_directory("files");
  write(dir / "motion.csv", "0 0\n0.005 0.005\n0.01 0.01\n");
  write(dir / "base.yaml",
        "case: water_entry\nsection: {shape: wedge, deadrise_deg: 30, half_breadth: 0.5}\n"
        "motion: {type: prescribed, file: motion.csv}\n");
  const auto plan =
      parse_sweep("base: base.yaml\nparameters: {section.deadrise_deg: [20]}\n", "sweep.yaml", dir);
  ASSERT_EQ(plan.cases.size(), 1U);
  EXPECT_EQ(YAML::Load(plan.cases[0].text)["motion"]["file"].as<std::string>(),
            (dir / "motion.csv").string());
}

// The cases of a hydroelastic sweep share one slamming-table cache; the base's hull and mass files
// (relative to the example) are absolute in the case texts.
TEST(SweepPlan, SlammingCasesShareTheSweepsTableCache) {
  const fs::path example = fs::path(HYDROFLEX_SOURCE_DIR) / "examples/hydroelastic_6750teu_slamming.yaml";
  if (!fs::exists(fs::path(HYDROFLEX_SHARED_DIR) / "hulls/issc2021_6750teu")) GTEST_SKIP() << "no ../shared";
  const auto dir = test_directory("slamming");
  const auto plan =
      parse_sweep("base: " + example.string() + "\nparameters: {slamming.contact_points: [40, 60]}\n",
                  "sweep.yaml", dir, {dir / "out/slamming_cache", dir / "out/flow_cache"});
  ASSERT_EQ(plan.cases.size(), 2U);
  const YAML::Node c = YAML::Load(plan.cases[1].text);
  EXPECT_EQ(c["slamming"]["cache_directory"].as<std::string>(), (dir / "out/slamming_cache").string());
  EXPECT_EQ(c["cache_directory"].as<std::string>(), (dir / "out/flow_cache").string());
  EXPECT_EQ(c["slamming"]["contact_points"].as<int>(), 60);
  EXPECT_TRUE(fs::path(c["hull"]["file"].as<std::string>()).is_absolute()) << plan.cases[1].text;
}

TEST(SweepPlan, ReductionsLeaveNaNOut) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> v{1.0, -4.0, nan, 2.0, nan};
  EXPECT_EQ(hydroflex::sweep::reduce(Reduction::max, v), 2.0);
  EXPECT_EQ(hydroflex::sweep::reduce(Reduction::min, v), -4.0);
  EXPECT_EQ(hydroflex::sweep::reduce(Reduction::max_abs, v), 4.0);
  EXPECT_EQ(hydroflex::sweep::reduce(Reduction::last, v), 2.0);
  EXPECT_NEAR(hydroflex::sweep::reduce(Reduction::mean, v), -1.0 / 3.0, 1e-15);
  EXPECT_TRUE(std::isnan(hydroflex::sweep::reduce(Reduction::max, {nan})));
}

std::vector<std::string> csv_lines(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// Three cases in sequence, one invalid: it is recorded as failed and the others run; a second
// sweep into the same folder skips the two finished cases; a changed case runs again.
TEST(SweepRunner, FailedCasesAreRecordedAndARestartSkipsTheFinishedOnes) {
  const auto dir = test_directory("runner");
  write(dir / "base.yaml", kBase);
  const std::string sweep =
      "base: base.yaml\nparameters:\n  section.deadrise_deg: [20, 95, 30]\n"
      "summary:\n  - {variable: vertical_force, reduction: max_abs}\n  - {variable: no_such_variable, "
      "reduction: max}\n";
  int argc = 1;
  std::string name = "sweep_test";
  std::vector<char*> args{name.data(), nullptr};
  char** argv = args.data();
  hydroflex::sweep::ParallelSession session(argc, argv);
  const hydroflex::sweep::SweepOptions options{dir / "out", 1, hydroflex::core::Verbosity::quiet, false};

  const auto first = hydroflex::sweep::run_sweep(parse_sweep(sweep, "sweep.yaml", dir), options, session);
  ASSERT_EQ(first.records.size(), 3U);
  EXPECT_EQ(first.complete, 2U);
  EXPECT_EQ(first.failed, 1U);
  EXPECT_EQ(first.records[1].status, "failed");
  EXPECT_NE(first.records[1].error.find("section.deadrise_deg"), std::string::npos) << first.records[1].error;
  EXPECT_GT(first.records[0].summary[0], 0.0);
  EXPECT_TRUE(std::isnan(first.records[1].summary[0]));
  EXPECT_TRUE(std::isnan(first.records[0].summary[1]));  // a variable the results lack
  EXPECT_EQ(hydroflex::io::ResultsFile(dir / "out/cases/case_000/results.nc").global_attribute("status"),
            "complete");
  const auto lines = csv_lines(dir / "out/sweep_summary.csv");
  ASSERT_EQ(lines.size(), 4U);
  EXPECT_EQ(lines[0],
            "case,section.deadrise_deg,status,error,wall_time_s,vertical_force_max_abs,no_such_variable_max");
  EXPECT_EQ(lines[2].rfind("case_001,95,failed,", 0), 0U) << lines[2];
  {
    const hydroflex::io::ResultsFile summary(dir / "out/sweep_summary.nc");
    EXPECT_EQ(summary.labels("status"), (std::vector<std::string>{"complete", "failed", "complete"}));
    EXPECT_EQ(summary.values("section.deadrise_deg"), (std::vector<double>{20, 95, 30}));
    EXPECT_EQ(summary.values("vertical_force_max_abs")[0], first.records[0].summary[0]);
  }

  const auto second = hydroflex::sweep::run_sweep(parse_sweep(sweep, "sweep.yaml", dir), options, session);
  EXPECT_EQ(second.skipped, 2U);
  EXPECT_EQ(second.failed, 1U);
  EXPECT_EQ(second.records[0].status, "skipped");
  EXPECT_EQ(second.records[0].summary[0], first.records[0].summary[0]);

  // The third case changed (its deadrise): it runs again, the first is still skipped.
  const std::string changed =
      "base: base.yaml\nparameters:\n  section.deadrise_deg: [20, 95, 35]\n"
      "summary:\n  - {variable: vertical_force, reduction: max_abs}\n";
  const auto third = hydroflex::sweep::run_sweep(parse_sweep(changed, "sweep.yaml", dir), options, session);
  EXPECT_EQ(third.records[0].status, "skipped");
  EXPECT_EQ(third.records[2].status, "complete");
}

}  // namespace
