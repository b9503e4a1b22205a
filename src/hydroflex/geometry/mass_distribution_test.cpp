// Mass distributions: closed-form mass matrices, the parallel-axis theorem, cuts, the ISSC 2021
// segment file against its published totals, the hydrostatic consistency check, and bad files.
#include "hydroflex/geometry/mass_distribution.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "hydroflex/geometry/mesh_readers.hpp"

namespace hydroflex::geometry {
namespace {

const std::filesystem::path kShared = HYDROFLEX_SHARED_DIR;
const std::filesystem::path kIsscMasses = kShared / "validation/issc2021_6750teu_segment_masses.csv";
const std::filesystem::path kIsscHull = kShared / "hulls/issc2021_6750teu/surface_mesh_model_scale.vtk";

// Closed forms evaluated in the same floating-point operations: round-off only.
constexpr double kRoundOff = 1e-12;

std::filesystem::path write(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / name;
  std::ofstream(path) << text;
  return path;
}

TEST(MassDistribution, LumpedMassMatrixHasTheClosedFormCouplings) {
  const double m = 3.0, xg = 0.4, zg = -0.2;
  const Vec3 radii(0.5, 1.5, 1.6);
  const MassDistribution body = MassDistribution::lumped(m, Vec3(xg, 0.0, zg), radii);
  const core::MatrixX M = body.mass_matrix();
  // Rigid body about the origin (e.g. Faltinsen 1990 §2): M15 = m z_G, M24 = −m z_G, M26 = m x_G,
  // M35 = −m x_G, M55 = m (r_yy² + x_G² + z_G²), M46 = −m x_G z_G … here with y_G = 0.
  EXPECT_NEAR(M(0, 0), m, kRoundOff);
  EXPECT_NEAR(M(0, 4), m * zg, kRoundOff);
  EXPECT_NEAR(M(1, 3), -m * zg, kRoundOff);
  EXPECT_NEAR(M(1, 5), m * xg, kRoundOff);
  EXPECT_NEAR(M(2, 4), -m * xg, kRoundOff);
  EXPECT_NEAR(M(3, 3), m * (radii.x() * radii.x() + zg * zg), kRoundOff);
  EXPECT_NEAR(M(4, 4), m * (radii.y() * radii.y() + xg * xg + zg * zg), kRoundOff);
  EXPECT_NEAR(M(5, 5), m * (radii.z() * radii.z() + xg * xg), kRoundOff);
  EXPECT_NEAR(M(3, 5), -m * xg * zg, kRoundOff);
  EXPECT_NEAR((M - M.transpose()).norm(), 0.0, kRoundOff);
  // About the centre of gravity the couplings vanish.
  const core::MatrixX about_cog = body.mass_matrix(Vec3(xg, 0.0, zg));
  EXPECT_NEAR(about_cog.topRightCorner(3, 3).norm(), 0.0, kRoundOff);
}

TEST(MassDistribution, TwoPointMassesAddUpByTheParallelAxisTheorem) {
  const double m = 2.0, a = 1.5, h = 0.3;
  MassElement fore{"fore", m, Vec3(a, 0.0, h), Eigen::Matrix3d::Zero()};
  MassElement aft{"aft", m, Vec3(-a, 0.0, h), Eigen::Matrix3d::Zero()};
  const MassDistribution pair({fore, aft}, "pair");
  EXPECT_NEAR(pair.total_mass(), 2.0 * m, kRoundOff);
  EXPECT_NEAR((pair.centre_of_gravity() - Vec3(0.0, 0.0, h)).norm(), 0.0, kRoundOff);
  // The pair is a body of mass 2m with I_yy = I_zz = 2 m a² about its centre of gravity.
  const MassDistribution lumped = MassDistribution::lumped(2.0 * m, Vec3(0.0, 0.0, h), Vec3(0.0, a, a));
  EXPECT_NEAR((pair.mass_matrix() - lumped.mass_matrix()).norm(), 0.0, kRoundOff * 100.0);
  const MassPart forward = pair.forward_of(0.0);
  EXPECT_EQ(forward.num_elements, 1U);
  EXPECT_NEAR(forward.mass, m, kRoundOff);
  EXPECT_NEAR(forward.centre_of_gravity.x(), a, kRoundOff);
  EXPECT_EQ(pair.forward_of(2.0).num_elements, 0U);
  EXPECT_NEAR(pair.translated(Vec3(1.0, 0.0, -h)).centre_of_gravity().x(), 1.0, kRoundOff);
}

TEST(MassDistribution, IsscSegmentFileAddsUpToThePublishedTotals) {
  if (!std::filesystem::exists(kIsscMasses)) GTEST_SKIP() << "missing " << kIsscMasses;
  const MassDistribution masses = read_mass_distribution(kIsscMasses);
  ASSERT_EQ(masses.elements().size(), 9U);
  EXPECT_EQ(masses.elements()[3].label, "S4");
  EXPECT_NEAR(masses.elements()[3].x_fore, 1.90455, 1e-12);
  EXPECT_TRUE(std::isnan(masses.elements()[8].x_fore));
  // references.md §2.6 (the benchmark README): "sums to 312.608 kg" (3 decimals: ±5e-4 kg);
  // CoG x 2.13 m from AP, z 0.256 m (±5e-3, ±5e-4 m: half the last quoted digit).
  EXPECT_NEAR(masses.total_mass(), 312.608, 5e-4);
  const Vec3 cog = masses.centre_of_gravity();
  EXPECT_NEAR(cog.x(), 2.13, 5e-3);
  EXPECT_NEAR(cog.z(), 0.256, 5e-4);
  // Radii of gyration of the whole model about its CoG: Rxx 0.18, Ryy 1.10, Rzz 1.10, Rxz −0.11 m,
  // quoted to two decimals (±5e-3 m). Rxz = sign(I_xz)·√(|I_xz|/m) of the tensor component.
  const core::MatrixX about_cog = masses.mass_matrix(cog);
  const double m = masses.total_mass();
  EXPECT_NEAR(std::sqrt(about_cog(3, 3) / m), 0.18, 5e-3);
  EXPECT_NEAR(std::sqrt(about_cog(4, 4) / m), 1.10, 5e-3);
  EXPECT_NEAR(std::sqrt(about_cog(5, 5) / m), 1.10, 5e-3);
  const double ixz = about_cog(3, 5);
  EXPECT_NEAR(std::copysign(std::sqrt(std::abs(ixz) / m), ixz), -0.11, 5e-3);
  // The S4/S5 joint: S5…S9 forward of it.
  EXPECT_EQ(masses.forward_of(1.90455).num_elements, 5U);
  // In the ship frame (z from the base line, draft 0.1843 m): G above the origin, the joint moved
  // with it, the mass matrix about the new origin = the old one about (x_G, 0, T).
  Vec3 offset;
  const MassDistribution ship = masses.in_ship_frame(0.1843, &offset);
  EXPECT_NEAR(ship.centre_of_gravity().x(), 0.0, 1e-12);
  EXPECT_NEAR(ship.centre_of_gravity().z(), cog.z() - 0.1843, 1e-12);
  EXPECT_NEAR(ship.elements()[3].x_fore, 1.90455 + offset.x(), 1e-12);
  EXPECT_NEAR((ship.mass_matrix() - masses.mass_matrix(-offset)).norm(), 0.0,
              1e-10 * masses.mass_matrix().norm());
}

TEST(MassDistribution, IsscMassesAgreeWithTheHullHydrostaticsAndAWrongOneIsReported) {
  if (!std::filesystem::exists(kIsscMasses)) GTEST_SKIP() << "missing " << kIsscMasses;
  if (!std::filesystem::exists(kIsscHull)) GTEST_SKIP() << "missing " << kIsscHull;
  const HullMesh hull =
      read_hull_mesh(kIsscHull, infer_hull_format(kIsscHull)).with_symmetry(Symmetry::port_starboard);
  HydrostaticsInput fresh;
  fresh.density = 1000.0;
  const Hydrostatics h = compute_hydrostatics(hull, fresh);
  // Same frame: x from AP in both; the mass file's z (base line) is not used by the check.
  const MassDistribution masses = read_mass_distribution(kIsscMasses);
  EXPECT_TRUE(check_against_hydrostatics(masses, h, "mass_distribution").empty());
  // Every segment 5 % heavier: the CoG stays, only the mass is reported.
  std::vector<MassElement> heavier = masses.elements();
  for (MassElement& e : heavier) e.mass *= 1.05;
  const auto problems =
      check_against_hydrostatics(MassDistribution(heavier, "heavy.csv"), h, "mass_distribution");
  ASSERT_EQ(problems.size(), 1U);
  EXPECT_EQ(problems[0].key_path, "mass_distribution");
  EXPECT_EQ(problems[0].file, "heavy.csv");
  EXPECT_NE(problems[0].message.find("displacement"), std::string::npos) << problems[0].message;
  // All masses moved 10 cm forward (about 2 % of L): only the trim moment is reported.
  const auto moved =
      check_against_hydrostatics(masses.translated(Vec3(0.1, 0.0, 0.0)), h, "mass_distribution");
  ASSERT_EQ(moved.size(), 1U);
  EXPECT_NE(moved[0].message.find("centre of gravity"), std::string::npos) << moved[0].message;
}

TEST(MassDistribution, BadFilesNameTheFileLineAndColumn) {
  const std::string header =
      "# test\nsegment,mass_kg,x_cog_m,y_cog_m,z_cog_m,Ixx,Iyy,Izz,Ixz,x_connection_m\n";
  const auto negative =
      write("hf_mass_negative.csv", header + "S1,1,0,0,0,1,1,1,0,0.5\nS2,-2,1,0,0,1,1,1,0,\n");
  try {
    (void)read_mass_distribution(negative);
    ADD_FAILURE() << "expected an InputError";
  } catch (const core::InputError& e) {
    ASSERT_EQ(e.problems().size(), 1U);
    EXPECT_EQ(e.problems()[0].line, 4);
    EXPECT_EQ(e.problems()[0].key_path, "mass_kg");
    EXPECT_NE(e.problems()[0].file.find("hf_mass_negative.csv"), std::string::npos);
  }
  const auto missing = write("hf_mass_missing.csv", "segment,mass_kg,x_cog_m\nS1,1,0\n");
  EXPECT_THROW((void)read_mass_distribution(missing), core::InputError);
  const auto short_row = write("hf_mass_short.csv", header + "S1,1,0,0\n");
  EXPECT_THROW((void)read_mass_distribution(short_row), core::InputError);
  const auto text = write("hf_mass_text.csv", header + "S1,heavy,0,0,0,1,1,1,0,\n");
  EXPECT_THROW((void)read_mass_distribution(text), core::InputError);
  const auto empty = write("hf_mass_empty.csv", header);
  EXPECT_THROW((void)read_mass_distribution(empty), core::InputError);
  // A non-positive-definite inertia tensor given directly.
  MassElement bad{"bad", 1.0, Vec3::Zero(), Eigen::Vector3d(1.0, 1.0, -1.0).asDiagonal()};
  EXPECT_THROW((void)MassDistribution({bad}), core::InputError);
}

}  // namespace
}  // namespace hydroflex::geometry
