// Rigid-body sectional loads by force summation against statics (docs/theory/structure.md §8):
// a uniform mass on a uniform buoyancy carries no bending; two point masses on a uniform buoyancy
// give the closed-form hogging moment; a free-falling body carries nothing. Pressure loads here are
// point loads at stations (the mesh-based checks with the Froude–Krylov model are in coupling/).
#include "hydroflex/structure/rigid_body_section_loads.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "hydroflex/core/error.hpp"

namespace hydroflex::structure {
namespace {

using core::Vec3;

constexpr double kG = 9.81;
constexpr double kLength = 4.0;
constexpr std::size_t kStations = 40;
// Statics with the midpoint rule at station centres is exact for the linear lever arms when the
// cuts lie on station boundaries: round-off only, relative to the total weight times the length.
constexpr double kRoundOff = 1e-12;

/// Uniform upward force per length q on stations of width L/N centred at x_i.
std::vector<PointLoad> uniform_buoyancy(double q) {
  std::vector<PointLoad> loads;
  const double width = kLength / kStations;
  for (std::size_t i = 0; i < kStations; ++i) {
    PointLoad p;
    p.position = Vec3(-0.5 * kLength + (static_cast<double>(i) + 0.5) * width, 0.0, -0.2);
    p.force = Vec3(0.0, 0.0, q * width);
    loads.push_back(p);
  }
  return loads;
}

geometry::MassDistribution uniform_mass(double total, double z = 0.1) {
  std::vector<geometry::MassElement> elements;
  const double width = kLength / kStations;
  for (std::size_t i = 0; i < kStations; ++i)
    elements.push_back({"station", total / kStations,
                        Vec3(-0.5 * kLength + (static_cast<double>(i) + 0.5) * width, 0.0, z),
                        Eigen::Matrix3d::Zero()});
  return geometry::MassDistribution(elements);
}

SectionCuts station_boundary_cuts() {
  SectionCuts cuts;
  for (int i = 1; i < 10; ++i) cuts.x.push_back(-0.5 * kLength + 0.4 * i);  // every 4 stations
  return cuts;
}

TEST(RigidBodySectionLoads, UniformMassOnUniformBuoyancyCarriesNoShearOrBending) {
  const double mass = 100.0;
  const RigidBodySectionLoads model(uniform_mass(mass), station_boundary_cuts(), kG);
  const auto buoyancy = uniform_buoyancy(mass * kG / kLength);
  for (const SectionLoads& s : model.compute({}, buoyancy)) {
    EXPECT_NEAR(s.vertical_shear_force(), 0.0, kRoundOff * mass * kG);
    EXPECT_NEAR(s.vertical_bending_moment(), 0.0, kRoundOff * mass * kG * kLength);
  }
}

TEST(RigidBodySectionLoads, TwoPointMassesOnUniformBuoyancyHogByTheClosedForm) {
  // Masses m/2 at x = ±a on buoyancy q = m g / L: for a cut x_c < 0, the aft part carries
  // Q = −[q (x_c + L/2) − (m g/2) H(x_c + a)] and M = (m g/2)(x_c + a) H(x_c + a) − q (x_c + L/2)²/2,
  // mirrored forward; at x_c = 0, M = (m g/2)(a − L/4) > 0 (hogging) for a > L/4.
  const double mass = 100.0, a = 1.5;
  const std::vector<geometry::MassElement> pair{
      {"aft", 0.5 * mass, Vec3(-a, 0.0, 0.3), Eigen::Matrix3d::Zero()},
      {"fore", 0.5 * mass, Vec3(a, 0.0, 0.3), Eigen::Matrix3d::Zero()}};
  const SectionCuts cuts = station_boundary_cuts();
  const RigidBodySectionLoads model(geometry::MassDistribution(pair), cuts, kG);
  const double q = mass * kG / kLength;
  const auto loads = model.compute({}, uniform_buoyancy(q));
  for (std::size_t i = 0; i < cuts.x.size(); ++i) {
    const double xc = cuts.x[i];
    const double s = xc <= 0.0 ? xc : -xc;  // mirror: the forward half by symmetry
    const double step = s + a > 0.0 ? 1.0 : 0.0;
    const double moment =
        0.5 * mass * kG * (s + a) * step - 0.5 * q * (s + 0.5 * kLength) * (s + 0.5 * kLength);
    const double shear_aft = -(q * (s + 0.5 * kLength) - 0.5 * mass * kG * step);
    EXPECT_NEAR(loads[i].vertical_bending_moment(), moment, kRoundOff * mass * kG * kLength) << xc;
    EXPECT_NEAR(loads[i].vertical_shear_force(), xc <= 0.0 ? shear_aft : -shear_aft, kRoundOff * mass * kG)
        << xc;
  }
  EXPECT_NEAR(loads[4].vertical_bending_moment(), 0.5 * mass * kG * (a - 0.25 * kLength),
              kRoundOff * mass * kG * kLength);
  EXPECT_GT(loads[4].vertical_bending_moment(), 0.0);  // hogging
}

TEST(RigidBodySectionLoads, FreeFallCarriesNothingAndPitchAccelerationBendsByTheClosedForm) {
  // Without external loads the accelerations ξ̈3 = −g (free fall) balance gravity everywhere.
  RigidBodyAcceleration falling;
  falling.acceleration[2] = -kG;
  const RigidBodySectionLoads model(uniform_mass(50.0), station_boundary_cuts(), kG);
  for (const SectionLoads& s : model.compute(falling, {})) {
    EXPECT_NEAR(s.force.norm(), 0.0, kRoundOff * 50.0 * kG);
    EXPECT_NEAR(s.moment.norm(), 0.0, kRoundOff * 50.0 * kG * kLength);
  }
  // A uniform rod (mass m, length L, N stations) in pitch acceleration α (bow down: a_z = −α x)
  // driven by the couple F_z = ∓I α / L at bow and stern, I = m L²/12, gravity balanced by a
  // uniform buoyancy, the masses on the reference height z = 0 (else a = α × x has a horizontal
  // part α z whose inertia bends too). At x = 0 the aft half's inertia gives α Σ_aft m_i x_i² =
  // α I_N / 2 with the stations' I_N = I (1 − 1/N²), the stern force −I α / 2:
  // M(0) = −m α L² / (24 N²); the shear Q(0) = −(−m α L/8 + I α / L) = m α L / 24.
  const double mass = 60.0, alpha = 0.3;
  RigidBodyAcceleration pitching;
  pitching.acceleration[4] = alpha;
  const double inertia = mass * kLength * kLength / 12.0;
  std::vector<PointLoad> external = uniform_buoyancy(mass * kG / kLength);
  external.push_back(
      {Vec3(0.5 * kLength, 0.0, 0.0), Vec3(0.0, 0.0, -inertia * alpha / kLength), Vec3::Zero()});
  external.push_back(
      {Vec3(-0.5 * kLength, 0.0, 0.0), Vec3(0.0, 0.0, inertia * alpha / kLength), Vec3::Zero()});
  SectionCuts middle;
  middle.x = {0.0};
  const RigidBodySectionLoads rod(uniform_mass(mass, 0.0), middle, kG);
  const SectionLoads s = rod.compute(pitching, external)[0];
  const double n = kStations;
  EXPECT_NEAR(s.vertical_bending_moment(), -mass * alpha * kLength * kLength / (24.0 * n * n),
              kRoundOff * mass * kG * kLength);
  EXPECT_NEAR(s.vertical_shear_force(), mass * alpha * kLength / 24.0, kRoundOff * mass * kG);
}

TEST(RigidBodySectionLoads, BadCutsAreInputErrors) {
  SectionCuts none;
  EXPECT_THROW(RigidBodySectionLoads(uniform_mass(1.0), none, kG), core::InputError);
  SectionCuts nan;
  nan.x = {std::nan("")};
  EXPECT_THROW(RigidBodySectionLoads(uniform_mass(1.0), nan, kG), core::InputError);
}

}  // namespace
}  // namespace hydroflex::structure
