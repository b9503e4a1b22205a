#include "hydroflex/io/vtk_series_writer.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "hydroflex/core/error.hpp"

namespace hydroflex::io {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto pos = text.find(what); pos != std::string::npos; pos = text.find(what, pos + 1)) ++n;
  return n;
}

fs::path fresh_dir(const std::string& name) {
  const auto dir = fs::temp_directory_path() / "hydroflex_vtk_series_test" / name;
  fs::remove_all(dir);
  return dir;
}

// A triangle and a quad sharing an edge.
const VtkPoints kPoints{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {2, 0.5, 0}};
const VtkCells kPolygons{{0, 1, 2, 3}, {1, 4, 2}};

TEST(VtkSeriesWriter, WritesOneVtuPerSnapshotAndAPvdListingThemWithTheirTimes) {
  const auto dir = fresh_dir("series");
  VtkSeriesWriter series(dir / "free_surface.pvd", kPoints, kPolygons);
  EXPECT_TRUE(fs::exists(dir / "free_surface.pvd"));  // valid (empty) from the start
  EXPECT_EQ(count(read_text(dir / "free_surface.pvd"), "<DataSet"), 0U);
  series.write(0.0, {{"elevation", {0.25, -0.5}}});
  series.write(0.5, {{"elevation", {1.0, 2.0}}, {"velocity", {1, 2, 3, 4, 5, 6}, 3}});
  series.write(1.25, {{"elevation", {3.0, 4.0}}});
  EXPECT_EQ(series.size(), 3U);

  const std::string pvd = read_text(dir / "free_surface.pvd");
  EXPECT_NE(pvd.find("type=\"Collection\""), std::string::npos) << pvd;
  EXPECT_EQ(count(pvd, "<DataSet"), 3U) << pvd;
  EXPECT_NE(pvd.find("timestep=\"0\" group=\"\" part=\"0\" file=\"free_surface_000000.vtu\""),
            std::string::npos)
      << pvd;
  EXPECT_NE(pvd.find("timestep=\"0.5\" group=\"\" part=\"0\" file=\"free_surface_000001.vtu\""),
            std::string::npos)
      << pvd;
  EXPECT_NE(pvd.find("timestep=\"1.25\" group=\"\" part=\"0\" file=\"free_surface_000002.vtu\""),
            std::string::npos)
      << pvd;
  EXPECT_NE(pvd.find("</Collection>\n</VTKFile>"), std::string::npos) << pvd;
  for (const auto& entry : fs::directory_iterator(dir)) {
    EXPECT_NE(entry.path().extension(), ".part") << entry.path();  // every rename done
  }

  const std::string vtu = read_text(dir / "free_surface_000001.vtu");
  EXPECT_NE(vtu.find("<Piece NumberOfPoints=\"5\" NumberOfCells=\"2\">"), std::string::npos) << vtu;
  EXPECT_NE(vtu.find("0 1 2 3 \n1 4 2 \n"), std::string::npos) << vtu;  // connectivity
  EXPECT_NE(vtu.find("Name=\"offsets\" format=\"ascii\">\n4\n7\n"), std::string::npos) << vtu;
  EXPECT_NE(vtu.find("Name=\"types\" format=\"ascii\">\n9\n5\n"), std::string::npos)
      << vtu;  // quad, triangle
  EXPECT_NE(vtu.find("<CellData>\n<DataArray type=\"Float64\" Name=\"elevation\" NumberOfComponents=\"1\" "
                     "format=\"ascii\">\n1\n2\n</DataArray>"),
            std::string::npos)
      << vtu;
  EXPECT_NE(vtu.find("Name=\"velocity\" NumberOfComponents=\"3\""), std::string::npos) << vtu;
  EXPECT_NE(vtu.find("</Piece>\n</UnstructuredGrid>\n</VTKFile>"), std::string::npos) << vtu;
}

// An interrupted series (the writer dropped after two snapshots, a stale .part left behind by a
// killed write) still has a .pvd that lists exactly the complete snapshots.
TEST(VtkSeriesWriter, InterruptedSeriesLeavesAValidPvdOfTheCompleteSnapshots) {
  const auto dir = fresh_dir("interrupted");
  {
    VtkSeriesWriter series(dir / "s.pvd", kPoints, kPolygons);
    series.write(0.1, {{"z", {1, 2}}});
    series.write(0.2, {{"z", {3, 4}}});
  }
  std::ofstream(dir / "s_000002.vtu.part") << "<?xml version=\"1.0\"?>\n<VTKFile";  // truncated
  const std::string pvd = read_text(dir / "s.pvd");
  EXPECT_EQ(count(pvd, "<DataSet"), 2U) << pvd;
  EXPECT_EQ(pvd.find("s_000002"), std::string::npos) << pvd;
  EXPECT_NE(pvd.find("</VTKFile>"), std::string::npos) << pvd;
}

TEST(VtkSeriesWriter, ArrayOfTheWrongLengthIsRejected) {
  const auto dir = fresh_dir("wrong_length");
  VtkSeriesWriter series(dir / "s.pvd", kPoints, kPolygons);
  EXPECT_THROW(series.write(0.0, {{"z", {1, 2, 3}}}), core::InternalError);
  EXPECT_EQ(series.size(), 0U);
  EXPECT_EQ(count(read_text(dir / "s.pvd"), "<DataSet"), 0U);
}

TEST(WriteVtu, PolylinesAndPolygonsWithMoreThanFourVertices) {
  const auto dir = fresh_dir("cells");
  fs::create_directories(dir);
  write_vtu(dir / "lines.vtu", kPoints, {{0, 1, 2}, {3, 4}}, VtkCellKind::polyline, {},
            {{"p", {1, 2, 3, 4, 5}}});
  const std::string lines = read_text(dir / "lines.vtu");
  EXPECT_NE(lines.find("Name=\"types\" format=\"ascii\">\n4\n4\n"), std::string::npos) << lines;
  EXPECT_NE(lines.find("<PointData>"), std::string::npos) << lines;
  EXPECT_EQ(lines.find("<CellData>"), std::string::npos) << lines;
  write_vtu(dir / "pentagon.vtu", kPoints, {{0, 1, 4, 2, 3}}, VtkCellKind::polygon, {});
  EXPECT_NE(read_text(dir / "pentagon.vtu").find("Name=\"types\" format=\"ascii\">\n7\n"), std::string::npos);
  EXPECT_THROW(write_vtu(dir / "bad.vtu", kPoints, {{0, 1, 9}}, VtkCellKind::polygon, {}),
               core::InternalError);
}

TEST(WriteVtu, UnwritablePathIsAnInputErrorNamingIt) {
  try {
    write_vtu("/nonexistent/dir/x.vtu", kPoints, kPolygons, VtkCellKind::polygon, {});
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.problems().front().file, "/nonexistent/dir/x.vtu");
  }
}

}  // namespace
}  // namespace hydroflex::io
