// Weakly nonlinear Froude–Krylov and restoring (docs/theory/rankine.md §11): (a) calm water at the
// hydrostatic equilibrium of a box, the Wigley I hull and the DTC against geometry/hydrostatics;
// (b) the small-amplitude heave force and pitch moment of a box barge against their closed forms,
// with mesh refinement; (c) the heave force of a wall-sided box at large amplitude: linear in A up
// to the deck and keel, then the closed forms of the wetted deck and the dry keel.
#include "hydroflex/rankine/nonlinear_froude_krylov.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "hydroflex/core/error.hpp"
#include "hydroflex/geometry/hydrostatics.hpp"
#include "hydroflex/geometry/mesh_readers.hpp"
#include "hydroflex/geometry/wigley_hull.hpp"
#include "hydroflex/waves/airy_wave.hpp"

namespace hydroflex::rankine {
namespace {

using core::kPi;
using core::Vec3;
using geometry::HullMesh;

constexpr double kRho = 1000.0;
constexpr double kG = 9.81;
// Integrals that the 3-point rule does exactly on flat triangles (polynomials of degree ≤ 2, e.g.
// the hydrostatic pressure on flat panels) agree with geometry/hydrostatics to round-off.
constexpr double kRoundOff = 1e-11;

NonlinearFroudeKrylovOptions fresh_water() {
  NonlinearFroudeKrylovOptions o;
  o.density = kRho;
  o.gravity = kG;
  return o;
}

geometry::HydrostaticsInput fresh_hydrostatics() {
  geometry::HydrostaticsInput in;
  in.density = kRho;
  in.gravity = kG;
  return in;
}

waves::AiryWave head_wave(double amplitude, double wavelength, double phase) {
  waves::AiryWaveOptions w;
  w.amplitude = amplitude;
  w.frequency = std::sqrt(kG * 2.0 * kPi / wavelength);
  w.direction = kPi;
  w.phase = phase;
  w.gravity = kG;
  return waves::AiryWave(w);
}

/// Box barge [−L/2, L/2] × [−B/2, B/2] × [−T, D − T] at rest, z = 0 the waterplane.
HullMesh box(double L, double B, double T, double D, std::size_t n_x, std::size_t n_y, std::size_t n_z) {
  return geometry::make_box(Vec3(-0.5 * L, -0.5 * B, -T), Vec3(0.5 * L, 0.5 * B, D - T), n_x, n_y, n_z);
}

/// `symmetric`: the hull is symmetric about y = 0, so that M_x and M_z vanish (geometry's
/// Hydrostatics gives the centre of buoyancy as (LCB, 0, VCB)); the DTC STL is not exactly.
void expect_calm_water_balance(const HullMesh& placed, const Vec3& reference, const char* name,
                               bool symmetric = true) {
  const geometry::Hydrostatics h = geometry::compute_hydrostatics(placed, fresh_hydrostatics());
  NonlinearFroudeKrylovOptions o = fresh_water();
  o.moment_reference = reference;
  const NonlinearFroudeKrylov model(placed, o);
  const NonlinearFroudeKrylovLoads loads = model.compute({}, 0.0, nullptr);
  const double weight = kRho * kG * h.displaced_volume;
  const auto& f = loads.generalised_force;
  EXPECT_NEAR(f[2], weight, kRoundOff * weight) << name;
  EXPECT_NEAR(f[0], 0.0, kRoundOff * weight) << name;
  EXPECT_NEAR(f[1], 0.0, kRoundOff * weight) << name;
  // Buoyancy at the centre of buoyancy: M = (x_B − x_ref) × (0, 0, ρg∇).
  const Vec3 expected = (h.centre_of_buoyancy - reference).cross(Vec3(0.0, 0.0, weight));
  const double scale = weight * h.waterline_length;
  EXPECT_NEAR(f[4], expected.y(), kRoundOff * scale) << name;
  if (symmetric) {
    EXPECT_NEAR(f[3], 0.0, kRoundOff * scale) << name;
    EXPECT_NEAR(f[5], 0.0, kRoundOff * scale) << name;
  }
  EXPECT_NEAR(loads.wetted_area, h.wetted_area, kRoundOff * h.wetted_area) << name;
}

TEST(NonlinearFroudeKrylov, CalmWaterBoxCarriesItsWeightWithoutMoment) {
  const double L = 2.0, B = 0.8, T = 0.3, D = 0.6;
  const HullMesh hull = box(L, B, T, D, 10, 4, 6);
  expect_calm_water_balance(hull, Vec3::Zero(), "box");
  // And the closed form ρ g L B T with no moment about the origin.
  const NonlinearFroudeKrylov model(hull, fresh_water());
  const auto f = model.compute({}, 0.0, nullptr).generalised_force;
  EXPECT_NEAR(f[2], kRho * kG * L * B * T, kRoundOff * kRho * kG * L * B * T);
  EXPECT_NEAR(f[4], 0.0, kRoundOff * kRho * kG * L * B * T * L);
  // Subtracting the still water leaves nothing at rest.
  NonlinearFroudeKrylovOptions o = fresh_water();
  o.subtract_still_water = true;
  const auto zero = NonlinearFroudeKrylov(hull, o).compute({}, 0.0, nullptr).generalised_force;
  for (double v : zero) EXPECT_NEAR(v, 0.0, kRoundOff * kRho * kG * L * B * T * L);
}

TEST(NonlinearFroudeKrylov, CalmWaterWigleyAtItsEquilibriumCarriesTheWeightAboutTheCentreOfGravity) {
  // Journée's Wigley I up to 0.1 m freeboard (half hull: the model makes it full), free floating
  // with a mass 3 % below its design displacement and x_G 2 cm forward: geometry's Newton solver
  // finds draft and trim; the integral at that pose must give m g and no pitch moment about G.
  const geometry::WigleyHull wigley = geometry::WigleyHull::journee(1, 0.1);
  const HullMesh hull = wigley.mesh(60, 16, 6);
  const double mass = 0.97 * kRho * wigley.volume();
  const Vec3 cog(0.02, 0.0, -0.05);
  geometry::Placement start;
  start.base_z = -wigley.draft;
  start.draft = wigley.draft;
  const geometry::EquilibriumResult eq =
      geometry::solve_equilibrium(hull, mass, cog, start, fresh_hydrostatics(), 1e-10);
  ASSERT_TRUE(eq.converged);
  const geometry::RigidTransform pose = eq.placement.transform();
  const HullMesh placed = hull.transformed(pose);
  const Vec3 placed_cog = pose.apply(cog);
  expect_calm_water_balance(placed, placed_cog, "wigley");
  NonlinearFroudeKrylovOptions o = fresh_water();
  o.moment_reference = placed_cog;
  const auto f = NonlinearFroudeKrylov(placed, o).compute({}, 0.0, nullptr).generalised_force;
  // The equilibrium is solved to 1e-10 in mass and in (x_B − x_G)/L.
  EXPECT_NEAR(f[2] / (mass * kG), 1.0, 1e-10);
  EXPECT_NEAR(f[4] / (mass * kG * wigley.length), 0.0, 1e-10);
}

TEST(NonlinearFroudeKrylov, CalmWaterDtcMatchesItsHydrostatics) {
  const std::filesystem::path dtc =
      "/usr/share/doc/openfoam-examples/examples/resources/geometry/DTC-scaled.stl.gz";
  if (!std::filesystem::exists(dtc)) GTEST_SKIP() << "missing " << dtc;
  geometry::Placement p;
  p.draft = 0.244;  // keel at z = 0 in the file
  const HullMesh placed = geometry::read_stl(dtc).transformed(p.transform());
  const geometry::Hydrostatics h = geometry::compute_hydrostatics(placed, fresh_hydrostatics());
  // The STL's halves differ by its facets: M_x = ρ g ∇ y_B is not zero there (1e-7 of ρ g ∇ L).
  expect_calm_water_balance(placed, Vec3(h.centre_of_buoyancy.x(), 0.0, 0.0), "dtc", false);
}

/// Closed forms of docs/theory/rankine.md §11.2: linear FK heave force and pitch moment (about the
/// origin) of the box in the head wave ζ = A cos(kx − ε) at t = 0.
struct BoxClosedForm {
  double L, B, T;
  double k;
  [[nodiscard]] double heave(double A, double eps) const {
    return kRho * kG * A * B * std::exp(-k * T) * std::cos(eps) * (2.0 / k) * std::sin(0.5 * k * L);
  }
  [[nodiscard]] double pitch(double A, double eps) const {
    const double s = std::sin(0.5 * k * L), c = std::cos(0.5 * k * L);
    const double bottom =
        -kRho * kG * A * B * std::exp(-k * T) * std::sin(eps) * 2.0 * (s / (k * k) - 0.5 * L * c / k);
    const double j = -1.0 / (k * k) + std::exp(-k * T) * (T / k + 1.0 / (k * k));
    const double ends = kRho * kG * A * B * j * (-2.0 * s * std::sin(eps));
    return bottom + ends;
  }
};

TEST(NonlinearFroudeKrylov, SmallAmplitudeBoxBargeConvergesToTheLinearClosedForms) {
  // Box barge L 2 m, B 0.5 m, T 0.25 m, depth 0.5 m in a head wave λ = 1.6 m (kL/2 = 3.93 rad, so
  // neither force nor moment vanishes). The O(A²) part (waterline and crest stretching on the end
  // walls) is removed by the antisymmetric difference of the waves ε and ε + π (same A), leaving
  // the linear part plus O(A³), i.e. O((kA)²) relative: A = 10 µm makes that 1e-9, below the
  // quadrature error of the meshes used.
  const double L = 2.0, B = 0.5, T = 0.25, D = 0.5, lambda = 1.6, A = 1e-5;
  const BoxClosedForm exact{L, B, T, 2.0 * kPi / lambda};
  NonlinearFroudeKrylovOptions o = fresh_water();
  o.subtract_still_water = true;
  double previous_heave = 0.0, previous_pitch = 0.0;
  std::printf("%6s %14s %14s %8s %8s\n", "n_x", "heave err", "pitch err", "order_h", "order_p");
  for (std::size_t n : {8U, 16U, 32U, 64U}) {
    const NonlinearFroudeKrylov model(box(L, B, T, D, n, n / 4, n / 4), o);
    auto linear = [&](double eps, std::size_t dof) {
      const waves::AiryWave a = head_wave(A, lambda, eps), b = head_wave(A, lambda, eps + kPi);
      return 0.5 * (model.compute({}, 0.0, &a).generalised_force[dof] -
                    model.compute({}, 0.0, &b).generalised_force[dof]);
    };
    const double eps = 0.6;  // crest 0.6/k aft of amidships
    const double heave_error = std::abs(linear(eps, 2) / exact.heave(A, eps) - 1.0);
    const double pitch_error = std::abs(linear(eps, 4) / exact.pitch(A, eps) - 1.0);
    const double order_h = previous_heave > 0.0 ? std::log2(previous_heave / heave_error) : 0.0;
    const double order_p = previous_pitch > 0.0 ? std::log2(previous_pitch / pitch_error) : 0.0;
    std::printf("%6zu %14.3e %14.3e %8.2f %8.2f\n", n, heave_error, pitch_error, order_h, order_p);
    if (n >= 32) {
      // The 3-point rule is exact to degree 2 on each flat triangle: O(h³) in general, O(h⁴) on
      // these uniform meshes whose triangle pairs cancel the odd error terms: order 4 ± 0.5.
      EXPECT_NEAR(order_h, 4.0, 0.5);
      EXPECT_NEAR(order_p, 4.0, 0.5);
    }
    previous_heave = heave_error;
    previous_pitch = pitch_error;
  }
  // On the finest mesh (k h = 0.12 along x) the fourth-order error scale is (k h)⁴ = 2e-4 times the
  // rule's error constant (below 1/100 for the smooth cos kx): 2e-6.
  EXPECT_LT(previous_heave, 2e-6);
  EXPECT_LT(previous_pitch, 2e-6);
}

TEST(NonlinearFroudeKrylov, WallSidedBoxHeaveForceIsLinearUntilTheCrestReachesTheDeckOrTheTroughTheKeel) {
  // L = λ/2: the crest amidships (ε = 0) covers the box, the ends are at the nodes. Freeboard
  // D − T = 0.15 m, draft T = 0.2 m. With the still water subtracted, the vertical walls carry no
  // vertical force and the bottom sees ρgA e^{−kT} cos kx at any amplitude, so F3/A is constant
  // (same quadrature: round-off) until the crest wets the deck (A > D − T) or the trough dries the
  // keel (ε = π, A > T); then the closed forms of the wetted deck under linear stretching and of
  // the dry keel (docs/theory/rankine.md §11.3).
  const double L = 2.0, B = 0.5, T = 0.2, freeboard = 0.15, lambda = 4.0;
  const double k = 2.0 * kPi / lambda;
  NonlinearFroudeKrylovOptions o = fresh_water();
  o.subtract_still_water = true;
  const BoxClosedForm linear{L, B, T, k};
  const auto deck = [&](double A) {  // crest amidships above the deck: −∫ρgB(ζ − D′) over |x| < x_c
    if (A <= freeboard) return 0.0;
    const double xc = std::acos(freeboard / A) / k;
    return -kRho * kG * B * (2.0 * A * std::sin(k * xc) / k - 2.0 * freeboard * xc);
  };
  const auto keel = [&](double A) {  // trough amidships below the keel: bottom dry over |x| < x_d
    if (A <= T) return 0.0;
    const double xd = std::acos(T / A) / k;
    return -kRho * kG * B * (2.0 * T * xd - 2.0 * A * std::exp(-k * T) * std::sin(k * xd) / k);
  };
  for (std::size_t n : {40U, 80U}) {
    const NonlinearFroudeKrylov model(box(L, B, T, T + freeboard, n, n / 4, n / 4), o);
    const auto heave = [&](double A, double eps) {
      const waves::AiryWave w = head_wave(A, lambda, eps);
      return model.compute({}, 0.0, &w).generalised_force[2];
    };
    const double crest_slope = heave(0.01, 0.0) / 0.01, trough_slope = heave(0.01, kPi) / 0.01;
    double worst_deck = 0.0, worst_keel = 0.0;
    for (double A : {0.05, 0.1, 0.14, 0.149}) {
      EXPECT_NEAR(heave(A, 0.0) / A, crest_slope, 1e-10 * std::abs(crest_slope)) << A;
      EXPECT_NEAR(heave(A, kPi) / A, trough_slope, 1e-10 * std::abs(trough_slope)) << A;  // A < T
    }
    for (double A : {0.17, 0.2, 0.25, 0.3}) {
      const double expected = linear.heave(A, 0.0) + deck(A);
      EXPECT_GT(std::abs(heave(A, 0.0) / A - crest_slope), 1e-3 * std::abs(crest_slope))
          << "deck wet at " << A;
      worst_deck = std::max(worst_deck, std::abs(heave(A, 0.0) / expected - 1.0));
    }
    for (double A : {0.22, 0.25, 0.3, 0.4}) {
      const double expected = linear.heave(A, kPi) + keel(A);
      EXPECT_GT(std::abs(heave(A, kPi) / A - trough_slope), 1e-3 * std::abs(trough_slope))
          << "keel dry at " << A;
      worst_keel = std::max(worst_keel, std::abs(heave(A, kPi) / expected - 1.0));
    }
    std::printf("n_x %zu: worst relative error, wetted deck %.3e, dry keel %.3e\n", n, worst_deck,
                worst_keel);
    // The clipped line is straight within a panel while the true one (ζ = D′, ζ = −T) is curved:
    // an O(h²) area error along it; with h = L/n_x and the curvature of cos kx, 1e-3 at n_x = 40.
    EXPECT_LT(worst_deck, n == 40 ? 1e-3 : 2.5e-4);
    EXPECT_LT(worst_keel, n == 40 ? 1e-3 : 2.5e-4);
  }
}

TEST(NonlinearFroudeKrylov, PoseMovesTheWettedSurfaceAndWheelerZeroesTheSurfacePressure) {
  // Heave down by δ in calm water: the buoyancy grows by ρ g L B δ exactly (vertical walls).
  const double L = 2.0, B = 0.8, T = 0.3, D = 0.6, delta = 0.05;
  const HullMesh hull = box(L, B, T, D, 8, 4, 6);
  NonlinearFroudeKrylovOptions o = fresh_water();
  o.subtract_still_water = true;
  const NonlinearFroudeKrylov model(hull, o);
  const auto f = model.compute({0.0, 0.0, -delta, 0.0, 0.0, 0.0}, 0.0, nullptr).generalised_force;
  EXPECT_NEAR(f[2], kRho * kG * L * B * delta, kRoundOff * kRho * kG * L * B * T);
  // Pitch by θ: restoring moment −C55 θ to first order (C55 = ρg(I_L + ∇ z_B) of the box).
  const double theta = 1e-4;
  const auto m = model.compute({0.0, 0.0, 0.0, 0.0, theta, 0.0}, 0.0, nullptr).generalised_force;
  const double c55 = kRho * kG * (B * L * L * L / 12.0 - L * B * T * T / 2.0);
  EXPECT_NEAR(m[4] / (-c55 * theta), 1.0, 1e-3);  // O(θ) relative: the second-order term
  // Wheeler and linear stretching agree to O(A²) on the wave force of a deep box (crest amidships).
  NonlinearFroudeKrylovOptions w = o;
  w.stretching = CrestStretching::wheeler;
  const waves::AiryWave wave = head_wave(0.002, 3.0, 0.0);
  const double linear = model.compute({}, 0.0, &wave).generalised_force[2];
  const double wheeler = NonlinearFroudeKrylov(hull, w).compute({}, 0.0, &wave).generalised_force[2];
  EXPECT_NEAR(wheeler / linear, 1.0, 10.0 * 2.0 * kPi / 3.0 * 0.002);
  EXPECT_NE(wheeler, linear);
  // Per-panel loads add up to the total (still water not subtracted in them).
  const auto loads = model.compute({}, 0.0, &wave);
  Vec3 sum = Vec3::Zero();
  for (const auto& p : loads.panels) sum += p.force;
  EXPECT_NEAR(sum.z() - model.still_water()[2], loads.generalised_force[2],
              kRoundOff * kRho * kG * L * B * T);
  // Invalid options are input errors.
  NonlinearFroudeKrylovOptions bad = o;
  bad.density = -1.0;
  EXPECT_THROW(NonlinearFroudeKrylov(hull, bad), core::InputError);
}

}  // namespace
}  // namespace hydroflex::rankine
