// The flexible ship's parts: beam vectors as hull displacement fields, the generalised restoring
// against the hydrostatics of the floating hemisphere, and the modal ship — rigid-only against the
// rigid-body motion solver, and the wet 2-node frequency of a flexible Wigley hull in calm water
// against the infinite-frequency prediction. Measured errors: docs/validation.md.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "hydroflex/core/error.hpp"
#include "hydroflex/core/state_buffer.hpp"
#include "hydroflex/geometry/hydrostatics.hpp"
#include "hydroflex/geometry/wigley_hull.hpp"
#include "hydroflex/hydroelastic/flexible_wigley_fixture.hpp"
#include "hydroflex/hydroelastic/generalized_restoring.hpp"
#include "hydroflex/hydroelastic/girder_modes.hpp"
#include "hydroflex/hydroelastic/modal_nonlinear_loads.hpp"
#include "hydroflex/hydroelastic/modal_ship.hpp"
#include "hydroflex/rankine/basis_flow.hpp"
#include "hydroflex/rankine/hemisphere_mesh.hpp"
#include "hydroflex/rankine/motion_solver.hpp"
#include "hydroflex/rankine/ship_mesh.hpp"
#include "hydroflex/waves/airy_wave.hpp"
#include "hydroflex/waves/ramped_wave.hpp"

namespace hydroflex::hydroelastic {
namespace {

using namespace test_fixtures;  // NOLINT(google-build-using-namespace): flexible_wigley_fixture.hpp

using core::kGravity;
using core::kPi;
using core::VectorX;

TEST(GirderModes, RigidMotionsOfTheBeamAreTheRigidDofFields) {
  const auto beam = uniform_beam(-0.5, 1.0, 10.0, 0.0, 3.0, 8);
  const auto rigid = rigid_beam_vectors(beam, {rankine::RigidDof::heave, rankine::RigidDof::pitch});
  const BeamDisplacementField heave(beam, rigid.col(0)), pitch(beam, rigid.col(1));
  for (const Vec3& p : {Vec3(0.13, 0.02, -0.04), Vec3(-0.49, 0.0, -0.01), Vec3(0.61, 0.03, 0.02)}) {
    EXPECT_NEAR((heave.displacement(p) - Vec3(0, 0, 1)).norm(), 0.0, 1e-12);
    EXPECT_NEAR((pitch.displacement(p) - Vec3(p.z(), 0.0, -p.x())).norm(), 0.0, 1e-12);
    Eigen::Matrix3d j = Eigen::Matrix3d::Zero();
    j(0, 2) = 1.0;
    j(2, 0) = -1.0;
    EXPECT_NEAR((pitch.gradient(p) - j).norm(), 0.0, 1e-12);
  }
  // The 2-node mode: nodes near 0.224 L from the ends (free-free Euler–Bernoulli), w' its slope.
  const auto dry = structure::compute_dry_modes(beam, 8);
  const auto index = vertical_bending_modes(dry, 1);
  const BeamDisplacementField bending(beam, VectorX(dry.shapes.col(static_cast<Eigen::Index>(index[0]))));
  const double node = -0.5 + 0.2242;
  EXPECT_LT(std::abs(bending.deflection(node)), 0.02 * std::abs(bending.deflection(-0.5)));
  const double h = 1e-6, x = 0.17;
  EXPECT_NEAR(bending.slope(x), (bending.deflection(x + h) - bending.deflection(x - h)) / (2 * h),
              1e-6 * std::abs(bending.deflection(-0.5)));
}

// The floating hemisphere a = 1 m with its centre of gravity at z_G: C33 = ρgπa², C55 = ρg(πa⁴/4 +
// V z_B) − m g z_G (the closed form of rankine::hemisphere_restoring); the panel integral of the
// general form on the mean wetted surface converges to it at second order (flat panels on the
// sphere).
TEST(GeneralizedRestoring, RigidFieldsReproduceTheHydrostaticsOfTheHemisphere) {
  const double z_g = -0.2;
  const double mass = kRho * 2.0 / 3.0 * kPi;
  const auto exact = rankine::hemisphere_restoring(1.0, kRho, kGravity, mass, z_g);
  const std::vector<rankine::BodyMode> modes =
      rankine::rigid_body_modes({rankine::RigidDof::heave, rankine::RigidDof::pitch});
  const std::vector<MassPoint> masses{{mass, Vec3(0.0, 0.0, z_g)}};
  std::vector<double> error33, error55;
  for (const int n : {16, 32}) {
    rankine::HemisphereMeshOptions mesh;
    mesh.num_azimuth = 4 * n;
    mesh.num_polar = n;
    mesh.part = rankine::MeshPart::half;
    const auto c = generalized_restoring(rankine::hemisphere_panels(mesh), modes, masses, kRho, kGravity);
    error33.push_back(std::abs(c(0, 0) / exact(2, 2) - 1.0));
    error55.push_back(std::abs(c(1, 1) / exact(4, 4) - 1.0));
    EXPECT_LT(std::abs(c(0, 1)), 1e-9 * exact(2, 2));  // fore–aft symmetric
    EXPECT_NEAR(c(0, 1), c(1, 0), 1e-9 * exact(2, 2));
    std::printf("hemisphere %d polar panels: C33 error %.3e, C55 error %.3e\n", n, error33.back(),
                error55.back());
  }
  EXPECT_LT(error33[1], 5e-3);
  EXPECT_LT(error55[1], 5e-3);
  EXPECT_GT(std::log2(error33[0] / error33[1]), 1.8);
  EXPECT_GT(std::log2(error55[0] / error55[1]), 1.8);
}

/// Heave of the rigid-only Wigley released from q0 = 2 mm in calm water over `steps` steps of Δt:
/// the modal ship with `integrator`, or (motion_solver) rankine::compute_motions on the same masses.
VectorX rigid_heave_decay(double dt, int steps, std::optional<StructureIntegrator> integrator) {
  const FlexibleWigley wigley(3.0);
  auto flow = wigley.flow;
  flow.time_step = dt;
  ModalShipOptions options;
  options.elastic_modes = 0;
  options.integrator = integrator.value_or(StructureIntegrator::verlet);
  ModalShip ship(wigley.mesh.body, wigley.mesh.free_surface, flow, wigley.beam, wigley.dry, options);
  const double q0 = 0.002;
  VectorX heave(steps + 1);
  if (integrator) {
    ship.start(-1, (VectorX(2) << q0, 0.0).finished());
    heave[0] = q0;
    for (int n = 0; n < steps; ++n) {
      ship.commit(ship.compute());
      heave[n + 1] = ship.state().displacement[0];
    }
    return heave;
  }
  rankine::MotionOptions motion;
  static_cast<rankine::WaveRunOptions&>(motion) = flow;
  motion.dofs = {rankine::RigidDof::heave, rankine::RigidDof::pitch};
  for (int a = 0; a < 2; ++a) {
    for (int b = 0; b < 2; ++b) {
      const int i = a == 0 ? 2 : 4, j = b == 0 ? 2 : 4;
      motion.body.mass(i, j) = ship.mass()(a, b);
      motion.body.restoring(i, j) = ship.restoring()(a, b);
    }
  }
  motion.decay = rankine::DecaySpec{rankine::RigidDof::heave, q0, steps * dt};
  return rankine::compute_motions(wigley.mesh.body, wigley.mesh.free_surface, motion).motion[0];
}

// Without elastic modes the modal ship is the rigid-body motion solver: the same equations, the
// same scheme, so the same heave–pitch decay to round-off.
TEST(ModalShip, RigidOnlyReproducesTheMotionSolver) {
  const int steps = 120;
  const double dt = FlexibleWigley(3.0).flow.time_step;
  const VectorX heave = rigid_heave_decay(dt, steps, StructureIntegrator::verlet);
  const VectorX reference = rigid_heave_decay(dt, steps, std::nullopt);
  ASSERT_EQ(reference.size(), steps + 1);
  EXPECT_LT((heave - reference).cwiseAbs().maxCoeff(), 1e-9 * heave[0]);
  // The ship's restoring is the hydrostatics of the panelled hull: C33 = ρgA_wp of the exact Wigley
  // waterplane up to the chords of the parabolic waterline (relative area error about 1/N² for N
  // stations, 0.2 % at 24, a few times that with the ends clustered): 1 %.
  const FlexibleWigley wigley(3.0);
  ModalShipOptions options;
  options.elastic_modes = 0;
  const ModalShip ship(wigley.mesh.body, wigley.mesh.free_surface, wigley.flow, wigley.beam, wigley.dry,
                       options);
  const double c33 =
      kRho * kGravity * geometry::WigleyHull::classic(1.0, 0.1, 0.0625, 0.0625).waterplane_area();
  EXPECT_NEAR(ship.restoring()(0, 0) / c33, 1.0, 0.01);
}

// A flexible Wigley hull (uniform beam, dry 2-node frequency 6 Hz: the hydrostatic stiffness of the
// 2-node mode a small fraction of the structural one, as on a ship) released from a 2-node deflection in calm
// water rings at its wet frequency. The prediction from the infinite-frequency added mass,
// eig(K_s + C, M_s + a0), differs from it only by the memory flow at that frequency (kL ≈ 120,
// where A(ω) → a0 and B → 0). Bound 2 % (issue 12).
/// The free 2-node ring of these tests with `integrator`: the infinite-frequency prediction, the
/// measured frequency and log decrement over 5 cycles, and the midship VBM at the end.
struct TwoNodeRing {
  double dry = 0.0, predicted = 0.0, measured = 0.0, log_decrement = 0.0, vbm = 0.0;
  int cycles = 0;
};
TwoNodeRing ring_two_node(StructureIntegrator integrator) {
  const double dry_hz = 6.0;
  const FlexibleWigley wigley(dry_hz);
  const auto& mesh = wigley.mesh;
  const auto& beam = wigley.beam;
  const auto& dry = wigley.dry;
  auto flow = wigley.flow;
  ModalShipOptions options;
  options.integrator = integrator;
  options.elastic_modes = 2;
  options.damping_ratio = 0.0;
  ModalShip ship(mesh.body, mesh.free_surface, flow, beam, dry, options);
  EXPECT_EQ(ship.modes().size(), 4U);
  EXPECT_NEAR(ship.dry_frequencies()[0] / (2 * kPi), dry_hz, 0.01 * dry_hz);
  EXPECT_GT(ship.flow().added_mass_infinite()(2, 2), 0.0);
  // Infinite-frequency prediction of the 2-node wet frequency: the eigenpair mostly in the 2-node
  // coordinate (a0 and C are symmetric to the discretisation error; their symmetric parts are used).
  const core::MatrixX k = ship.structural_stiffness() + ship.restoring();
  const core::MatrixX m = ship.mass() + ship.flow().added_mass_infinite();
  const Eigen::GeneralizedSelfAdjointEigenSolver<core::MatrixX> eig(0.5 * (k + k.transpose()),
                                                                    0.5 * (m + m.transpose()));
  TwoNodeRing ring;
  ring.dry = ship.dry_frequencies()[0];
  double best = 0.0;
  for (Eigen::Index i = 0; i < eig.eigenvalues().size(); ++i) {
    const auto v = eig.eigenvectors().col(i);
    const double share = std::abs(v[2]) / v.norm();
    if (share > best) {
      best = share;
      ring.predicted = std::sqrt(eig.eigenvalues()[i]);
    }
  }
  VectorX q0 = VectorX::Zero(4);
  q0[2] = 1e-3;
  ship.start(-1, q0);
  const auto steps = static_cast<int>(7.0 * 2.0 * kPi / ring.predicted / flow.time_step);
  VectorX record(steps + 1);
  record[0] = q0[2];
  for (int n = 0; n < steps; ++n) {
    ship.commit(ship.compute());
    record[n + 1] = ship.state().displacement[2];
  }
  const auto decay = rankine::analyse_decay(record, flow.time_step, 5);
  ring.cycles = decay.cycles;
  ring.measured = 2 * kPi / decay.period;
  ring.log_decrement = decay.log_decrement;
  ring.vbm = std::abs(ship.vertical_bending_moment(ship.state().displacement, beam.nearest_node(0.0)));
  std::printf(
      "Wigley 2-node (%s): dry %.4f Hz, wet predicted (a0) %.4f Hz, measured %.4f Hz (%+.3f %%), log dec "
      "%.5f\n",
      integrator == StructureIntegrator::abm4 ? "ABM4" : "Verlet", ring.dry / (2 * kPi),
      ring.predicted / (2 * kPi), ring.measured / (2 * kPi), 100 * (ring.measured / ring.predicted - 1),
      ring.log_decrement);
  return ring;
}

TEST(ModalShip, WetTwoNodeFrequencyInCalmWaterMatchesTheInfiniteFrequencyPrediction) {
  const TwoNodeRing ring = ring_two_node(StructureIntegrator::verlet);
  ASSERT_GE(ring.cycles, 5);
  EXPECT_NEAR(ring.measured / ring.predicted, 1.0, 0.02);
  // No structural damping, almost no wave damping at kL ≈ 120: the ring neither grows nor dies
  // by more than 1 % per cycle.
  EXPECT_LT(std::abs(ring.log_decrement), 0.01);
  EXPECT_GT(ring.vbm, 0.0);
}

// The same ring stepped with ABM4 (seed eq. 34), the flow inside the coupling iteration: the same
// 2 % against the prediction and 1 % per cycle (issue 12). The two schemes' frequencies differ by
// the Verlet period error (ωΔt)²/24 (2e-4 here) plus the flow's own time error, common to both only
// in part; bound 0.2 %, ten times the Verlet error, so that a wrong staggering of the flow (an O(Δt)
// phase error, ωΔt/2 = 3.5 %) fails it.
TEST(ModalShipAbm4, WetTwoNodeFrequencyMatchesThePredictionAndTheVerletShip) {
  const TwoNodeRing abm4 = ring_two_node(StructureIntegrator::abm4);
  const TwoNodeRing verlet = ring_two_node(StructureIntegrator::verlet);
  ASSERT_GE(abm4.cycles, 5);
  EXPECT_NEAR(abm4.measured / abm4.predicted, 1.0, 0.02);
  EXPECT_LT(std::abs(abm4.log_decrement), 0.01);
  EXPECT_NEAR(abm4.measured / verlet.measured, 1.0, 0.002);
  std::printf("ABM4 / Verlet wet frequency %+.4f %%, log decrement %.5f / %.5f\n",
              100 * (abm4.measured / verlet.measured - 1), abm4.log_decrement, verlet.log_decrement);
}

// Energy in calm water without structural damping (issue 12). The structure's energy
// E_s = ½ q̇ᵀM_s q̇ + ½ qᵀK_s q changes by the work of the fluid forces on it,
// F = F_flow − a0 q̈ − b0 q̇ − (C + c0) q (the flow's memory force and the local flow, hydrostatics
// and weight), W = Σ ½(F^n + F^{n+1})·(q^{n+1} − q^n). For the velocity Verlet scheme the identity
// is exact with the scheme's energy correction, E_s − (Δt²/8) q̈ᵀM_s q̈ − W = const, whatever F is, so
// it holds to round-off when the force that moves the structure is the one whose work is summed
// (no lagged or double-counted part); without the correction it holds to O((ωΔt)²/4) of the ring's
// energy, within the 1 % over 20 periods at this step (about 150 steps per 2-node period).
// These two check the scheme's consistency, not the physics. The physics: the ship and its local
// flow, E = ½ q̇ᵀ(M_s + a0) q̇ + ½ qᵀ(K_s + C + c0) q, can only lose energy to the waves (the free
// surface starts calm and the damping zone absorbs), so it never rises above its start by more than
// the O((ωΔt)²) scheme error, and ends below it.
/// The energy record of the test below with `integrator` (ABM4: the acceleration iterated to 1e-12).
struct EnergyRun {
  int steps = 0;
  double worst_exact = 0.0;     ///< max |E_s − (Δt²/8) q̈ᵀM_s q̈ − (E_s − corr)_0 − W|
  double worst_plain = 0.0;     ///< max |E_s − E_s0 − W|
  double worst_identity = 0.0;  ///< max ‖M_s q̈ + K_s q − F‖ / ‖F‖
  double scale = 0.0;           ///< max E_s
  double ship_max = 0.0, ship_end = 0.0;  ///< ship + local flow energy over its start
  double scheme = 0.0;                    ///< (ω_max Δt)²
};
EnergyRun energy_run(StructureIntegrator integrator) {
  const FlexibleWigley wigley(6.0);
  const auto& mesh = wigley.mesh;
  const auto& beam = wigley.beam;
  const auto& dry = wigley.dry;
  auto flow = wigley.flow;
  flow.time_step = 0.00125;
  ModalShipOptions options;
  options.integrator = integrator;
  options.elastic_modes = 2;
  options.damping_ratio = 0.0;
  options.coupling_tolerance = 1e-12;
  ModalShip ship(mesh.body, mesh.free_surface, flow, beam, dry, options);
  const auto& m = ship.mass();
  const auto& k = ship.structural_stiffness();
  const auto& a0 = ship.flow().added_mass_infinite();
  const auto& b0 = ship.flow().local_damping();
  const core::MatrixX c = ship.restoring() + ship.flow().local_restoring();
  VectorX q0 = VectorX::Zero(4);
  q0[0] = 2e-3;  // heave: radiates waves
  q0[2] = 1e-3;  // 2-node
  ship.start(-1, q0);
  auto fluid_force = [&](const ModalShip::State& s, const VectorX& flow_force) {
    return VectorX(flow_force - a0 * s.acceleration - b0 * s.velocity - c * s.displacement);
  };
  auto structural_energy = [&](const ModalShip::State& s) {
    return 0.5 * s.velocity.dot(m * s.velocity) + 0.5 * s.displacement.dot(k * s.displacement);
  };
  auto ship_energy = [&](const ModalShip::State& s) {
    return 0.5 * s.velocity.dot((m + a0) * s.velocity) + 0.5 * s.displacement.dot((k + c) * s.displacement);
  };
  const double dt = flow.time_step;
  auto correction = [&](const ModalShip::State& s) {
    return dt * dt / 8.0 * s.acceleration.dot(m * s.acceleration);
  };
  const ModalShip::State first = ship.state();
  VectorX force = fluid_force(first, ship.flow().force());
  const double e0 = structural_energy(first), ship0 = ship_energy(first), corr0 = correction(first);
  const double period = 2.0 * kPi / ship.wet_frequencies()[2];
  EnergyRun run;
  run.steps = static_cast<int>(20.0 * period / dt);
  run.scale = e0;
  double work = 0.0, ship_max = ship0;
  for (int n = 0; n < run.steps; ++n) {
    const VectorX q = ship.state().displacement;
    const auto step = ship.compute();
    const VectorX next_force = fluid_force(step.state, step.flow.force);
    // The force that moved the structure: M_s q̈ + K_s q = F at the new step.
    run.worst_identity = std::max(
        run.worst_identity, (m * step.state.acceleration + k * step.state.displacement - next_force).norm() /
                                (next_force.norm() + 1e-300));
    work += 0.5 * (force + next_force).dot(step.state.displacement - q);
    force = next_force;
    ship.commit(step);
    const auto& s = ship.state();
    const double e = structural_energy(s);
    run.scale = std::max(run.scale, e);
    run.worst_exact = std::max(run.worst_exact, std::abs(e - correction(s) - (e0 - corr0) - work));
    run.worst_plain = std::max(run.worst_plain, std::abs(e - e0 - work));
    ship_max = std::max(ship_max, ship_energy(s));
  }
  run.ship_max = ship_max / ship0;
  run.ship_end = ship_energy(ship.state()) / ship0;
  run.scheme = std::pow(ship.wet_frequencies().maxCoeff() * dt, 2);
  std::printf(
      "energy (%s) over %d steps (20 wet 2-node periods): |E_s - W| / max E_s: with the Verlet correction "
      "%.2e, plain %.2e; ship + local flow: max %.4f, end %.4f of its start; force identity %.1e\n",
      integrator == StructureIntegrator::abm4 ? "ABM4" : "Verlet", run.steps, run.worst_exact / run.scale,
      run.worst_plain / run.scale, run.ship_max, run.ship_end, run.worst_identity);
  return run;
}

TEST(ModalShip, StructuralEnergyChangeIsTheWorkOfTheFluidForces) {
  const EnergyRun run = energy_run(StructureIntegrator::verlet);
  EXPECT_LT(run.worst_identity, 1e-9);
  EXPECT_LT(run.worst_exact, 1e-9 * run.scale);
  EXPECT_LT(run.worst_plain, 0.01 * run.scale);
  EXPECT_LT(run.ship_max - 1.0, run.scheme);
  EXPECT_LT(run.ship_end, 1.0);
}

// The same with ABM4: the structure moves under the force whose work is summed (to the iteration's
// 1e-12), and E_s − E_s0 − W, with W by the trapezoidal rule (its O(Δt²) error on the work; the ABM4
// step has no exact discrete energy identity), stays within the 1 % over 20 periods. The
// ship and its local flow only lose energy to the waves, as above.
TEST(ModalShipAbm4, StructuralEnergyChangeIsTheWorkOfTheFluidForces) {
  const EnergyRun run = energy_run(StructureIntegrator::abm4);
  EXPECT_LT(run.worst_identity, 1e-9);
  EXPECT_LT(run.worst_plain, 0.01 * run.scale);
  EXPECT_LT(run.ship_max - 1.0, run.scheme);
  EXPECT_LT(run.ship_end, 1.0);
}

// Force summation over the part forward of a cut at the aft end of the beam is the whole ship: its
// vertical shear force is the heave equation's residual, zero to round-off at every step (same
// adjoint functionals, restoring and inertia rows as the heave row) while the shear at midship is
// not. A fore-end cut has nothing forward of it.
TEST(ModalShip, ShearForceAtTheAftEndIsTheHeaveEquationAndVanishes) {
  const FlexibleWigley wigley(6.0);
  const auto& mesh = wigley.mesh;
  const auto& beam = wigley.beam;
  const auto& dry = wigley.dry;
  auto flow = wigley.flow;
  flow.amplitude = 0.002;
  flow.heading = kPi;
  flow.frequencies = {std::sqrt(2.0 * kPi * kGravity / 1.0)};  // λ = L
  flow.ramp_periods = 1.0;
  ModalShipOptions options;
  options.elastic_modes = 2;
  options.cuts_x = {-0.5, 0.0, 0.5};
  ModalShip ship(mesh.body, mesh.free_surface, flow, beam, dry, options);
  ASSERT_EQ(ship.cut_modes().size(), 6U);
  ship.start(0);
  double aft = 0.0, mid = 0.0, fore = 0.0, mid_moment = 0.0;
  for (int n = 0; n < 200; ++n) {
    ship.commit(ship.compute());
    const auto loads = ship.section_loads(ship.state());
    aft = std::max(aft, std::abs(loads[0].vertical_shear_force));
    mid = std::max(mid, std::abs(loads[1].vertical_shear_force));
    fore =
        std::max(fore, std::abs(loads[2].vertical_shear_force) + std::abs(loads[2].vertical_bending_moment));
    mid_moment = std::max(mid_moment, std::abs(loads[1].vertical_bending_moment));
  }
  std::printf("force summation: |shear| aft end %.3e N, midship %.3e N; |VBM| midship %.3e N m\n", aft, mid,
              mid_moment);
  EXPECT_GT(mid, 0.0);
  EXPECT_GT(mid_moment, 0.0);
  EXPECT_LT(aft, 1e-8 * mid);
  EXPECT_EQ(fore, 0.0);
}

// Rigid-only, ABM4 against the rigid-body motion solver (velocity Verlet): not the same scheme, so
// not to round-off, but within the motion solver's own time-discretisation error. That solver is
// second order (docs/validation.md), so its error at Δt is about 4/3 of its change from Δt to Δt/2;
// ABM4's error being no larger, the two differ by at most twice that: bound (8/3) × the change.
TEST(ModalShipAbm4, RigidOnlyAgreesWithTheMotionSolverWithinItsTimeError) {
  const double dt = 0.0025;
  const int steps = 120;
  const VectorX abm4 = rigid_heave_decay(dt, steps, StructureIntegrator::abm4);
  const VectorX coarse = rigid_heave_decay(dt, steps, std::nullopt);
  const VectorX fine = rigid_heave_decay(0.5 * dt, 2 * steps, std::nullopt);
  ASSERT_EQ(coarse.size(), steps + 1);
  double difference = 0.0, change = 0.0;
  for (Eigen::Index n = 0; n <= steps; ++n) {
    difference = std::max(difference, std::abs(abm4[n] - coarse[n]));
    change = std::max(change, std::abs(fine[2 * n] - coarse[n]));
  }
  std::printf("rigid heave decay: |ABM4 - motion solver| %.3e m, motion solver dt -> dt/2 %.3e m (of 2 mm)\n",
              difference, change);
  EXPECT_GT(change, 0.0);
  EXPECT_LT(difference, 8.0 / 3.0 * change);
}

// Kill and resume: the ABM4 ship's checkpoint (structure, ABM4 history and relaxation, flow) after
// 2 steps (start-up) and after 9 continues bit for bit.
TEST(ModalShipAbm4, RestoredStateContinuesBitForBit) {
  const FlexibleWigley wigley(6.0);
  ModalShipOptions options = wigley.options;
  options.integrator = StructureIntegrator::abm4;
  VectorX q0 = VectorX::Zero(4);
  q0[0] = 2e-3;
  q0[2] = 1e-3;
  for (const int stop : {2, 9}) {
    const auto whole = wigley.ship();
    whole->start(-1, q0);
    core::StateWriter out;
    for (int n = 0; n < 14; ++n) {
      if (n == stop) whole->append_state(out);
      whole->commit(whole->compute());
    }
    const auto resumed = wigley.ship();
    resumed->start(-1, q0);
    const std::vector<double> data = out.release();
    core::StateReader in(data, "test");
    resumed->restore_state(in);
    in.finish();
    for (int n = stop; n < 14; ++n) resumed->commit(resumed->compute());
    EXPECT_EQ(resumed->state().displacement, whole->state().displacement);
    EXPECT_EQ(resumed->state().velocity, whole->state().velocity);
    EXPECT_EQ(resumed->state().load_force, whole->state().load_force);
  }
}

/// The coupled flexible Wigley released from heave 2 mm and 2-node 1e-3 in calm water, 0.25 s:
/// heave, 2-node coordinate and midship VBM (force summation) at every 2.5 ms. `filter`: the
/// free-surface filter every 20 steps of the coarsest Δt (passes at the same times for every
/// refinement), or none.
struct CoupledRecord {
  VectorX heave, two_node, vbm;
};
CoupledRecord coupled_release(StructureIntegrator integrator, int refinement, bool filter) {
  const FlexibleWigley wigley(6.0);
  auto flow = wigley.flow;
  const double coarse = 0.0025;
  flow.time_step = coarse / refinement;
  flow.filter_interval = filter ? flow.filter_interval * refinement : 0;  // 0: no filter
  ModalShipOptions options = wigley.options;
  options.integrator = integrator;
  options.damping_ratio = 0.0;
  options.coupling_tolerance = 1e-12;
  ModalShip ship(wigley.mesh.body, wigley.mesh.free_surface, flow, wigley.beam, wigley.dry, options);
  VectorX q0 = VectorX::Zero(4);
  q0[0] = 2e-3;
  q0[2] = 1e-3;
  ship.start(-1, q0);
  const int samples = 100;
  CoupledRecord r{VectorX(samples + 1), VectorX(samples + 1), VectorX(samples + 1)};
  const auto sample = [&](int i) {
    r.heave[i] = ship.state().displacement[0];
    r.two_node[i] = ship.state().displacement[2];
    r.vbm[i] = ship.section_loads(ship.state())[0].vertical_bending_moment;
  };
  sample(0);
  for (int i = 1; i <= samples; ++i) {
    for (int k = 0; k < refinement; ++k) ship.commit(ship.compute());
    sample(i);
  }
  return r;
}

/// Observed orders (heave, 2-node, midship VBM) of `integrator` over Δt 2.5 / 1.25 / 0.625 ms, from
/// the changes per halving, p = log2(‖u_Δt − u_Δt/2‖ / ‖u_Δt/2 − u_Δt/4‖) (max norm over the record),
/// printed with each run's error against the Richardson extrapolation u_Δt/4 + (u_Δt/4 − u_Δt/2)/(2^p − 1).
std::array<double, 3> coupled_orders(StructureIntegrator integrator, bool filter) {
  const CoupledRecord r1 = coupled_release(integrator, 1, filter);
  const CoupledRecord r2 = coupled_release(integrator, 2, filter);
  const CoupledRecord r4 = coupled_release(integrator, 4, filter);
  const auto order = [&](const VectorX& a, const VectorX& b, const VectorX& c, const char* what) {
    const double d12 = (a - b).cwiseAbs().maxCoeff(), d24 = (b - c).cwiseAbs().maxCoeff();
    const double p = std::log2(d12 / d24);
    const VectorX reference = c + (c - b) / (std::pow(2.0, p) - 1.0);
    const double size = reference.cwiseAbs().maxCoeff();
    std::printf(
        "%s, %s, %s: observed order %.2f; error vs Richardson at dt 2.5 / 1.25 / 0.625 ms: %.2e / %.2e / "
        "%.2e of max\n",
        integrator == StructureIntegrator::abm4 ? "ABM4" : "Verlet",
        filter ? "filter at fixed times" : "no filter", what, p, (a - reference).cwiseAbs().maxCoeff() / size,
        (b - reference).cwiseAbs().maxCoeff() / size, (c - reference).cwiseAbs().maxCoeff() / size);
    return p;
  };
  return {order(r1.heave, r2.heave, r4.heave, "heave"),
          order(r1.two_node, r2.two_node, r4.two_node, "2-node"),
          order(r1.vbm, r2.vbm, r4.vbm, "midship VBM")};
}

// Observed order in Δt of both schemes on the coupled run (heave radiating, 2-node ringing). Without
// the free-surface filter: Verlet is second order (2 ± 0.2); ABM4 is third on the ring, the 2-node
// mode and the VBM (the ramped start-up's O(Δt³) first step): above 2.7. The radiating heave also
// carries the free surface's own second-order error, which with the consistent waterline junction
// (docs/theory/rankine.md §5) is no longer below ABM4's here: at least second order, less the
// scatter of a three-step estimate at these steps (0.2, as for Verlet). With the filter at fixed
// times (the ship path's filter_period) both stay at least second order on the 2-node mode and the
// VBM (1.8), Verlet's heave too (1.8 less that scatter: 1.7). The filter every 20 steps, the default,
// is what made the refinement of docs/validation.md's "time-step refinement of the flow" row fail to
// converge.
TEST(ModalShipAbm4, CoupledRunConvergesInTheTimeStep) {
  for (const double p : coupled_orders(StructureIntegrator::verlet, false)) EXPECT_NEAR(p, 2.0, 0.2);
  const auto abm4_unfiltered = coupled_orders(StructureIntegrator::abm4, false);
  EXPECT_GT(abm4_unfiltered[0], 1.8);
  for (std::size_t i = 1; i < 3; ++i) EXPECT_GT(abm4_unfiltered[i], 2.7) << i;
  const auto verlet = coupled_orders(StructureIntegrator::verlet, true);
  const auto abm4 = coupled_orders(StructureIntegrator::abm4, true);
  for (std::size_t i = 1; i < 3; ++i) {
    EXPECT_GT(verlet[i], 1.8) << i;
    EXPECT_GT(abm4[i], 1.8) << i;
  }
  EXPECT_GT(verlet[0], 1.7);
}

TEST(ModalShip, BadInputIsAnInputError) {
  const FlexibleWigley wigley(3.0, 4);
  const auto& mesh = wigley.mesh;
  const auto& beam = wigley.beam;
  const auto& dry = wigley.dry;
  auto flow = wigley.flow;
  ModalShipOptions options;
  options.elastic_modes = 9;
  EXPECT_THROW(ModalShip(mesh.body, mesh.free_surface, flow, beam, dry, options), core::InputError);
  options.elastic_modes = 1;
  options.rigid_dofs = {rankine::RigidDof::roll};
  EXPECT_THROW(ModalShip(mesh.body, mesh.free_surface, flow, beam, dry, options), core::InputError);
}

// ---- Weakly nonlinear FK and restoring on the deformed hull (modal_nonlinear_loads.hpp) ----

/// The box |x| ≤ L/2, |y| ≤ B/2, −T ≤ z ≤ D − T up to its deck (n_x × n_y × n_z panels per side, a
/// vertex row on z = 0) and its mean wetted half (y ≥ 0, z ≤ 0, no lid) as Rankine panels.
struct BoxHull {
  geometry::HullMesh to_deck;
  std::vector<rankine::Panel> mean_wetted_half;
};
BoxHull box_hull(double length, double breadth, double draft, std::size_t n) {
  BoxHull b;
  b.to_deck = geometry::make_box(Vec3(-0.5 * length, -0.5 * breadth, -draft),
                                 Vec3(0.5 * length, 0.5 * breadth, draft), 4 * n, n, n);
  for (const auto& p : rankine::rankine_panels(geometry::make_box(Vec3(-0.5 * length, 0.0, -draft),
                                                                  Vec3(0.5 * length, 0.5 * breadth, 0.0),
                                                                  4 * n, n / 2, n / 2, true))) {
    if (!(p.centroid.z() > -1e-12 && p.normal.z() < -0.5)) b.mean_wetted_half.push_back(p);
  }
  return b;
}

// The generalised hydrostatic force of a small displacement of each mode (rigid heave and pitch,
// the 2- and 3-node modes of a uniform beam) on a floating box, −∂G_j/∂q_k by central differences
// of the nonlinear integral on the moved mesh, against the linear generalised restoring C_jk of the
// mean wetted surface (generalized_restoring.hpp), on the modes and on the cut modes at midship.
// Both are discretisations of the same derivative (moved flat panels with a 3-point rule; one point
// per mean panel): their difference must fall at second order in the panel size.
TEST(ModalNonlinearLoads, SmallDeflectionsGiveTheLinearGeneralisedRestoring) {
  const double length = 1.0, breadth = 0.2, draft = 0.05;
  const auto beam =
      uniform_beam(-0.5 * length, length, kRho * length * breadth * draft, -0.2 * draft, 4.0, 16);
  const auto dry = structure::compute_dry_modes(beam, 10);
  std::vector<rankine::BodyMode> modes =
      rankine::rigid_body_modes({rankine::RigidDof::heave, rankine::RigidDof::pitch});
  for (auto& m : girder_body_modes(beam, dry, vertical_bending_modes(dry, 2))) modes.push_back(std::move(m));
  const auto cuts = section_cut_modes(0.0, 0.0);
  const auto masses = beam_mass_points(beam);
  const auto nm = static_cast<Eigen::Index>(modes.size());
  std::vector<double> error;
  for (const std::size_t n : {std::size_t{8}, std::size_t{16}}) {
    const BoxHull box = box_hull(length, breadth, draft, n);
    const core::MatrixX c = generalized_restoring(box.mean_wetted_half, modes, masses, kRho, kGravity);
    const core::MatrixX c_cut =
        generalized_restoring(box.mean_wetted_half, cuts, modes, masses, kRho, kGravity);
    const ModalNonlinearLoads loads(box.to_deck, modes, 2, cuts, masses, nullptr, {kRho, kGravity});
    double worst = 0.0, scale = 0.0;
    for (Eigen::Index k = 0; k < nm; ++k) {
      // A displacement of 0.1 % of the draught at the largest point of the mode.
      double largest = 0.0;
      for (int i = 0; i <= 100; ++i) {
        const Vec3 p(length * (0.01 * i - 0.5), 0.0, 0.0);
        largest = std::max(largest, std::abs(modes[static_cast<std::size_t>(k)].displacement(p).z()));
      }
      const double eps = 1e-3 * draft / largest;
      VectorX q = VectorX::Zero(nm);
      q[k] = eps;
      const auto plus = loads.total(0.0, q, true);
      q[k] = -eps;
      const auto minus = loads.total(0.0, q, true);
      const VectorX jacobian = -(plus.modal_force - minus.modal_force) / (2.0 * eps);
      const VectorX jacobian_cut = -(plus.cut_force - minus.cut_force) / (2.0 * eps);
      for (Eigen::Index j = 0; j < nm; ++j) {
        worst = std::max(worst, std::abs(jacobian[j] - c(j, k)) / std::sqrt(std::abs(c(j, j) * c(k, k))));
        scale = std::max(scale, std::abs(c(j, k)));
      }
      for (Eigen::Index j = 0; j < 2; ++j) {
        const double unit = std::sqrt(std::abs(c_cut(j, 0) * c(0, 0))) + 1e-300;
        worst = std::max(worst, std::abs(jacobian_cut[j] - c_cut(j, k)) / unit);
      }
    }
    error.push_back(worst);
    std::printf("box %zu panels across: largest |dG/dq + C| / sqrt(C_jj C_kk) = %.3e\n", n, worst);
  }
  const double order = std::log2(error[0] / error[1]);
  std::printf("observed order %.2f\n", order);
  EXPECT_GT(order, 1.8);
  EXPECT_LT(error[1], 1e-2);
}

// At rest in calm water the nonlinear loads minus the still water vanish, so the ship stays at rest
// and its sectional loads stay zero; the still water itself is the hydrostatics of the mesh minus the
// beam's weight (heave) and the still-water bending moment at the cut (not zero: the buoyancy and
// the weight are distributed differently).
TEST(ModalNonlinearLoads, AtRestInCalmWaterTheShipStaysAtRest) {
  const FlexibleWigley wigley;
  const auto hull = geometry::WigleyHull::classic(1.0, 0.1, 0.0625, 0.0625).mesh(40, 8, 4);
  const auto& beam = wigley.beam;
  auto owned = wigley.ship();
  ModalShip& ship = *owned;
  ship.use_nonlinear_loads(hull, nullptr);
  const auto& still = ship.nonlinear_loads()->still_water();
  geometry::HydrostaticsInput in;
  in.density = kRho;
  const double buoyancy = kGravity * geometry::compute_hydrostatics(hull, in).displacement_mass;
  EXPECT_NEAR(still.modal_force[0], buoyancy - kGravity * beam.total_mass(), 1e-9 * buoyancy);
  const double still_bending = std::abs(still.cut_force[1]);
  EXPECT_GT(still_bending, 1e-4 * buoyancy);
  ship.start(-1);
  double q_max = 0.0, vbm_max = 0.0;
  for (int n = 0; n < 40; ++n) {
    ship.commit(ship.compute());
    q_max = std::max(q_max, ship.state().displacement.cwiseAbs().maxCoeff());
    vbm_max = std::max(vbm_max, std::abs(ship.section_loads(ship.state())[0].vertical_bending_moment));
  }
  std::printf("calm water at rest: |q| <= %.3e, |VBM| <= %.3e N m (still-water bending %.3e N m)\n", q_max,
              vbm_max, still_bending);
  EXPECT_LT(q_max, 1e-12);
  EXPECT_LT(vbm_max, 1e-12 * still_bending);
}

// Without elastic modes the modal ship with the nonlinear loads is the rigid-body motion solver with
// its own weakly nonlinear load (rankine::NonlinearFroudeKrylov on the posed hull plus the weight at
// the posed centre of gravity, the still water subtracted as here): the same equations, the same
// scheme, the same wetted polygons (the moved mesh clipped in place of the posed heights: an affine
// map), so the same heave and pitch in a steep head wave (H/λ = 5 %) to round-off.
TEST(ModalNonlinearLoads, RigidOnlyReproducesTheMotionSolversNonlinearLoad) {
  FlexibleWigley wigley;
  const auto hull = geometry::WigleyHull::classic(1.0, 0.1, 0.0625, 0.0625).mesh(40, 8, 4);
  auto& flow = wigley.flow;
  const double omega = std::sqrt(2.0 * kPi * kGravity / 1.0);
  flow.amplitude = 0.025;
  flow.heading = kPi;
  flow.frequencies = {omega};
  flow.ramp_periods = 1.0;
  flow.fit_periods = 1.0;  // 2 periods in all: the steep wave reaches the hull for a whole period
  wigley.options.elastic_modes = 0;
  wigley.options.cuts_x = {};
  const waves::AiryWave wave(waves::AiryWaveOptions{flow.amplitude, omega, kPi, 0.0, 0.0, kGravity});
  const waves::RampedWave ramped(wave, flow.ramp_periods * 2.0 * kPi / omega);
  auto ship = wigley.ship();
  ship->use_nonlinear_loads(hull, &ramped);

  rankine::MotionOptions motion;
  static_cast<rankine::WaveRunOptions&>(motion) = flow;
  motion.dofs = {rankine::RigidDof::heave, rankine::RigidDof::pitch};
  for (int a = 0; a < 2; ++a) {
    for (int b = 0; b < 2; ++b) motion.body.mass(a == 0 ? 2 : 4, b == 0 ? 2 : 4) = ship->mass()(a, b);
  }
  rankine::NonlinearFroudeKrylovOptions o;
  o.density = kRho;
  const rankine::NonlinearFroudeKrylov integral(hull, o);
  double mass = 0.0;
  Vec3 cog = Vec3::Zero();
  for (const auto& m : beam_mass_points(wigley.beam)) {
    mass += m.mass;
    cog += m.mass * m.position;
  }
  cog /= mass;
  const auto load = [&](const std::array<double, 6>& xi, double time, const waves::IncidentWave* w) {
    const auto loads = integral.compute(xi, time, w);
    VectorX f(6);
    for (Eigen::Index k = 0; k < 6; ++k) f[k] = loads.generalised_force[static_cast<std::size_t>(k)];
    const Vec3 weight(0.0, 0.0, -mass * kGravity);
    f.segment<3>(0) += weight;
    f.segment<3>(3) += geometry::RigidTransform::from_motions(xi).apply(cog).cross(weight);
    return f;
  };
  const VectorX still = load({}, 0.0, nullptr);
  motion.nonlinear_load = [&](Eigen::Index, double time, const VectorX& q) {
    return VectorX(load({q[0], q[1], q[2], q[3], q[4], q[5]}, time, &ramped) - still);
  };
  const auto reference = rankine::compute_motions(wigley.mesh.body, wigley.mesh.free_surface, motion);
  const auto steps = reference.motion[0].size() - 1;
  ASSERT_GT(steps, 100);
  ship->start(0);
  double worst = 0.0, largest = 0.0;
  for (Eigen::Index n = 1; n <= steps; ++n) {
    ship->commit(ship->compute());
    for (int a = 0; a < 2; ++a) {
      worst = std::max(worst, std::abs(ship->state().displacement[a] - reference.motion[a == 0 ? 0 : 1][n]));
      largest = std::max(largest, std::abs(reference.motion[a == 0 ? 0 : 1][n]));
    }
  }
  std::printf("rigid-only nonlinear vs the motion solver: %.3e of the largest motion, %lld steps\n",
              worst / largest, static_cast<long long>(steps));
  EXPECT_LT(worst, 1e-9 * largest);
}

/// Heave, the 2-node coordinate and the midship VBM of the flexible Wigley hull in a head wave λ = L
/// of steepness H/λ, linear or with the nonlinear loads, over `steps` steps.
struct WaveRecord {
  std::vector<double> heave, two_node, vbm;
};
WaveRecord wigley_in_waves(double steepness, bool nonlinear, int steps) {
  FlexibleWigley wigley;
  const auto hull = geometry::WigleyHull::classic(1.0, 0.1, 0.0625, 0.0625).mesh(40, 8, 4);
  auto& flow = wigley.flow;
  flow.amplitude = 0.5 * steepness * 1.0;
  flow.heading = kPi;
  const double omega = std::sqrt(2.0 * kPi * kGravity / 1.0);
  flow.frequencies = {omega};
  flow.ramp_periods = 1.0;
  auto owned = wigley.ship();
  ModalShip& ship = *owned;
  const waves::AiryWave wave(waves::AiryWaveOptions{flow.amplitude, omega, kPi, 0.0, 0.0, kGravity});
  const waves::RampedWave ramped(wave, flow.ramp_periods * 2.0 * kPi / omega);
  if (nonlinear) ship.use_nonlinear_loads(hull, &ramped);
  ship.start(0);
  WaveRecord r;
  for (int n = 0; n < steps; ++n) {
    ship.commit(ship.compute());
    r.heave.push_back(ship.state().displacement[0]);
    r.two_node.push_back(ship.state().displacement[2]);
    r.vbm.push_back(ship.section_loads(ship.state())[0].vertical_bending_moment);
  }
  return r;
}

/// max |a − b| / max |b|.
double relative_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0.0, m = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    d = std::max(d, std::abs(a[i] - b[i]));
    m = std::max(m, std::abs(b[i]));
  }
  return d / m;
}

// In a small wave the nonlinear loads reproduce the linear run: heave, the 2-node coordinate and the
// midship VBM by force summation, in a head wave λ = L. Two differences remain. (1) Discretisation:
// the linear FK and C integrate the flow's mean panels with one point per panel, the nonlinear
// integral the hull file's mesh with three points per triangle; both errors are O((kh)²) with
// kh = 2π/24 for 24 stations, (kh)²/12 ≈ 0.6 % of the wave forces, and the response near the
// heave–pitch resonance of λ = L can double that: 1.5 %, independent of the amplitude. (2) The
// second-order terms (the waterline sliver, the stretched crest pressure, the rotated normals),
// relative O(kA) = π H/λ: 0.3 % at H/λ = 0.1 %. Hence 2 % at H/λ = 0.1 %, and the part that grows with
// the amplitude, the change of the difference from H/λ = 0.1 % to 0.2 %, at most 2 kA (a second-
// order coefficient of order one).
TEST(ModalNonlinearLoads, SmallAmplitudeRunEqualsTheLinearRun) {
  const int steps = 400;  // 1.25 wave periods, the last quarter after the ramp
  std::vector<std::array<double, 3>> differences;
  for (const double steepness : {0.001, 0.002}) {
    const auto linear = wigley_in_waves(steepness, false, steps);
    const auto nonlinear = wigley_in_waves(steepness, true, steps);
    differences.push_back({relative_difference(nonlinear.heave, linear.heave),
                           relative_difference(nonlinear.two_node, linear.two_node),
                           relative_difference(nonlinear.vbm, linear.vbm)});
    std::printf("H/lambda %.3f: nonlinear vs linear: heave %.3e, 2-node %.3e, VBM %.3e\n", steepness,
                differences.back()[0], differences.back()[1], differences.back()[2]);
  }
  const double ka = kPi * 0.001;
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_LT(differences[0][i], 0.02);
    EXPECT_LT(std::abs(differences[1][i] - differences[0][i]), 2.0 * ka);
  }
}

// An independent check of `elastic_local_damping: antisymmetric` (docs/theory/hydroelastic.md §9):
// the forward-speed local damping b0 of the elastic modes formed by Tuck's theorem
// (WaveRunOptions::hull_advection = tuck, b0_jk = ρ∬(M_k n_j − N_k m_j)) is antisymmetric by
// construction up to the collocation's reciprocity error, so its diagonal is ~0; the default form
// (the hull gradient of N_k) has a diagonal of discretisation error, which the correction drops.
// What the correction keeps, the antisymmetric part, must then be what Tuck's form gives. Flexible
// Wigley at Fn 0.2 (double body). Bounds: Tuck's elastic diagonal below 1e-3 as a damping ratio
// (a twentieth of the 2 % structural damping it would otherwise offset; the rigid b0 of the same
// form keeps antisymmetry to 0.2 % of its size, docs/validation.md Timman–Newman row); the
// antisymmetric elastic–rigid coupling of the two forms equal within 15 % of the largest such term
// (the two forms differ by the hull gradient's discretisation error, 11–31 % in the rigid b0 on
// grids like this one, and less in its antisymmetric part).
TEST(ModalShip, TucksLocalDampingOfTheElasticModesIsTheAntisymmetricPartOfTheComputedOne) {
  const FlexibleWigley wigley(6.0);
  auto flow = wigley.flow;
  rankine::BasisFlowOptions basis;
  basis.speed = 0.2 * std::sqrt(kGravity * 1.0);
  flow.basis_flow = std::make_shared<const rankine::BasisFlow>(
      wigley.mesh.body,
      rankine::Symmetry{rankine::Parity::none, rankine::Parity::even, rankine::Parity::none}, basis);
  ModalShipOptions options = wigley.options;
  options.antisymmetric_elastic_local_damping = false;  // b0 as formed
  const auto b0_of = [&](rankine::HullAdvectionForm form, VectorX& ratios) {
    auto f = flow;
    f.hull_advection = form;
    const ModalShip ship(wigley.mesh.body, wigley.mesh.free_surface, f, wigley.beam, wigley.dry, options);
    ratios = ship.local_damping_ratios();
    return core::MatrixX(ship.flow().local_damping());
  };
  VectorX tuck_ratios, gradient_ratios;
  const core::MatrixX tuck = b0_of(rankine::HullAdvectionForm::tuck, tuck_ratios);
  const core::MatrixX gradient = b0_of(rankine::HullAdvectionForm::gradient, gradient_ratios);
  const auto n = tuck.rows();
  ASSERT_EQ(n, 4);  // heave, pitch, 2-node, 3-node
  const core::MatrixX tuck_anti = 0.5 * (tuck - tuck.transpose());
  const core::MatrixX gradient_anti = 0.5 * (gradient - gradient.transpose());
  double largest = 0.0, worst = 0.0;
  for (Eigen::Index j = 0; j < n; ++j) {
    for (Eigen::Index k = 2; k < n; ++k) {  // every entry with an elastic mode
      largest = std::max(largest, std::abs(tuck_anti(j, k)));
      worst = std::max(worst, std::abs(tuck_anti(j, k) - gradient_anti(j, k)));
    }
  }
  for (Eigen::Index m = 2; m < n; ++m) {
    std::printf("elastic mode %td: b0 diagonal as a damping ratio: tuck %.3g, gradient %.3g\n", m,
                tuck_ratios[m], gradient_ratios[m]);
    EXPECT_LT(std::abs(tuck_ratios[m]), 1e-3) << m;
  }
  std::printf("antisymmetric elastic b0: largest %.4g, tuck - gradient %.4g (%.3f)\n", largest, worst,
              worst / largest);
  EXPECT_LT(worst, 0.15 * largest);
}
}  // namespace
}  // namespace hydroflex::hydroelastic
