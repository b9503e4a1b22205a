// Ship slamming sections: cut → contour converter, prismatic wedge hull against the 2-D wedge,
// relative motion against a hand calculation, the table cache (hit, miss, corrupt files), the DTC
// bow, projections onto beam nodes and modes, bad input.
#include "hydroflex/slamming/ship_slamming_sections.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "hydroflex/core/error.hpp"
#include "hydroflex/geometry/mesh_readers.hpp"
#include "hydroflex/slamming/contact_point_table_cache.hpp"
#include "hydroflex/waves/airy_wave.hpp"

namespace hydroflex::slamming {
namespace {

using core::deg_to_rad;
using geometry::Face;
using geometry::HullMesh;
using geometry::Vec3;

/// A closed prism along x ∈ [x0, x1] whose cross-section is a V (keel at keel_z, straight sides up
/// to the chines at ±half_breadth) closed by a flat deck at chine height. The deadrise varies
/// linearly from deadrise0 at x0 to deadrise1 at x1 (equal: a prismatic wedge).
HullMesh v_prism(double deadrise0, double deadrise1, double half_breadth, double keel_z, double x0, double x1,
                 int num_slices) {
  std::vector<Vec3> vertices;
  std::vector<Face> faces;
  for (int i = 0; i <= num_slices; ++i) {
    const double s = static_cast<double>(i) / num_slices;
    const double x = x0 + s * (x1 - x0);
    const double chine = keel_z + half_breadth * std::tan(deadrise0 + s * (deadrise1 - deadrise0));
    vertices.emplace_back(x, 0.0, keel_z);
    vertices.emplace_back(x, half_breadth, chine);
    vertices.emplace_back(x, -half_breadth, chine);
  }
  auto quad = [&](std::size_t a, std::size_t b, std::size_t c, std::size_t d) {
    Face f;
    f.vertex = {a, b, c, d};
    faces.push_back(f);
  };
  for (int i = 0; i < num_slices; ++i) {
    const std::size_t a = 3 * static_cast<std::size_t>(i);
    const std::size_t b = a + 3;
    quad(a, b, b + 1, a + 1);          // port bottom
    quad(a + 1, b + 1, b + 2, a + 2);  // deck
    quad(a + 2, b + 2, b, a);          // starboard bottom
  }
  Face aft;
  aft.vertex = {0, 2, 1, geometry::kNoVertex};
  faces.push_back(aft);
  const std::size_t last = 3 * static_cast<std::size_t>(num_slices);
  Face fore;
  fore.vertex = {last, last + 1, last + 2, geometry::kNoVertex};
  faces.push_back(fore);
  return {std::move(vertices), std::move(faces)};
}

ShipSlammingSectionsOptions small_options() {
  ShipSlammingSectionsOptions o;
  o.num_sections = 3;
  o.x_range = {-0.6, 0.6};
  o.table.num_contact_points = 40;
  o.table.num_body_nodes = 64;
  o.density = 1025.0;
  o.gravity = 9.81;
  return o;
}

bool has_key(const core::InputError& e, const std::string& key) {
  for (const auto& p : e.problems())
    if (p.key_path == key) return true;
  return false;
}

template <typename F>
void expect_input_error(F&& f, const std::string& key) {
  try {
    f();
    ADD_FAILURE() << "no core::InputError for " << key;
  } catch (const core::InputError& e) {
    EXPECT_TRUE(has_key(e, key)) << "key " << key << " not in: " << e.what();
  }
}

/// A cut given by its (y, z) points, girth accumulated.
geometry::SectionContour cut_of(const std::vector<core::Vec2>& points, double x = 1.0) {
  geometry::SectionContour cut;
  cut.x = x;
  double girth = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i > 0) girth += (points[i] - points[i - 1]).norm();
    geometry::SectionPoint p;
    p.y = points[i].x();
    p.z = points[i].y();
    p.girth = girth;
    cut.points.push_back(p);
  }
  cut.deck_edge = cut.points.size() - 1;
  cut.keel_z = points.front().y();
  return cut;
}

TEST(ShipSlammingSections, ABulbBelowTheWaterlineIsLeftOutAndTheSectionStartsAtTheWaist) {
  // Bulb (out to 0.075 m), waist at z = −0.06 m, then a flare to the deck edge.
  const geometry::SectionContour cut = cut_of({{0.0, -0.25},
                                               {0.07, -0.2},
                                               {0.075, -0.15},
                                               {0.03, -0.06},
                                               {0.035, -0.04},
                                               {0.1, 0.05},
                                               {0.3, 0.2},
                                               {0.36, 0.3}});
  ShipSectionOptions o;
  o.simplify_tolerance = 0.0;
  const ShipSection s = ship_section_from_cut(cut, o, "k");
  ASSERT_FALSE(s.substitutions.empty());
  EXPECT_NE(s.substitutions.front().find("bulb"), std::string::npos) << s.substitutions.front();
  // The V below the waist turns into the stem (atan(0.02/0.005) = 75.96°) by 0.8 × 30°: its
  // deadrise is 51.96°, and the keel is 0.03 tan(51.96°) below the waist (hand calculation).
  const double stem = std::atan2(0.02, 0.005);
  const double deadrise = stem - 0.8 * deg_to_rad(30.0);
  EXPECT_NEAR(s.keel_height, -0.06 - 0.03 * std::tan(deadrise), 1e-12);
  ASSERT_EQ(s.contour.vertices().size(), 6U);
  EXPECT_NEAR(s.contour.vertices()[1].x(), 0.03, 1e-12);
  // No false separation: the contour wets up to the deck edge.
  EXPECT_EQ(s.contour.separation_vertex(), s.contour.vertices().size() - 1);
  EXPECT_NEAR(s.keel_height + s.contour.vertices().back().y(), 0.3, 1e-12);

  // Without the option the wetted range ends on the bulb (here at its knuckle, y = 0.07 m).
  o.start_above_bulb = false;
  const ShipSection enveloped = ship_section_from_cut(cut, o, "k");
  EXPECT_LE(enveloped.contour.separation_half_width(), 0.075 + 1e-12);
  EXPECT_NEAR(enveloped.keel_height, -0.25, 1e-12);
  // A waist above the bulb level is kept (the bulb may emerge and slam itself).
  o.start_above_bulb = true;
  o.bulb_level = -0.1;
  EXPECT_NEAR(ship_section_from_cut(cut, o, "k").keel_height, -0.25, 1e-12);
}

// A flat keel strip (tilted to the minimum deadrise) meeting a steep V makes a knuckle of more than
// 30° at the keel (the ISSC 6750 TEU bow sections); for a ship section it is not a chine: the
// wetted range runs on to the flare, where the 2-D contour of water_entry would stop at the keel.
TEST(ShipSlammingSections, AFlatKeelStripIsNotAChine) {
  const geometry::SectionContour cut =
      cut_of({{0.0, -0.2}, {0.01, -0.2}, {0.08, -0.1}, {0.2, 0.05}, {0.3, 0.2}});
  ShipSectionOptions o;
  o.simplify_tolerance = 0.0;
  const ShipSection s = ship_section_from_cut(cut, o, "k");
  EXPECT_EQ(s.contour.separation_vertex(), s.contour.vertices().size() - 1) << s.contour.separation_reason();
  o.contour.keel_strip_girth = 0.0;
  const ShipSection chine = ship_section_from_cut(cut, o, "k");
  EXPECT_EQ(chine.contour.separation_vertex(), 1U) << chine.contour.separation_reason();
}

TEST(ShipSlammingSections, AnOverhangIsRaisedAndReported) {
  const ShipSection s =
      ship_section_from_cut(cut_of({{0.0, 0.0}, {0.2, 0.1}, {0.3, 0.08}, {0.35, 0.3}}), {}, "k");
  bool reported = false;
  for (const auto& w : s.substitutions) reported = reported || w.find("turns down") != std::string::npos;
  EXPECT_TRUE(reported);
  for (std::size_t i = 1; i < s.contour.vertices().size(); ++i)
    EXPECT_GT(s.contour.vertices()[i].y(), s.contour.vertices()[i - 1].y());
  expect_input_error([] { (void)ship_section_from_cut(geometry::SectionContour{}, {}, "slamming.x_range"); },
                     "slamming.x_range");
}

TEST(ShipSlammingSections, StripsTileTheRegionsWithSectionsAtTheirCentres) {
  const HullMesh hull = v_prism(deg_to_rad(20.0), deg_to_rad(20.0), 0.5, 0.0, -1.0, 1.0, 8);
  ShipSlammingSectionsOptions o = small_options();
  o.regions = {{{-0.9, -0.5}, 2}, {{0.2, 0.8}, 3}};
  const ShipSlammingSections set(hull, o);
  ASSERT_EQ(set.num_sections(), 5U);
  const std::vector<double> expected_x{-0.8, -0.6, 0.3, 0.5, 0.7};
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_NEAR(set.section(i).x, expected_x[i], 1e-14);
    EXPECT_NEAR(0.5 * (set.strips()[i][0] + set.strips()[i][1]), expected_x[i], 1e-14);
  }
  EXPECT_DOUBLE_EQ(set.strips()[1][1], -0.5);
  EXPECT_DOUBLE_EQ(set.strips()[2][0], 0.2);
  // A prismatic hull: one distinct geometry, computed once and shared.
  EXPECT_EQ(set.preprocessing().computed, 1);
  EXPECT_EQ(set.preprocessing().shared, 4);
}

TEST(ShipSlammingSections, PrismaticWedgeHullEqualsTheTwoDimensionalWedge) {
  // A V prism with straight sides: the cut is the wedge itself (no contour discretisation error),
  // so the ship sections must reproduce SlammingSection on SectionContour::wedge up to the
  // round-off of the plane–edge intersections (1e-9 relative allows it by orders of magnitude).
  const double deadrise = deg_to_rad(20.0);
  const double half_breadth = 0.5;
  const HullMesh hull = v_prism(deadrise, deadrise, half_breadth, 0.0, -1.0, 1.0, 8);
  ShipSlammingSectionsOptions o = small_options();
  ShipSlammingSections set(hull, o);
  ASSERT_EQ(set.num_sections(), 3U);
  const ShipSection& s = set.section(1);
  EXPECT_NEAR(s.keel_height, 0.0, 1e-14);
  const SectionContour wedge = SectionContour::wedge(deadrise, half_breadth);
  ASSERT_EQ(s.contour.vertices().size(), wedge.vertices().size());
  for (std::size_t k = 0; k < wedge.vertices().size(); ++k)
    EXPECT_NEAR((s.contour.vertices()[k] - wedge.vertices()[k]).norm(), 0.0, 1e-12);
  EXPECT_NEAR(s.contour.separation_half_width(), half_breadth, 1e-12);

  SlammingSection reference(std::make_shared<const ContactPointTable>(wedge, o.table), o.density, o.gravity);
  // Constant-velocity entry by heave, keel at the calm waterline at t = 0, calm water.
  waves::AiryWaveOptions calm;
  calm.amplitude = 0.0;
  const waves::AiryWave wave(calm);
  const double velocity = 1.0;
  const double dt = 2e-3;
  ShipSlammingLoads loads;
  int compared = 0;
  double largest = 0.0;  // largest relative force difference
  for (int n = 0; n <= 80; ++n) {
    const double t = n * dt;
    HeavePitchMotion rigid;
    rigid.heave = -velocity * t;
    rigid.heave_velocity = -velocity;
    const auto states = set.relative_motions(rigid, {}, wave, t);
    for (const auto& st : states) {
      EXPECT_NEAR(st.penetration, velocity * t, 1e-15);
      EXPECT_NEAR(st.velocity, velocity, 1e-12);
      EXPECT_NEAR(st.acceleration, 0.0, 1e-9);
    }
    set.compute(states, loads);
    const SectionLoads expected = reference.compute(states[1]);
    for (const auto& l : loads.sections) {
      EXPECT_EQ(l.phase, expected.phase) << t;
      EXPECT_NEAR(l.vertical_force, expected.vertical_force, 1e-9 * std::abs(expected.vertical_force) + 1e-12)
          << t;
      EXPECT_NEAR(l.vertical_force_impact, expected.vertical_force_impact,
                  1e-9 * std::abs(expected.vertical_force_impact) + 1e-12);
      EXPECT_NEAR(l.vertical_force_hydrostatic, expected.vertical_force_hydrostatic,
                  1e-9 * std::abs(expected.vertical_force_hydrostatic) + 1e-12);
    }
    // Default applied part: the impact part only (theory §10.4).
    EXPECT_DOUBLE_EQ(loads.applied_force[1], loads.sections[1].vertical_force_impact);
    if (expected.vertical_force > 0.0) {
      ++compared;
      for (const auto& l : loads.sections) {
        largest = std::max(largest, std::abs(l.vertical_force / expected.vertical_force - 1.0));
      }
    }
    set.commit(states);
    reference.commit(states[1]);
  }
  EXPECT_GT(compared, 40);  // the entry was wetted for most of the comparison
  std::printf("prismatic wedge hull vs 2-D wedge: largest relative force difference %.2e over %d steps\n",
              largest, compared);
}

TEST(ShipSlammingSections, HeaveOscillationGivesEntryExitAndReEntryEvents) {
  // Keel 0.05 m below the calm waterline, heave ξ3 = 0.04 sin(2πt) for two periods: each
  // down-stroke is an entry starting at the penetration where the motion turned (offset rule),
  // each up-stroke an exit without slamming force.
  const HullMesh hull = v_prism(deg_to_rad(25.0), deg_to_rad(25.0), 0.5, -0.05, -1.0, 1.0, 4);
  ShipSlammingSectionsOptions o = small_options();
  o.num_sections = 1;
  ShipSlammingSections set(hull, o);
  waves::AiryWaveOptions calm;
  calm.amplitude = 0.0;
  const waves::AiryWave wave(calm);
  ShipSlammingLoads loads;
  std::vector<double> starts;  // event start penetrations, one per entry
  SlammingPhase previous = SlammingPhase::dry;
  const double omega = 2.0 * core::kPi;
  for (int n = 1; n <= 400; ++n) {
    const double t = n * 5e-3;
    HeavePitchMotion rigid;
    rigid.heave = 0.04 * std::sin(omega * t);
    rigid.heave_velocity = 0.04 * omega * std::cos(omega * t);
    rigid.heave_acceleration = -0.04 * omega * omega * std::sin(omega * t);
    const auto states = set.relative_motions(rigid, {}, wave, t);
    set.compute(states, loads);
    const SectionLoads& l = loads.sections[0];
    if (l.phase == SlammingPhase::entering && previous != SlammingPhase::entering) {
      starts.push_back(l.event_start_penetration);
    }
    if (l.phase == SlammingPhase::exiting) {
      EXPECT_EQ(l.vertical_force_impact, 0.0) << t;
      EXPECT_EQ(l.vertical_force_added_mass, 0.0) << t;
    }
    previous = l.phase;
    set.commit(states);
  }
  // Two down-strokes (t = 0.25–0.75 s and 1.25–1.75 s), each starting from the highest position,
  // h = 0.05 − 0.04 = 0.01 m. The 5 ms steps miss the turning point by at most 2.5 ms, which moves
  // the committed h by 0.04 (2π · 2.5e-3)²/2 = 5e-6 m: 1e-5 allows it.
  ASSERT_EQ(starts.size(), 2U);
  for (double a : starts) EXPECT_NEAR(a, 0.01, 1e-5);
}

TEST(ShipSlammingSections, RelativeMotionMatchesAHandCalculation) {
  // Airy wave in head seas seen from the ship at U (method.md §1.6): θ = k x cosχ − ω_e t + ε,
  // ω_e = ω − kU cosχ, ζ = A cos θ; ∂tζ = A ω_e sin θ, ∂t²ζ = −A ω_e² cos θ (ship frame, (a));
  // (∂t − U∂x) brings ω in place of ω_e (earth-fixed strip, (b)).
  waves::AiryWaveOptions w;
  w.amplitude = 0.5;
  w.frequency = 2.0;
  w.direction = core::kPi;
  w.phase = 0.3;
  w.forward_speed = 1.5;
  w.gravity = 9.81;
  const waves::AiryWave wave(w);
  const double x = 2.0, x_ref = 0.5, keel = -0.3, t = 1.2, speed = 1.5;
  const double k = w.frequency * w.frequency / w.gravity;
  const double omega_e = w.frequency + k * speed;
  const double theta = -k * x - omega_e * t + w.phase;
  HeavePitchMotion rigid;
  rigid.heave = 0.1;
  rigid.heave_velocity = -0.2;
  rigid.heave_acceleration = 0.7;
  rigid.pitch = 0.02;
  rigid.pitch_velocity = 0.05;
  rigid.pitch_acceleration = -0.3;
  ElasticDeflection e;
  e.deflection = 0.01;
  e.velocity = 0.04;
  e.acceleration = -1.1;
  e.slope = 0.003;
  e.slope_velocity = -0.02;
  e.curvature = 0.001;
  const double arm = x - x_ref;  // 1.5 m forward of the pitch axis: bow-down pitch lowers the keel
  const double keel_now = keel + 0.1 - arm * 0.02 + 0.01;

  const WaveAtSection wa = wave_at_section(wave, x, t, speed, RelativeVelocity::ship_fixed);
  // Central differences over ±1 ms: relative error (ω_e·1 ms)²/6 < 2e-6; 1e-5 of the amplitude.
  EXPECT_NEAR(wa.elevation, w.amplitude * std::cos(theta), 1e-15);
  EXPECT_NEAR(wa.rate, w.amplitude * omega_e * std::sin(theta), 1e-5 * w.amplitude * omega_e);
  EXPECT_NEAR(wa.acceleration, -w.amplitude * omega_e * omega_e * std::cos(theta),
              1e-5 * w.amplitude * omega_e * omega_e);
  const SectionState a = relative_motion(x, keel, x_ref, rigid, e, wa, speed, RelativeVelocity::ship_fixed);
  EXPECT_NEAR(a.penetration, w.amplitude * std::cos(theta) - keel_now, 1e-14);
  EXPECT_NEAR(a.velocity, wa.rate - (-0.2 - arm * 0.05 + 0.04), 1e-14);
  EXPECT_NEAR(a.acceleration, wa.acceleration - (0.7 - arm * -0.3 - 1.1), 1e-13);

  const WaveAtSection wb = wave_at_section(wave, x, t, speed, RelativeVelocity::earth_fixed_strip);
  EXPECT_NEAR(wb.rate, w.amplitude * w.frequency * std::sin(theta), 1e-5 * w.amplitude * w.frequency);
  EXPECT_NEAR(wb.acceleration, -w.amplitude * w.frequency * w.frequency * std::cos(theta),
              1e-5 * w.amplitude * w.frequency * w.frequency);
  const SectionState b =
      relative_motion(x, keel, x_ref, rigid, e, wb, speed, RelativeVelocity::earth_fixed_strip);
  EXPECT_NEAR(b.penetration, a.penetration, 1e-14);
  // (b): the keel's earth-fixed rate adds U ξ5 − U w_e'; its acceleration 2U ξ̇5 − 2U ẇ_e' + U² w_e''.
  EXPECT_NEAR(b.velocity, wb.rate - (-0.2 - arm * 0.05 + speed * 0.02 + 0.04 - speed * 0.003), 1e-14);
  EXPECT_NEAR(b.acceleration,
              wb.acceleration -
                  (0.7 - arm * -0.3 + 2 * speed * 0.05 - 1.1 - 2 * speed * -0.02 + speed * speed * 0.001),
              1e-13);
  // The two definitions agree at zero speed.
  const SectionState a0 = relative_motion(x, keel, x_ref, rigid, e, wa, 0.0, RelativeVelocity::ship_fixed);
  const SectionState b0 =
      relative_motion(x, keel, x_ref, rigid, e, wa, 0.0, RelativeVelocity::earth_fixed_strip);
  EXPECT_DOUBLE_EQ(a0.velocity, b0.velocity);
  EXPECT_DOUBLE_EQ(a0.acceleration, b0.acceleration);
}

class TableCache : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ =
        std::filesystem::path(HYDROFLEX_TEST_BINARY_DIR) /
        ("table_cache_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::remove_all(directory_);
  }
  void TearDown() override { std::filesystem::remove_all(directory_); }
  /// Four distinct wedge sections (deadrise 15°–35° along the prism).
  [[nodiscard]] ShipSlammingSectionsOptions options() const {
    ShipSlammingSectionsOptions o;
    o.num_sections = 4;
    o.x_range = {-0.8, 0.8};
    o.table.num_contact_points = 20;
    o.table.num_body_nodes = 32;
    o.cache_directory = directory_;
    return o;
  }
  static HullMesh hull(double half_breadth = 0.5) {
    return v_prism(deg_to_rad(15.0), deg_to_rad(35.0), half_breadth, -0.05, -1.0, 1.0, 4);
  }
  std::filesystem::path directory_;
};

void expect_same_tables(const ShipSlammingSections& a, const ShipSlammingSections& b) {
  ASSERT_EQ(a.num_sections(), b.num_sections());
  const SectionState state{0.12, 2.0, -5.0};
  for (std::size_t i = 0; i < a.num_sections(); ++i) {
    const auto ta = a.slamming_section(i).table().tabulation();
    const auto tb = b.slamming_section(i).table().tabulation();
    EXPECT_EQ(ta.contact, tb.contact);
    EXPECT_EQ(ta.penetration, tb.penetration);
    EXPECT_EQ(ta.penetration_rate, tb.penetration_rate);
    EXPECT_EQ(ta.scale, tb.scale);
    ASSERT_EQ(ta.entries.size(), tb.entries.size());
    for (std::size_t k = 0; k < ta.entries.size(); ++k) {
      EXPECT_EQ(ta.entries[k].pw, tb.entries[k].pw);
      EXPECT_EQ(ta.entries[k].pv0, tb.entries[k].pv0);
      EXPECT_EQ(ta.entries[k].pc, tb.entries[k].pc);
      EXPECT_EQ(ta.entries[k].girth, tb.entries[k].girth);
      EXPECT_EQ(ta.entries[k].weight_y, tb.entries[k].weight_y);
    }
    // Bitwise equal loads (EXPECT_EQ on doubles, not NEAR).
    const SectionLoads la = a.slamming_section(i).compute(state);
    const SectionLoads lb = b.slamming_section(i).compute(state);
    EXPECT_EQ(la.vertical_force, lb.vertical_force);
    EXPECT_EQ(la.vertical_force_impact, lb.vertical_force_impact);
    EXPECT_EQ(la.max_pressure, lb.max_pressure);
  }
}

TEST_F(TableCache, SameGeometryLoadsBitwiseEqualTablesAndChangedGeometryMisses) {
  const ShipSlammingSections cold(hull(), options());
  EXPECT_EQ(cold.preprocessing().computed, 4);
  EXPECT_EQ(cold.preprocessing().loaded, 0);
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(directory_)) {
    EXPECT_EQ(entry.path().extension(), ".table") << entry.path();  // no temporary left behind
    ++files;
  }
  EXPECT_EQ(files, 4U);

  const ShipSlammingSections warm(hull(), options());
  EXPECT_EQ(warm.preprocessing().loaded, 4);
  EXPECT_EQ(warm.preprocessing().computed, 0);
  expect_same_tables(cold, warm);

  // 0.1 % broader: another geometry, every table misses.
  const ShipSlammingSections changed(hull(0.5005), options());
  EXPECT_EQ(changed.preprocessing().loaded, 0);
  EXPECT_EQ(changed.preprocessing().computed, 4);
  // Other table options miss as well.
  ShipSlammingSectionsOptions more = options();
  more.table.num_contact_points = 21;
  EXPECT_EQ(ShipSlammingSections(hull(), more).preprocessing().loaded, 0);
}

TEST_F(TableCache, CorruptOrTruncatedFilesAreRecomputed) {
  const ShipSlammingSections cold(hull(), options());
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(directory_)) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  ASSERT_EQ(files.size(), 4U);
  // 0: truncated to half; 1: one byte flipped in the middle; 2: a few bytes of garbage; 3: intact.
  std::filesystem::resize_file(files[0], std::filesystem::file_size(files[0]) / 2);
  {
    std::fstream f(files[1], std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(std::filesystem::file_size(files[1]) / 2));
    f.put('\x5a');
  }
  { std::ofstream(files[2], std::ios::binary | std::ios::trunc) << "abc"; }
  const ShipSlammingSections recovered(hull(), options());
  EXPECT_EQ(recovered.preprocessing().recovered, 3);
  EXPECT_EQ(recovered.preprocessing().loaded, 1);
  expect_same_tables(cold, recovered);
  // The bad files were rewritten: the next run loads all four.
  EXPECT_EQ(ShipSlammingSections(hull(), options()).preprocessing().loaded, 4);
}

TEST_F(TableCache, AFileOfAnotherGeometryUnderTheSameNameIsAMiss) {
  // Guards against a hash collision: the file's own contour is compared, not just its name.
  const ShipSlammingSections cold(hull(), options());
  const auto& a = cold.slamming_section(0).table();
  const auto& b = cold.slamming_section(1).table();
  const auto file_a = table_cache_file(directory_, table_cache_key(a.contour(), a.options()));
  const auto file_b = table_cache_file(directory_, table_cache_key(b.contour(), b.options()));
  std::filesystem::copy_file(file_b, file_a, std::filesystem::copy_options::overwrite_existing);
  const TableCacheLoad load = load_cached_table(directory_, a.contour(), a.options());
  EXPECT_FALSE(load.table);
  EXPECT_TRUE(load.bad_file);
  EXPECT_NE(load.reason.find("another section geometry"), std::string::npos) << load.reason;
}

TEST(ShipSlammingSections, DtcBowSectionsGiveValidTables) {
  const std::filesystem::path dtc =
      "/usr/share/doc/openfoam-examples/examples/resources/geometry/DTC-scaled.stl.gz";
  if (!std::filesystem::exists(dtc)) GTEST_SKIP() << "DTC hull missing: " << dtc.string();
  // Earth frame: the file has the keel at z = 0; design draught 0.244 m (references.md §7).
  const HullMesh hull = geometry::read_stl(dtc).translated(Vec3(0.0, 0.0, -0.244));
  // The benchmark's set: 41 sections × 100 contact points from the end of the parallel body to
  // the stem (the bulb's nose, x > 6.0, left out).
  ShipSlammingSectionsOptions o;
  o.num_sections = 41;
  o.x_range = {4.2, 6.0};
  const ShipSlammingSections set(hull, o);
  ASSERT_EQ(set.num_sections(), 41U);
  // Rebuilds on a coarser contour are allowed (docs/validation.md lists the one seen), but few.
  EXPECT_LE(set.preprocessing().retried, 2);
  int bulb_sections = 0;
  for (std::size_t i = 0; i < set.num_sections(); ++i) {
    const ShipSection& s = set.section(i);
    const ContactPointTable& table = set.slamming_section(i).table();
    // The deck edge is above the calm waterline (deck at 0.572 m in the file); the keel below it
    // except at the stem above the bulb's nose (last station).
    EXPECT_GT(s.keel_height + s.contour.vertices().back().y(), 0.25) << s.x;
    if (s.x < 5.95) {
      EXPECT_LT(s.keel_height, 0.0) << s.x;
    }
    EXPECT_GT(s.keel_height, -0.26) << s.x;
    const geometry::SectionContour cut = geometry::cut_section(hull, s.x);
    EXPECT_NEAR(s.keel_height + s.contour.vertices().back().y(), cut.points[cut.deck_edge].z, 1e-12) << s.x;
    bool bulb = false;
    for (const auto& w : s.substitutions) bulb = bulb || w.find("bulb") != std::string::npos;
    if (bulb) {
      // The section starts at the waist above the bulb: its keel is above the cut's keel.
      ++bulb_sections;
      EXPECT_GT(s.keel_height, cut.keel_z + 0.01) << s.x;
    } else {
      // The cut's keel, or below it by the flat-bottom tilt (mm here).
      EXPECT_LE(s.keel_height, cut.keel_z + 1e-12) << s.x;
      EXPECT_GT(s.keel_height, cut.keel_z - 0.01) << s.x;
    }
    // Every section forward of the parallel body wets up to its deck edge (no false separation
    // at a bulb or a simplified vertex); the parallel body separates at its vertical side.
    if (s.x > 4.95 && s.x < 5.87) {
      EXPECT_NE(s.contour.separation_reason().find("deck edge"), std::string::npos) << s.x;
    }
    EXPECT_GT(table.max_contact_half_width(), 0.05) << s.x;
    EXPECT_LE(table.max_contact_half_width(), 0.4293) << s.x;  // half the beam
    double previous = 0.0;
    for (std::size_t k = 0; k < table.num_entries(); ++k) {
      EXPECT_GT(table.penetration(k), previous) << s.x << " entry " << k;
      EXPECT_GT(table.penetration_rate(k), 0.0) << s.x << " entry " << k;
      previous = table.penetration(k);
      int non_finite = 0;
      for (const auto* values : {&table.entry(k).pw, &table.entry(k).pv0, &table.entry(k).pc})
        for (double v : *values) non_finite += std::isfinite(v) ? 0 : 1;
      EXPECT_EQ(non_finite, 0) << s.x << " entry " << k;
    }
    // 2 cm below the calm draught with an entry rate: a finite upward force, and the event starts
    // at the calm draught (the section begins in the calm-water position).
    const SectionLoads l = set.slamming_section(i).compute({-s.keel_height + 0.02, 1.0, 0.0});
    EXPECT_TRUE(std::isfinite(l.vertical_force)) << s.x;
    EXPECT_GE(l.vertical_force, 0.0) << s.x;
    EXPECT_DOUBLE_EQ(l.event_start_penetration, std::max(-s.keel_height, 0.0)) << s.x;
  }
  EXPECT_GE(bulb_sections, 3);  // the stem above the bulb, forward of the flare
  std::size_t fewest = 1000, most = 0;
  for (std::size_t i = 0; i < set.num_sections(); ++i) {
    fewest = std::min(fewest, set.section(i).contour.vertices().size());
    most = std::max(most, set.section(i).contour.vertices().size());
  }
  std::printf(
      "DTC bow: %zu sections (%zu–%zu contour vertices), %d start above the bulb, %d table rebuild(s)\n",
      set.num_sections(), fewest, most, bulb_sections, set.preprocessing().retried);
}

TEST(ShipSlammingSections, DtcFlareForceConvergesWithTheContourSimplification) {
  const std::filesystem::path dtc =
      "/usr/share/doc/openfoam-examples/examples/resources/geometry/DTC-scaled.stl.gz";
  if (!std::filesystem::exists(dtc)) GTEST_SKIP() << "DTC hull missing: " << dtc.string();
  const HullMesh hull = geometry::read_stl(dtc).translated(Vec3(0.0, 0.0, -0.244));
  const geometry::SectionContour cut = geometry::cut_section(hull, 5.5);
  // Flare entry at 2 m/s, the event started at the calm draught.
  ContactPointTableOptions table;
  auto impact_force = [&](double tolerance, std::size_t* vertices) {
    ShipSectionOptions o;
    o.simplify_tolerance = tolerance;
    const ShipSection s = ship_section_from_cut(cut, o, "k");
    *vertices = s.contour.vertices().size();
    SlammingSection section(std::make_shared<const ContactPointTable>(s.contour, table), 1025.0, 9.81);
    section.restore({false, false, 0.0, -s.keel_height});
    // The impulse of a constant-speed entry from 0.05 m to 0.15 m above the draught (mean force,
    // 101 samples): the force at one instant follows the polyline's local slope f'(c) through
    // dc/dh and jumps where the contact passes a vertex (see docs/validation.md).
    double sum = 0.0;
    for (int k = 0; k <= 100; ++k) {
      sum += section.compute({-s.keel_height + 0.05 + 0.001 * k, 2.0, 0.0}).vertical_force_impact;
    }
    return sum / 101.0;
  };
  std::size_t finest_vertices = 0;
  const double reference = impact_force(0.0, &finest_vertices);  // every cut vertex
  std::vector<double> errors;
  for (double tolerance : {4e-3, 2e-3, 1e-3, 5e-4}) {
    std::size_t vertices = 0;
    errors.push_back(std::abs(impact_force(tolerance, &vertices) / reference - 1.0));
    std::printf("simplification %.1e of the girth: %zu vertices (all: %zu), impact force error %.3e\n",
                tolerance, vertices, finest_vertices, errors.back());
  }
  // The error shrinks with the tolerance, and the default (1e-3) is within 1 % of the
  // unsimplified contour (the cut's own 83 vertices).
  for (std::size_t k = 1; k < errors.size(); ++k) EXPECT_LT(errors[k], errors[k - 1]);
  EXPECT_LT(errors[2], 0.01);
}

TEST(ShipSlammingSections, AFailedTableIsRebuiltOnACoarserContour) {
  const std::filesystem::path dtc =
      "/usr/share/doc/openfoam-examples/examples/resources/geometry/DTC-scaled.stl.gz";
  if (!std::filesystem::exists(dtc)) GTEST_SKIP() << "DTC hull missing: " << dtc.string();
  const HullMesh hull = geometry::read_stl(dtc).translated(Vec3(0.0, 0.0, -0.244));
  // Station 55 of 81 over [4.0, 6.1] m: at the default simplification (1e-3 of the girth) its
  // Schwarz–Christoffel parameter problem does not converge near the deck edge. (This pins a known
  // failure of the map; once the map solves it, pick another failing contour for the retry path.)
  const double width = 2.1 / 81.0;
  const double x = 4.0 + 55.5 * width;
  ShipSlammingSectionsOptions o;
  o.num_sections = 1;
  o.x_range = {x - 0.5 * width, x + 0.5 * width};
  const ShipSlammingSections set(hull, o);
  EXPECT_GE(set.preprocessing().retried, 1);
  EXPECT_NE(set.section(0).substitutions.front().find("retried"), std::string::npos);
  const ContactPointTable& table = set.slamming_section(0).table();
  EXPECT_NEAR(table.max_contact_half_width(), set.section(0).contour.separation_half_width(), 1e-12);
  EXPECT_GT(table.max_penetration(), 0.0);
}

TEST(ShipSlammingSections, ProjectionsKeepForceMomentAndModalWork) {
  const std::vector<std::array<double, 2>> strips{{0.0, 0.4}, {0.4, 0.8}, {1.3, 1.9}};
  const std::vector<double> f{100.0, -40.0, 250.0};
  const std::vector<double> nodes{-0.5, 0.5, 1.0, 1.6, 2.5};
  const auto nodal = project_on_nodes(strips, f, nodes);
  double force = 0.0, moment = 0.0, nodal_force = 0.0, nodal_moment = 0.0;
  for (std::size_t i = 0; i < strips.size(); ++i) {
    const double width = strips[i][1] - strips[i][0];
    force += f[i] * width;
    moment += f[i] * width * 0.5 * (strips[i][0] + strips[i][1]);
  }
  for (std::size_t j = 0; j < nodes.size(); ++j) {
    nodal_force += nodal[j];
    nodal_moment += nodal[j] * nodes[j];
  }
  EXPECT_NEAR(nodal_force, force, 1e-12);
  EXPECT_NEAR(nodal_moment, moment, 1e-12);
  // Hand calculation. Node 0 (hat on [−0.5, 0.5]): strip 0 gives ∫_0^0.4 (0.5 − x) dx = 0.12 and
  // strip 1 ∫_0.4^0.5 (0.5 − x) dx = 0.005. Node 4 (hat on [1.6, 2.5]): strip 2 gives
  // ∫_1.6^1.9 (x − 1.6)/0.9 dx = 0.05.
  EXPECT_NEAR(nodal[0], 100.0 * 0.12 - 40.0 * 0.005, 1e-12);
  EXPECT_NEAR(nodal[4], 250.0 * 0.05, 1e-12);
  // A mode linear in x is integrated exactly: Q = Σ f_i Δx_i w(x_i).
  std::vector<double> mode;
  mode.reserve(nodes.size());
  for (double x : nodes) mode.push_back(0.3 - 0.7 * x);
  double q = 0.0;
  for (std::size_t i = 0; i < strips.size(); ++i) {
    const double xc = 0.5 * (strips[i][0] + strips[i][1]);
    q += f[i] * (strips[i][1] - strips[i][0]) * (0.3 - 0.7 * xc);
  }
  EXPECT_NEAR(project_on_mode(strips, f, nodes, mode), q, 1e-12);
  // A kinked mode (1 at node 3, 0 elsewhere): the exact integral of the hat over strip 2 [1.3, 1.9]:
  // ∫_{1.3}^{1.6} (x − 1)/0.6 dx + ∫_{1.6}^{1.9} (2.5 − x)/0.9 dx = 0.225 + 0.25.
  const std::vector<double> hat{0.0, 0.0, 0.0, 1.0, 0.0};
  EXPECT_NEAR(project_on_mode(strips, f, nodes, hat), 250.0 * (0.225 + 0.25), 1e-12);
}

TEST(ShipSlammingSections, BadInputNamesTheKey) {
  const HullMesh hull = v_prism(deg_to_rad(20.0), deg_to_rad(20.0), 0.5, 0.0, -1.0, 1.0, 4);
  auto build = [&](const ShipSlammingSectionsOptions& o) {
    return [&hull, o] { (void)ShipSlammingSections(hull, o); };
  };
  ShipSlammingSectionsOptions outside = small_options();
  outside.x_range = {0.5, 1.6};  // the last stations are ahead of the hull (x ≤ 1)
  expect_input_error(build(outside), "slamming.x_range");
  ShipSlammingSectionsOptions reversed = small_options();
  reversed.x_range = {0.5, -0.5};
  expect_input_error(build(reversed), "slamming.x_range");
  ShipSlammingSectionsOptions few = small_options();
  few.table.num_contact_points = 5;
  expect_input_error(build(few), "slamming.contact_points");
  ShipSlammingSectionsOptions none = small_options();
  none.num_sections = 0;
  expect_input_error(build(none), "slamming.sections");
  ShipSlammingSectionsOptions overlap = small_options();
  overlap.regions = {{{-0.9, 0.0}, 2}, {{-0.1, 0.5}, 2}};
  expect_input_error(build(overlap), "slamming.regions[1].x_range");
  ShipSlammingSectionsOptions region_outside = small_options();
  region_outside.regions = {{{-0.9, 0.0}, 2}, {{1.2, 1.5}, 2}};
  expect_input_error(build(region_outside), "slamming.regions[1].x_range");
  expect_input_error([] { (void)project_on_nodes({{0.0, 1.0}}, {1.0}, {0.2, 2.0}); }, "structure.nodes");
  expect_input_error([] { (void)project_on_nodes({{0.0, 1.0}}, {1.0}, {0.0, 0.0, 2.0}); }, "structure.nodes");
  expect_input_error(
      [] {
        (void)project_on_mode({{0.0, 1.0}}, {1.0}, {0.0, 2.0}, {1.0});
      },
      "structure.mode_shape");
  EXPECT_FALSE(relative_velocity_from_string("earth").has_value());
  EXPECT_EQ(applied_slamming_force_from_string(to_string(AppliedSlammingForce::dynamic)),
            AppliedSlammingForce::dynamic);
}

/// Constant-velocity heave entry of the V prism (keel at the calm waterline at t = 0).
std::vector<SectionState> heave_entry(const ShipSlammingSections& set, double t, double velocity) {
  waves::AiryWaveOptions calm;
  calm.amplitude = 0.0;
  const waves::AiryWave wave(calm);
  HeavePitchMotion rigid;
  rigid.heave = -velocity * t;
  rigid.heave_velocity = -velocity;
  return set.relative_motions(rigid, {}, wave, t);
}

TEST(ShipSlammingSections, APressureSensorReadsItsSectionsPressureAtItsGirth) {
  // Sensors on the flank of the V prism (keel at z = 0): P1 at the centre station of section 1,
  // P2 off the station but inside strip 1 (a prism: same contour), F1 a force panel. Each must
  // read what a SlammingSection on the same wedge reads at the girth y / cos β from the keel.
  const double deadrise = deg_to_rad(20.0);
  const HullMesh hull = v_prism(deadrise, deadrise, 0.5, 0.0, -1.0, 1.0, 8);
  ShipSlammingSectionsOptions o = small_options();
  const double y1 = 0.12, y2 = 0.3;
  o.sensors = {{"P1", Vec3(0.0, y1, y1 * std::tan(deadrise))},
               {"P2", Vec3(0.15, -y2, y2 * std::tan(deadrise))},
               {"F1", Vec3(-0.05, y2, y2 * std::tan(deadrise)), 0.1, 0.08}};
  ShipSlammingSections set(hull, o);
  ASSERT_EQ(set.sensor_placements().size(), 3U);
  for (const auto& placed : set.sensor_placements()) {
    EXPECT_EQ(placed.section, 1U);
    EXPECT_LT(placed.hull_distance, 1e-12);
  }
  const double g1 = y1 / std::cos(deadrise), g2 = y2 / std::cos(deadrise);
  EXPECT_NEAR(set.sensor_placements()[0].girth, g1, 1e-12);
  EXPECT_NEAR(set.sensor_placements()[1].girth, g2, 1e-12);
  EXPECT_NEAR(set.sensor_placements()[2].girth_start, g2 - 0.04, 1e-12);
  EXPECT_NEAR(set.sensor_placements()[2].girth_end, g2 + 0.04, 1e-12);
  SlammingSection reference(std::make_shared<const ContactPointTable>(set.section(1).contour, o.table),
                            o.density, o.gravity, {{"P1", g1}, {"P2", g2}}, {{"F1", g2 - 0.04, g2 + 0.04}});
  ShipSlammingLoads loads;
  double largest = 0.0;
  for (int n = 0; n <= 80; ++n) {
    const auto states = heave_entry(set, n * 2e-3, 1.0);
    set.compute(states, loads);
    const SectionLoads expected = reference.compute(states[1]);
    const auto& s = loads.sensors;
    // Same table, same girth up to the round-off of the projection: 1e-9 relative allows it.
    auto near = [](double a, double b) { EXPECT_NEAR(a, b, 1e-9 * std::abs(b) + 1e-9); };
    for (std::size_t k = 0; k < 2; ++k) {
      near(s.pressure[k], expected.sensor_pressure[k]);
      near(s.pressure_impact[k], expected.sensor_pressure_impact[k]);
      near(s.pressure_added_mass[k], expected.sensor_pressure_added_mass[k]);
      near(s.pressure_hydrostatic[k], expected.sensor_pressure_hydrostatic[k]);
      EXPECT_TRUE(std::isnan(s.force[k]));  // pressure sensors have no force
    }
    near(s.force[2], 0.1 * expected.sensor_force[0]);
    near(s.force_impact[2], 0.1 * expected.sensor_force_impact[0]);
    near(s.force_hydrostatic[2], 0.1 * expected.sensor_force_hydrostatic[0]);
    largest = std::max(largest, s.pressure[0]);
    set.commit(states);
    reference.commit(states[1]);
  }
  EXPECT_GT(largest, 0.0);  // the sensor was wetted
}

TEST(ShipSlammingSections, AForcePanelOverOneWholeSideCarriesHalfTheSectionalForce) {
  // On a wedge ds cos β = dy: the normal force on one whole side times cos β is half the vertical
  // sectional force (impact, added-mass and hydrostatic parts each), times the panel length.
  const double deadrise = deg_to_rad(25.0);
  const double half_breadth = 0.5;
  const HullMesh hull = v_prism(deadrise, deadrise, half_breadth, 0.0, -1.0, 1.0, 8);
  ShipSlammingSectionsOptions o = small_options();
  const double girth = half_breadth / std::cos(deadrise);
  const double y = 0.5 * half_breadth;
  const double length = 0.2;
  o.sensors = {{"side", Vec3(0.0, y, y * std::tan(deadrise)), length, girth}};
  ShipSlammingSections set(hull, o);
  ShipSlammingLoads loads;
  int compared = 0;
  for (int n = 0; n <= 80; ++n) {
    const auto states = heave_entry(set, n * 2e-3, 1.0);
    set.compute(states, loads);
    const SectionLoads& l = loads.sections[1];
    const auto& s = loads.sensors;
    const double c = std::cos(deadrise) / length;
    // The two sums use one node set with weights whose ratio is cos β up to round-off.
    EXPECT_NEAR(c * s.force[0], 0.5 * l.vertical_force, 1e-9 * l.vertical_force + 1e-9) << n;
    EXPECT_NEAR(c * s.force_impact[0], 0.5 * l.vertical_force_impact, 1e-9 * l.vertical_force + 1e-9) << n;
    EXPECT_NEAR(c * s.force_added_mass[0], 0.5 * l.vertical_force_added_mass, 1e-9 * l.vertical_force + 1e-9);
    EXPECT_NEAR(c * s.force_hydrostatic[0], 0.5 * l.vertical_force_hydrostatic,
                1e-9 * l.vertical_force + 1e-9);
    if (l.vertical_force_impact > 0.0) ++compared;
    set.commit(states);
  }
  EXPECT_GT(compared, 40);
}

TEST(ShipSlammingSections, MeanOfTheThreeLargestPeaksCountsEachExcursionOnce) {
  // Four humps of heights 3, 5, 4 and 1; the 5-hump has a second local maximum 4.9 (one slam's
  // wiggle), which must not count as a peak of its own: (5 + 4 + 3) / 3 = 4.
  const std::vector<double> series{0.0, 2.0, 3.0, 1.0, 0.0, 4.0, 5.0, 4.5, 4.9,
                                   2.0, 0.0, 3.0, 4.0, 0.0, 0.2, 1.0, 0.4, 0.0};
  EXPECT_DOUBLE_EQ(mean_of_largest_peaks(series), 4.0);
  EXPECT_DOUBLE_EQ(mean_of_largest_peaks(series, 1), 5.0);
  // The last hump (1.0, between 0.2 and 0.4) rises above the 10 % level (0.5): a fourth peak.
  EXPECT_DOUBLE_EQ(mean_of_largest_peaks(series, 4), 13.0 / 4.0);
  // Fewer excursions than asked for: the mean of those there are.
  EXPECT_DOUBLE_EQ(mean_of_largest_peaks({0.0, 2.0, 0.0, 4.0, 0.0}), 3.0);
  // A series ending inside an excursion; NaN samples (not recorded) are skipped.
  EXPECT_DOUBLE_EQ(mean_of_largest_peaks({0.0, std::nan(""), 6.0, std::nan(""), 0.0, 3.0}), 4.5);
  EXPECT_EQ(mean_of_largest_peaks({}), 0.0);
  EXPECT_EQ(mean_of_largest_peaks({0.0, -1.0, 0.0}), 0.0);
}

TEST(ShipSlammingSections, BadSensorsNameTheKey) {
  const double deadrise = deg_to_rad(20.0);
  const HullMesh hull = v_prism(deadrise, deadrise, 0.5, 0.0, -1.0, 1.0, 4);
  auto build = [&](std::vector<ShipSensor> sensors) {
    ShipSlammingSectionsOptions o = small_options();
    o.sensors = std::move(sensors);
    return [&hull, o] { (void)ShipSlammingSections(hull, o); };
  };
  const double z = 0.2 * std::tan(deadrise);  // on the flank at y = 0.2
  expect_input_error(build({{"", Vec3(0.0, 0.2, z)}}), "sensors[0].name");
  expect_input_error(build({{"P", Vec3(0.0, 0.2, z)}, {"P", Vec3(0.1, 0.2, z)}}), "sensors[1].name");
  expect_input_error(build({{"P", Vec3(0.8, 0.2, z)}}), "sensors[0].position");    // ahead of x_range
  expect_input_error(build({{"P", Vec3(0.0, 0.25, z)}}), "sensors[0].position");   // 5 cm off the flank
  expect_input_error(build({{"P", Vec3(0.0, 0.3, 0.5)}}), "sensors[0].position");  // above the deck
  expect_input_error(build({{"F", Vec3(0.0, 0.2, z), 0.1, 0.0}}), "sensors[0].size");
  expect_input_error(build({{"F", Vec3(0.0, 0.45, 0.45 * std::tan(deadrise)), 0.1, 0.2}}),
                     "sensors[0].size");  // the panel reaches past the deck edge
  // Within 1 % of the girth of the surface: accepted.
  EXPECT_NO_THROW(build({{"P", Vec3(0.0, 0.2 + 0.002, z)}})());
}

}  // namespace
}  // namespace hydroflex::slamming
