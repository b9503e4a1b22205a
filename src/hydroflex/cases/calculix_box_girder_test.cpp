// CalculiX shell model of a box girder against the equivalent beam (issue 5: within 5 %), and a
// failing ccx run reported with CalculiX's own message. Needs `ccx` (calculix-ccx): label integration.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "hydroflex/cases/beam_input.hpp"
#include "hydroflex/core/error.hpp"
#include "hydroflex/structure/calculix_modes.hpp"

namespace hydroflex::cases {
namespace {

namespace fs = std::filesystem;
const fs::path kExample = fs::path(HYDROFLEX_SOURCE_DIR) / "examples/calculix_box_girder";
const fs::path kOut = fs::path(HYDROFLEX_TEST_BINARY_DIR) / "calculix_box_girder_test_output";

TEST(CalculixBoxGirder, FirstBendingAndTorsionMatchTheBeamWithin5Percent) {
  structure::CalculixOptions options;
  options.work_directory = kOut / "ccx";
  const structure::FeModes fe = structure::run_calculix(kExample / "box_girder.inp", options);
  ASSERT_EQ(fe.num_modes(), 20U);
  const double length = 20.0, half_side = 0.5;
  double fe_bending = NAN, fe_torsion = NAN;
  for (std::size_t m = 0; m < fe.num_modes(); ++m) {
    const structure::SectionMotion tip = structure::fit_section_motion(fe, m, length, 1e-6);
    if (tip.rigid_share < 0.8) continue;  // local plate / distortion mode
    const double twist = std::abs(tip.twist) * half_side;
    const double sway_heave = std::hypot(tip.translation.y(), tip.translation.z());
    if (std::isnan(fe_bending) && sway_heave > 3 * twist)
      fe_bending = fe.frequencies_hz(static_cast<Eigen::Index>(m));
    if (std::isnan(fe_torsion) && twist > 3 * sway_heave)
      fe_torsion = fe.frequencies_hz(static_cast<Eigen::Index>(m));
  }
  ASSERT_FALSE(std::isnan(fe_bending));
  ASSERT_FALSE(std::isnan(fe_torsion));

  auto doc = io::CaseDocument::load(kExample / "beam.yaml");
  BeamInput input = read_beam_input(doc, doc.root().required_section("beam"));
  doc.root().accept("case");
  doc.root().accept("modes");
  doc.throw_if_problems();
  const structure::TimoshenkoBeam beam = build_beam(input);
  const structure::DryModes modes = structure::compute_dry_modes(beam, 12);
  const double beam_bending = modes.frequencies_hz()(modes.first_of_kind("vertical_bending"));
  const double beam_torsion = modes.frequencies_hz()(modes.first_of_kind("torsion"));
  // Issue 5 / KR §203.7: the beam and the 3-D model agree within 5 % for the first vertical bending
  // and torsion modes (thin-walled beam theory vs shells: shear lag and wall bending are the gaps).
  EXPECT_NEAR(beam_bending / fe_bending, 1.0, 0.05) << beam_bending << " Hz vs " << fe_bending << " Hz";
  EXPECT_NEAR(beam_torsion / fe_torsion, 1.0, 0.05) << beam_torsion << " Hz vs " << fe_torsion << " Hz";
  ::testing::Test::RecordProperty("fe_bending_hz", std::to_string(fe_bending));
  ::testing::Test::RecordProperty("beam_bending_hz", std::to_string(beam_bending));
  ::testing::Test::RecordProperty("fe_torsion_hz", std::to_string(fe_torsion));
  ::testing::Test::RecordProperty("beam_torsion_hz", std::to_string(beam_torsion));
  std::cout << "bending: ccx " << fe_bending << " Hz, beam " << beam_bending << " Hz; torsion: ccx "
            << fe_torsion << " Hz, beam " << beam_torsion << " Hz\n";
}

TEST(CalculixBoxGirder, FailingRunQuotesCalculixError) {
  fs::create_directories(kOut);
  std::ifstream in(kExample / "box_girder.inp");
  std::stringstream deck;
  deck << in.rdbuf();
  std::string text = deck.str();
  text.replace(text.find("CLAMPED, 1, 6"), 13, "NOSUCHSET, 1, 6");
  const fs::path bad = kOut / "bad_deck.inp";
  std::ofstream(bad) << text;
  structure::CalculixOptions options;
  options.work_directory = kOut / "ccx_bad";
  try {
    (void)structure::run_calculix(bad, options);
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("CalculiX ('ccx') failed"), std::string::npos) << message;
    EXPECT_NE(message.find("*ERROR reading *BOUNDARY: node set NOSUCHSET"), std::string::npos) << message;
  }
  options.executable = "ccx-does-not-exist";
  try {
    (void)structure::run_calculix(kExample / "box_girder.inp", options);
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("could not be started"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("(log: "), std::string::npos) << e.what();
  }
}

// ccx runs without a shell: a work directory whose name holds quotes, blanks and `;` is just a
// name. A program that does not finish is stopped at the timeout, and the error names its log.
TEST(CalculixBoxGirder, NoShellAndATimeout) {
  structure::CalculixOptions options;
  options.work_directory = kOut / "it's a dir; echo x";
  const structure::FeModes fe = structure::run_calculix(kExample / "box_girder.inp", options);
  EXPECT_EQ(fe.num_modes(), 20U);
  const fs::path slow = kOut / "slow_ccx.sh";
  std::ofstream(slow) << "#!/bin/sh\nsleep 30\n";
  fs::permissions(slow, fs::perms::owner_all);
  options.executable = slow.string();
  options.timeout_s = 0.5;
  try {
    (void)structure::run_calculix(kExample / "box_girder.inp", options);
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("did not finish within 0.5 s"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("ccx.log"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hydroflex::cases
