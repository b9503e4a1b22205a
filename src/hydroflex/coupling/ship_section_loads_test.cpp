// Rigid-body sectional loads of a box barge with the weakly nonlinear Froude–Krylov and restoring
// pressures (docs/theory/structure.md §8): calm water with a uniform mass (no bending) and with two
// point masses (statics), a quasi-static wave with the crest amidships (hogging) and the trough
// amidships (sagging) against the closed forms; statistics of a sectional-load series.
#include "hydroflex/coupling/ship_section_loads.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "hydroflex/core/error.hpp"
#include "hydroflex/structure/rigid_body_section_loads.hpp"
#include "hydroflex/waves/airy_wave.hpp"

namespace hydroflex::coupling {
namespace {

using core::kPi;
using core::Vec3;

constexpr double kRho = 1000.0;
constexpr double kG = 9.81;
// Box barge L 4 m, B 0.6 m, T 0.25 m, depth 0.5 m. The vertical bending moment is taken about the
// height z_r = −2T/3, the line of action of the still-water end-wall pressure (ρgBT²/2 at depth
// 2T/3): the axial force of the end walls then carries no moment about it (structure.md §8).
constexpr double kL = 4.0, kB = 0.6, kT = 0.25, kDepth = 0.5;
constexpr double kReferenceZ = -2.0 * kT / 3.0;
// Constant pressures on flat, cut-aligned panels and point masses are integrated exactly.
constexpr double kRoundOff = 1e-10;

geometry::HullMesh barge(std::size_t n_x) {
  return geometry::make_box(Vec3(-0.5 * kL, -0.5 * kB, -kT), Vec3(0.5 * kL, 0.5 * kB, kDepth - kT), n_x,
                            n_x / 8, n_x / 8);
}

geometry::MassDistribution uniform_mass(std::size_t stations) {
  const double mass = kRho * kL * kB * kT, width = kL / static_cast<double>(stations);
  std::vector<geometry::MassElement> e;
  for (std::size_t i = 0; i < stations; ++i)
    e.push_back({"station", mass / static_cast<double>(stations),
                 Vec3(-0.5 * kL + (static_cast<double>(i) + 0.5) * width, 0.0, 0.05),
                 Eigen::Matrix3d::Zero()});
  return geometry::MassDistribution(e);
}

structure::SectionCuts cuts_every(double spacing) {
  structure::SectionCuts cuts;
  cuts.reference_z = kReferenceZ;
  for (double x = -0.5 * kL + spacing; x < 0.5 * kL - 0.5 * spacing; x += spacing) cuts.x.push_back(x);
  return cuts;
}

std::vector<structure::SectionLoads> sectional(const geometry::HullMesh& hull,
                                               const geometry::MassDistribution& m,
                                               const structure::SectionCuts& cuts,
                                               const waves::IncidentWave* wave) {
  rankine::NonlinearFroudeKrylovOptions o;
  o.density = kRho;
  o.gravity = kG;
  const rankine::NonlinearFroudeKrylov pressure(hull, o);
  std::vector<structure::PointLoad> loads;
  to_point_loads(pressure.compute({}, 0.0, wave), loads);
  return structure::RigidBodySectionLoads(m, cuts, kG).compute({}, loads);
}

TEST(ShipSectionLoads, UniformBargeInCalmWaterHasNoShearOrBending) {
  const double weight = kRho * kG * kL * kB * kT;
  for (const auto& s : sectional(barge(32), uniform_mass(32), cuts_every(0.5), nullptr)) {
    EXPECT_NEAR(s.vertical_shear_force(), 0.0, kRoundOff * weight);
    EXPECT_NEAR(s.vertical_bending_moment(), 0.0, kRoundOff * weight * kL);
  }
}

TEST(ShipSectionLoads, TwoPointMassesInCalmWaterGiveTheStaticBendingMoment) {
  // Masses m/2 at x = ±a on the buoyancy ρ g B T per metre: for x_c ≤ 0,
  // M(x_c) = (m g/2)(x_c + a) H(x_c + a) − ρ g B T (x_c + L/2)²/2 (mirrored forward).
  const double mass = kRho * kL * kB * kT, a = 1.25, q = kRho * kG * kB * kT;
  const geometry::MassDistribution pair({{"aft", 0.5 * mass, Vec3(-a, 0.0, 0.1), Eigen::Matrix3d::Zero()},
                                         {"fore", 0.5 * mass, Vec3(a, 0.0, 0.1), Eigen::Matrix3d::Zero()}});
  const structure::SectionCuts cuts = cuts_every(0.5);
  const auto loads = sectional(barge(32), pair, cuts, nullptr);
  for (std::size_t i = 0; i < cuts.x.size(); ++i) {
    const double s = -std::abs(cuts.x[i]);
    const double step = s + a > 0.0 ? 1.0 : 0.0;
    const double expected = 0.5 * mass * kG * (s + a) * step - 0.5 * q * (s + 0.5 * kL) * (s + 0.5 * kL);
    EXPECT_NEAR(loads[i].vertical_bending_moment(), expected, kRoundOff * mass * kG * kL) << cuts.x[i];
  }
}

/// Closed form of the quasi-static wave VBM amidships (docs/theory/structure.md §8.3): barge held
/// at rest in ζ = A cos(kx − ε), L = λ, ε = 0 (crest amidships) or π (trough amidships).
double wave_bending_moment(double A, double eps) {
  const double k = 2.0 * kPi / kL, zr = kReferenceZ;
  // Bottom: ρ g B A e^{−kT} ∫_{−L/2}^0 x cos(kx − ε) dx = ρ g B A e^{−kT} (2/k²) cos ε.
  const double bottom = kRho * kG * kB * A * std::exp(-k * kT) * 2.0 / (k * k) * std::cos(eps);
  // Stern wall x = −L/2 (ζ_s = −A cos ε): −ρ g B ∫_{−T}^{ζ_s} (z − z_r) p dz, p/ρg = ζ_s e^{k min(z,0)} − z.
  const double eta = -A * std::cos(eps);
  const auto P = [&](double z) {
    return std::exp(k * z) * ((z - zr) / k - 1.0 / (k * k));
  };                                                                            // ∫(z−z_r)e^{kz}
  const auto Q = [&](double z) { return z * z * z / 3.0 - zr * z * z / 2.0; };  // ∫(z−z_r)z
  const auto R = [&](double z) { return z * z / 2.0 - zr * z; };                // ∫(z−z_r)
  double wall = 0.0;
  if (eta <= 0.0) {
    wall = eta * (P(eta) - P(-kT)) - (Q(eta) - Q(-kT));
  } else {  // above z = 0 the linear stretching: p/ρg = ζ_s − z
    wall = eta * (P(0.0) - P(-kT)) - (Q(0.0) - Q(-kT)) + eta * (R(eta) - R(0.0)) - (Q(eta) - Q(0.0));
  }
  return bottom - kRho * kG * kB * wall;  // the still-water part −ρgB(T³/3 + z_r T²/2) = 0
}

TEST(ShipSectionLoads, QuasiStaticWaveHogsUnderTheCrestAndSagsUnderTheTroughByTheClosedForm) {
  // L = λ: with the crest or the trough amidships the net wave force and moment vanish, so the
  // barge held at rest is in equilibrium (no inertia): the ω → 0 limit of the wave bending moment.
  const double A = 0.08;  // below the freeboard (0.25 m) and the draft: deck dry, keel wet
  double previous[2] = {0.0, 0.0};
  std::printf("%6s %14s %14s %8s %8s\n", "n_x", "hog err", "sag err", "order", "order");
  for (std::size_t n : {16U, 32U, 64U}) {
    structure::SectionCuts middle;
    middle.x = {0.0};
    middle.reference_z = kReferenceZ;
    double errors[2] = {0.0, 0.0};
    double orders[2] = {0.0, 0.0};
    for (int j = 0; j < 2; ++j) {
      const double eps = j == 0 ? 0.0 : kPi;
      waves::AiryWaveOptions w;
      w.amplitude = A;
      w.frequency = std::sqrt(kG * 2.0 * kPi / kL);
      w.phase = eps;
      w.gravity = kG;
      const waves::AiryWave wave(w);
      const double m = sectional(barge(n), uniform_mass(n), middle, &wave)[0].vertical_bending_moment();
      const double expected = wave_bending_moment(A, eps);
      // Crest amidships (j = 0): hogging, M_y > 0; trough amidships (j = 1): sagging, M_y < 0.
      EXPECT_GT(j == 0 ? m : -m, 0.0) << (j == 0 ? "crest amidships: hogging" : "trough amidships: sagging");
      errors[j] = std::abs(m / expected - 1.0);
      orders[j] = previous[j] > 0.0 ? std::log2(previous[j] / errors[j]) : 0.0;
      previous[j] = errors[j];
    }
    std::printf("%6zu %14.3e %14.3e %8.2f %8.2f\n", n, errors[0], errors[1], orders[0], orders[1]);
    if (n >= 32) {
      // The 3-point rule (exact to degree 2) on the smooth e^{kz}, cos kx of uniform meshes: fourth
      // order (odd error terms cancel in the triangle pairs), 4 ± 0.5; on the finest mesh
      // (k h = 0.1 in x and z) below the (k h)⁴/100 = 1e-6 scale of that error.
      EXPECT_NEAR(orders[0], 4.0, 0.5);
      EXPECT_NEAR(orders[1], 4.0, 0.5);
    }
    if (n == 64) {
      EXPECT_LT(errors[0], 1e-6);
      EXPECT_LT(errors[1], 1e-6);
    }
  }
  // The trough amidships wets the end walls above z = 0 (stretching): the sagging moment is larger
  // in magnitude than the hogging one at the same amplitude.
  EXPECT_GT(std::abs(wave_bending_moment(A, kPi)), std::abs(wave_bending_moment(A, 0.0)));
}

TEST(ShipSectionLoads, AccelerationsFromTheMassMatrixLeaveNoLoadBeyondTheEnds) {
  // Dynamic equilibrium: with ξ̈ = M⁻¹ (F_FK + F_gravity) (6 × 6 mass matrix about the origin of
  // the same mass distribution), the loads on the whole barge sum to zero, so a cut forward of the
  // bow carries nothing. The wave (λ = 3 m, ε = 0.6) gives surge, heave and pitch forcing; the
  // stations have rotational inertia and sit above the origin, so every term of the inertia
  // (a = ξ̈_T + α × r and −I α) enters.
  std::vector<geometry::MassElement> stations = uniform_mass(16).elements();
  for (auto& e : stations) e.inertia = Eigen::Vector3d(0.2, 0.5, 0.4).asDiagonal();
  const geometry::MassDistribution masses(stations);
  waves::AiryWaveOptions w;
  w.amplitude = 0.05;
  w.frequency = std::sqrt(kG * 2.0 * kPi / 3.0);
  w.phase = 0.6;
  w.gravity = kG;
  const waves::AiryWave wave(w);
  rankine::NonlinearFroudeKrylovOptions o;
  o.density = kRho;
  o.gravity = kG;
  const rankine::NonlinearFroudeKrylov pressure(barge(16), o);
  const rankine::NonlinearFroudeKrylovLoads fk = pressure.compute({}, 0.0, &wave);
  Eigen::Matrix<double, 6, 1> net;
  for (int i = 0; i < 6; ++i) net(i) = fk.generalised_force[static_cast<std::size_t>(i)];
  const double m = masses.total_mass();
  const Vec3 weight(0.0, 0.0, -m * kG);
  net.head<3>() += weight;
  net.tail<3>() += masses.centre_of_gravity().cross(weight);
  const Eigen::Matrix<double, 6, 1> acceleration = masses.mass_matrix().ldlt().solve(net);
  ASSERT_GT(std::abs(acceleration(2)), 1e-3);
  ASSERT_GT(std::abs(acceleration(4)), 1e-3);
  structure::RigidBodyAcceleration state;
  for (int i = 0; i < 6; ++i) state.acceleration[static_cast<std::size_t>(i)] = acceleration(i);
  structure::SectionCuts beyond;
  beyond.x = {0.5 * kL + 0.1, 0.0};
  std::vector<structure::PointLoad> loads;
  to_point_loads(fk, loads);
  const auto s = structure::RigidBodySectionLoads(masses, beyond, kG).compute(state, loads);
  // Round-off of sums of loads of the size of the weight (1e-10 relative).
  EXPECT_NEAR(s[0].force.norm(), 0.0, kRoundOff * m * kG);
  EXPECT_NEAR(s[0].moment.norm(), 0.0, kRoundOff * m * kG * kL);
  EXPECT_GT(std::abs(s[1].vertical_bending_moment()), 1.0);  // amidships the barge is loaded
}

TEST(ShipSectionLoads, StatisticsGiveTheFirstHarmonicAndSignedPeaks) {
  // M(t) = M0 + M1 cos(ωt + φ) + 0.3 M1 cos 2ωt over whole periods: first harmonic M1 e^{iφ};
  // peaks of cos u + 0.3 cos 2u: max 1.3 at u = 0, min −0.71667 at cos u = −5/6 (φ = 0).
  const double m0 = -2.0, m1 = 10.0, omega = 2.0 * kPi, dt = 0.001, phi = 0.4;
  const Eigen::Index n = 20001;  // 20 whole periods and the closing sample
  core::VectorX series(n), plain(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) * dt;
    series[i] = m0 + m1 * std::cos(omega * t + phi) + 0.3 * m1 * std::cos(2.0 * omega * t);
    plain[i] = m0 + m1 * std::cos(omega * t) + 0.3 * m1 * std::cos(2.0 * omega * t);
  }
  const SectionLoadStatistics s = analyse_section_load(series, dt, omega, 0, n - 1);
  // Least squares over whole periods: the mean and the 2ω term are orthogonal to cos ωt, sin ωt up
  // to the closing sample, O(1/n) = 5e-5: 1e-3 M1.
  EXPECT_NEAR(std::abs(s.first_harmonic), m1, 1e-3 * m1);
  EXPECT_NEAR(std::arg(s.first_harmonic), phi, 1e-3);
  EXPECT_NEAR(s.mean, m0, 1e-3 * m1);
  const SectionLoadStatistics p = analyse_section_load(plain, dt, omega, 0, n - 1);
  // Sampling error of a peak: ½|M''|(ωΔt/2)² ≤ 3e-5 M1 here.
  EXPECT_NEAR(p.hogging_peak, m0 + 1.3 * m1, 1e-4 * m1);
  EXPECT_NEAR(p.sagging_peak, m0 - (5.0 / 6.0 - 0.6 * 25.0 / 36.0 + 0.3) * m1, 1e-4 * m1);
  EXPECT_THROW((void)analyse_section_load(series, dt, omega, 10, 12), core::InputError);
  EXPECT_THROW((void)analyse_section_load(series, dt, omega, 0, n), core::InputError);
}

}  // namespace
}  // namespace hydroflex::coupling
