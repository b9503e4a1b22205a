// The flow operator cache (flow_operator_cache.hpp): a memory problem read from the cache gives
// the solves of one assembled and factorised here bit for bit; another mesh is a miss; a damaged
// file is refused, recomputed and rewritten; and a ship flow at speed read from the cache steps
// as the one that wrote it, bit for bit, with the growth probe's result read back.
#include "hydroflex/rankine/flow_operator_cache.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "hydroflex/core/scratch_folder_fixture.hpp"
#include "hydroflex/rankine/basis_flow.hpp"
#include "hydroflex/rankine/free_surface_marcher.hpp"
#include "hydroflex/rankine/half_hemisphere_fixture.hpp"
#include "hydroflex/rankine/radiation_solver.hpp"
#include "hydroflex/rankine/ship_flow.hpp"

namespace hydroflex::rankine {
namespace {

namespace fs = std::filesystem;

/// A fresh folder in this process's scratch folder (removed when the test program ends).
fs::path scratch_directory(const std::string& name) {
  const fs::path dir = core::scratch_folder("hydroflex_flow_cache_test") / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

/// The floating hemisphere a = 1 m as a half body with a coarse polar free surface.
HalfBody half_hemisphere() { return rankine::half_hemisphere(16, 4, 6.0); }

const Symmetry kHalf{Parity::none, Parity::even, Parity::none};

BoundaryProblemOptions memory_options(const HalfBody& hull, const fs::path& directory) {
  BoundaryProblemOptions o;
  o.body_normal_data = false;
  o.cache_directory = directory;
  o.body_normal_patterns = MatrixX::Zero(static_cast<Eigen::Index>(hull.body.size()), 2);
  for (Eigen::Index i = 0; i < o.body_normal_patterns.rows(); ++i) {
    o.body_normal_patterns(i, 0) = hull.body[static_cast<std::size_t>(i)].normal.z();
    o.body_normal_patterns(i, 1) = std::sin(0.3 * static_cast<double>(i));
  }
  return o;
}

int files_with(const fs::path& directory, const std::string& extension) {
  int count = 0;
  for (const auto& entry : fs::directory_iterator(directory)) count += entry.path().extension() == extension;
  return count;
}

/// The last write time of every file in `directory`, by name (a file read is not rewritten).
std::map<std::string, fs::file_time_type> last_writes(const fs::path& directory) {
  std::map<std::string, fs::file_time_type> times;
  for (const auto& entry : fs::directory_iterator(directory))
    times[entry.path().filename().string()] = entry.last_write_time();
  return times;
}

void expect_bitwise(const MatrixX& a, const MatrixX& b, const char* what) {
  ASSERT_EQ(a.rows(), b.rows()) << what;
  ASSERT_EQ(a.cols(), b.cols()) << what;
  EXPECT_TRUE((a.array() == b.array()).all()) << what << ": max difference " << (a - b).cwiseAbs().maxCoeff();
}

TEST(FlowOperatorCache, AProblemReadFromTheCacheSolvesBitForBitAsTheAssembledOne) {
  const fs::path dir = scratch_directory("same");
  const HalfBody hull = half_hemisphere();
  const BoundaryProblem written(hull.body, hull.free_surface, kHalf, memory_options(hull, dir));
  EXPECT_FALSE(written.from_cache());
  EXPECT_NE(written.cache_key(), 0U);
  const MatrixX dtn = written.dirichlet_to_neumann_matrix();
  const double radius = dirichlet_to_neumann_spectral_radius(dtn);
  written.store_in_cache(dtn, radius);
  ASSERT_EQ(files_with(dir, ".operators"), 1);

  const BoundaryProblem read(hull.body, hull.free_surface, kHalf, memory_options(hull, dir));
  ASSERT_TRUE(read.from_cache());
  EXPECT_EQ(read.cache_key(), written.cache_key());
  expect_bitwise(*read.cached_dirichlet_to_neumann(), dtn, "Dirichlet-to-Neumann matrix");
  EXPECT_EQ(read.cached_spectral_radius(), radius);
  expect_bitwise(read.dirichlet_to_neumann_matrix(), dtn, "formed again from the read LU");
  expect_bitwise(read.solve_each_pattern(), written.solve_each_pattern(), "pattern solutions");
  const VectorX weights = VectorX::LinSpaced(read.num_body(), 0.5, 1.5);
  expect_bitwise(read.adjoint_body_functional(weights), written.adjoint_body_functional(weights), "adjoint");
  const VectorX psi = VectorX::LinSpaced(read.num_free_surface(), -1.0, 2.0);
  const auto a = read.solve(VectorX(), psi);
  const auto b = written.solve(VectorX(), psi);
  expect_bitwise(a.body_potential, b.body_potential, "body potential with free-surface data");
  // Without a directory nothing is cached.
  BoundaryProblemOptions none = memory_options(hull, dir);
  none.cache_directory.clear();
  const BoundaryProblem plain(hull.body, hull.free_surface, kHalf, none);
  EXPECT_FALSE(plain.from_cache());
  EXPECT_EQ(plain.cache_key(), 0U);
  expect_bitwise(plain.dirichlet_to_neumann_matrix(), dtn, "uncached");
}

TEST(FlowOperatorCache, AnotherMeshOrIntegrationOptionIsAMiss) {
  const fs::path dir = scratch_directory("other");
  const HalfBody hull = half_hemisphere();
  const BoundaryProblem first(hull.body, hull.free_surface, kHalf, memory_options(hull, dir));
  first.store_in_cache(first.dirichlet_to_neumann_matrix(), 1.0);
  HalfBody moved = hull;
  moved.free_surface.back() = Panel::from_vertices(
      {moved.free_surface.back().vertices[0] * 1.01, moved.free_surface.back().vertices[1] * 1.01,
       moved.free_surface.back().vertices[2] * 1.01, moved.free_surface.back().vertices[3] * 1.01});
  const BoundaryProblem other_mesh(moved.body, moved.free_surface, kHalf, memory_options(moved, dir));
  EXPECT_FALSE(other_mesh.from_cache());
  EXPECT_NE(other_mesh.cache_key(), first.cache_key());
  BoundaryProblemOptions switches = memory_options(hull, dir);
  switches.integrals.gauss_distance = 5.0;
  const BoundaryProblem other_switch(hull.body, hull.free_surface, kHalf, switches);
  EXPECT_FALSE(other_switch.from_cache());
  // Other patterns (other wave frequencies) are not part of the key: they are assembled anew.
  BoundaryProblemOptions patterns = memory_options(hull, dir);
  patterns.body_normal_patterns *= 2.0;
  const BoundaryProblem other_patterns(hull.body, hull.free_surface, kHalf, patterns);
  EXPECT_TRUE(other_patterns.from_cache());
  // Exact: doubling every source term and right-hand side commutes with rounding (a power of two).
  EXPECT_EQ(other_patterns.solve_each_pattern().col(0), 2.0 * first.solve_each_pattern().col(0));
}

TEST(FlowOperatorCache, ADamagedFileIsRefusedRecomputedAndRewritten) {
  const fs::path dir = scratch_directory("damaged");
  const HalfBody hull = half_hemisphere();
  const BoundaryProblem first(hull.body, hull.free_surface, kHalf, memory_options(hull, dir));
  const MatrixX dtn = first.dirichlet_to_neumann_matrix();
  first.store_in_cache(dtn, 2.0);
  const fs::path file = flow_operator_file(dir, first.cache_key());
  ASSERT_TRUE(fs::exists(file));
  const auto size = fs::file_size(file);
  {
    std::fstream f(file, std::ios::binary | std::ios::in | std::ios::out);
    f.seekp(static_cast<std::streamoff>(size / 2));
    f.put('\x7f');
  }
  const BoundaryProblem again(hull.body, hull.free_surface, kHalf, memory_options(hull, dir));
  EXPECT_FALSE(again.from_cache());
  expect_bitwise(again.dirichlet_to_neumann_matrix(), dtn, "recomputed");
  again.store_in_cache(dtn, 2.0);
  fs::resize_file(file, fs::file_size(file) - 24);  // killed mid-write: never renamed, but say so
  const BoundaryProblem truncated(hull.body, hull.free_surface, kHalf, memory_options(hull, dir));
  EXPECT_FALSE(truncated.from_cache());
  truncated.store_in_cache(dtn, 2.0);
  const BoundaryProblem repaired(hull.body, hull.free_surface, kHalf, memory_options(hull, dir));
  EXPECT_TRUE(repaired.from_cache());
  const FlowOperatorLoad direct = load_flow_operators(
      dir, flow_operator_identity(hull.body, hull.free_surface, kHalf, memory_options(hull, dir)),
      repaired.num_body(), repaired.num_free_surface(), true);
  ASSERT_TRUE(direct.operators) << direct.reason;
  EXPECT_EQ(direct.operators->spectral_radius, 2.0);
}

WaveRunOptions options_at_speed(const HalfBody& hull, const fs::path& directory) {
  WaveRunOptions o = half_hemisphere_head_sea(0.5, hull, 4.0, 6.0);
  o.boundary.cache_directory = directory;
  return o;
}

TEST(FlowOperatorCache, AShipFlowReadFromTheCacheStepsAsTheOneThatWroteIt) {
  const fs::path dir = scratch_directory("ship");
  const HalfBody hull = half_hemisphere();
  const auto modes = rigid_body_modes({RigidDof::heave, RigidDof::pitch});
  const auto run = [&](const fs::path& directory) {
    ShipFlow flow(hull.body, hull.free_surface, modes, options_at_speed(hull, directory));
    flow.start(0);
    std::vector<VectorX> forces;
    for (int k = 0; k < 30; ++k) {
      const VectorX v = VectorX::Constant(2, 0.01 * std::sin(0.2 * k));
      auto step = flow.compute(v, 0.1 * v);
      forces.push_back(step.force);
      flow.commit(std::move(step));
    }
    return std::make_pair(forces, flow.stable_time_step());
  };
  const auto plain = run({});
  const auto writer = run(dir);
  EXPECT_EQ(files_with(dir, ".operators"), 1);
  EXPECT_EQ(files_with(dir, ".probe"), 1);
  const auto written = last_writes(dir);
  const auto reader = run(dir);
  EXPECT_EQ(last_writes(dir), written);  // read, not formed and rewritten
  EXPECT_EQ(writer.second, plain.second);
  EXPECT_EQ(reader.second, plain.second);
  for (std::size_t k = 0; k < plain.first.size(); ++k) {
    expect_bitwise(writer.first[k], plain.first[k], "writer against no cache");
    expect_bitwise(reader.first[k], plain.first[k], "reader against no cache");
  }
}

// The zero-speed impulse-response path (compute_radiation, `case: radiation` of a hull) shares the
// cache: its memory problem is written once and read by the next run, whose coefficients are the
// writer's bit for bit.
TEST(FlowOperatorCache, ZeroSpeedRadiationReadsTheCacheAndGivesTheSameCoefficients) {
  const fs::path dir = scratch_directory("radiation");
  const HalfBody hull = half_hemisphere();
  RadiationOptions options;
  options.dofs = {RigidDof::heave, RigidDof::pitch};
  options.fore_aft_symmetric = false;
  options.time_step = 0.05;
  options.duration = 3.0;
  options.frequencies = {2.0, 3.0};
  options.beach.start_radius = 4.0;
  options.beach.end_radius = 6.0;
  options.beach.strength = 2.0;
  const RadiationResult plain = compute_radiation(hull.body, hull.free_surface, options);
  options.boundary.cache_directory = dir;
  const RadiationResult writer = compute_radiation(hull.body, hull.free_surface, options);
  ASSERT_EQ(files_with(dir, ".operators"), 1);
  const auto written = last_writes(dir);
  const RadiationResult reader = compute_radiation(hull.body, hull.free_surface, options);
  EXPECT_EQ(last_writes(dir), written);
  EXPECT_EQ(reader.stable_time_step, plain.stable_time_step);
  for (std::size_t w = 0; w < plain.added_mass.size(); ++w) {
    expect_bitwise(writer.added_mass[w], plain.added_mass[w], "writer's added mass");
    expect_bitwise(reader.added_mass[w], plain.added_mass[w], "reader's added mass");
    expect_bitwise(reader.damping[w], plain.damping[w], "reader's damping");
  }
}

}  // namespace
}  // namespace hydroflex::rankine
