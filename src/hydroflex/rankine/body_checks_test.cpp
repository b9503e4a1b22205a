// Bad body meshes for the mean-position problem (issue 6, "bad input"): panels that cross the free
// surface and inverted normals are input errors whose message names the key (`body`), the panel
// and the offending value, both from validate_body_panels and end to end from compute_radiation.
// The built-in hemisphere of `case: radiation` cannot produce them, so they are tested here.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "hydroflex/core/error.hpp"
#include "hydroflex/rankine/hemisphere_mesh.hpp"
#include "hydroflex/rankine/radiation_solver.hpp"

namespace hydroflex::rankine {
namespace {

std::vector<Panel> quarter_hemisphere() {
  return hemisphere_panels(HemisphereMeshOptions{1.0, 16, 4, false, MeshPart::quarter});
}

/// The same panels lifted by dz (every vertex).
std::vector<Panel> lifted(const std::vector<Panel>& panels, double dz) {
  std::vector<Panel> out;
  for (const auto& p : panels) {
    std::vector<Vec3> v;
    for (int k = 0; k < p.num_vertices; ++k)
      v.push_back(p.vertices[static_cast<std::size_t>(k)] + Vec3(0, 0, dz));
    out.push_back(Panel::from_vertices(v));
  }
  return out;
}

/// The same panels with their vertex order reversed (normals out of the body, into the fluid).
std::vector<Panel> inverted(const std::vector<Panel>& panels) {
  std::vector<Panel> out;
  for (const auto& p : panels) {
    std::vector<Vec3> v;
    for (int k = p.num_vertices - 1; k >= 0; --k) v.push_back(p.vertices[static_cast<std::size_t>(k)]);
    out.push_back(Panel::from_vertices(v));
  }
  return out;
}

/// The first problem of the InputError thrown by `f` ("" when none is thrown).
template <class F>
core::InputProblem first_problem(F&& f) {
  try {
    f();
  } catch (const core::InputError& e) {
    return e.problems().front();
  }
  return {};
}

TEST(BodyChecks, CorrectHemispherePasses) {
  EXPECT_NO_THROW(validate_body_panels(quarter_hemisphere(), 4.0));
  // The 16 × 4 mesh is an inscribed polyhedron: its volume is 6 % below the hemisphere's ⅔πa³.
  EXPECT_NEAR(submerged_volume(quarter_hemisphere(), 4.0) / (2.0 / 3.0 * core::kPi), 0.94, 0.01);
}

TEST(BodyChecks, PanelCrossingTheFreeSurfaceNamesThePanelAndItsHighestVertex) {
  const auto p = first_problem([] { validate_body_panels(lifted(quarter_hemisphere(), 0.05), 4.0); });
  EXPECT_EQ(p.key_path, "body");
  EXPECT_NE(p.message.find("crosses the free surface"), std::string::npos) << p.message;
  EXPECT_NE(p.message.find("z = 0.050000 m"), std::string::npos) << p.message;  // the waterline vertices
  EXPECT_NE(p.message.find("panel "), std::string::npos) << p.message;
  // A closed sphere (upper half above z = 0) is the same error.
  const auto sphere = hemisphere_panels(HemisphereMeshOptions{1.0, 16, 4, true, MeshPart::quarter});
  const auto q = first_problem([&] { validate_body_panels(sphere, 4.0); });
  EXPECT_NE(q.message.find("crosses the free surface"), std::string::npos) << q.message;
  // The first offending panel is the first quarter ring above the equator (polar step 22.5°),
  // its highest vertex at z = a sin 22.5° = 0.382683 m.
  EXPECT_NE(q.message.find("panel 16 crosses"), std::string::npos) << q.message;
  EXPECT_NE(q.message.find("z = 0.382683 m"), std::string::npos) << q.message;
}

TEST(BodyChecks, InvertedNormalsNameTheNegativeVolume) {
  const auto p = first_problem([] { validate_body_panels(inverted(quarter_hemisphere()), 4.0); });
  EXPECT_EQ(p.key_path, "body");
  EXPECT_NE(p.message.find("inverted normals"), std::string::npos) << p.message;
  const std::string volume = std::to_string(-submerged_volume(quarter_hemisphere(), 4.0));  // "-1.963298"
  EXPECT_NE(p.message.find("enclosed volume is " + volume + " m3"), std::string::npos) << p.message;
}

// compute_radiation checks the body before any assembly: the same messages reach the caller.
TEST(BodyChecks, RadiationSolverRejectsBadBodiesBeforeAssembly) {
  const auto fs = polar_free_surface_panels(PolarFreeSurfaceOptions{1.0, 5.0, 16, 1.0, MeshPart::quarter});
  RadiationOptions options;
  options.dofs = {RigidDof::heave};
  options.frequencies = {1.0};
  options.duration = 1.0;
  options.time_step = 0.05;
  const auto crossing =
      first_problem([&] { (void)compute_radiation(lifted(quarter_hemisphere(), 0.05), fs, options); });
  EXPECT_EQ(crossing.key_path, "body");
  EXPECT_NE(crossing.message.find("crosses the free surface"), std::string::npos) << crossing.message;
  const auto inverted_normals =
      first_problem([&] { (void)compute_radiation(inverted(quarter_hemisphere()), fs, options); });
  EXPECT_EQ(inverted_normals.key_path, "body");
  EXPECT_NE(inverted_normals.message.find("inverted normals"), std::string::npos) << inverted_normals.message;
}

}  // namespace
}  // namespace hydroflex::rankine
