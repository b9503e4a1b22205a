#include "hydroflex/geometry/mesh_readers.hpp"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cstring>
#include <fstream>
#include <sstream>

#include "hydroflex/core/error.hpp"
#include "hydroflex/core/shared_data_skip.hpp"
#include "hydroflex/geometry/hydrostatics.hpp"

namespace hydroflex::geometry {
namespace {

const std::filesystem::path kDir =
    std::filesystem::path(HYDROFLEX_TEST_BINARY_DIR) / "mesh_readers_test_files";
const std::filesystem::path kShared = HYDROFLEX_SHARED_DIR;
const std::filesystem::path kOpenFoam = "/usr/share/doc/openfoam-examples/examples/resources/geometry";

std::filesystem::path write(const std::string& name, const std::string& text) {
  std::filesystem::create_directories(kDir);
  const auto path = kDir / name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// Unit cube [0,1]³ as 12 outward-oriented triangles (STL convention).
std::vector<std::array<Vec3, 3>> cube_triangles() {
  const HullMesh box = make_box(Vec3(0, 0, 0), Vec3(1, 1, 1), 1, 1, 1).reversed();  // outward
  std::vector<std::array<Vec3, 3>> tris;
  for (const Face& f : box.faces()) {
    const auto& v = box.vertices();
    tris.push_back({v[f.vertex[0]], v[f.vertex[1]], v[f.vertex[2]]});
    tris.push_back({v[f.vertex[0]], v[f.vertex[2]], v[f.vertex[3]]});
  }
  return tris;
}

std::string cube_ascii_stl() {
  std::ostringstream out;
  out.precision(17);
  out << "solid cube\n";
  for (const auto& t : cube_triangles()) {
    out << " facet normal 0 0 0\n  outer loop\n";
    for (const auto& p : t) out << "   vertex " << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
    out << "  endloop\n endfacet\n";
  }
  out << "endsolid cube\n";
  return out.str();
}

double submerged_volume(const HullMesh& mesh, double draft) {
  Placement p;
  p.draft = draft;
  return compute_hydrostatics(mesh.transformed(p.transform())).displaced_volume;
}

constexpr double kExact = 1e-12;  // flat faces: round-off only

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

TEST(MeshReaders, AsciiBinaryAndGzipStlGiveTheSameCube) {
  const auto ascii = write("cube.stl", cube_ascii_stl());
  std::string binary(80, ' ');
  const auto tris = cube_triangles();
  const auto count = static_cast<std::uint32_t>(tris.size());
  binary.append(reinterpret_cast<const char*>(&count), 4);
  for (const auto& t : tris) {
    std::array<float, 12> record{};
    for (std::size_t k = 0; k < 3; ++k)
      for (std::size_t d = 0; d < 3; ++d)
        record[3 + 3 * k + d] = static_cast<float>(t[k][static_cast<Eigen::Index>(d)]);
    binary.append(reinterpret_cast<const char*>(record.data()), 48);
    binary.append(2, '\0');
  }
  const auto bin = write("cube_binary.stl", binary);
  // gzip with zlib's gz* API.
  const auto gz = kDir / "cube.stl.gz";
  gzFile out = gzopen(gz.c_str(), "wb");
  const std::string text = cube_ascii_stl();
  gzwrite(out, text.data(), static_cast<unsigned>(text.size()));
  gzclose(out);
  for (const auto& path : {ascii, bin, gz}) {
    const HullMesh m = read_stl(path);
    EXPECT_EQ(m.num_panels(), 12U) << path;
    EXPECT_EQ(m.num_vertices(), 8U) << path;  // corners merged
    EXPECT_EQ(m.check().num_open_edges, 0U) << path;
    EXPECT_NEAR(submerged_volume(m, 0.5), 0.5, kExact) << path;  // normals turned into the hull
  }
  EXPECT_EQ(infer_hull_format(gz), HullFormat::stl);
}

TEST(MeshReaders, GdfHalfHullWithTriangleAsRepeatedVertex) {
  // Half box [0,2]×[0,0.5]×[−1,0] (ISY = 1): bottom, two ends, the outer side; one panel written
  // as two GDF "triangles" with a repeated vertex.
  const std::string gdf =
      "half box\n1.0 9.81\n0 1\n5\n"
      "0 0 -1  2 0 -1  2 0.5 -1  0 0.5 -1\n"    // bottom
      "0 0.5 -1  2 0.5 -1  2 0.5 0  0 0.5 0\n"  // side y = 0.5
      "0 0 -1  0 0.5 -1  0 0.5 0  0 0 0\n"      // end x = 0
      "2 0 -1  2 0 0  2 0.5 0  2 0.5 0\n"       // end x = 2, first triangle
      "2 0 -1  2 0.5 0  2 0.5 -1  2 0.5 -1\n";  // end x = 2, second triangle
  const HullMesh m = read_gdf(write("half_box.gdf", gdf));
  EXPECT_EQ(m.symmetry(), Symmetry::port_starboard);
  EXPECT_EQ(m.num_panels(), 5U);
  EXPECT_EQ(m.faces()[3].size(), 3U);
  EXPECT_NEAR(compute_hydrostatics(m).displaced_volume, 2.0 * 1.0 * 1.0, kExact);
}

TEST(MeshReaders, HstAndVtkOfTheIssc6750Teu) {
  HYDROFLEX_SKIP_WITHOUT_SHARED_FILE("hulls/issc2021_6750teu/surface_mesh_mode_scale.hst");
  const HullMesh hst = read_hst(kShared / "hulls/issc2021_6750teu/surface_mesh_mode_scale.hst");
  EXPECT_EQ(hst.num_panels(), 7410U);                   // NUMPANEL/NUMFPONT: panels 1–7410
  EXPECT_EQ(hst.num_vertices(), 7643U);                 // references.md §2.6: 7 643 nodes
  EXPECT_EQ(hst.symmetry(), Symmetry::port_starboard);  // SYMMETRY_BODY 1 1
  const HullMesh vtk = read_vtk(kShared / "hulls/issc2021_6750teu/surface_mesh_model_scale.vtk");
  EXPECT_EQ(vtk.num_panels(), 7410U);
  EXPECT_EQ(vtk.num_vertices(), 7643U);  // the 7 163 unused, uninitialised points are dropped
  const MeshCheck c = hst.check();
  EXPECT_EQ(c.num_non_manifold_edges, 0U);
  EXPECT_EQ(c.num_inconsistent_edges, 0U);
}

TEST(MeshReaders, VtkPolydataSmallFile) {
  const std::string vtk =
      "# vtk DataFile Version 3.0\nsquare pyramid\nASCII\nDATASET POLYDATA\nPOINTS 5 float\n"
      "0 0 -1\n1 0 -1\n1 1 -1\n0 1 -1\n0.5 0.5 0\nPOLYGONS 5 21\n4 0 3 2 1\n3 0 1 4\n3 1 2 4\n3 2 3 4\n3 3 0 "
      "4\n";
  const HullMesh m = read_vtk(write("pyramid.vtk", vtk));
  EXPECT_EQ(m.num_panels(), 5U);
  // Pyramid of base 1 and height 1, apex on z = 0: volume 1/3.
  EXPECT_NEAR(compute_hydrostatics(m).displaced_volume, 1.0 / 3.0, kExact);
}

TEST(MeshReaders, DtcStl) {
  const HullMesh dtc = read_stl(kOpenFoam / "DTC-scaled.stl.gz");
  EXPECT_EQ(dtc.num_panels(), 116062U);  // references.md §7
  const BoundingBox box = dtc.bounding_box();
  // references.md §7: x from about −0.114 to 6.162 m, |y| ≤ 0.4293 m, z from 0 to 0.5723 m.
  EXPECT_NEAR(box.min.x(), -0.114, 5e-4);
  EXPECT_NEAR(box.max.x(), 6.162, 5e-4);
  EXPECT_NEAR(box.max.y(), 0.4293, 5e-5);
  EXPECT_NEAR(box.max.z(), 0.5723, 5e-5);
  const MeshCheck c = dtc.check();
  EXPECT_EQ(c.num_open_edges, 0U);
  EXPECT_EQ(c.num_non_manifold_edges, 0U);
}

TEST(MeshReaders, OffsetsTableOrdersStationsAndPoints) {
  const std::string csv =
      "# box-like offsets\nsection,x,y,z\n"
      "1,0.0,0.5,1.0\n1,0.0,0.5,0.0\n1,0.0,0.0,0.0\n"
      "2,2.0,0.5,1.0\n2,2.0,0.5,0.0\n2,2.0,0.0,0.0\n";
  const OffsetsTable t = read_offsets(write("offsets.csv", csv));
  ASSERT_EQ(t.stations.size(), 2U);
  EXPECT_EQ(t.stations[0].points.front().y(), 0.0);  // keel first
  const HullMesh m = mesh_from_offsets(t, {12, true});
  EXPECT_EQ(m.symmetry(), Symmetry::port_starboard);
  // Box 2 × 1 × 1 with end caps, immersed to 0.5.
  EXPECT_NEAR(submerged_volume(m, 0.5), 2.0 * 1.0 * 0.5, 1e-12);
  Placement p;
  p.draft = 0.5;
  EXPECT_NEAR(compute_hydrostatics(m.transformed(p.transform())).wetted_area,
              2.0 + 2.0 * 2.0 * 0.5 + 2.0 * 1.0 * 0.5, 1e-12);
}

TEST(MeshReaders, MissingFileUnknownFormatAndMalformedLinesNameFileAndLine) {
  EXPECT_NE(message_of([] { (void)read_stl(kDir / "nope.stl"); }).find("nope.stl: hull file not found"),
            std::string::npos);
  EXPECT_NE(
      message_of([] { (void)infer_hull_format("hull.obj"); }).find("unknown hull format of extension '.obj'"),
      std::string::npos);
  const auto bad_stl = write("bad.stl", "solid x\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 zero\n");
  EXPECT_NE(message_of([&] {
              (void)read_stl(bad_stl);
            }).find("bad.stl:4: expected a number for vertex z, found 'zero'"),
            std::string::npos)
      << message_of([&] { (void)read_stl(bad_stl); });
  const auto quad_stl = write("quad.stl",
                              "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
                              "vertex 1 1 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid\n");
  EXPECT_NE(
      message_of([&] { (void)read_stl(quad_stl); }).find("quad.stl:8: a facet needs 3 vertices, found 4"),
      std::string::npos);
  const auto bad_hst = write("bad.hst", "COORDINATES\n1 0 0 0\n2 1 0 0\n3 1 1\nENDCOORDINATES\n");
  EXPECT_NE(message_of([&] { (void)read_hst(bad_hst); }).find("bad.hst:4: expected 'id x y z'"),
            std::string::npos);
  const auto ref_hst = write(
      "ref.hst", "COORDINATES\n1 0 0 0\n2 1 0 0\n3 1 1 0\nENDCOORDINATES\nPANEL TYPE 0\n1 2 9\nENDPANEL\n");
  EXPECT_NE(message_of([&] { (void)read_hst(ref_hst); }).find("ref.hst:7: panel refers to node 9"),
            std::string::npos);
  const auto short_gdf = write("short.gdf", "x\n1 9.81\n0 0\n2\n0 0 0 1 0 0 1 1 0 0 1 0\n");
  EXPECT_NE(message_of([&] { (void)read_gdf(short_gdf); }).find("expected 2 panels of 4 vertices"),
            std::string::npos);
  const auto bad_csv = write("bad.csv", "section,x,y,z\n1,0,0.5,1\n1,0,0.5\n");
  EXPECT_NE(message_of([&] { (void)read_offsets(bad_csv); }).find("bad.csv:3: expected 4 values"),
            std::string::npos);
  const auto neg_csv = write("neg.csv", "1,0,-0.5,1\n");
  EXPECT_NE(message_of([&] { (void)read_offsets(neg_csv); }).find("neg.csv:1: half-breadth must be"),
            std::string::npos);
  const auto bad_vtk = write("bad.vtk", "# vtk DataFile Version 3.0\nx\nBINARY\n");
  EXPECT_NE(message_of([&] { (void)read_vtk(bad_vtk); }).find("bad.vtk:3: only ASCII"), std::string::npos);
  const auto corrupt_gz = write("corrupt.stl.gz", std::string("\x1f\x8b\x08\x00garbage", 11));
  EXPECT_NE(message_of([&] { (void)read_stl(corrupt_gz); }).find("gzip"), std::string::npos);
  const auto empty = write("empty.stl", "");
  EXPECT_NE(message_of([&] { (void)read_stl(empty); }).find("not an STL file"), std::string::npos);
}

}  // namespace
}  // namespace hydroflex::geometry
