// ShipFlow: the steppable flow of the coupled run (compute() pure, commit() once per step) and body
// modes given as displacement fields (the elastic modes' path), checked on the half hemisphere at
// forward speed against the rigid dofs' closed forms; the pressure on the body panels against the
// generalised forces.
#include "hydroflex/rankine/ship_flow.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "hydroflex/core/error.hpp"
#include "hydroflex/rankine/basis_flow.hpp"
#include "hydroflex/rankine/half_hemisphere_fixture.hpp"
#include "hydroflex/rankine/hemisphere_mesh.hpp"
#include "hydroflex/waves/airy_wave.hpp"

namespace hydroflex::rankine {
namespace {

using core::kGravity;
using core::kPi;

/// The floating hemisphere a = 1 m as a half body (y ≥ 0), a coarse polar free surface.
HalfBody half_hemisphere() { return rankine::half_hemisphere(24, 6, 8.0); }

WaveRunOptions options_at(double speed, const HalfBody& hull) {
  return half_hemisphere_head_sea(speed, hull, 5.0, 8.0);
}

/// Heave and pitch as displacement fields h = ê_z and h = ê_y × x, with their gradients.
std::vector<BodyMode> field_modes() {
  const DofParity even{Parity::none, Parity::even};
  BodyMode heave(
      "heave_field", even, [](const Vec3&) { return Vec3(0.0, 0.0, 1.0); },
      [](const Vec3&) { return Eigen::Matrix3d(Eigen::Matrix3d::Zero()); });
  BodyMode pitch(
      "pitch_field", even, [](const Vec3& x) { return Vec3(x.z(), 0.0, -x.x()); },
      [](const Vec3&) {
        Eigen::Matrix3d j = Eigen::Matrix3d::Zero();
        j(0, 2) = 1.0;
        j(2, 0) = -1.0;
        return j;
      });
  return {heave, pitch};
}

TEST(ShipFlow, ComputeIsPureAndCommitAdvancesOneStep) {
  const auto hull = half_hemisphere();
  const auto options = options_at(0.5, hull);
  ShipFlow flow(hull.body, hull.free_surface,
                rigid_body_modes({RigidDof::surge, RigidDof::heave, RigidDof::pitch}), options);
  flow.start(0);
  const VectorX v = VectorX::Constant(3, 0.01), q = VectorX::Constant(3, 0.002);
  const auto first = flow.compute(v, q);
  const auto again = flow.compute(v, q);
  EXPECT_EQ(flow.step_index(), 0);
  EXPECT_DOUBLE_EQ(first.time, options.time_step);
  ASSERT_EQ(first.force.size(), 3);
  for (Eigen::Index k = 0; k < 3; ++k) EXPECT_EQ(first.force[k], again.force[k]);  // bitwise
  // Another iterate gives another force; the committed one is the one accepted.
  const auto other = flow.compute(2.0 * v, q);
  EXPECT_NE(other.force[1], first.force[1]);
  flow.commit(first);
  EXPECT_EQ(flow.step_index(), 1);
  for (Eigen::Index k = 0; k < 3; ++k) EXPECT_EQ(flow.force()[k], first.force[k]);
  // A step computed before the commit cannot be committed after it.
  EXPECT_THROW(flow.commit(again), core::InternalError);
}

// A mode given by its displacement field takes the general path (h·n, the general m-term form,
// mode_m_terms); for h = ê_z and ê_y × x it must reproduce the rigid heave and pitch, whose normals
// and m-terms come from the closed forms. The general m-term differs from the rigid one only by
// the round-off of its Hessian products (basis_flow_test), so the local coefficients agree to 1e-9
// of their scale, and so do the forces after some steps in a head wave.
TEST(ShipFlow, ModesGivenAsDisplacementFieldsReproduceTheRigidDofsAtSpeed) {
  const auto hull = half_hemisphere();
  const auto options = options_at(0.6, hull);
  ShipFlow rigid(hull.body, hull.free_surface, rigid_body_modes({RigidDof::heave, RigidDof::pitch}), options);
  ShipFlow field(hull.body, hull.free_surface, field_modes(), options);
  const auto close = [](const MatrixX& a, const MatrixX& b) {
    const double scale = std::max(a.cwiseAbs().maxCoeff(), 1e-30);
    return (a - b).cwiseAbs().maxCoeff() / scale;
  };
  EXPECT_LT(close(rigid.added_mass_infinite(), field.added_mass_infinite()), 1e-9);
  EXPECT_LT(close(rigid.local_damping(), field.local_damping()), 1e-9);
  EXPECT_LT(close(rigid.local_restoring(), field.local_restoring()), 1e-9);
  EXPECT_GT(rigid.local_restoring().cwiseAbs().maxCoeff(), 0.0);  // the speed terms are there
  rigid.start(0);
  field.start(0);
  const VectorX v = (VectorX(2) << 0.01, 0.003).finished();
  for (int n = 0; n < 40; ++n) {
    rigid.commit(rigid.compute(v, 0.5 * v));
    field.commit(field.compute(v, 0.5 * v));
  }
  EXPECT_LT(close(rigid.force(), field.force()), 1e-9);
}

// An elastic mode (a vertical bending shape, even about y = 0) and a sway-like odd mode fall into
// their parity groups; a0 of the bending mode is positive.
TEST(ShipFlow, ElasticModesGroupByParityAndHaveAPositiveAddedMass) {
  const auto hull = half_hemisphere();
  const auto options = options_at(0.0, hull);
  std::vector<BodyMode> modes = rigid_body_modes({RigidDof::heave, RigidDof::sway});
  modes.emplace_back(
      "bending", DofParity{Parity::none, Parity::even},
      [](const Vec3& x) { return Vec3(0.0, 0.0, x.x() * x.x() - 0.2); },
      [](const Vec3& x) {
        Eigen::Matrix3d j = Eigen::Matrix3d::Zero();
        j(2, 0) = 2.0 * x.x();
        return j;
      });
  ShipFlow flow(hull.body, hull.free_surface, modes, options);
  ASSERT_EQ(flow.groups().size(), 2U);
  const MatrixX& a0 = flow.added_mass_infinite();
  EXPECT_GT(a0(2, 2), 0.0);
  EXPECT_EQ(a0(1, 2), 0.0);  // sway and bending are in different groups
}

// A load-only mode (it does not move; its generalised force is computed) equal to a moving mode
// gives that mode's force and its row of a0, b0, c0: the same adjoint functional, the same local
// weights — in the hull-gradient form of the speed terms, which the load modes always use (a
// hinge mode's Tuck form would need a line integral at its cut; Tuck's form for the moving modes,
// HullAdvectionForm::tuck, differs from it by the discretisation error of the hull gradient).
TEST(ShipFlow, ALoadModeEqualToAMovingModeGivesItsForceAndLocalRows) {
  const auto hull = half_hemisphere();
  auto options = options_at(0.6, hull);
  options.hull_advection = HullAdvectionForm::gradient;
  ShipFlow flow(hull.body, hull.free_surface, rigid_body_modes({RigidDof::heave, RigidDof::pitch}), options,
                true, {field_modes()[1]});
  ASSERT_EQ(flow.load_modes().size(), 1U);
  const double scale = flow.added_mass_infinite().cwiseAbs().maxCoeff();
  for (Eigen::Index j = 0; j < 2; ++j) {
    EXPECT_NEAR(flow.load_added_mass_infinite()(0, j), flow.added_mass_infinite()(1, j), 1e-9 * scale);
    EXPECT_NEAR(flow.load_local_restoring()(0, j), flow.local_restoring()(1, j),
                1e-9 * flow.local_restoring().cwiseAbs().maxCoeff());
  }
  flow.start(0);
  const VectorX v = (VectorX(2) << 0.01, 0.003).finished();
  for (int n = 0; n < 30; ++n) flow.commit(flow.compute(v, 0.5 * v));
  EXPECT_NEAR(flow.load_force()[0], flow.force()[1], 1e-9 * std::abs(flow.force()[1]));
}

// An irregular sea (WaveRunOptions::components, start_sea) on the linear flow: the response to
// two components of different frequency, direction and phase is the sum of the responses to each
// alone (the flow is linear in the incident wave), and a one-component sea with the regular run's
// amplitude, phase 0 and ramp is the regular run. Oblique directions put load on both parity
// groups; at speed the double-body interaction terms take part.
std::vector<Eigen::VectorXd> sea_forces(const HalfBody& hull, WaveRunOptions options,
                                        const waves::WaveComponents& sea, int steps) {
  options.components = sea;
  ShipFlow flow(hull.body, hull.free_surface,
                rigid_body_modes({RigidDof::surge, RigidDof::sway, RigidDof::heave, RigidDof::roll,
                                  RigidDof::pitch, RigidDof::yaw}),
                options, false);
  flow.start_sea();
  std::vector<Eigen::VectorXd> forces;
  for (int n = 0; n < steps; ++n) {
    flow.commit(flow.compute(VectorX()));
    forces.push_back(flow.force());
  }
  return forces;
}

TEST(ShipFlow, AnIrregularSeaIsTheSumOfItsComponents) {
  const auto hull = half_hemisphere();
  auto options = options_at(0.4, hull);
  options.sea_ramp_time = 2.0;
  const waves::WaveComponent first{0.01, 2.6, 0.8 * kPi, 0.7};
  const waves::WaveComponent second{0.006, 3.5, 0.6 * kPi, -2.1};
  const int steps = 60;
  const auto one = sea_forces(hull, options, {first}, steps);
  const auto two = sea_forces(hull, options, {second}, steps);
  const auto both = sea_forces(hull, options, {first, second}, steps);
  double scale = 0.0;
  for (const auto& f : both) scale = std::max(scale, f.cwiseAbs().maxCoeff());
  ASSERT_GT(scale, 0.0);
  // Round-off of the summed patterns only.
  for (std::size_t n = 0; n < both.size(); ++n) {
    for (Eigen::Index j = 0; j < 6; ++j)
      EXPECT_NEAR(both[n][j], one[n][j] + two[n][j], 1e-10 * scale) << "step " << n << " dof " << j;
  }
  // Sway, roll and yaw (the odd group) are loaded by the oblique sea.
  EXPECT_GT(std::abs(both.back()[1]), 1e-3 * scale);
}

TEST(ShipFlow, ASeaOfOneComponentIsTheRegularWave) {
  const auto hull = half_hemisphere();
  auto options = options_at(0.5, hull);
  const double omega = options.frequencies[0];
  options.sea_ramp_time = options.ramp_periods * 2.0 * kPi / std::abs(options.encounter_frequency(omega));
  const int steps = 40;
  const auto sea = sea_forces(hull, options, {{options.amplitude, omega, options.heading, 0.0}}, steps);
  ShipFlow flow(hull.body, hull.free_surface,
                rigid_body_modes({RigidDof::surge, RigidDof::sway, RigidDof::heave, RigidDof::roll,
                                  RigidDof::pitch, RigidDof::yaw}),
                options, false);
  flow.start(0);
  for (std::size_t n = 0; n < sea.size(); ++n) {
    flow.commit(flow.compute(VectorX()));
    for (Eigen::Index j = 0; j < 6; ++j)
      EXPECT_NEAR(flow.force()[j], sea[n][j], 1e-12 * (1.0 + std::abs(flow.force()[j])));
  }
}

// The phase convention of a component: the linear Froude–Krylov force of a sea equals the integral
// of the incident pressure p_FK of waves::AiryWave (the field the weakly nonlinear loads and the
// slamming sections see) with the component's phase, over the whole mean body, at every step.
TEST(ShipFlow, TheFroudeKrylovForceOfASeaIsTheIntegralOfItsIncidentPressure) {
  const auto hull = half_hemisphere();
  auto options = options_at(0.5, hull);
  options.sea_ramp_time = 0.0;
  const waves::WaveComponents sea{{0.01, 2.8, 0.75 * kPi, 1.1}, {0.004, 3.9, kPi, -0.4}};
  options.components = sea;
  const auto modes = rigid_body_modes(
      {RigidDof::surge, RigidDof::sway, RigidDof::heave, RigidDof::roll, RigidDof::pitch, RigidDof::yaw});
  ShipFlow flow(hull.body, hull.free_surface, modes, options, false);
  flow.start_sea();
  std::vector<waves::AiryWave> waves_of_sea;
  for (const auto& c : sea)
    waves_of_sea.emplace_back(
        waves::AiryWaveOptions{c.amplitude, c.frequency, c.direction, c.phase, options.speed(), kGravity});
  for (int n = 0; n < 25; ++n) {
    const double t = flow.time();
    VectorX expected = VectorX::Zero(6);
    for (const auto& p : hull.body) {
      for (const double ry : {1.0, -1.0}) {
        const Vec3 point(p.centroid.x(), ry * p.centroid.y(), p.centroid.z());
        const Vec3 normal(p.normal.x(), ry * p.normal.y(), p.normal.z());
        double pressure = 0.0;
        for (const auto& w : waves_of_sea) pressure += w.dynamic_pressure(point, t, options.density);
        for (Eigen::Index j = 0; j < 6; ++j)
          expected[j] +=
              pressure * modes[static_cast<std::size_t>(j)].normal_component(point, normal) * p.area;
      }
    }
    const VectorX fk = flow.froude_krylov_force();
    const double scale = expected.cwiseAbs().maxCoeff();
    for (Eigen::Index j = 0; j < 6; ++j)
      EXPECT_NEAR(fk[j], expected[j], 1e-9 * scale) << "t " << t << " dof " << j;
    flow.commit(flow.compute(VectorX()));
  }
}

/// Σ p n_j dS over the whole body (the stored half and its image y → −y, BodyPressure's columns)
/// for every mode.
VectorX pressure_integral(const MatrixX& pressure, const std::vector<Panel>& body,
                          const std::vector<BodyMode>& modes) {
  VectorX f = VectorX::Zero(static_cast<Eigen::Index>(modes.size()));
  for (std::size_t i = 0; i < body.size(); ++i) {
    const Panel& p = body[i];
    for (Eigen::Index r = 0; r < 2; ++r) {
      const double ry = r == 0 ? 1.0 : -1.0;
      const Vec3 point(p.centroid.x(), ry * p.centroid.y(), p.centroid.z());
      const Vec3 normal(p.normal.x(), ry * p.normal.y(), p.normal.z());
      for (std::size_t j = 0; j < modes.size(); ++j) {
        f[static_cast<Eigen::Index>(j)] +=
            pressure(static_cast<Eigen::Index>(i), r) * modes[j].normal_component(point, normal) * p.area;
      }
    }
  }
  return f;
}

/// The body pressure of `flow` at its committed step with the motions q, q̇, q̈ integrates to the
/// flow's force plus the local part −a0 q̈ − b0 q̇ − c0 q, per mode, to round-off of the largest.
void expect_pressure_integrates_to_force(const ShipFlow& flow, const std::vector<Panel>& body,
                                         const VectorX& q = VectorX(), const VectorX& v = VectorX(),
                                         const VectorX& a = VectorX()) {
  const auto pressure = flow.body_pressure(q, v, a);
  VectorX expected = flow.force();
  if (a.size() > 0) expected -= flow.added_mass_infinite() * a;
  if (v.size() > 0) expected -= flow.local_damping() * v;
  if (q.size() > 0) expected -= flow.local_restoring() * q;
  const VectorX integral = pressure_integral(pressure.total(), body, flow.modes());
  const VectorX incident = pressure_integral(pressure.incident, body, flow.modes());
  const VectorX froude_krylov = flow.froude_krylov_force();
  const double scale = std::max(expected.cwiseAbs().maxCoeff(), 1e-300);
  for (Eigen::Index j = 0; j < expected.size(); ++j) {
    EXPECT_NEAR(integral[j], expected[j], 1e-12 * scale) << "t " << flow.time() << " mode " << j;
    EXPECT_NEAR(incident[j], froude_krylov[j], 1e-12 * scale) << "t " << flow.time() << " mode " << j;
  }
}

// The pressure query of ShipFlow::body_pressure against the generalised forces (the force comes by
// adjoint rows, the pressure by solving for the body potential: the same linear map, other sums):
// a fixed body in an oblique wave (diffraction, both parity groups, in the ramp: Ṙ ≠ 0) at zero
// speed, a forced heave and pitch at zero speed (radiation and the local flow's a0), and the moving
// body in an oblique wave at forward speed with either basis flow (the W_Φ·∇ terms, b0, c0 and for
// the double body the interaction −ρ∇Φ·∇φ_I). Round-off: 1e-12 of the largest force.
TEST(ShipFlow, TheBodyPressureIntegratesToTheForceInDiffraction) {
  const auto hull = half_hemisphere();
  auto options = options_at(0.0, hull);
  options.heading = 0.75 * kPi;
  const auto modes = rigid_body_modes(
      {RigidDof::surge, RigidDof::sway, RigidDof::heave, RigidDof::roll, RigidDof::pitch, RigidDof::yaw});
  ShipFlow flow(hull.body, hull.free_surface, modes, options, false);
  flow.start(0);
  for (int n = 0; n <= 30; ++n) {
    if (n % 10 == 0) expect_pressure_integrates_to_force(flow, hull.body);
    flow.commit(flow.compute(VectorX()));
  }
  EXPECT_GT(flow.force().cwiseAbs().maxCoeff(), 0.0);
}

TEST(ShipFlow, TheBodyPressureIntegratesToTheForceOfAForcedHeave) {
  const auto hull = half_hemisphere();
  const auto options = options_at(0.0, hull);
  ShipFlow flow(hull.body, hull.free_surface, rigid_body_modes({RigidDof::heave, RigidDof::pitch}), options);
  flow.start(-1);
  for (int n = 0; n < 30; ++n) {
    const double t = flow.time() + 0.5 * options.time_step;
    const VectorX v = (VectorX(2) << 0.01 * std::sin(3.0 * t), 0.004 * std::cos(2.0 * t)).finished();
    flow.commit(flow.compute(v));
  }
  const VectorX q = (VectorX(2) << 0.002, -0.001).finished();
  const VectorX v = (VectorX(2) << 0.01, 0.003).finished();
  const VectorX a = (VectorX(2) << -0.03, 0.02).finished();
  expect_pressure_integrates_to_force(flow, hull.body, q, v, a);
  expect_pressure_integrates_to_force(flow, hull.body);  // the memory part alone
}

TEST(ShipFlow, TheBodyPressureIntegratesToTheForceAtForwardSpeed) {
  const auto hull = half_hemisphere();
  const auto modes = rigid_body_modes(
      {RigidDof::surge, RigidDof::sway, RigidDof::heave, RigidDof::roll, RigidDof::pitch, RigidDof::yaw});
  for (const auto kind : {BasisFlowKind::double_body, BasisFlowKind::uniform}) {
    auto options = options_at(0.0, hull);
    options.heading = 0.75 * kPi;
    // The pressure's own form of the W_Φ·∇φ term (the default; Tuck's ∬ m_j φ in the forces is
    // equal to it only to the discretisation error).
    options.hull_advection = HullAdvectionForm::gradient;
    BasisFlowOptions basis;
    basis.speed = 0.5;
    basis.kind = kind;
    options.basis_flow = std::make_shared<const BasisFlow>(
        hull.body, Symmetry{Parity::none, Parity::even, Parity::none}, basis);
    ShipFlow flow(hull.body, hull.free_surface, modes, options);
    flow.start(0);
    const VectorX v = VectorX::Constant(6, 0.004), q = VectorX::Constant(6, 0.001);
    for (int n = 0; n < 30; ++n) flow.commit(flow.compute(v, q));
    const VectorX a = VectorX::LinSpaced(6, -0.02, 0.03);
    SCOPED_TRACE(std::string(basis_flow_name(kind)));
    expect_pressure_integrates_to_force(flow, hull.body, q, v, a);
    EXPECT_GT(flow.local_restoring().cwiseAbs().maxCoeff(), 0.0);  // the speed terms are there
  }
}

// The steady double-body pressure in the flow (docs/theory/rankine.md §12.2): its force on every
// mode is ∬ p_s h·n dS over the whole body (the same through the rigid closed forms, a mode given
// as a field, and a load mode), its rigid restoring joins c0 only with the option, and with
// steady_force the calm flow at rest carries exactly that force. On this coarse half hemisphere the
// heave force is also within 10 % of the sphere's closed form −(11/32)ρU²πa² (basis_flow_test
// checks the convergence; the coarse mesh's own error is of that size).
TEST(ShipFlow, TheSteadyPressureGivesTheSteadyForceAndItsRestoringOnlyWhenAsked) {
  const auto hull = half_hemisphere();
  constexpr double kSpeed = 0.6;
  WaveRunOptions options = options_at(kSpeed, hull);
  const RigidPressureLoad steady = steady_pressure_load(*options.basis_flow, options.density);
  const double f3_closed = -11.0 / 32.0 * options.density * kSpeed * kSpeed * kPi;
  EXPECT_NEAR(steady.force(2), f3_closed, 0.1 * std::abs(f3_closed));
  ShipFlow without(hull.body, hull.free_surface, rigid_body_modes({RigidDof::heave, RigidDof::pitch}),
                   options, true, {field_modes()[0]});
  options.steady_pressure_restoring = true;
  options.steady_force = true;
  ShipFlow with(hull.body, hull.free_surface, rigid_body_modes({RigidDof::heave, RigidDof::pitch}), options);
  ShipFlow field(hull.body, hull.free_surface, field_modes(), options);
  const std::array<Eigen::Index, 2> dofs{2, 4};
  const double scale = steady.restoring.block<1, 1>(2, 2).norm();
  for (Eigen::Index a = 0; a < 2; ++a) {
    const double force_scale = std::abs(steady.force(2));
    EXPECT_NEAR(without.steady_force()[a], steady.force(dofs[static_cast<std::size_t>(a)]),
                1e-9 * force_scale);
    EXPECT_NEAR(field.steady_force()[a], with.steady_force()[a], 1e-9 * force_scale);
    for (Eigen::Index b = 0; b < 2; ++b) {
      EXPECT_NEAR(with.local_restoring()(a, b) - without.local_restoring()(a, b),
                  steady.restoring(dofs[static_cast<std::size_t>(a)], dofs[static_cast<std::size_t>(b)]),
                  1e-9 * scale);
    }
  }
  EXPECT_NEAR(without.load_steady_force()[0], without.steady_force()[0], 1e-12 * std::abs(steady.force(2)));
  // Calm flow at rest: only the steady force remains (and none without the option).
  with.start(-1);
  without.start(-1);
  EXPECT_NEAR(with.force()[0], with.steady_force()[0], 1e-9 * std::abs(steady.force(2)));
  EXPECT_EQ(without.force()[0], 0.0);
}

TEST(ShipFlow, BadModesAreInputErrors) {
  EXPECT_THROW(BodyMode(
                   "", DofParity{Parity::none, Parity::even}, [](const Vec3&) { return Vec3::Zero(); },
                   [](const Vec3&) { return Eigen::Matrix3d(Eigen::Matrix3d::Zero()); }),
               core::InputError);
  EXPECT_THROW(BodyMode("w", DofParity{Parity::none, Parity::even}, nullptr, nullptr), core::InputError);
  const auto hull = half_hemisphere();
  EXPECT_THROW(ShipFlow(hull.body, hull.free_surface, {}, options_at(0.0, hull)), core::InputError);
}

}  // namespace
}  // namespace hydroflex::rankine
