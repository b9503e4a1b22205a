// `case: hydroelastic` end to end on a flexible Wigley hull: the run writes the modal coordinates,
// the rigid motions and the VBM at the cuts; bad input names the key. The physics is verified in
// hydroelastic_test (library) and docs/validation.md.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "hydroflex/cases/case_kind.hpp"
#include "hydroflex/core/constants.hpp"
#include "hydroflex/core/error.hpp"
#include "hydroflex/io/case_reader.hpp"
#include "hydroflex/io/results_writer.hpp"

namespace hydroflex::cases {
namespace {

/// The classic Wigley hull L = 1 m carried by a uniform beam of its displacement (ρ∇ = 2.7778 kg).
std::string wigley_case(const std::string& extra) {
  return R"(case: hydroelastic
hull: {wigley: {form: classic, length: 1.0, beam: 0.1, draft: 0.0625, freeboard: 0.0625, stations: 40, rows: 8}}
condition: {draft: 0.0625}
water: {density: 1000.0}
panels: {stations: 24, girth: 6}
free_surface: {upstream_lengths: 1.5, downstream_lengths: 1.5, side_lengths: 1.5, damping_lengths: 0.75,
               panels_per_length: 12, num_side: 10}
structure:
  model: modes
  beam:
    x_aft: -0.5
    length: 1.0
    elements: 20
    ends: free
    sections: [{x: -0.5, mass_per_length: 2.7778, bending_stiffness_vertical: 10.0, neutral_axis_z: 0.0}]
    target_two_node_frequency: 6.0
  elastic_modes: 2
  damping_ratio: 0.0
sectional_loads: {cuts_x: [0.0, 0.25]}
)" + extra;
}

std::filesystem::path run_case(const std::string& text, const std::string& directory) {
  auto doc = io::CaseDocument::parse(text, "hydroelastic.yaml", HYDROFLEX_TEST_BINARY_DIR);
  auto run = prepare_case(doc);
  const auto out = std::filesystem::path(HYDROFLEX_TEST_BINARY_DIR) / directory;
  std::filesystem::remove_all(out);
  (void)run->run(RunContext{out, 0, core::Verbosity::quiet, "hydroelastic.yaml"});
  return out / "results.nc";
}

std::string problems_of(const std::string& text) {
  try {
    auto doc = io::CaseDocument::parse(text, "hydroelastic.yaml", HYDROFLEX_TEST_BINARY_DIR);
    auto run = prepare_case(doc);
    (void)run->run(RunContext{std::filesystem::path(HYDROFLEX_TEST_BINARY_DIR) / "hydroelastic_bad", 0,
                              core::Verbosity::quiet, "hydroelastic.yaml"});
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(HydroelasticCase, CalmWaterRingWritesModesMotionsAndBendingMoments) {
  const auto path = run_case(wigley_case("time: {time_step: 0.0025, duration: 0.5}\ninitial: {mode: "
                                         "vertical_bending_2node, value: 0.001}\n"),
                             "hydroelastic_ring");
  io::ResultsFile file(path);
  const auto time = file.values("time");
  ASSERT_EQ(time.size(), 201U);
  const auto q = file.values("modal_coordinate");  // time × 4 modes
  ASSERT_EQ(q.size(), 4 * time.size());
  EXPECT_DOUBLE_EQ(q[2], 0.001);
  const auto vbm = file.values("vertical_bending_moment");  // time × 2 cuts
  ASSERT_EQ(vbm.size(), 2 * time.size());
  double largest = 0.0;
  for (const double v : vbm) largest = std::max(largest, std::abs(v));
  EXPECT_GT(largest, 0.0);
  EXPECT_TRUE(std::isfinite(largest));
  const auto wet = file.values("wet_frequency_estimate");
  ASSERT_EQ(wet.size(), 4U);
  EXPECT_GT(wet[2], 4.0);
  EXPECT_LT(wet[2], 6.0);  // below the dry 6 Hz: the water's added mass outweighs its restoring
  EXPECT_EQ(file.values("motion_heave").size(), time.size());
}

TEST(HydroelasticCase, RegularWaveRunCompletes) {
  const auto path =
      run_case(wigley_case("time: {time_step: 0.0025, duration: 0.4}\n"
                           "waves: {height: 0.002, period: 0.8, heading_deg: 180, ramp_periods: 0.25}\n"),
               "hydroelastic_wave");
  io::ResultsFile file(path);
  const auto heave = file.values("motion_heave");
  ASSERT_EQ(heave.size(), 161U);
  EXPECT_GT(std::abs(heave.back()), 0.0);
  EXPECT_EQ(file.values("wave_elevation").size(), heave.size());
}

// Bow slamming in a steep head wave (H/λ = 0.1, λ = L) on the fore quarter: the GWM impact force on
// the sections is projected on the modes and rings the girder at its wet 2-node frequency. The
// whipping part (split_whipping: the same ship without slamming run alongside) must be there and its
// spectral peak must sit at the wet 2-node estimate within the record's frequency resolution
// (1 / 3 s after the first second).
TEST(HydroelasticCase, BowSlammingRingsTheGirderAtItsWetTwoNodeFrequency) {
  std::string text = wigley_case(
      "time: {time_step: 0.0025, duration: 4.0}\n"
      "waves: {height: 0.1, period: 0.8, heading_deg: 180, ramp_periods: 1}\n"
      "slamming: {sections: 11, x_range: [0.25, 0.48], contact_points: 40}\n"
      "split_whipping: true\n");
  text.replace(text.find("damping_ratio: 0.0"), 18, "damping_ratio: 0.02");
  const auto path = run_case(text, "hydroelastic_slamming");
  io::ResultsFile file(path);
  const auto time = file.values("time");
  const auto free = file.values("vertical_bending_moment_without_slamming");  // time × 2 cuts
  const auto whip = file.values("whipping_vertical_bending_moment");
  const auto impact = file.values("slamming_force_impact");
  ASSERT_EQ(whip.size(), 2 * time.size());
  double largest_impact = 0.0, largest_free = 0.0, largest_whip = 0.0;
  for (const double f : impact) largest_impact = std::max(largest_impact, f);
  for (std::size_t i = 0; i < whip.size(); i += 2) {  // midship cut
    largest_free = std::max(largest_free, std::abs(free[i]));
    largest_whip = std::max(largest_whip, std::abs(whip[i]));
  }
  EXPECT_GT(largest_impact, 0.0);
  // A presence check (the whipping part is more than round-off), not a measure of its size.
  EXPECT_GT(largest_whip, 0.05 * largest_free);
  // Spectral peak of the midship whipping VBM after the first second (direct DFT on a 1/3-Hz grid).
  std::vector<double> w, t;
  for (std::size_t i = 0; i < time.size(); ++i) {
    if (time[i] > 1.0) {
      w.push_back(whip[2 * i]);
      t.push_back(time[i]);
    }
  }
  double best = 0.0, peak = 0.0;
  for (double f = 1.0; f < 20.0; f += 1.0 / 3.0) {
    double c = 0.0, s = 0.0;
    for (std::size_t i = 0; i < w.size(); ++i) {
      c += w[i] * std::cos(2.0 * core::kPi * f * t[i]);
      s += w[i] * std::sin(2.0 * core::kPi * f * t[i]);
    }
    if (c * c + s * s > best) {
      best = c * c + s * s;
      peak = f;
    }
  }
  const double wet = file.values("wet_frequency_estimate")[2];
  std::printf("whipping peak %.3f Hz, wet 2-node estimate %.3f Hz\n", peak, wet);
  EXPECT_NEAR(peak, wet, 1.0 / 3.0);
}

// With the added-mass part applied too (ρḧPw: the load depends on the acceleration being solved
// for), the step iterates on q̈ (Aitken) until its relative change is below the tolerance; the
// explicit run of the impact part evaluates the load once per step.
TEST(HydroelasticCase, AccelerationDependentSlammingIsIteratedToConvergence) {
  std::string text = wigley_case(
      "time: {time_step: 0.0025, duration: 2.0}\n"
      "waves: {height: 0.1, period: 0.8, heading_deg: 180, ramp_periods: 1}\n"
      "slamming: {sections: 11, x_range: [0.25, 0.48], contact_points: 40, applied_force: dynamic}\n"
      "coupling: {iterations: 30, tolerance: 1.0e-9}\n");
  const auto path = run_case(text, "hydroelastic_slamming_dynamic");
  io::ResultsFile file(path);
  const auto iterations = file.values("coupling_iterations");
  double most = 0.0;
  for (const double it : iterations) most = std::max(most, it);
  EXPECT_GT(most, 1.0);   // the slams were iterated
  EXPECT_LT(most, 30.0);  // and converged before the limit
}

// At Fn 0.2 (double-body basis flow: the elastic modes' general m-terms, b0 and c0, the advected free
// surface) the calm-water ring of the 2-node mode stays at the wet estimate eig(K + C + c0, M + a0)
// within the bound of the zero-speed check (2 %, issue 12) and does not grow (no energy source).
TEST(HydroelasticCase, AtForwardSpeedTheRingStaysAtItsWetFrequencyAndDoesNotGrow) {
  const auto path = run_case(wigley_case("froude_number: 0.2\ntime: {time_step: 0.0025, duration: 1.5}\n"
                                         "initial: {mode: vertical_bending_2node, value: 0.001}\n"),
                             "hydroelastic_ring_speed");
  io::ResultsFile file(path);
  const auto time = file.values("time");
  const auto q = file.values("modal_coordinate");  // time × 4 modes
  std::vector<double> crossings;
  double first = 0.0, last = 0.0;
  for (std::size_t i = 0; i + 1 < time.size(); ++i) {
    const double a = q[4 * i + 2], b = q[4 * (i + 1) + 2];
    if (a < 0.0 && b >= 0.0) crossings.push_back(time[i] + (time[i + 1] - time[i]) * a / (a - b));
    if (4 * i < time.size()) first = std::max(first, std::abs(a));
    if (4 * i > 3 * time.size()) last = std::max(last, std::abs(a));
  }
  ASSERT_GE(crossings.size(), 5U);
  const double measured = static_cast<double>(crossings.size() - 1) / (crossings.back() - crossings.front());
  const double wet = file.values("wet_frequency_estimate")[2];
  std::printf("Fn 0.2: 2-node ring %.4f Hz, wet estimate %.4f Hz; |q| %.3e -> %.3e\n", measured, wet, first,
              last);
  EXPECT_NEAR(measured / wet, 1.0, 0.02);
  EXPECT_LT(last, 1.05 * first);
}

// `nonlinear: {froude_krylov: true, restoring: true}`: the weakly nonlinear FK and restoring on the
// deformed hull in a small wave (H/λ = 0.1 %) give the linear run's VBM, within the 2 % that
// hydroelastic_test (ModalNonlinearLoads.SmallAmplitudeRunEqualsTheLinearRun) reasons for the
// two discretisations and the second-order terms; the still water is subtracted (zero at t = 0).
TEST(HydroelasticCase, NonlinearLoadsInASmallWaveGiveTheLinearBendingMoment) {
  const std::string waves =
      "time: {time_step: 0.0025, duration: 0.8}\n"
      "waves: {height: 0.001, period: 0.8, heading_deg: 180, ramp_periods: 0.5}\n";
  const auto linear = io::ResultsFile(run_case(wigley_case(waves), "hydroelastic_linear_small"))
                          .values("vertical_bending_moment");
  const auto nonlinear =
      io::ResultsFile(run_case(wigley_case(waves + "nonlinear: {froude_krylov: true, restoring: true}\n"),
                               "hydroelastic_nonlinear_small"))
          .values("vertical_bending_moment");
  ASSERT_EQ(linear.size(), nonlinear.size());
  EXPECT_EQ(nonlinear[0], 0.0);
  // `hydroflex check` says that the nonlinear loads are on.
  auto doc = io::CaseDocument::parse(wigley_case("nonlinear: {froude_krylov: true, restoring: true}\n"),
                                     "hydroelastic.yaml", HYDROFLEX_TEST_BINARY_DIR);
  bool mentioned = false;
  for (const auto& line : prepare_case(doc)->check_report()) mentioned |= line.rfind("nonlinear:", 0) == 0;
  EXPECT_TRUE(mentioned);
  double difference = 0.0, largest = 0.0;
  for (std::size_t i = 0; i < linear.size(); ++i) {
    difference = std::max(difference, std::abs(nonlinear[i] - linear[i]));
    largest = std::max(largest, std::abs(linear[i]));
  }
  std::printf("VBM nonlinear vs linear, H/lambda 0.1 %%: %.3e relative\n", difference / largest);
  EXPECT_GT(largest, 0.0);
  EXPECT_LT(difference, 0.02 * largest);
}

TEST(HydroelasticCase, BadInputNamesTheKey) {
  EXPECT_NE(problems_of(wigley_case("waves: {height: 0.01}\n")).find("period"), std::string::npos);
  EXPECT_NE(problems_of(wigley_case("initial: {mode: torsion, value: 1.0}\n")).find("initial.mode"),
            std::string::npos);
  EXPECT_NE(problems_of(wigley_case("time: {time_step: 0.05, duration: 1.0}\n")).find("time.time_step"),
            std::string::npos);
  EXPECT_NE(problems_of(wigley_case("split_whipping: true\n")).find("split_whipping"), std::string::npos);
  EXPECT_NE(problems_of(wigley_case("slamming: {sections: 5}\n")).find("slamming.x_range"),
            std::string::npos);
  EXPECT_NE(problems_of(wigley_case("slamming: {sections: 5, x_range: [0.6, 0.9]}\n")).find("slamming"),
            std::string::npos);
  std::string heavy = wigley_case("");
  heavy.replace(heavy.find("mass_per_length: 2.7778"), 23, "mass_per_length: 3.0");
  EXPECT_NE(problems_of(heavy).find("beam"), std::string::npos);
  std::string no_beam = wigley_case("");
  no_beam.erase(no_beam.find("  beam:\n"), no_beam.find("  elastic_modes:") - no_beam.find("  beam:\n"));
  EXPECT_NE(problems_of(no_beam).find("structure.beam"), std::string::npos);
  EXPECT_NE(problems_of(wigley_case("nonlinear: {froude_krylov: true}\n")).find("nonlinear.froude_krylov"),
            std::string::npos);
  EXPECT_NE(problems_of(wigley_case("nonlinear: {froude_krylov: true, restoring: true, stretching: cubic}\n"))
                .find("nonlinear.stretching"),
            std::string::npos);
  std::string variant_a = wigley_case("");
  variant_a.replace(variant_a.find("model: modes"), 12, "model: beam");
  EXPECT_NE(problems_of(variant_a).find("structure.model"), std::string::npos);
}

}  // namespace
}  // namespace hydroflex::cases
