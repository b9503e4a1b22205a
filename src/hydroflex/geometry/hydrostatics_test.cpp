#include "hydroflex/geometry/hydrostatics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <vector>

#include "hydroflex/core/error.hpp"
#include "hydroflex/core/shared_data_skip.hpp"
#include "hydroflex/geometry/gauss_legendre.hpp"
#include "hydroflex/geometry/mesh_readers.hpp"
#include "hydroflex/geometry/wetted_surface.hpp"
#include "hydroflex/geometry/wigley_hull.hpp"

namespace hydroflex::geometry {
namespace {

const std::filesystem::path kShared = HYDROFLEX_SHARED_DIR;
const std::filesystem::path kOpenFoamGeometry =
    "/usr/share/doc/openfoam-examples/examples/resources/geometry";

// Flat-sided bodies are integrated exactly (polynomial integrands of degree ≤ 2 on flat
// triangles): only round-off, 1e-12 relative.
constexpr double kExact = 1e-12;

HydrostaticsInput fresh_water() {
  HydrostaticsInput in;
  in.density = 1000.0;
  in.gravity = 9.81;
  return in;
}

TEST(Hydrostatics, BoxMatchesClosedForms) {
  const double L = 2.0, B = 1.0, D = 1.0, T = 0.4, vcg = 0.1;
  const HullMesh box = make_box(Vec3(-1, -0.5, 0), Vec3(1, 0.5, D), 6, 3, 5);
  Placement placement;
  placement.draft = T;
  HydrostaticsInput in = fresh_water();
  in.vcg = vcg - T;  // in the placed frame (z = 0 at the waterline)
  const Hydrostatics h = compute_hydrostatics(box.transformed(placement.transform()), in);
  const double rho_g = 1000.0 * 9.81;
  EXPECT_NEAR(h.displaced_volume, L * B * T, kExact);
  EXPECT_NEAR(h.displacement_mass, 1000.0 * L * B * T, 1000.0 * kExact);
  EXPECT_NEAR(h.wetted_area, L * B + 2.0 * (L + B) * T, kExact);
  EXPECT_NEAR(h.waterplane_area, L * B, kExact);
  EXPECT_NEAR(h.centre_of_buoyancy.x(), 0.0, kExact);
  EXPECT_NEAR(h.centre_of_buoyancy.z(), -T / 2.0, kExact);
  EXPECT_NEAR(h.lcf, 0.0, kExact);
  EXPECT_NEAR(h.bm_t, B * B / (12.0 * T), kExact);
  EXPECT_NEAR(h.bm_l, L * L / (12.0 * T), kExact);
  EXPECT_NEAR(h.c33, rho_g * L * B, rho_g * kExact);
  EXPECT_NEAR(h.c35, 0.0, rho_g * kExact);
  ASSERT_TRUE(h.gm_t.has_value());
  EXPECT_NEAR(*h.gm_t, -T / 2.0 + B * B / (12.0 * T) - (vcg - T), kExact);
  EXPECT_NEAR(*h.gm_l, -T / 2.0 + L * L / (12.0 * T) - (vcg - T), kExact);
  EXPECT_NEAR(*h.c44, rho_g * L * B * T * *h.gm_t, rho_g * kExact);
  // C55 about the centre of buoyancy = ρ g ∇ GM_L for a free-floating body.
  EXPECT_NEAR(h.c55, rho_g * L * B * T * *h.gm_l, rho_g * 1e-11);
}

TEST(Hydrostatics, RestoringAboutAnOffsetReferencePoint) {
  // Box [0, 2] in x: ∫(x − x_r) dA = L B (1 − x_r).
  const HullMesh box = make_box(Vec3(0, -0.5, -0.5), Vec3(2, 0.5, 0.5), 4, 2, 2);
  HydrostaticsInput in = fresh_water();
  in.reference_x = 0.25;
  const Hydrostatics h = compute_hydrostatics(box, in);
  const double rho_g = 1000.0 * 9.81;
  EXPECT_NEAR(h.c35, -rho_g * 2.0 * (1.0 - 0.25), rho_g * kExact);
  // ∫(x − x_r)² dA = B ∫_0^2 (x − 0.25)² dx
  const double second = (std::pow(1.75, 3) + std::pow(0.25, 3)) / 3.0;
  EXPECT_NEAR(h.c55, rho_g * (second + 1.0 * (-0.25)), rho_g * kExact);
}

TEST(Hydrostatics, TrimmedBoxKeepsVolumeAndMovesBuoyancyForward) {
  const double L = 2.0, B = 1.0, T = 0.4, theta = 0.05;
  const HullMesh box = make_box(Vec3(-1, -0.5, 0), Vec3(1, 0.5, 1), 4, 2, 4);
  Placement p;
  p.draft = T;
  p.trim = theta;
  const Hydrostatics h = compute_hydrostatics(box.transformed(p.transform()), fresh_water());
  EXPECT_NEAR(h.displaced_volume, L * B * T, kExact);
  // Body-frame x_B = tanθ L²/(12 T) (trapezoidal prism), rotated into the earth frame.
  const double tau = std::tan(theta);
  const Vec3 b_body(tau * L * L / (12.0 * T), 0.0, T / 2.0 + tau * tau * L * L / (24.0 * T));
  const Vec3 b_earth = p.transform().apply(b_body);
  EXPECT_NEAR(h.centre_of_buoyancy.x(), b_earth.x(), kExact);
  EXPECT_NEAR(h.centre_of_buoyancy.z(), b_earth.z(), kExact);
}

TEST(Hydrostatics, HalfHullGivesTheSameAsTheFullHull) {
  const HullMesh half = make_box(Vec3(-1, 0, -0.3), Vec3(1, 0.5, 0.7), 4, 2, 4, true);
  const Hydrostatics hh = compute_hydrostatics(half, fresh_water());
  const Hydrostatics hf = compute_hydrostatics(half.full(), fresh_water());
  EXPECT_NEAR(hh.displaced_volume, hf.displaced_volume, kExact);
  EXPECT_NEAR(hh.wetted_area, hf.wetted_area, kExact);
  EXPECT_NEAR(hh.bm_t, hf.bm_t, kExact);
  EXPECT_NEAR(hh.waterline_beam, 1.0, kExact);
}

TEST(Hydrostatics, HullAboveTheWaterIsANumericalError) {
  const HullMesh box = make_box(Vec3(0, 0, 0.1), Vec3(1, 1, 1), 1, 1, 1);
  try {
    (void)compute_hydrostatics(box);
    FAIL() << "expected a NumericalError";
  } catch (const core::NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("displaces no water"), std::string::npos) << e.what();
  }
}

// Wetted area of the classic Wigley hull by a 96×96 Gauss–Legendre rule on the smooth integrand
// 2 √(1 + y_x² + y_z²) over (x, z) (independent of the mesh code; converged to < 1e-12).
double wigley_wetted_area_reference(const WigleyHull& w) {
  const GaussLegendreRule rule = gauss_legendre_rule(96);
  const auto& xg = rule.nodes;
  const auto& wg = rule.weights;
  double sum = 0.0;
  for (std::size_t i = 0; i < xg.size(); ++i)
    for (std::size_t j = 0; j < xg.size(); ++j) {
      const double xi = xg[i], zeta = 0.5 * (xg[j] - 1.0);  // ζ ∈ [−1, 0]
      const double yx = 0.5 * w.beam * (-2.0 * xi) * (2.0 / w.length) * (1.0 - zeta * zeta);
      const double yz = 0.5 * w.beam * (1.0 - xi * xi) * (-2.0 * zeta) / w.draft;
      sum += wg[i] * wg[j] * 0.5 * std::sqrt(1.0 + yx * yx + yz * yz);
    }
  return 2.0 * sum * 0.5 * w.length * w.draft;
}

TEST(Hydrostatics, WigleyConvergesAtSecondOrderToTheClosedForms) {
  const WigleyHull w = WigleyHull::classic(1.0, 0.1, 0.0625);
  // Closed forms (docs/theory/geometry.md §2): ∇ = 4LBT/9, A_wp = 2LB/3, VCB = −3T/8,
  // I_T = 4B³L/105, I_L = BL³/30.
  EXPECT_NEAR(w.volume(), 4.0 * 1.0 * 0.1 * 0.0625 / 9.0, 1e-15);
  EXPECT_NEAR(w.waterplane_area(), 2.0 * 0.1 / 3.0, 1e-15);
  EXPECT_NEAR(w.vcb(), -3.0 * 0.0625 / 8.0, 1e-15);
  EXPECT_NEAR(w.waterplane_inertia_t(), 4.0 * 1e-3 / 105.0, 1e-17);
  EXPECT_NEAR(w.waterplane_inertia_l(), 0.1 / 30.0, 1e-16);
  const double wetted = wigley_wetted_area_reference(w);
  std::vector<double> e_volume, e_wetted, e_waterplane;
  for (std::size_t n : {16U, 32U, 64U}) {
    const Hydrostatics h = compute_hydrostatics(w.mesh(n, n / 4), fresh_water());
    e_volume.push_back(std::abs(h.displaced_volume - w.volume()) / w.volume());
    e_wetted.push_back(std::abs(h.wetted_area - wetted) / wetted);
    e_waterplane.push_back(std::abs(h.waterplane_area - w.waterplane_area()) / w.waterplane_area());
  }
  // Flat panels through points of a smooth surface: error O(h²), so halving h divides it by 4.
  // Accept an observed order within ±0.25 of 2 (the pre-asymptotic range at 16 panels).
  for (const auto* e : {&e_volume, &e_wetted, &e_waterplane}) {
    for (std::size_t k = 0; k + 1 < e->size(); ++k) {
      const double order = std::log2((*e)[k] / (*e)[k + 1]);
      EXPECT_NEAR(order, 2.0, 0.25) << "refinement " << k;
    }
  }
  // At 64 × 16 panels all three are within 0.3 % (measured errors in docs/validation.md).
  EXPECT_LT(e_volume.back(), 3e-3);
  EXPECT_LT(e_wetted.back(), 3e-3);
  EXPECT_LT(e_waterplane.back(), 3e-3);
}

TEST(Hydrostatics, JourneeWigleyVolumesMatchReferences) {
  // references.md §2.4 quotes ∇ = 0.0946 / 0.1892 / 0.0780 / 0.1560 m³ (four digits: ±5e-5).
  const std::array<double, 4> reference{0.0946, 0.1892, 0.0780, 0.1560};
  for (int i = 1; i <= 4; ++i) {
    const WigleyHull w = WigleyHull::journee(i);
    EXPECT_NEAR(w.volume(), reference[static_cast<std::size_t>(i - 1)], 5e-5) << "Wigley " << i;
    // A 96 × 24 mesh is within 0.2 % of the closed form (O(h²) as above).
    const Hydrostatics h = compute_hydrostatics(w.mesh(96, 24, 0, true), fresh_water());
    EXPECT_NEAR(h.displaced_volume / w.volume(), 1.0, 2e-3) << "Wigley " << i;
    // CW = 0.693 for all four (references.md): A_wp / (L B).
    EXPECT_NEAR(w.waterplane_area() / (w.length * w.beam), 0.693, 5e-4);
  }
}

TEST(Hydrostatics, S175FromOffsetsMatchesPublishedHydrostatics) {
  HYDROFLEX_SKIP_WITHOUT_SHARED_FILE("validation/s175_offsets_shipx.csv");
  // Offsets: x positive aft from midship, z above base; flip x so that the bow points to +x.
  const HullMesh hull =
      mesh_from_offsets(read_offsets(kShared / "validation/s175_offsets_shipx.csv")).flipped_x();
  Placement p;
  p.draft = 9.5;  // base plane z = 0
  HydrostaticsInput in;
  in.density = 1025.0;
  in.vcg = 9.55 - 9.5;
  const Hydrostatics h = compute_hydrostatics(hull.transformed(p.transform()), in);
  // Published (ShipX, references.md §2.5): Δ 24 610 t, KB 5.207 m, LCB 2.547 m aft, GM_L 204.4 m.
  // Tolerances: linear interpolation between 24 stations (spacing L/20) against ShipX's own
  // integration of the same offsets: 0.5 % on volume, 0.5 % on KB, 0.1 m (0.06 % L) on LCB; GM_L
  // depends on ∫x² dA near the ends, where the stations are sparse: 2 %.
  EXPECT_NEAR(h.displacement_mass / 24610e3, 1.0, 5e-3);
  EXPECT_NEAR(h.centre_of_buoyancy.z() + 9.5, 5.207, 0.005 * 5.207);
  EXPECT_NEAR(-h.centre_of_buoyancy.x(), 2.547, 0.1);
  ASSERT_TRUE(h.gm_l.has_value());
  EXPECT_NEAR(*h.gm_l / 204.4, 1.0, 0.02);
  // CW 0.704 (published) with Lpp 175, B 25.4: 1 % (waterline between stations is linear).
  EXPECT_NEAR(h.waterplane_area / (175.0 * 25.4), 0.704, 0.01 * 0.704);
}

TEST(Hydrostatics, Issc6750TeuMeshVolumeAndLcb) {
  HYDROFLEX_SKIP_WITHOUT_SHARED_FILE("hulls/issc2021_6750teu/surface_mesh_model_scale.vtk");
  // references.md §2.6: ∇ 0.3110 m³, LCB 2.127 m from AP, integrated from this mesh (half hull,
  // z = 0 at the waterline, x from AP). The values are quoted to 4 digits: ±5e-5 m³, ±5e-4 m.
  for (const char* name : {"surface_mesh_mode_scale.hst", "surface_mesh_model_scale.vtk"}) {
    HullMesh hull = read_hull_mesh(kShared / "hulls/issc2021_6750teu" / name,
                                   infer_hull_format(kShared / "hulls/issc2021_6750teu" / name));
    hull = hull.with_symmetry(Symmetry::port_starboard);  // the VTK file does not say so
    const Hydrostatics h = compute_hydrostatics(hull, fresh_water());
    EXPECT_NEAR(h.displaced_volume, 0.3110, 5e-5) << name;
    EXPECT_NEAR(h.centre_of_buoyancy.x(), 2.127, 5e-4) << name;
    // Model particulars (references.md §2.6): B 0.615 m, T 0.1843 m, to their 3–4 digits.
    // The mesh is 0.2 % broader than the quoted B = 40 m / 65 = 0.6154 m (its largest half-breadth
    // vertex is at y = 0.30836 m); 0.3 % accepts that and still catches a lost or doubled half.
    EXPECT_NEAR(h.waterline_beam / (40.0 / 65.0), 1.0, 3e-3) << name;
    EXPECT_NEAR(-h.lowest_z, 0.1843, 1e-3) << name;
  }
}

TEST(Hydrostatics, DtcAtDesignDraught) {
  const HullMesh hull = read_stl(kOpenFoamGeometry / "DTC-scaled.stl.gz");
  Placement p;
  p.draft = 0.244;  // keel at z = 0 in the file
  const Hydrostatics h = compute_hydrostatics(hull.transformed(p.transform()), fresh_water());
  // references.md §7 (R, recalled): ∇ = 173 467 m³ full scale at scale 1:59.407 → 0.8274 m³;
  // B 0.859 m. Recalled values: 1 % on volume, 0.5 % on the beam.
  EXPECT_NEAR(h.displaced_volume / (173467.0 / std::pow(59.407, 3)), 1.0, 0.01);
  EXPECT_NEAR(h.waterline_beam / 0.859, 1.0, 0.005);
  // CB 0.661 on Lpp 5.976 m, B 0.859 m, T 0.244 m (R): 1 %.
  EXPECT_NEAR(h.displaced_volume / (5.976 * 0.859 * 0.244) / 0.661, 1.0, 0.01);
}

TEST(Hydrostatics, RestoringCoefficientsAreTheDerivativesOfThePressureResultant) {
  // Independent check of the signs and of C35, C55: pitch the Wigley I hull by ±δ about the
  // reference point, integrate the hydrostatic pressure −ρ g z over the clipped wetted surface and
  // difference. F = −C ξ gives dF_z/dθ = −C35 and dM_y/dθ = −C55 (hydrostatic part, no VCG).
  const HullMesh hull = WigleyHull::journee(1, 0.1).mesh(120, 24, 8);
  const HydrostaticsInput in = fresh_water();
  const double rho_g = in.density * in.gravity;
  const double x_r = 0.3;  // off the LCB, so that C35 ≠ 0
  HydrostaticsInput with_reference = in;
  with_reference.reference_x = x_r;
  // The waterline is put between two rows of mesh vertices (z = −7.5 mm, rows every 7.8 mm):
  // where it crosses a row the second derivative of the faceted hull's volume jumps, and a
  // central difference straddling the jump would carry an O(δ) error.
  Placement level;
  level.draft = 0.18;
  level.base_z = -0.1875;
  level.reference_x = x_r;
  const Hydrostatics h = compute_hydrostatics(hull.transformed(level.transform()), with_reference);
  const double delta = 1e-5;
  auto resultant = [&](double theta) {
    Placement p = level;
    p.trim = theta;
    const WettedSurface wet =
        clip_wetted(hull.transformed(p.transform()), [](double, double) { return 0.0; });
    return wet.integrate([&](const Vec3& q) { return -rho_g * q.z(); }, Vec3(x_r, 0.0, 0.0));
  };
  const PressureResultant plus = resultant(delta), minus = resultant(-delta);
  const double dfz = (plus.force.z() - minus.force.z()) / (2.0 * delta);
  const double dmy = (plus.moment.y() - minus.moment.y()) / (2.0 * delta);
  // Central differences of the exactly integrated faceted hull: O(δ²) ≈ 1e-10 relative, plus the
  // cancellation error of the difference (≈ 1e-16 / δ relative): 1e-6 relative.
  EXPECT_NEAR(dfz, -h.c35, 1e-6 * std::abs(h.c35));
  EXPECT_NEAR(dmy, -h.c55, 1e-6 * std::abs(h.c55));
  // And the level buoyancy equals ρ g ∇ (method.md §7, static check).
  EXPECT_NEAR(resultant(0.0).force.z(), rho_g * h.displaced_volume, 1e-10 * rho_g * h.displaced_volume);
}

TEST(Hydrostatics, BoxEquilibriumForAGivenMassAndCentreOfGravity) {
  const double L = 2.0, B = 1.0, rho = 1000.0;
  const HullMesh box = make_box(Vec3(-1, -0.5, 0), Vec3(1, 0.5, 1), 4, 2, 4);
  const double T = 0.35;
  const double mass = rho * L * B * T;
  const Vec3 g(0.04, 0.0, 0.3);
  // Exact: draft T at the centre; τ = tanθ solves x_G = τ [L²/(12T) − z_G + T/2] + τ³ L²/(24T)
  // (trapezoidal prism, B and G on one vertical). Solved here by bisection.
  auto f = [&](double tau) {
    return tau * (L * L / (12 * T) - g.z() + T / 2) + tau * tau * tau * L * L / (24 * T) - g.x();
  };
  double lo = 0.0, hi = 0.5;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) > 0 ? hi : lo) = mid;
  }
  const double theta = std::atan(0.5 * (lo + hi));
  Placement start;
  start.draft = 0.5;
  HydrostaticsInput in = fresh_water();
  const EquilibriumResult r = solve_equilibrium(box, mass, g, start, in, 1e-11);
  EXPECT_TRUE(r.converged);
  EXPECT_LE(r.iterations, 10);
  // Newton to a residual of 1e-11: the placement is exact to ~1e-10 m / rad.
  EXPECT_NEAR(r.placement.draft, T, 1e-9);
  EXPECT_NEAR(r.placement.trim, theta, 1e-9);
  EXPECT_NEAR(r.hydrostatics.displacement_mass, mass, 1e-8 * mass);
}

}  // namespace
}  // namespace hydroflex::geometry
