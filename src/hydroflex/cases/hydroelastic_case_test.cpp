// `case: hydroelastic` end to end on a flexible Wigley hull: the run writes the modal coordinates,
// the rigid motions and the VBM at the cuts; bad input names the key. The physics is verified in
// hydroelastic_test (library) and docs/validation.md.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "hydroflex/cases/case_kind.hpp"
#include "hydroflex/cases/killed_run_fixture.hpp"
#include "hydroflex/core/constants.hpp"
#include "hydroflex/core/error.hpp"
#include "hydroflex/geometry/wigley_hull.hpp"
#include "hydroflex/io/case_reader.hpp"
#include "hydroflex/io/results_writer.hpp"
#include "hydroflex/rankine/ship_mesh.hpp"
#include "hydroflex/slamming/ship_slamming_sections.hpp"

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

/// The damping ratio of the 2-node ring (modal coordinate 2 of `num_modes`) in results.nc `path`:
/// the logarithmic decrement between its first and last positive peaks.
double ring_damping_ratio(const std::filesystem::path& path, std::size_t num_modes) {
  io::ResultsFile file(path);
  const auto q = file.values("modal_coordinate");  // time × modes
  std::vector<double> peaks;
  for (std::size_t i = 1; i + 1 < q.size() / num_modes; ++i) {
    const double a = q[num_modes * (i - 1) + 2], b = q[num_modes * i + 2], c = q[num_modes * (i + 1) + 2];
    if (b > a && b >= c && b > 0.0) peaks.push_back(b);
  }
  return std::log(peaks.front() / peaks.back()) / (2.0 * core::kPi * static_cast<double>(peaks.size() - 1));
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
  // The mode shapes at the 21 beam nodes: heave is 1 everywhere; the 2-node mode is symmetric about
  // midship on this uniform free-free beam.
  const auto nodes = file.values("beam_node_x");
  const auto deflection = file.values("mode_deflection");  // mode × node
  ASSERT_EQ(nodes.size(), 21U);
  ASSERT_EQ(deflection.size(), 4 * nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) EXPECT_DOUBLE_EQ(deflection[i], 1.0);
  EXPECT_NEAR(deflection[2 * 21], deflection[2 * 21 + 20], 1e-9 * std::abs(deflection[2 * 21]));
}

// `structure.integrator: abm4`: the ring runs with ABM4 (two evaluations per step, each at least two
// force calls: the iterated acceleration confirms itself), rings at the same wet frequency estimate,
// and `hydroflex check` states ABM4's limit; an unknown scheme names the key.
TEST(HydroelasticCase, Abm4IntegratorRunsTheRingAndCheckStatesItsLimit) {
  std::string text = wigley_case(
      "time: {time_step: 0.0025, duration: 0.25}\ninitial: {mode: "
      "vertical_bending_2node, value: 0.001}\n");
  text.replace(text.find("  damping_ratio: 0.0\n"), 20, "  damping_ratio: 0.0\n  integrator: abm4\n");
  io::ResultsFile file(run_case(text, "hydroelastic_abm4"));
  const auto time = file.values("time");
  ASSERT_EQ(time.size(), 101U);
  const auto calls = file.values("coupling_iterations");
  ASSERT_EQ(calls.size(), time.size());
  for (std::size_t i = 1; i < calls.size(); ++i) EXPECT_GE(calls[i], 4.0) << i;
  const auto q = file.values("modal_coordinate");
  EXPECT_DOUBLE_EQ(q[2], 0.001);
  EXPECT_TRUE(std::isfinite(q.back()));
  EXPECT_LT(std::abs(q[4 * 100 + 2]), 0.0011);  // undamped and not growing
  auto doc = io::CaseDocument::parse(text, "hydroelastic.yaml", HYDROFLEX_TEST_BINARY_DIR);
  bool stated = false;
  for (const auto& line : prepare_case(doc)->check_report()) stated |= line.find("ABM4") != std::string::npos;
  EXPECT_TRUE(stated);
  std::string unknown = text;
  unknown.replace(unknown.find("integrator: abm4"), 16, "integrator: rk4");
  EXPECT_NE(problems_of(unknown).find("structure.integrator"), std::string::npos);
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

// `cache_directory`: the first run writes the flow operators (and at speed the growth probe's
// result), the second reads them, and the two runs' records agree bit for bit.
TEST(HydroelasticCase, ASecondRunOfTheMeshReadsTheFlowCacheAndGivesTheSameResults) {
  const auto cache = std::filesystem::path(HYDROFLEX_TEST_BINARY_DIR) / "hydroelastic_flow_cache";
  std::filesystem::remove_all(cache);
  const std::string text =
      wigley_case("speed: 0.3\ncache_directory: " + cache.string() +
                  "\ntime: {time_step: 0.0025, duration: 0.2}\n"
                  "waves: {height: 0.002, period: 0.8, heading_deg: 180, ramp_periods: 0.25}\n");
  const auto first = run_case(text, "hydroelastic_flow_cache_first");
  int operators = 0, probes = 0;
  std::map<std::string, std::filesystem::file_time_type> written;
  for (const auto& entry : std::filesystem::directory_iterator(cache)) {
    operators += entry.path().extension() == ".operators";
    probes += entry.path().extension() == ".probe";
    written[entry.path().filename().string()] = entry.last_write_time();
  }
  EXPECT_EQ(operators, 1);
  EXPECT_EQ(probes, 1);
  {  // `hydroflex check` says what the folder holds
    auto doc = io::CaseDocument::parse(text, "hydroelastic.yaml", HYDROFLEX_TEST_BINARY_DIR);
    const auto lines = prepare_case(doc)->check_report();
    const bool listed = std::any_of(lines.begin(), lines.end(), [](const std::string& line) {
      return line.find("flow cache") != std::string::npos &&
             line.find("1 operator file(s)") != std::string::npos;
    });
    EXPECT_TRUE(listed);
  }
  const auto second = run_case(text, "hydroelastic_flow_cache_second");
  for (const auto& entry : std::filesystem::directory_iterator(cache))  // read, not rewritten
    EXPECT_EQ(entry.last_write_time(), written[entry.path().filename().string()]) << entry.path();
  io::ResultsFile a(first), b(second);
  for (const char* name : {"motion_heave", "motion_pitch", "modal_coordinate", "vertical_bending_moment"}) {
    const auto x = a.values(name), y = b.values(name);
    ASSERT_EQ(x.size(), y.size()) << name;
    ASSERT_FALSE(x.empty()) << name;
    for (std::size_t i = 0; i < x.size(); ++i) ASSERT_EQ(x[i], y[i]) << name << " at " << i;
  }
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

// With `elastic_wave_radiation: false` the elastic modes move the water through their local flow
// (a0) alone and radiate no waves: an undamped 2-node ring at zero speed keeps its amplitude (only
// its weak coupling to heave and pitch, whose motion does radiate, takes energy), at the same wet
// frequency estimate (a0 is the same).
TEST(HydroelasticCase, WithoutElasticWaveRadiationAnUndampedRingKeepsItsAmplitude) {
  const auto ring = [](const std::string& extra, const std::string& directory) {
    const auto path = run_case(wigley_case("time: {time_step: 0.0025, duration: 1.5}\n"
                                           "initial: {mode: vertical_bending_2node, value: 0.001}\n" +
                                           extra),
                               directory);
    io::ResultsFile file(path);
    const auto time = file.values("time");
    const auto q = file.values("modal_coordinate");  // time × 4 modes
    double first = 0.0, last = 0.0;
    for (std::size_t i = 0; i < time.size(); ++i) {
      const double a = std::abs(q[4 * i + 2]);
      if (4 * i < time.size()) first = std::max(first, a);
      if (4 * i > 3 * time.size()) last = std::max(last, a);
    }
    return last / first;
  };
  const double local = ring("elastic_wave_radiation: false\n", "hydroelastic_ring_local");
  const double coupled = ring("", "hydroelastic_ring_coupled");
  std::printf("2-node ring envelope, last quarter / first quarter: local %.5f, coupled %.5f\n", local,
              coupled);
  EXPECT_NEAR(local, 1.0, 0.01);
  // The option acts: without the elastic modes' forcing the free surface responds differently (the
  // envelope above is near 1 either way on this hull, so it alone would not show it).
  EXPECT_NE(local, coupled);
}

// At forward speed the local flow's damping b0 is antisymmetric (Tuck's theorem), so it takes no
// energy from a mode: a ring with 2 % structural damping decays at Fn 0.2 at about its zero-speed
// rate (the free surface's own small share aside). On this Wigley grid the computed b0's diagonal is
// small, so the run with `elastic_local_damping: computed` (printed beside) decays alike and this
// test does not tell the two forms apart: ElasticLocalDampingCorrectionIsConfirmedByTucksFormOnTheDtc
// below does, on the DTC at 18 kn.
TEST(HydroelasticCase, AtForwardSpeedTheLocalFlowDoesNotDampOrDriveTheRing) {
  const auto decay = [](const std::string& extra, const std::string& directory) {
    std::string text = wigley_case(
        "time: {time_step: 0.0025, duration: 1.5}\n"
        "initial: {mode: vertical_bending_2node, value: 0.001}\n" +
        extra);
    text.replace(text.find("damping_ratio: 0.0"), 18, "damping_ratio: 0.02");
    return ring_damping_ratio(run_case(text, directory), 4);
  };
  const double still = decay("", "hydroelastic_decay_0");
  const double moving = decay("froude_number: 0.2\n", "hydroelastic_decay_speed");
  const double computed =
      decay("froude_number: 0.2\nelastic_local_damping: computed\n", "hydroelastic_decay_speed_computed");
  std::printf("2-node ring damping ratio: Fn 0 %.5f, Fn 0.2 %.5f (computed b0: %.5f)\n", still, moving,
              computed);
  EXPECT_NEAR(moving / still, 1.0, 0.2);
}

/// A point of the classic Wigley hull of wigley_case below the waterline: y = (B/2)(1 − ξ²)(1 − ζ²).
std::string wigley_point(double x, double z) {
  const double xi = 2.0 * x, zeta = z / 0.0625;
  return fmt::format("[{}, {:.9f}, {}]", x, 0.05 * (1.0 - xi * xi) * (1.0 - zeta * zeta), z);
}

// Sensors on the bow of the flexible Wigley slam: two force panels and a pressure gauge read the GWM
// pressure of the sections they lie on; the parts add up to the total; sensor_peak_mean3 is the mean
// of the three largest peaks; every sensor sees an impact part. The Wigley bow is no flare (steep V
// sections, vertical sides above the waterline, and the bow goes under in this wave), so its force
// peaks are hydrostatic; the seed's finding that the impact part dominates the force peak of a flare
// sensor is checked on the 6750 TEU bow flare (docs/validation.md).
TEST(HydroelasticCase, BowSensorsRecordForcesWithTheirImpactPartAndPeakMeans) {
  const std::string sensors = "sensors:\n  - {name: F1, position: " + wigley_point(0.40, -0.02) +
                              ", size: [0.02, 0.01]}\n  - {name: F2, position: " + wigley_point(0.44, -0.03) +
                              ", area: 1.0e-4}\n  - {name: P1, position: " + wigley_point(0.40, -0.035) +
                              "}\n";
  const auto path =
      run_case(wigley_case("time: {time_step: 0.0025, duration: 2.0}\n"
                           "waves: {height: 0.1, period: 0.8, heading_deg: 180, ramp_periods: 1}\n"
                           "slamming: {sections: 11, x_range: [0.25, 0.48], contact_points: 40}\n" +
                           sensors),
               "hydroelastic_sensors");
  io::ResultsFile file(path);
  const auto time = file.values("time");
  const auto force = file.values("sensor_force");
  const auto impact = file.values("sensor_force_impact");
  const auto added = file.values("sensor_force_added_mass");
  const auto hydrostatic = file.values("sensor_force_hydrostatic");
  const auto pressure = file.values("sensor_pressure");
  const auto pressure_impact = file.values("sensor_pressure_impact");
  const auto peaks = file.values("sensor_peak_mean3");
  const auto x = file.values("sensor_x");
  ASSERT_EQ(force.size(), 3 * time.size());
  ASSERT_EQ(peaks.size(), 3U);
  EXPECT_DOUBLE_EQ(x[1], 0.44);  // the hull file frame
  for (std::size_t k = 0; k < 3; ++k) {
    std::vector<double> series;
    std::size_t largest = 0;
    for (std::size_t i = 0; i < time.size(); ++i) {
      const std::size_t j = 3 * i + k;
      series.push_back(k < 2 ? force[j] : pressure[j]);
      if (k == 2) {
        EXPECT_TRUE(std::isnan(force[j]));  // a pressure gauge has no force
        continue;
      }
      EXPECT_NEAR(force[j], impact[j] + added[j] + hydrostatic[j], 1e-12 * std::abs(force[j]) + 1e-12);
      if (force[j] > force[3 * largest + k]) largest = i;
    }
    EXPECT_DOUBLE_EQ(peaks[k], slamming::mean_of_largest_peaks(series));
    EXPECT_GT(peaks[k], 0.0) << k;
    double impact_peak = 0.0;
    for (std::size_t i = 0; i < time.size(); ++i)
      impact_peak = std::max(impact_peak, (k < 2 ? impact : pressure_impact)[3 * i + k]);
    EXPECT_GT(impact_peak, 0.0) << k;  // every sensor was slammed
    if (k < 2) {
      const std::size_t j = 3 * largest + k;
      std::printf(
          "sensor F%zu: largest force %.4g N at t = %.3f s, impact part %.1f %%, added-mass %.1f %%, "
          "hydrostatic %.1f %%; peak mean of 3: %.4g N\n",
          k + 1, force[j], time[largest], 100.0 * impact[j] / force[j], 100.0 * added[j] / force[j],
          100.0 * hydrostatic[j] / force[j], peaks[k]);
    }
  }
}

// The seed's finding on a ship (Fig. 18): on the 6750 TEU bow flare the impact part dominates the
// force peak of the foremost panels. The example case itself (examples/), shortened to the ramp and
// two wave periods and without the split_whipping companion run. Which panels this holds for, and
// the share, are reported in docs/validation.md.
TEST(HydroelasticCase, OnTheContainershipFlareTheImpactPartDominatesTheForcePeak) {
  const std::filesystem::path example =
      std::filesystem::path(HYDROFLEX_SOURCE_DIR) / "examples" / "hydroelastic_6750teu_slamming.yaml";
  const std::string hull =
      std::string(HYDROFLEX_SHARED_DIR) + "/hulls/issc2021_6750teu/surface_mesh_mode_scale.hst";
  if (!std::filesystem::exists(hull)) GTEST_SKIP() << "hull missing: " << hull;
  std::ifstream in(example);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string step = "time: {time_step: 0.003}";
  ASSERT_NE(text.find(step), std::string::npos);
  text.replace(text.find(step), step.size(), "time: {time_step: 0.003, duration: 8.5}");
  text.replace(text.find("split_whipping: true"), 20, "split_whipping: false");
  auto doc = io::CaseDocument::parse(text, example.string(), example.parent_path());
  auto run = prepare_case(doc);
  ASSERT_NE(run, nullptr);
  const auto out = std::filesystem::path(HYDROFLEX_TEST_BINARY_DIR) / "hydroelastic_6750teu_sensors";
  std::filesystem::remove_all(out);
  (void)run->run(RunContext{out, 0, core::Verbosity::quiet, example.string()});
  io::ResultsFile file(out / "results.nc");
  const auto time = file.values("time");
  const auto x = file.values("sensor_x");
  const auto force = file.values("sensor_force");
  const auto impact = file.values("sensor_force_impact");
  const std::size_t ns = x.size();
  int checked = 0;
  for (std::size_t k = 0; k < ns; ++k) {
    if (!(x[k] > 4.1) || std::isnan(force[k])) continue;  // the foremost force panels
    std::size_t largest = 0;
    for (std::size_t i = 0; i < time.size(); ++i)
      if (force[ns * i + k] > force[ns * largest + k]) largest = i;
    const double total = force[ns * largest + k], part = impact[ns * largest + k];
    std::printf("6750 TEU panel %zu at x = %.3f m: force peak %.4g N at t = %.3f s, impact part %.4g N\n", k,
                x[k], total, time[largest], part);
    EXPECT_GT(total, 0.0);
    EXPECT_GT(part, 0.5 * total) << k;  // dominates: more than half of the total at its peak
    ++checked;
  }
  EXPECT_EQ(checked, 4);
}

/// The standard deviation of the samples of column `column` (of `columns`) from sample `first` on.
double column_standard_deviation(const std::vector<double>& values, std::size_t columns, std::size_t column,
                                 std::size_t first) {
  double sum = 0.0, squares = 0.0;
  std::size_t count = 0;
  for (std::size_t i = first * columns + column; i < values.size(); i += columns) {
    sum += values[i];
    ++count;
  }
  const double mean = sum / static_cast<double>(count);
  for (std::size_t i = first * columns + column; i < values.size(); i += columns)
    squares += (values[i] - mean) * (values[i] - mean);
  return std::sqrt(squares / static_cast<double>(count));
}

// The flexible Wigley with bow slamming in a JONSWAP head sea: after the run results.nc holds the
// statistics of the VBM and the VSF at every cut (with and without slamming, the whipping factors of
// both signs, Gumbel block maxima and the design extremes) and of the sensor loads, computed from
// the very series the run recorded (their standard deviations after the ramp).
TEST(HydroelasticCase, AnIrregularSeaRunWritesTheLoadStatisticsOfCutsAndSensors) {
  std::string text = wigley_case(
      "time: {time_step: 0.0035, duration: 12.0}\n"
      "waves: {spectrum: jonswap, hs: 0.08, tp: 1.0, components: 100, seed: 2, ramp_time: 2.0}\n"
      "statistics: {extreme_duration: 3600}\n"
      "slamming: {sections: 11, x_range: [0.25, 0.48], contact_points: 40}\n"
      "split_whipping: true\n"
      "sensors:\n  - {name: P1, position: " +
      wigley_point(0.40, -0.035) + "}\n");
  text.replace(text.find("damping_ratio: 0.0"), 18, "damping_ratio: 0.02");
  const auto path = run_case(text, "hydroelastic_sea_statistics");
  io::ResultsFile file(path);
  for (const char* name :
       {"vbm_peak", "vbm_trough", "vbm_peak_gumbel_location", "vbm_peak_extreme_weibull",
        "vbm_trough_extreme_gumbel", "whipping_factor", "whipping_factor_sagging", "vbm_spectrum", "vsf_peak",
        "vsf_trough_without_slamming", "vsf_whipping_factor", "vsf_whipping_factor_sagging_high",
        "vsf_spectrum", "sensor_load_peak", "sensor_load_peak_weibull_shape",
        "sensor_load_peak_extreme_gumbel", "statistics_block_duration", "statistics_extreme_duration"})
    EXPECT_TRUE(file.has_variable(name)) << name;
  EXPECT_FALSE(file.has_variable("sensor_load_trough"));
  EXPECT_DOUBLE_EQ(file.values("statistics_extreme_duration")[0], 3600.0);
  const std::size_t first = 572;  // the ramp, 2 s at 0.0035 s
  const auto vsf = file.values("vertical_shear_force");
  const auto vsf_free = file.values("vertical_shear_force_without_slamming");
  const auto std_vsf = file.values("vsf_standard_deviation");
  const auto std_vsf_free = file.values("vsf_standard_deviation_without_slamming");
  ASSERT_EQ(std_vsf.size(), 2U);
  for (std::size_t c = 0; c < 2; ++c) {
    EXPECT_NEAR(std_vsf[c], column_standard_deviation(vsf, 2, c, first), 1e-9 * std_vsf[c]) << c;
    EXPECT_NEAR(std_vsf_free[c], column_standard_deviation(vsf_free, 2, c, first), 1e-9 * std_vsf_free[c]);
  }
  // The sensor's slam peaks: the largest lies between the mean and the record's largest sample.
  const auto pressure = file.values("sensor_pressure");
  double largest = 0.0, mean = 0.0;
  for (std::size_t i = first; i < pressure.size(); ++i) {
    largest = std::max(largest, pressure[i]);
    mean += pressure[i] / static_cast<double>(pressure.size() - first);
  }
  const double peak = file.values("sensor_load_peak")[0];
  EXPECT_GT(peak, 0.0);
  EXPECT_LE(peak, largest - mean + 1e-9 * largest);
  EXPECT_NEAR(file.values("sensor_load_standard_deviation")[0],
              column_standard_deviation(pressure, 1, 0, first), 1e-9 * largest);
  EXPECT_EQ(file.global_attribute("status"), "complete");
}

/// A slamming run with split_whipping and sensors, long enough to be killed in the middle.
std::string resumable_case() {
  return wigley_case(
      "time: {time_step: 0.0025, duration: 4.0}\n"
      "waves: {height: 0.1, period: 0.8, heading_deg: 180, ramp_periods: 1}\n"
      "slamming: {sections: 11, x_range: [0.25, 0.48], contact_points: 40}\n"
      "split_whipping: true\n"
      "sensors:\n  - {name: P1, position: " +
      wigley_point(0.40, -0.035) + "}\n");
}

// Not a test by itself: the run that KilledRunResumesToTheUninterruptedResults starts in a fresh
// process (exec of this program, so that no OpenMP thread pool crosses a fork) and kills.
TEST(HydroelasticCase, DISABLED_RunToBeKilled) {
  const char* dir = std::getenv("HYDROFLEX_KILLED_RUN_DIR");
  ASSERT_NE(dir, nullptr);
  auto doc = io::CaseDocument::parse(resumable_case(), "hydroelastic.yaml", HYDROFLEX_TEST_BINARY_DIR);
  auto prepared = prepare_case(doc);
  (void)prepared->run(RunContext{dir, 0, core::Verbosity::quiet, "hydroelastic.yaml"});
}

// A coupled run killed (SIGKILL) in the middle and continued with `run --resume` from its last
// checkpoint (free surface, structure, slamming events, the ship without slamming) ends with
// results.nc bitwise equal to an uninterrupted run's; a changed case is refused with its key.
TEST(HydroelasticCase, KilledRunResumesToTheUninterruptedResults) {
  const std::string text = resumable_case();
  const auto base = std::filesystem::path(HYDROFLEX_TEST_BINARY_DIR);
  const auto killed_dir = base / "hydroelastic_killed";
  const auto whole_dir = base / "hydroelastic_whole";
  std::filesystem::remove_all(killed_dir);
  std::filesystem::remove_all(whole_dir);
  setenv("HYDROFLEX_FLUSH_INTERVAL_S", "0.01", 1);
  setenv("HYDROFLEX_KILLED_RUN_DIR", killed_dir.c_str(), 1);
  // Killed at a random step between 100 and 600 of the 1 600.
  ASSERT_TRUE(kill_run_at_random_step("hydroelastic_case_test", "HydroelasticCase.DISABLED_RunToBeKilled",
                                      killed_dir, 100, 600))
      << "the run ended before the kill: make it longer";
  std::size_t killed_steps = 0;
  {
    io::ResultsFile killed(killed_dir / "results.nc");
    ASSERT_EQ(killed.global_attribute("status"), "incomplete");
    killed_steps = killed.dimension("time");
  }
  const auto run = [&](const std::filesystem::path& dir, bool resume, const std::string& case_text) {
    auto doc = io::CaseDocument::parse(case_text, "hydroelastic.yaml", HYDROFLEX_TEST_BINARY_DIR);
    auto prepared = prepare_case(doc);
    RunContext context{dir, 0, core::Verbosity::quiet, "hydroelastic.yaml"};
    context.resume = resume;
    return prepared->run(context);
  };
  std::string changed = text;
  changed.replace(changed.find("height: 0.1,"), 12, "height: 0.09,");
  try {
    (void)run(killed_dir, true, changed);
    ADD_FAILURE() << "a changed case was resumed";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.problems().front().key_path, "waves.height");
  }
  const auto resumed = run(killed_dir, true, text);
  const auto whole = run(whole_dir, false, text);
  unsetenv("HYDROFLEX_FLUSH_INTERVAL_S");
  io::ResultsFile a(killed_dir / "results.nc");
  io::ResultsFile b(whole_dir / "results.nc");
  EXPECT_EQ(a.global_attribute("status"), "complete");
  EXPECT_GT(a.global_number("resumed_at_step"), 0.0);
  expect_bitwise_equal(
      a, b,
      {"time", "modal_coordinate", "modal_velocity", "vertical_bending_moment", "vertical_shear_force",
       "vertical_bending_moment_without_slamming", "whipping_vertical_bending_moment", "slamming_force",
       "slamming_force_impact", "section_penetration", "modal_slamming_force", "sensor_pressure",
       "sensor_peak_mean3", "motion_heave", "motion_pitch", "wave_elevation"},
      killed_steps);
  // The summary's running values (restored from the checkpoint) agree too.
  const auto peaks = [](const core::RunSummary& summary) {
    std::string found;
    for (const auto& note : summary.notes) {
      if (note.rfind("VBM at", 0) == 0 || note.rfind("sensor peaks", 0) == 0 ||
          note.rfind("coupling", 0) == 0)
        found += note + "\n";
    }
    return found;
  };
  EXPECT_EQ(peaks(resumed), peaks(whole));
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
  const std::string slamming = "slamming: {sections: 5, x_range: [0.25, 0.48], contact_points: 20}\n";
  auto sensor_problems = [&](const std::string& sensors) {
    return problems_of(wigley_case(slamming + "sensors:\n" + sensors));
  };
  const std::string on_hull = wigley_point(0.40, -0.02);
  EXPECT_NE(sensor_problems("  - {position: " + on_hull + "}\n").find("sensors[0].name"), std::string::npos);
  EXPECT_NE(
      sensor_problems("  - {name: A, position: " + on_hull + "}\n  - {name: A, position: " + on_hull + "}\n")
          .find("sensors[1].name"),
      std::string::npos);
  EXPECT_NE(sensor_problems("  - {name: A, position: [0.40, 0.03, -0.02]}\n").find("off the hull"),
            std::string::npos);
  EXPECT_NE(
      sensor_problems("  - {name: A, position: " + wigley_point(0.1, -0.02) + "}\n").find("slamming range"),
      std::string::npos);
  EXPECT_NE(sensor_problems("  - {name: A, position: [0.40, 0.018, 0.08]}\n").find("above the deck"),
            std::string::npos);
  EXPECT_NE(
      sensor_problems("  - {name: A, position: " + on_hull + ", size: [0.01]}\n").find("sensors[0].size"),
      std::string::npos);
  EXPECT_NE(problems_of(wigley_case("sensors:\n  - {name: A, position: " + on_hull + "}\n")).find("sensors"),
            std::string::npos);
  // `hydroflex check` places the sensors as the run does (no tables) and names a bad one.
  {
    auto doc = io::CaseDocument::parse(
        wigley_case(slamming + "sensors:\n  - {name: A, position: [0.40, 0.03, -0.02]}\n"),
        "hydroelastic.yaml", HYDROFLEX_TEST_BINARY_DIR);
    auto prepared = prepare_case(doc);
    std::string problems;
    try {
      (void)prepared->check_report();
    } catch (const core::InputError& e) {
      problems = e.what();
    }
    EXPECT_NE(problems.find("off the hull"), std::string::npos) << problems;
  }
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
}

/// `text` (a wigley_case) with `structure.model: beam` (Variant A).
std::string beam_model(std::string text) {
  text.replace(text.find("model: modes"), 12, "model: beam");
  return text;
}

/// The largest |value| of the first of two cuts (midship) in a time × 2 record.
double midship_peak(const std::vector<double>& record) {
  double peak = 0.0;
  for (std::size_t i = 0; i < record.size(); i += 2) peak = std::max(peak, std::abs(record[i]));
  return peak;
}

// `model: beam` writes the modal run's variables in the same modes: the calm-water 2-node ring
// (0.5 s) starts from the same modal coordinate and its midship VBM (force summation) follows the
// modal run's within the 2-node frequency difference of the two (docs/validation.md).
TEST(HydroelasticCase, BeamModelWritesTheModalRunsVariables) {
  const std::string ring = wigley_case(
      "time: {time_step: 0.0025, duration: 0.5}\ninitial: {mode: vertical_bending_2node, value: 0.001}\n");
  const auto a_path = run_case(beam_model(ring), "hydroelastic_beam_ring");
  const auto b_path = run_case(ring, "hydroelastic_beam_ring_modal");
  io::ResultsFile a(a_path), b(b_path);
  const auto time = a.values("time");
  ASSERT_EQ(time.size(), 201U);
  const auto q = a.values("modal_coordinate");
  ASSERT_EQ(q.size(), 4 * time.size());
  EXPECT_NEAR(q[2], 0.001, 1e-15);
  EXPECT_EQ(a.values("motion_heave").size(), time.size());
  EXPECT_EQ(a.values("mode_deflection"), b.values("mode_deflection"));
  const auto wet = a.values("wet_frequency_estimate");
  ASSERT_EQ(wet.size(), 4U);
  EXPECT_NEAR(wet[2], b.values("wet_frequency_estimate")[2], 0.01 * wet[2]);
  const double peak_a = midship_peak(a.values("vertical_bending_moment"));
  const double peak_b = midship_peak(b.values("vertical_bending_moment"));
  const double modal_a = midship_peak(a.values("vertical_bending_moment_modal"));
  std::printf("ring VBM midship peak: beam %.5g N m (element forces %.5g), modes %.5g N m (%+.2f %%)\n",
              peak_a, modal_a, peak_b, 100 * (peak_a / peak_b - 1));
  EXPECT_NEAR(peak_a / peak_b, 1.0, 0.05);
  EXPECT_NEAR(modal_a / peak_a, 1.0, 0.1);
}

// The whipping VBM peak of the flexible Wigley bow slam (BowSlammingRingsTheGirder…, 2 s) with
// `model: beam` against the modal run with its mode count raised until the truncation is below
// the issue's 5 % (2 and 6 elastic modes; the difference between them is reported).
TEST(HydroelasticCase, BeamModelWhippingPeakMatchesTheModalRun) {
  std::string text = wigley_case(
      "time: {time_step: 0.0025, duration: 2.0}\n"
      "waves: {height: 0.1, period: 0.8, heading_deg: 180, ramp_periods: 1}\n"
      "slamming: {sections: 11, x_range: [0.25, 0.48], contact_points: 40}\n"
      "split_whipping: true\n");
  text.replace(text.find("damping_ratio: 0.0"), 18, "damping_ratio: 0.02");
  std::string six = text;
  six.replace(six.find("elastic_modes: 2"), 16, "elastic_modes: 6");
  const auto start = std::chrono::steady_clock::now();
  const double a = midship_peak(io::ResultsFile(run_case(beam_model(text), "hydroelastic_beam_whip"))
                                    .values("whipping_vertical_bending_moment"));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double b2 = midship_peak(io::ResultsFile(run_case(text, "hydroelastic_beam_whip_b2"))
                                     .values("whipping_vertical_bending_moment"));
  const double b6 = midship_peak(
      io::ResultsFile(run_case(six, "hydroelastic_beam_whip_b6")).values("whipping_vertical_bending_moment"));
  std::printf(
      "whipping VBM midship peak: beam %.5g N m (%.1f s), modes 2: %.5g, 6: %.5g (2 vs 6 %+.2f %%, beam vs 6 "
      "%+.2f %%)\n",
      a, seconds, b2, b6, 100 * (b2 / b6 - 1), 100 * (a / b6 - 1));
  EXPECT_GT(a, 0.0);
  EXPECT_NEAR(a / b6, 1.0, 0.05);
}

// `model: beam` reuses the modal run's checks (the beam's mass against the hydrostatics) and adds
// its own: a beam that does not cover the wetted hull, and the parts not built for it.
TEST(HydroelasticCase, BeamModelBadInputNamesTheKey) {
  std::string heavy = beam_model(wigley_case(""));
  heavy.replace(heavy.find("mass_per_length: 2.7778"), 23, "mass_per_length: 3.0");
  EXPECT_NE(problems_of(heavy).find("expected the beam to carry the displacement"), std::string::npos);
  std::string short_beam = beam_model(wigley_case("time: {time_step: 0.0025, duration: 0.01}\n"));
  short_beam.replace(short_beam.find("x_aft: -0.5"), 11, "x_aft: -0.45");
  short_beam.replace(short_beam.find("length: 1.0\n    elements"), 11, "length: 0.9");
  short_beam.replace(short_beam.find("{x: -0.5, mass_per_length: 2.7778"), 33,
                     "{x: -0.45, mass_per_length: 3.0864");
  EXPECT_NE(problems_of(short_beam).find("structure.beam"), std::string::npos) << problems_of(short_beam);
  EXPECT_NE(problems_of(beam_model(wigley_case("nonlinear: {froude_krylov: true}\n")))
                .find("nonlinear.froude_krylov"),
            std::string::npos);
}

// The discriminating check of `elastic_local_damping` (docs/theory/hydroelastic.md §9), on the mesh
// where it matters: the DTC of Table 1 at model scale (case_17_model_scale.yaml, brought back to the
// double-body basis flow that b0 and Tuck's form are about, and to the 469 half-hull panels, the 20
// free-surface panels per L and the time step that the check was made on) at 18 kn full scale, a calm-water
// 2-node ring with the 2 % structural damping. With b0 as formed by the hull gradient (`computed`) its
// diagonal cancels the structural damping and the ring hardly decays; the default keeps b0's antisymmetric
// part and the ring decays at nearly the structural rate; Tuck's form (`hull_advection: tuck`), whose b0 is
// antisymmetric by construction, applied as formed decays alike: the dropped diagonal was discretisation
// error. Bounds: the structural rate is 0.02 × f_dry/f_wet ≈ 0.014 of the wet mode, less what the free
// surface and the coupling take or give at speed (the two forms also differ in the memory flow's hull term,
// so their rings need not agree closely; docs/validation.md has the rates); `computed` must be below half of
// the structural rate, the other two above 0.01, 70 % of it.
TEST(HydroelasticCase, ElasticLocalDampingCorrectionIsConfirmedByTucksFormOnTheDtc) {
  std::ifstream in(std::filesystem::path(HYDROFLEX_SOURCE_DIR) /
                   "validation/dtc_table1/case_17_model_scale.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_NE(text.find("\nwaves:"), std::string::npos);
  text.erase(text.find("\nwaves:") + 1);  // calm water: no waves, cuts, slamming or sensors
  const auto replace = [&text](const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    if (at == std::string::npos) {
      ADD_FAILURE() << "case_17_model_scale.yaml has no `" << from << "`";
      return;
    }
    text.replace(at, from.size(), to);
  };
  replace("duration: 13.104", "duration: 1.8");
  replace("time_step: 0.0049302", "time_step: 0.0024651");
  replace("basis_flow: uniform\n", "");
  replace("panels: {stations: 60, girth: 14}", "panels: {stations: 40, girth: 10}");
  replace("panels_per_length: 40", "panels_per_length: 20");
  replace("num_side: 32", "num_side: 16");
  text.replace(
      text.find("dtc_segment_masses_model_scale.csv"), 34,
      std::string(HYDROFLEX_SOURCE_DIR) + "/validation/dtc_table1/dtc_segment_masses_model_scale.csv");
  text += "initial: {mode: vertical_bending_2node, value: 0.004}\n";
  const double computed =
      ring_damping_ratio(run_case(text + "elastic_local_damping: computed\n", "dtc_ring_b0_computed"), 5);
  const double corrected = ring_damping_ratio(run_case(text, "dtc_ring_b0_antisymmetric"), 5);
  const double tuck = ring_damping_ratio(
      run_case(text + "hull_advection: tuck\nelastic_local_damping: computed\n", "dtc_ring_b0_tuck"), 5);
  std::printf(
      "DTC model, 18 kn full scale: 2-node ring damping ratio: b0 computed %.5f, antisymmetric %.5f, "
      "Tuck's form as computed %.5f\n",
      computed, corrected, tuck);
  EXPECT_LT(computed, 0.5 * 0.014);
  EXPECT_GT(corrected, 0.01);
  EXPECT_GT(tuck, 0.01);
}

// `model: beam` with `nonlinear:` in a small wave (H/λ = 0.1 %) gives the linear beam run's VBM
// within the 2 % of NonlinearLoadsInASmallWaveGiveTheLinearBendingMoment (the same two
// discretisations and second-order terms; beam_ship_test NonlinearLoadsInASmallWaveGiveTheLinearRun
// reasons it for the nodal coordinates); the still water is subtracted (zero at t = 0).
TEST(HydroelasticCase, BeamModelWithNonlinearLoadsInASmallWaveGivesTheLinearBendingMoment) {
  const std::string waves =
      "time: {time_step: 0.0025, duration: 0.8}\n"
      "waves: {height: 0.001, period: 0.8, heading_deg: 180, ramp_periods: 0.5}\n";
  const auto linear =
      io::ResultsFile(run_case(beam_model(wigley_case(waves)), "hydroelastic_beam_linear_small"))
          .values("vertical_bending_moment");
  const auto nonlinear =
      io::ResultsFile(
          run_case(beam_model(wigley_case(waves + "nonlinear: {froude_krylov: true, restoring: true}\n")),
                   "hydroelastic_beam_nonlinear_small"))
          .values("vertical_bending_moment");
  ASSERT_EQ(linear.size(), nonlinear.size());
  EXPECT_EQ(nonlinear[0], 0.0);
  double difference = 0.0, largest = 0.0;
  for (std::size_t i = 0; i < linear.size(); ++i) {
    difference = std::max(difference, std::abs(nonlinear[i] - linear[i]));
    largest = std::max(largest, std::abs(linear[i]));
  }
  std::printf("model beam: VBM nonlinear vs linear, H/lambda 0.1 %%: %.3e relative\n", difference / largest);
  EXPECT_GT(largest, 0.0);
  EXPECT_LT(difference, 0.02 * largest);
}

/// The number after `key="` in a VTK file (NumberOfCells, NumberOfPoints of its first piece).
long vtk_count(const std::string& vtu, const std::string& key) {
  const auto at = vtu.find(key + "=\"");
  if (at == std::string::npos) return -1;
  return std::stol(vtu.substr(at + key.size() + 2));
}

// `output.paraview` with `model: beam`: the hull series holds one snapshot every `every` steps, each
// the whole hull (the flow's half body mirrored: the modal run's panel and point counts), with the
// hull moved by the nodal state and an elastic part that the wave makes nonzero.
TEST(HydroelasticCase, BeamModelWritesTheParaViewSeries) {
  const std::string text = wigley_case(
      "time: {time_step: 0.0025, duration: 0.05}\n"
      "waves: {height: 0.002, period: 0.8, heading_deg: 180, ramp_periods: 0.25}\n"
      "output: {paraview: {every: 5, magnification: 50.0}}\n");
  const auto a = run_case(beam_model(text), "hydroelastic_beam_paraview").parent_path() / "paraview";
  const auto b = run_case(text, "hydroelastic_beam_paraview_modal").parent_path() / "paraview";
  const auto read = [](const std::filesystem::path& path) {
    std::ifstream in(path);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  };
  const std::string series = read(a / "hull.pvd");
  std::size_t snapshots = 0;
  for (auto p = series.find("<DataSet"); p != std::string::npos; p = series.find("<DataSet", p + 1))
    ++snapshots;
  EXPECT_EQ(snapshots, 4U) << series;  // 20 steps, every 5
  EXPECT_TRUE(std::filesystem::exists(a / "free_surface_000003.vtu"));
  const std::string vtu_a = read(a / "hull_000003.vtu"), vtu_b = read(b / "hull_000003.vtu");
  // The whole hull: the flow's half body (wigley_case's ship-path mesh) and its mirror image.
  rankine::ShipMeshSettings settings;
  settings.hull.num_stations = 24;
  settings.hull.num_girth = 6;
  settings.free_surface.upstream_lengths = settings.free_surface.downstream_lengths = 1.5;
  settings.free_surface.side_lengths = 1.5;
  settings.free_surface.damping_lengths = 0.75;
  settings.free_surface.panels_per_length = 12;
  settings.free_surface.num_side = 10;
  const auto half_body =
      rankine::ship_mesh(geometry::WigleyHull::classic(1.0, 0.1, 0.0625, 0.0625).mesh(40, 8, 4), settings)
          .body;
  EXPECT_EQ(vtk_count(vtu_a, "NumberOfCells"), static_cast<long>(2 * half_body.size()));
  EXPECT_EQ(vtk_count(vtu_a, "NumberOfCells"), vtk_count(vtu_b, "NumberOfCells"));
  EXPECT_EQ(vtk_count(vtu_a, "NumberOfPoints"), vtk_count(vtu_b, "NumberOfPoints"));
  // The point array elastic_displacement (after <PointData>) is not zero: the wave bends the girder.
  const auto point_data = vtu_a.find("<PointData");
  ASSERT_NE(point_data, std::string::npos);
  const auto elastic = vtu_a.find("elastic_displacement", point_data);
  ASSERT_NE(elastic, std::string::npos);
  const auto begin = vtu_a.find('>', elastic) + 1;
  std::istringstream values(vtu_a.substr(begin, vtu_a.find('<', begin) - begin));
  double largest = 0.0;
  for (double v = 0.0; values >> v;) largest = std::max(largest, std::abs(v));
  EXPECT_GT(largest, 0.0);
}

}  // namespace
}  // namespace hydroflex::cases
