// `case: water_entry`: bad input is reported with the key (and the CSV line), and a small run
// writes results.nc whose peak force matches the constant-speed GWM value.
#include "hydroflex/cases/water_entry_case.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "hydroflex/cases/killed_run_fixture.hpp"
#include "hydroflex/core/error.hpp"
#include "hydroflex/io/results_writer.hpp"

namespace hydroflex::cases {
namespace {

const std::filesystem::path kOut =
    std::filesystem::path(HYDROFLEX_TEST_BINARY_DIR) / "water_entry_case_test_output";

/// The problems of a case text, one string each ("key: message").
std::string problems_of(const std::string& text) {
  std::filesystem::create_directories(kOut);
  auto doc = io::CaseDocument::parse(text, "case.yaml", kOut);
  try {
    (void)prepare_case(doc);
  } catch (const core::InputError& e) {
    std::string all;
    for (const auto& p : e.problems()) all += p.key_path + ": " + p.message + "\n";
    return all;
  }
  return "";
}

const std::string kWedge =
    "case: water_entry\nsection: {shape: wedge, deadrise_deg: 30, half_breadth: 0.5}\n";

TEST(WaterEntryCase, BadInputNamesTheKey) {
  EXPECT_NE(problems_of("case: water_entry\nsection: {shape: wedge, deadrise_deg: 0, half_breadth: 0.5}\n"
                        "motion: {type: constant_velocity, velocity: 1, duration: 0.1}\n")
                .find("section.deadrise_deg"),
            std::string::npos);
  EXPECT_NE(problems_of("case: water_entry\nsection: {shape: wedge, deadrise_deg: 90, half_breadth: 0.5}\n"
                        "motion: {type: constant_velocity, velocity: 1, duration: 0.1}\n")
                .find("section.deadrise_deg"),
            std::string::npos);
  EXPECT_NE(problems_of(kWedge +
                        "motion: {type: free_fall, drop_height: -0.5, mass_per_length: 100, duration: 0.1}\n")
                .find("motion.drop_height"),
            std::string::npos);
  EXPECT_NE(problems_of(kWedge +
                        "motion: {type: free_fall, drop_height: 0.5, mass_per_length: -1, duration: 0.1}\n")
                .find("motion.mass_per_length"),
            std::string::npos);
  EXPECT_NE(problems_of(kWedge + "motion: {type: constant_velocity, velocity: 1, duration: 0.1}\n"
                                 "sensors: [{name: P1, girth: 0.2}, {name: P2, girth: 0.9}]\n")
                .find("sensors[1].girth"),
            std::string::npos);
  const std::string folded = problems_of(
      "case: water_entry\nsection: {shape: offsets, offsets: [[0, 0], [0.3, 0.2], [0.5, 0.1]]}\n"
      "motion: {type: constant_velocity, velocity: 1, duration: 0.1}\n");
  EXPECT_NE(folded.find("section.offsets"), std::string::npos);
  EXPECT_NE(folded.find("offsets[2]"), std::string::npos);
  EXPECT_NE(folded.find("cannot be enveloped"), std::string::npos);
  // A prescribed-motion CSV whose time does not increase: the file and line are named.
  {
    std::filesystem::create_directories(kOut);
    std::ofstream csv(kOut / "motion.csv");
    csv << "t, h\n0.0, 0.0\n0.01, 0.01\n0.01, 0.02\n";
  }
  const std::string csv_problem = problems_of(kWedge + "motion: {type: prescribed, file: motion.csv}\n");
  EXPECT_NE(csv_problem.find("motion.file"), std::string::npos);
  EXPECT_NE(csv_problem.find("motion.csv:4"), std::string::npos);
  // An offsets file: a good one is accepted, a malformed line is named with file and line.
  {
    std::ofstream good(kOut / "offsets_good.csv");
    good << "y, z\n0, 0\n0.1, 0.03\n0.3, 0.15\n0.4, 0.3\n";
    std::ofstream bad(kOut / "offsets_bad.csv");
    bad << "y, z\n0, 0\n0.1, abc\n";
  }
  const std::string motion = "motion: {type: constant_velocity, velocity: 1, duration: 0.1}\n";
  EXPECT_EQ(
      problems_of("case: water_entry\nsection: {shape: offsets, offsets_file: offsets_good.csv}\n" + motion),
      "");
  const std::string offsets_problem =
      problems_of("case: water_entry\nsection: {shape: offsets, offsets_file: offsets_bad.csv}\n" + motion);
  EXPECT_NE(offsets_problem.find("section.offsets_file"), std::string::npos) << offsets_problem;
  EXPECT_NE(offsets_problem.find("offsets_bad.csv:3"), std::string::npos) << offsets_problem;
  // Unknown keys are reported.
  EXPECT_NE(problems_of(kWedge + "motion: {type: constant_velocity, velocity: 1, duration: 0.1, speed: 2}\n")
                .find("speed"),
            std::string::npos);
}

TEST(WaterEntryCase, ConstantSpeedRunWritesResultsWithTheGwmForce) {
  std::filesystem::create_directories(kOut);
  auto doc = io::CaseDocument::parse(
      "case: water_entry\nwater: {density: 1000.0, gravity: 0.0}\n"
      "section: {shape: wedge, deadrise_deg: 30, half_breadth: 0.5}\n"
      "motion: {type: constant_velocity, velocity: 2.0, duration: 0.02, time_step: 0.001}\n"
      "sensors: [{name: P1, girth: 0.02}]\nforce_sensors: [{name: F1, girth_start: 0.0, girth_end: 0.05}]\n",
      "case.yaml", kOut);
  auto prepared = prepare_case(doc);
  RunContext context;
  context.output_directory = kOut / "run";
  const core::RunSummary summary = prepared->run(context);
  EXPECT_EQ(summary.steps, 20u);
  EXPECT_TRUE(std::filesystem::exists(context.output_directory / "results.nc"));
  // Peak force at t = 0.02 s: F = 14.50 ρ V³ t (method.md §4.8 prototype, GWM condition) = 2320 N/m.
  bool found = false;
  for (const auto& note : summary.notes) {
    if (note.rfind("peak vertical force", 0) == 0) {
      found = true;
      const double force = std::stod(note.substr(std::string("peak vertical force ").size()));
      EXPECT_NEAR(force / (1000.0 * 8.0 * 0.02), 14.50, 0.015);  // 1.5 units of the prototype's last digit
    }
  }
  EXPECT_TRUE(found);
}

const std::string kLongFreeFall =
    "case: water_entry\nsection: {shape: wedge, deadrise_deg: 30, half_breadth: 0.5}\n"
    "motion: {type: free_fall, drop_height: 0.2, mass_per_length: 60, duration: 0.06, time_step: 0.000002}\n"
    "sensors: [{name: P1, girth: 0.1}]\n";

// Not a test by itself: the run that KilledRunResumesToTheUninterruptedResults starts in a fresh
// process (exec of this program, so that no OpenMP thread pool crosses a fork) and kills.
TEST(WaterEntryCase, DISABLED_RunToBeKilled) {
  const char* dir = std::getenv("HYDROFLEX_KILLED_RUN_DIR");
  ASSERT_NE(dir, nullptr);
  auto doc = io::CaseDocument::parse(kLongFreeFall, "case.yaml", kOut);
  auto prepared = prepare_case(doc);
  RunContext context;
  context.output_directory = dir;
  (void)prepared->run(context);
}

// A run killed (SIGKILL) at a random moment and continued with resume gives results.nc bitwise
// equal to an uninterrupted run's, and a changed case is refused with the key that differs.
TEST(WaterEntryCase, KilledRunResumesToTheUninterruptedResults) {
  const std::string& text = kLongFreeFall;
  const auto killed_dir = kOut / "killed";
  const auto whole_dir = kOut / "whole";
  std::filesystem::remove_all(killed_dir);
  std::filesystem::remove_all(whole_dir);
  setenv("HYDROFLEX_FLUSH_INTERVAL_S", "0.01", 1);
  setenv("HYDROFLEX_KILLED_RUN_DIR", killed_dir.c_str(), 1);
  // Killed at a random step between 1 000 and 20 000 of the 30 000.
  ASSERT_TRUE(kill_run_at_random_step("water_entry_case_test", "WaterEntryCase.DISABLED_RunToBeKilled",
                                      killed_dir, 1000, 20000, 5, 15.0))
      << "the run ended before the kill: make it longer";
  const auto run = [&](const std::filesystem::path& dir, bool resume, const std::string& case_text) {
    auto doc = io::CaseDocument::parse(case_text, "case.yaml", kOut);
    auto prepared = prepare_case(doc);
    RunContext context;
    context.output_directory = dir;
    context.resume = resume;
    return prepared->run(context);
  };

  std::size_t killed_steps = 0;
  {
    io::ResultsFile killed(killed_dir / "results.nc");
    ASSERT_EQ(killed.global_attribute("status"), "incomplete");
    killed_steps = killed.dimension("time");
  }
  // A changed case is refused, naming the key.
  std::string changed = text;
  changed.replace(changed.find("drop_height: 0.2"), 16, "drop_height: 0.3");
  try {
    (void)run(killed_dir, true, changed);
    if (killed_steps > 0) {
      ADD_FAILURE() << "a changed case was resumed";
    }
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.problems().front().key_path, "motion.drop_height");
  }
  const auto resumed = run(killed_dir, true, text);
  const auto whole = run(whole_dir, false, text);
  unsetenv("HYDROFLEX_FLUSH_INTERVAL_S");
  io::ResultsFile a(killed_dir / "results.nc");
  io::ResultsFile b(whole_dir / "results.nc");
  EXPECT_EQ(a.global_attribute("status"), "complete");
  if (killed_steps > 0) {
    EXPECT_GT(a.global_number("resumed_at_step"), 0.0);
  }
  expect_bitwise_equal(a, b,
                       {"time", "penetration", "entry_velocity", "entry_acceleration", "wetted_half_width",
                        "vertical_force", "added_mass", "max_pressure", "sensor_pressure"},
                       killed_steps);
  // The summary's peaks (restored from the checkpoint) agree too.
  const auto peaks = [](const core::RunSummary& summary) {
    std::string found;
    for (const auto& note : summary.notes) {
      if (note.rfind("peak", 0) == 0 || note.rfind("slamming event", 0) == 0) found += note + "\n";
    }
    return found;
  };
  EXPECT_EQ(peaks(resumed), peaks(whole));
}

}  // namespace
}  // namespace hydroflex::cases
