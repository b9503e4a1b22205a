// `case: beam_modes`: the uniform example end to end, and bad input named by key.
#include "hydroflex/cases/beam_modes_case.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "hydroflex/cases/beam_input.hpp"
#include "hydroflex/core/error.hpp"
#include "hydroflex/io/results_writer.hpp"

namespace hydroflex::cases {
namespace {

namespace fs = std::filesystem;
const fs::path kOut = fs::path(HYDROFLEX_TEST_BINARY_DIR) / "beam_modes_case_test_output";

std::string problems_of(const std::string& text) {
  fs::create_directories(kOut);
  auto doc = io::CaseDocument::parse(text, "case.yaml", kOut);
  try {
    (void)prepare_case(doc);
  } catch (const core::InputError& e) {
    std::string all;
    for (const auto& p : e.problems()) all += p.to_string() + "\n";
    return all;
  }
  return "";
}

TEST(BeamModesCase, UniformExampleWritesNamedModesMatchingEulerBernoulli) {
  auto doc = io::CaseDocument::load(fs::path(HYDROFLEX_SOURCE_DIR) / "examples/beam_modes_uniform.yaml");
  auto prepared = prepare_case(doc);
  RunContext context;
  context.output_directory = kOut / "uniform";
  (void)prepared->run(context);
  const io::ResultsFile results(context.output_directory / "results.nc");
  const auto labels = results.labels("mode");
  ASSERT_EQ(labels.size(), 10U);
  EXPECT_EQ(labels[0], "rigid_heave");
  EXPECT_EQ(labels[1], "rigid_pitch");
  EXPECT_EQ(labels[2], "vertical_bending_2node");
  EXPECT_EQ(labels[3], "vertical_bending_3node");
  // mode_kind(mode), the interface named by the structure issue, holds the same kinds.
  EXPECT_EQ(results.shape("mode_kind"), (std::vector<std::size_t>{10}));
  EXPECT_EQ(results.labels("mode_kind"), labels);
  EXPECT_NE(results.variable_attribute("mode_kind", "long_name").find("kind"), std::string::npos);
  const auto f = results.values("natural_frequency");
  EXPECT_EQ(results.variable_attribute("natural_frequency", "units"), "Hz");
  // Euler–Bernoulli 2-node: (4.730041)² / L² √(EI/m) / 2π = 3.560836 Hz. Shear (s = 1e-4) and rotary
  // inertia (r = 5e-5) lower it; linear sensitivities from the transfer-matrix table
  // (beam_free_free_timoshenko.csv: −0.306 % at s = 5e-4; −1.19 % for r = 5e-4 at s = 1e-3) give
  // 1 − 6.1e-4 − 1.19e-3 = 0.99820. Second-order terms (~(s + r)² · 1e2) and the FE error (< 1e-5)
  // stay below 1e-4.
  const double eb = 4.730041 * 4.730041 / 100.0 * std::sqrt(1.0e6 / 100.0) / (2 * core::kPi);
  EXPECT_NEAR(f[2] / eb, 0.99820, 1e-4);
  EXPECT_EQ(results.shape("mode_shape"), (std::vector<std::size_t>{10, 41, 7}));
  EXPECT_EQ(results.labels("dof")[2], "w");
  const auto x = results.values("node_x");
  EXPECT_DOUBLE_EQ(x.back(), 10.0);
  // Heave shape, mass-normalised: w = 1/√(total mass) = 1/√1000 at every node.
  const auto shape = results.values("mode_shape");
  EXPECT_NEAR(std::abs(shape[2]), 1.0 / std::sqrt(1000.0), 1e-12);
  EXPECT_TRUE(fs::exists(context.output_directory / "modes.csv"));
}

TEST(BeamModesCase, SegmentedExampleHitsItsTargetFrequency) {
  auto doc = io::CaseDocument::load(fs::path(HYDROFLEX_SOURCE_DIR) / "examples/beam_modes_6750teu.yaml");
  auto prepared = prepare_case(doc);
  RunContext context;
  context.output_directory = kOut / "6750teu";
  const core::RunSummary summary = prepared->run(context);
  const io::ResultsFile results(context.output_directory / "results.nc");
  const auto labels = results.labels("mode");
  const auto f = results.values("natural_frequency");
  std::size_t i = 0;
  while (i < labels.size() && labels[i].rfind("vertical_bending", 0) != 0) ++i;
  ASSERT_LT(i, labels.size());
  EXPECT_EQ(labels[i], "vertical_bending_2node");
  EXPECT_NEAR(f[i], 4.43, 4.43e-8);  // the scaling iterates to 1e-8 relative
  // Total mass: nine segments (312.608 kg, references.md §2.6) + 4.55 m of 1 kg/m backbone.
  EXPECT_NEAR(results.global_number("total_mass_kg"), 312.608 + 4.55, 1e-9);
  EXPECT_FALSE(summary.notes.empty());
}

const std::string kHead = "case: beam_modes\nbeam:\n  length: 10.0\n  elements: 8\n";

TEST(BeamModesCase, BadInputIsReportedAtTheKey) {
  const std::string negative = problems_of(
      kHead + "  sections: [{x: 0.0, mass_per_length: 100.0, bending_stiffness_vertical: -1.0}]\n");
  EXPECT_NE(negative.find("beam.sections[0].bending_stiffness_vertical"), std::string::npos) << negative;
  EXPECT_NE(negative.find("expected a number > 0"), std::string::npos) << negative;
  EXPECT_NE(negative.find("case.yaml:5"), std::string::npos) << negative;
  const std::string massless =
      problems_of(kHead + "  sections: [{x: 0.0, mass_per_length: 0.0, bending_stiffness_vertical: 1.0}]\n");
  EXPECT_NE(massless.find("beam.sections[0].mass_per_length"), std::string::npos) << massless;
  const std::string unsorted =
      problems_of(kHead +
                  "  sections:\n"
                  "    - {x: 0.0, mass_per_length: 1.0, bending_stiffness_vertical: 1.0}\n"
                  "    - {x: 6.0, mass_per_length: 1.0, bending_stiffness_vertical: 1.0}\n"
                  "    - {x: 3.0, mass_per_length: 1.0, bending_stiffness_vertical: 1.0}\n");
  EXPECT_NE(unsorted.find("beam.sections[2].x"), std::string::npos) << unsorted;
  EXPECT_NE(unsorted.find("rows must be sorted by x"), std::string::npos) << unsorted;
  const std::string overlap =
      problems_of(kHead +
                  "  sections:\n"
                  "    - {x: 0.0, x_end: 6.0, mass_per_length: 1.0, bending_stiffness_vertical: 1.0}\n"
                  "    - {x: 5.0, mass_per_length: 1.0, bending_stiffness_vertical: 1.0}\n");
  EXPECT_NE(overlap.find("beam.sections[0].x_end"), std::string::npos) << overlap;
  EXPECT_NE(overlap.find("overlapping rows"), std::string::npos) << overlap;
  const std::string too_many = problems_of(
      kHead +
      "  sections: [{x: 0.0, mass_per_length: 1.0, bending_stiffness_vertical: 1.0}]\nmodes: {count: 9}\n");
  EXPECT_NE(too_many.find("modes.count"), std::string::npos) << too_many;
  EXPECT_NE(too_many.find("9 modes asked for, but the beam has only 8 elements"), std::string::npos)
      << too_many;
  const std::string typo =
      problems_of(kHead + "  sections: [{x: 0.0, mass_per_length: 1.0, bending_stiffnes_vertical: 1.0}]\n");
  EXPECT_NE(typo.find("bending_stiffnes_vertical"), std::string::npos) << typo;
  const std::string ends = problems_of(kHead +
                                       "  ends: [clamped, hinged]\n  sections: [{x: 0.0, mass_per_length: "
                                       "1.0, bending_stiffness_vertical: 1.0}]\n");
  EXPECT_NE(ends.find("'hinged' is not an end condition"), std::string::npos) << ends;
}

}  // namespace
}  // namespace hydroflex::cases
