// Beam FE and dry modes against closed forms (method.md §5.4, references.md §4).
#include "hydroflex/structure/timoshenko_beam.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <string>
#include <vector>

#include "hydroflex/core/error.hpp"
#include "hydroflex/core/number_table.hpp"
#include "hydroflex/core/shared_data_skip.hpp"
#include "hydroflex/structure/benchmark_beams.hpp"
#include "hydroflex/structure/dry_modes.hpp"

namespace hydroflex::structure {
namespace {

using core::kPi;

BeamDefinition uniform_beam(int elements, SectionProperties p, double length = 10.0) {
  BeamDefinition d;
  d.length = length;
  d.elements = elements;
  d.sections = {SectionRow{0.0, std::numeric_limits<double>::quiet_NaN(), p}};
  return d;
}

SectionProperties vertical_only(double mass, double ei) {
  SectionProperties p;
  p.mass_per_length = mass;
  p.bending_stiffness_vertical = ei;
  return p;
}

/// Rows of a reference table (core/number_table.hpp).
std::vector<std::vector<double>> read_csv(const std::string& path) {
  return core::read_number_table(path).rows;
}

/// Static response of a clamped–free beam to loads at the free tip: {dof, value} pairs.
core::VectorX clamped_tip_response(const TimoshenkoBeam& beam,
                                   std::initializer_list<std::pair<BeamDof, double>> loads) {
  const std::size_t tip = beam.num_nodes() - 1;
  core::VectorX load = core::VectorX::Zero(static_cast<Eigen::Index>(beam.num_dofs()));
  for (const auto& [dof, value] : loads) load(beam.dof_index(tip, dof)) = value;
  return beam.solve_static(load);
}

double elastic_frequency(const DryModes& modes, std::size_t elastic_index) {
  std::size_t seen = 0;
  for (std::size_t i = 0; i < modes.size(); ++i) {
    if (modes.rigid[i]) continue;
    if (seen++ == elastic_index) return modes.angular_frequencies(static_cast<Eigen::Index>(i));
  }
  ADD_FAILURE() << "not enough elastic modes";
  return 0.0;
}

TEST(TimoshenkoBeam, FreeFreeEulerBernoulliBetaLWithin0p1PercentAt40Elements) {
  HYDROFLEX_SKIP_WITHOUT_SHARED_FILE("validation/beam_free_free_euler_bernoulli.csv");
  const double m = 100.0, ei = 1.0e6, length = 10.0;
  const auto rows = read_csv(HYDROFLEX_SHARED_DIR "/validation/beam_free_free_euler_bernoulli.csv");
  ASSERT_GE(rows.size(), 3U);
  const TimoshenkoBeam beam(uniform_beam(40, vertical_only(m, ei), length));
  const DryModes modes = compute_dry_modes(beam, 10);
  ASSERT_EQ(modes.kinds[0], "rigid_heave");
  ASSERT_EQ(modes.kinds[1], "rigid_pitch");
  EXPECT_EQ(modes.kinds[2], "vertical_bending_2node");
  EXPECT_EQ(modes.kinds[3], "vertical_bending_3node");
  EXPECT_EQ(modes.kinds[4], "vertical_bending_4node");
  for (std::size_t n = 0; n < 3; ++n) {
    const double beta_l = rows[n][1];
    const double exact = beta_l * beta_l / (length * length) * std::sqrt(ei / m);
    const double computed = elastic_frequency(modes, n);
    // Issue 5: 0.1 % with 40 elements. Cubic Hermite elements with consistent mass converge as
    // h⁴ with errors far below this for the first three modes; 0.1 % is the stated gate.
    EXPECT_NEAR(computed / exact, 1.0, 1e-3) << "mode " << n + 1;
  }
  // Mass normalisation: ΦᵀMΦ = I (round-off of a dense eigensolver on ~80 DOFs).
  const core::MatrixX gram = modes.shapes.transpose() * (beam.mass() * modes.shapes);
  EXPECT_LT((gram - core::MatrixX::Identity(gram.rows(), gram.cols())).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(TimoshenkoBeam, FreeFreeEulerBernoulliConvergesAtFourthOrder) {
  const double m = 100.0, ei = 1.0e6, length = 10.0;
  const double beta_l = 10.995608;  // third root of cos βL cosh βL = 1 (references.md §4.1)
  const double exact = beta_l * beta_l / (length * length) * std::sqrt(ei / m);
  std::vector<double> errors;
  for (int elements : {5, 10, 20}) {
    const DryModes modes =
        compute_dry_modes(TimoshenkoBeam(uniform_beam(elements, vertical_only(m, ei), length)), 5);
    errors.push_back(elastic_frequency(modes, 2) / exact - 1.0);
  }
  const double order_1 = std::log2(errors[0] / errors[1]);
  const double order_2 = std::log2(errors[1] / errors[2]);
  // Consistent-mass cubic elements: eigenvalue error O(h⁴) (Strang & Fix); the measured order in
  // the asymptotic range must be 4 within ±0.3 (pre-asymptotic coarse meshes drift by ~0.2).
  EXPECT_GT(errors[2], 0.0);  // consistent mass overestimates (Rayleigh–Ritz upper bound)
  EXPECT_NEAR(order_2, 4.0, 0.3) << "orders " << order_1 << ", " << order_2;
}

TEST(TimoshenkoBeam, FreeFreeTimoshenkoMatchesTransferMatrixTableWithin0p5Percent) {
  HYDROFLEX_SKIP_WITHOUT_SHARED_FILE("validation/beam_free_free_timoshenko.csv");
  const auto rows = read_csv(HYDROFLEX_SHARED_DIR "/validation/beam_free_free_timoshenko.csv");
  ASSERT_GE(rows.size(), 5U);
  for (const auto& row : rows) {
    const double s = row[0], r = row[1];
    SectionProperties p = vertical_only(1.0, 1.0);  // L = m = EI = 1: ω̄ = ω
    if (s > 0) p.shear_stiffness_vertical = 1.0 / s;
    p.rotary_inertia_vertical = r;
    const DryModes modes = compute_dry_modes(TimoshenkoBeam(uniform_beam(40, p, 1.0)), 8);
    for (std::size_t n = 0; n < 4; ++n) {
      // Issue 5 gate 0.5 %: the table is exact (transfer matrix, 1e-6); 40 interdependent
      // Timoshenko elements are far inside it for the 4th mode (error ~1e-4).
      EXPECT_NEAR(elastic_frequency(modes, n) / row[2 + n], 1.0, 5e-3)
          << "s=" << s << " r=" << r << " mode " << n + 1;
    }
  }
}

TEST(TimoshenkoBeam, SimplySupportedTimoshenkoMatchesClosedForm) {
  const double length = 10.0, m = 100.0, ei = 1.0e6, kga = 1.0e7, rho_i = 5.0;
  SectionProperties p = vertical_only(m, ei);
  p.shear_stiffness_vertical = kga;
  p.rotary_inertia_vertical = rho_i;
  BeamDefinition d = uniform_beam(40, p, length);
  d.aft_end = d.fore_end = EndCondition::simply_supported;
  const DryModes modes = compute_dry_modes(TimoshenkoBeam(d), 5);
  for (std::size_t n = 1; n <= 3; ++n) {
    const double k = static_cast<double>(n) * kPi / length;
    // EI k⁴ − ω²[ρA + ρI k² + ρA EI k²/κGA] + ω⁴ ρI ρA/κGA = 0, lower root (method.md §5.4).
    const double a = rho_i * m / kga;
    const double b = m + rho_i * k * k + m * ei * k * k / kga;
    const double c = ei * k * k * k * k;
    const double omega2 = (b - std::sqrt(b * b - 4 * a * c)) / (2 * a);
    EXPECT_FALSE(modes.rigid[n - 1]);
    EXPECT_EQ(modes.kinds[n - 1], "vertical_bending_" + std::to_string(n + 1) + "node");
    // With shear and rotary inertia the interdependent element converges at second order only
    // (measured 10→80 elements: error ratio 4.0–4.4 per halving; 1.8e-4 for n = 3 at 40 elements).
    // 5e-4 still fails for a wrong shear parameter or rotary-inertia term (each shifts ω > 1 % here).
    EXPECT_NEAR(modes.angular_frequencies(static_cast<Eigen::Index>(n - 1)) / std::sqrt(omega2), 1.0, 5e-4);
  }
  // Observed order between 40 and 80 elements for n = 3: at least 1.8 (measured 2.0).
  BeamDefinition fine = d;
  fine.elements = 80;
  const DryModes fine_modes = compute_dry_modes(TimoshenkoBeam(fine), 5);
  const double k3 = 3 * kPi / length;
  const double a = rho_i * m / kga, b = m + rho_i * k3 * k3 + m * ei * k3 * k3 / kga,
               c = ei * std::pow(k3, 4);
  const double exact3 = std::sqrt((b - std::sqrt(b * b - 4 * a * c)) / (2 * a));
  const double order = std::log2((modes.angular_frequencies(2) / exact3 - 1) /
                                 (fine_modes.angular_frequencies(2) / exact3 - 1));
  EXPECT_GT(order, 1.8);
}

TEST(TimoshenkoBeam, SimplySupportedWarpingTorsionMatchesClosedForm) {
  const double length = 10.0;
  SectionProperties p;
  p.mass_per_length = 100.0;
  p.torsion_stiffness = 2.0e5;
  p.warping_stiffness = 5.0e6;
  p.polar_inertia = 20.0;
  BeamDefinition d = uniform_beam(40, p, length);
  d.aft_end = d.fore_end = EndCondition::simply_supported;
  const DryModes modes = compute_dry_modes(TimoshenkoBeam(d), 4);
  for (std::size_t n = 1; n <= 3; ++n) {
    const double k = static_cast<double>(n) * kPi / length;
    const double exact =
        std::sqrt((p.torsion_stiffness * k * k + p.warping_stiffness * k * k * k * k) / p.polar_inertia);
    EXPECT_EQ(modes.kinds[n - 1], "torsion_" + std::to_string(n + 1) + "node");
    // Hermite torsion elements converge as h⁴: ~1e-6 at 40 elements; gate 1e-4 as above.
    EXPECT_NEAR(modes.angular_frequencies(static_cast<Eigen::Index>(n - 1)) / exact, 1.0, 1e-4);
  }
}

TEST(TimoshenkoBeam, StaticCantileverTipIsExact) {
  const double length = 7.0, ei = 3.0e6, kga = 2.0e7, ea = 5.0e8, gj = 4.0e5, force = 1.0e3, torque = 2.0e2;
  SectionProperties p = vertical_only(50.0, ei);
  p.shear_stiffness_vertical = kga;
  p.axial_stiffness = ea;
  p.bending_stiffness_horizontal = 2.0 * ei;
  p.torsion_stiffness = gj;
  p.polar_inertia = 1.0;
  BeamDefinition d = uniform_beam(4, p, length);
  d.aft_end = EndCondition::clamped;
  const TimoshenkoBeam beam(d);
  const std::size_t tip = beam.num_nodes() - 1;
  const core::VectorX u = clamped_tip_response(
      beam, {{BeamDof::w, force}, {BeamDof::v, force}, {BeamDof::u, force}, {BeamDof::theta_x, torque}});
  // The interdependent Timoshenko element reproduces the exact solution at the nodes for nodal
  // loads; linear axial and Hermite St Venant torsion too: only round-off remains (1e-10).
  const double w_tip = force * length * length * length / (3 * ei) + force * length / kga;
  EXPECT_NEAR(u(beam.dof_index(tip, BeamDof::w)) / w_tip, 1.0, 1e-10);
  EXPECT_NEAR(u(beam.dof_index(tip, BeamDof::theta_y)) / (-force * length * length / (2 * ei)), 1.0, 1e-10);
  EXPECT_NEAR(u(beam.dof_index(tip, BeamDof::v)) / (force * length * length * length / (6 * ei)), 1.0, 1e-10);
  EXPECT_NEAR(u(beam.dof_index(tip, BeamDof::theta_z)) / (force * length * length / (4 * ei)), 1.0, 1e-10);
  EXPECT_NEAR(u(beam.dof_index(tip, BeamDof::u)) / (force * length / ea), 1.0, 1e-10);
  EXPECT_NEAR(u(beam.dof_index(tip, BeamDof::theta_x)) / (torque * length / gj), 1.0, 1e-10);
}

TEST(TimoshenkoBeam, CantileverWithWarpingRestraintConvergesToVlasovSolution) {
  const double length = 5.0, gj = 1.0e5, eiw = 2.0e5, torque = 1.0e3;
  SectionProperties p;
  p.mass_per_length = 10.0;
  p.torsion_stiffness = gj;
  p.warping_stiffness = eiw;
  p.polar_inertia = 1.0;
  BeamDefinition d = uniform_beam(40, p, length);
  d.aft_end = EndCondition::clamped;
  const TimoshenkoBeam beam(d);
  const std::size_t tip = beam.num_nodes() - 1;
  const core::VectorX u = clamped_tip_response(beam, {{BeamDof::theta_x, torque}});
  // Clamped (ψ = ψ' = 0) / free (ψ'' = 0): ψ(L) = T/GJ (L − tanh(kL)/k), k = √(GJ/EI_w).
  const double k = std::sqrt(gj / eiw);
  const double exact = torque / gj * (length - std::tanh(k * length) / k);
  // Hermite elements are not exact for hyperbolic solutions; at 40 elements the error is ~1e-7.
  EXPECT_NEAR(u(beam.dof_index(tip, BeamDof::theta_x)) / exact, 1.0, 1e-5);
}

TEST(TimoshenkoBeam, FreeFreeBeamWithAllFamiliesHasSixNamedRigidModes) {
  SectionProperties p = vertical_only(100.0, 1.0e6);
  p.axial_stiffness = 1.0e9;
  p.bending_stiffness_horizontal = 2.0e6;
  p.shear_stiffness_vertical = 1.0e8;
  p.torsion_stiffness = 1.0e5;
  p.warping_stiffness = 1.0e4;
  p.neutral_axis_z = 1.0;
  p.shear_centre_z = -0.5;
  p.mass_centre_z = 0.8;
  p.polar_inertia = 100.0 * 1.3 * 1.3 + 30.0;
  BeamDefinition d = uniform_beam(20, p);
  d.point_masses.push_back({"engine", 2.0, 0.1, 2.0, 500.0, 50.0, 80.0, 90.0, 0.0, 5.0, 0.0});
  const TimoshenkoBeam beam(d);
  const DryModes modes = compute_dry_modes(beam, 12);
  const std::vector<std::string> expected = {"rigid_surge", "rigid_sway",  "rigid_heave",
                                             "rigid_roll",  "rigid_pitch", "rigid_yaw"};
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(modes.kinds[i], expected[i]);
    EXPECT_TRUE(modes.rigid[i]);
  }
  EXPECT_FALSE(modes.rigid[6]);
  EXPECT_GT(modes.angular_frequencies(6), 1.0);
  // Rigid modes strain nothing and all modes are mass-orthonormal (round-off level).
  const core::MatrixX k = beam.stiffness();
  for (Eigen::Index i = 0; i < 6; ++i) {
    EXPECT_LT(modes.shapes.col(i).dot(k * modes.shapes.col(i)), 1e-8 * modes.angular_frequencies(6));
  }
  // Orthogonality of LAPACK's eigenvectors degrades like ε·cond(M)·n; here cond(M) = 2.4e6 (the
  // 500 kg point mass against small rotational masses) and n ≈ 140, so ~7e-8: gate 1e-7 (measured 9e-9).
  const core::MatrixX gram = modes.shapes.transpose() * (beam.mass() * modes.shapes);
  EXPECT_LT((gram - core::MatrixX::Identity(12, 12)).cwiseAbs().maxCoeff(), 1e-7);
  // Total mass seen by the heave mode: 1/φ_w² for a unit translation normalised by M.
  const core::VectorX heave = modes.shapes.col(2);
  EXPECT_NEAR(1.0 / (heave(beam.dof_index(0, BeamDof::w)) * heave(beam.dof_index(0, BeamDof::w))),
              beam.total_mass(), 1e-8 * beam.total_mass());
}

TEST(TimoshenkoBeam, ShearFlexibleBeamWithMassOffsetHasPositiveDefiniteMass) {
  // Short elements make Φ_h = 12EI/(κGA L²) ~ 1e4; the torsion–sway mass coupling must use the
  // Timoshenko translational shapes to keep M positive definite (ρI_p = ρA e² + 3e7 here).
  const TimoshenkoBeam beam(full_hull_girder(200));
  const Eigen::SelfAdjointEigenSolver<core::MatrixX> eig{core::MatrixX(beam.mass())};
  EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);
  const DryModes modes = compute_dry_modes(beam, 20);
  for (std::size_t i = 0; i < 6; ++i) EXPECT_TRUE(modes.rigid[i]);
  EXPECT_EQ(modes.first_of_kind("vertical_bending"), modes.first_of_kind("vertical_bending_2node"));
}

TEST(TimoshenkoBeam, SpringsAndPointMassGiveRigidBarFrequencies) {
  const double length = 10.0, m = 100.0, spring = 1.0e4, point = 400.0;
  // Two competing errors against the rigid-bar formula: flexibility, ~(ω_rigid/ω_elastic)² ≈ 3e-7 at
  // EI = 1e11 (measured 1.1e-5 at EI = 1e10), and round-off in ω², growing like ε‖K‖ (measured 3e-5
  // at EI = 1e12). EI = 1e11 puts both near 3e-6: gate 1e-5.
  BeamDefinition d = uniform_beam(10, vertical_only(m, 1.0e11), length);
  d.springs = {{0.0, BeamDof::w, spring}, {length, BeamDof::w, spring}};
  d.point_masses.push_back({"block", length / 2, 0.0, 0.0, point, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0});
  const DryModes modes = compute_dry_modes(TimoshenkoBeam(d), 4);
  const double mass = m * length + point;
  const double inertia = m * length * length * length / 12;
  EXPECT_EQ(modes.kinds[0], "rigid_heave");  // spring modes keep rigid names but are not zero
  EXPECT_FALSE(modes.rigid[0]);
  EXPECT_NEAR(modes.angular_frequencies(0) / std::sqrt(2 * spring / mass), 1.0, 1e-5);
  EXPECT_NEAR(modes.angular_frequencies(1) / std::sqrt(2 * spring * length * length / 4 / inertia), 1.0,
              1e-5);
}

TEST(TimoshenkoBeam, ScalingHitsTargetTwoNodeFrequency) {
  SectionProperties p = vertical_only(100.0, 1.0e6);
  p.shear_stiffness_vertical = 1.0e8;
  BeamDefinition d = uniform_beam(20, p);
  const DryModes before = compute_dry_modes(TimoshenkoBeam(d), 4);
  const double f0 = before.frequencies_hz()(before.first_of_kind("vertical_bending"));
  const double scale = scale_vertical_stiffness_to_frequency(d, 2.0 * f0);
  // Scaling EI and κGA together scales the vertical K, so ω² ∝ scale exactly: scale = 4.
  EXPECT_NEAR(scale, 4.0, 1e-8);
  const DryModes after = compute_dry_modes(TimoshenkoBeam(d), 4);
  EXPECT_NEAR(after.frequencies_hz()(after.first_of_kind("vertical_bending")) / (2.0 * f0), 1.0, 1e-8);
}

TEST(RayleighDamping, MatchesRatioAtBothFrequencies) {
  const RayleighCoefficients c = rayleigh_damping(0.02, 2.0, 12.0);
  EXPECT_NEAR(c.ratio_at(2.0), 0.02, 1e-15);
  EXPECT_NEAR(c.ratio_at(12.0), 0.02, 1e-15);
  EXPECT_LT(c.ratio_at(5.0), 0.02);
  EXPECT_THROW(rayleigh_damping(-0.1, 1.0, 2.0), core::InputError);
}

std::string message_of(const BeamDefinition& d) {
  try {
    const TimoshenkoBeam beam(d);
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(TimoshenkoBeamInput, RejectsNonPositiveMassAndStiffness) {
  SectionProperties p = vertical_only(0.0, 1.0e6);
  EXPECT_NE(message_of(uniform_beam(10, p)).find("mass_per_length: expected a number > 0"), std::string::npos)
      << message_of(uniform_beam(10, p));
  BeamDefinition d = uniform_beam(10, vertical_only(10.0, 1.0e6));
  SectionRow second = d.sections[0];
  second.x_start = 5.0;
  second.properties.bending_stiffness_vertical = -3.0;
  d.sections.push_back(second);
  EXPECT_NE(message_of(d).find("sections[1].bending_stiffness_vertical: expected a number > 0"),
            std::string::npos)
      << message_of(d);
  SectionProperties q = vertical_only(10.0, 1.0e6);
  q.shear_stiffness_vertical = 0.0;
  EXPECT_NE(message_of(uniform_beam(10, q)).find("shear_stiffness_vertical: expected a number > 0"),
            std::string::npos);
}

TEST(TimoshenkoBeamInput, RejectsUnsortedAndOverlappingRows) {
  BeamDefinition d = uniform_beam(10, vertical_only(10.0, 1.0e6));
  SectionRow a = d.sections[0];
  a.x_start = 6.0;
  SectionRow b = d.sections[0];
  b.x_start = 3.0;
  d.sections = {d.sections[0], a, b};
  EXPECT_NE(message_of(d).find("rows must be sorted by x"), std::string::npos) << message_of(d);
  BeamDefinition e = uniform_beam(10, vertical_only(10.0, 1.0e6));
  e.sections[0].x_end = 6.0;
  SectionRow c = e.sections[0];
  c.x_start = 5.0;
  c.x_end = std::numeric_limits<double>::quiet_NaN();
  e.sections.push_back(c);
  EXPECT_NE(message_of(e).find("overlapping rows: x_end = 6 but the next row starts at x = 5"),
            std::string::npos)
      << message_of(e);
}

TEST(TimoshenkoBeamInput, RejectsMoreModesThanElements) {
  const TimoshenkoBeam beam(uniform_beam(4, vertical_only(10.0, 1.0e6)));
  EXPECT_EQ(compute_dry_modes(beam, 0).size(), beam.num_dofs());  // 0 = all DOFs, no element limit
  try {
    (void)compute_dry_modes(beam, 6);
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("6 modes asked for, but the beam has only 4 elements"),
              std::string::npos)
        << e.what();
  }
}

TEST(TimoshenkoBeam, RequiredNodesLandOnTheMesh) {
  BeamDefinition d = uniform_beam(10, vertical_only(10.0, 1.0e6));
  d.required_nodes = {3.3, 3.45, 9.99};
  const TimoshenkoBeam beam(d);
  for (double x : d.required_nodes) EXPECT_NEAR(beam.node_x()[beam.nearest_node(x)], x, 1e-12);
  EXPECT_NEAR(beam.total_mass(), 100.0, 1e-10);
}

}  // namespace
}  // namespace hydroflex::structure
