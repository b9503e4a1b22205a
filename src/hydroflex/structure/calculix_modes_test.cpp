// Reading CalculiX .frd and CSV mode files, and mapping modes onto points.
#include "hydroflex/structure/calculix_modes.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "hydroflex/core/error.hpp"

namespace hydroflex::structure {
namespace {

namespace fs = std::filesystem;

/// A unit square shell (4 nodes, one S4) with two modes, written as CalculiX 2.20 does.
const char* const kSquareFrd =
    "    1C\n"
    "    2C                             4                                     1\n"
    " -1         1 0.00000E+00 0.00000E+00 0.00000E+00\n"
    " -1         2 1.00000E+00 0.00000E+00 0.00000E+00\n"
    " -1         3 1.00000E+00 1.00000E+00 0.00000E+00\n"
    " -1         4 0.00000E+00 1.00000E+00 0.00000E+00\n"
    " -3\n"
    "    3C                             1                                     1\n"
    " -1         1    9    0    1\n"
    " -2         1         2         3         4\n"
    " -3\n"
    "    1PSTEP                         1           1           1\n"
    "  100CL  101 2.500000000           4                     2    1MODAL      1\n"
    " -4  DISP        4    1\n"
    " -5  D1          1    2    1    0\n"
    " -5  D2          1    2    2    0\n"
    " -5  D3          1    2    3    0\n"
    " -5  ALL         1    2    0    0    1ALL\n"
    " -1         1 0.00000E+00 0.00000E+00 1.00000E+00\n"
    " -1         2 0.00000E+00 0.00000E+00 2.00000E+00\n"
    " -1         3 0.00000E+00 0.00000E+00 3.00000E+00\n"
    " -1         4 0.00000E+00 0.00000E+00 4.00000E+00\n"
    " -3\n"
    "  100CL  102 7.000000000           4                     2    2MODAL      1\n"
    " -4  DISP        4    1\n"
    " -5  D1          1    2    1    0\n"
    " -1         1 1.00000E+00-1.00000E+00 0.00000E+00\n"
    " -1         2 1.00000E+00-1.00000E+00 0.00000E+00\n"
    " -1         3 1.00000E+00-1.00000E+00 0.00000E+00\n"
    " -1         4 1.00000E+00-1.00000E+00 0.00000E+00\n"
    " -3\n"
    " 9999\n";

fs::path write_file(const std::string& name, const std::string& text) {
  const fs::path path = fs::path(HYDROFLEX_TEST_BINARY_DIR) / name;
  std::ofstream(path) << text;
  return path;
}

TEST(CalculixModes, ReadsNodesElementsFrequenciesAndShapesFromFrd) {
  const FeModes modes = read_frd(write_file("square.frd", kSquareFrd));
  ASSERT_EQ(modes.num_nodes(), 4U);
  ASSERT_EQ(modes.num_modes(), 2U);
  ASSERT_EQ(modes.elements.size(), 1U);
  EXPECT_DOUBLE_EQ(modes.frequencies_hz(0), 2.5);
  EXPECT_DOUBLE_EQ(modes.frequencies_hz(1), 7.0);
  EXPECT_DOUBLE_EQ(modes.node_coordinates(2, 1), 1.0);
  EXPECT_DOUBLE_EQ(modes.shapes[0](3, 2), 4.0);
  EXPECT_DOUBLE_EQ(modes.shapes[1](0, 1), -1.0);  // fields that touch ("1.0E+00-1.0E+00")
}

TEST(CalculixModes, InterpolatesLinearlyOnTheSurface) {
  const FeModes modes = read_frd(write_file("square.frd", kSquareFrd));
  const ModeInterpolator interpolate(modes);
  // At a node: the nodal value. Inside the triangle of nodes 1, 2, 3 the nodal w (1, 2, 3) is the
  // linear field w = 1 + x + y, reproduced exactly; in the triangle 1, 3, 4 it is w = 1 + 3y − x.
  EXPECT_NEAR(interpolate.at(core::Vec3(1.0, 0.0, 0.0))(2, 0), 2.0, 1e-12);
  EXPECT_NEAR(interpolate.at(core::Vec3(0.75, 0.25, 0.0))(2, 0), 1.0 + 0.75 + 0.25, 1e-12);
  EXPECT_NEAR(interpolate.at(core::Vec3(0.25, 0.75, 0.0))(2, 0), 1.0 + 3 * 0.75 - 0.25, 1e-12);
  // A point off the surface maps to its projection.
  EXPECT_NEAR(interpolate.at(core::Vec3(0.75, 0.25, 0.3))(2, 0), 2.0, 1e-12);
  EXPECT_NEAR(interpolate.at(core::Vec3(0.5, 0.5, 0.0))(0, 1), 1.0, 1e-12);
}

TEST(CalculixModes, MalformedFrdNamesFileAndLine) {
  std::string truncated = kSquareFrd;
  truncated = truncated.substr(0, truncated.find(" -3\n  100CL  102"));
  const fs::path path = write_file("truncated.frd", truncated);
  try {
    (void)read_frd(path);
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("truncated.frd:22"), std::string::npos) << message;
    EXPECT_NE(message.find("malformed CalculiX .frd file: DISP block not closed by -3"), std::string::npos)
        << message;
  }
  EXPECT_THROW((void)read_frd(write_file("empty.frd", "    1C\n 9999\n")), core::InputError);
  EXPECT_THROW((void)read_frd(fs::path(HYDROFLEX_TEST_BINARY_DIR) / "missing.frd"), core::InputError);
}

// Regression cases of the reader audit (issue #11): each used to escape as std::invalid_argument /
// std::out_of_range ("internal error") or to convert a non-integer to an index.
TEST(CalculixModes, MalformedNumbersAreInputErrors) {
  std::string bad_element = kSquareFrd;
  bad_element.replace(bad_element.find(" -2         1         2"), 23, " -2         1       abc");
  try {
    (void)read_frd(write_file("bad_element.frd", bad_element));
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("expected a node number in an element record, found 'abc'"),
              std::string::npos)
        << e.what();
  }
  std::string huge_node = kSquareFrd;
  huge_node.replace(huge_node.find(" -2         1         2"), 23, " -2         1 99999999999999999999");
  EXPECT_THROW((void)read_frd(write_file("huge_node.frd", huge_node)), core::InputError);
  std::string twice = kSquareFrd;
  twice.replace(twice.find(" -1         2 1.0"), 14, " -1         1 ");
  try {
    (void)read_frd(write_file("twice.frd", twice));
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("node 1 defined twice"), std::string::npos) << e.what();
  }
  for (const char* cell : {"1e999", "nan", "2.5", "x"}) {
    const std::string text =
        std::string("mode,frequency_hz,node,x,y,z,ux,uy,uz\n") + cell + ",1.5,10,0,0,0,0,0,1\n";
    EXPECT_THROW((void)read_modes_csv(write_file("bad_cell.csv", text)), core::InputError) << cell;
  }
  EXPECT_THROW((void)read_frd("/dev/zero"), core::InputError);
}

TEST(CalculixModes, ReadsTheDocumentedCsvFormat) {
  const fs::path path = write_file("modes.csv",
                                   "# two nodes, two modes\n"
                                   "mode,frequency_hz,node,x,y,z,ux,uy,uz\n"
                                   "1,1.5,10,0,0,0,0,0,1\n"
                                   "1,1.5,11,1,0,0,0,0,-1\n"
                                   "2,4.0,10,0,0,0,1,0,0\n"
                                   "2,4.0,11,1,0,0,1,0,0\n");
  const FeModes modes = read_modes_csv(path);
  ASSERT_EQ(modes.num_modes(), 2U);
  EXPECT_DOUBLE_EQ(modes.frequencies_hz(1), 4.0);
  EXPECT_DOUBLE_EQ(modes.shapes[0](1, 2), -1.0);
  EXPECT_EQ(modes.node_ids[1], 11);
  const fs::path bad =
      write_file("bad_modes.csv", "mode,frequency_hz,node,x,y,z,ux,uy,uz\n1,1.5,10,0,0,0,0,0\n");
  try {
    (void)read_modes_csv(bad);
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad_modes.csv:2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("expected 9 columns, found 8"), std::string::npos) << e.what();
  }
}

TEST(CalculixModes, SectionFitSeparatesRigidTwistFromLocalMotion) {
  FeModes modes;
  modes.node_ids = {1, 2, 3, 4};
  modes.node_coordinates.resize(4, 3);
  modes.node_coordinates << 0, 1, 0, 0, 0, 1, 0, -1, 0, 0, 0, -1;
  // Mode 0: rigid twist 0.1 rad about x; mode 1: a breathing (radial) pattern.
  core::MatrixX twist(4, 3), breathing(4, 3);
  twist << 0, 0, 0.1, 0, -0.1, 0, 0, 0, -0.1, 0, 0.1, 0;
  breathing << 0, 1, 0, 0, 0, 1, 0, -1, 0, 0, 0, -1;
  modes.shapes = {twist, breathing};
  modes.frequencies_hz = core::VectorX::Ones(2);
  const SectionMotion rigid = fit_section_motion(modes, 0, 0.0, 0.1);
  EXPECT_NEAR(rigid.twist, 0.1, 1e-14);
  EXPECT_NEAR(rigid.rigid_share, 1.0, 1e-12);
  EXPECT_NEAR(fit_section_motion(modes, 1, 0.0, 0.1).rigid_share, 0.0, 1e-12);
}

}  // namespace
}  // namespace hydroflex::structure
