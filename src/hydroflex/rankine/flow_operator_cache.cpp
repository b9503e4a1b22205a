#include "hydroflex/rankine/flow_operator_cache.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstring>

#include "hydroflex/core/cache_file.hpp"

namespace hydroflex::rankine {

namespace {

constexpr core::CacheMagic kOperatorMagic = {'H', 'F', 'X', 'R', 'K', 'L', 'U', 'D'};
constexpr core::CacheMagic kProbeMagic = {'H', 'F', 'X', 'R', 'K', 'P', 'R', 'B'};

class IdentityWords {
 public:
  void add(std::uint64_t word) { words_.push_back(word); }
  void add(int value) { add(static_cast<std::uint64_t>(static_cast<std::int64_t>(value))); }
  void add(double value) {
    std::uint64_t word = 0;
    std::memcpy(&word, &value, sizeof(word));
    add(word);
  }
  void add(const Vec3& v) {
    add(v.x());
    add(v.y());
    add(v.z());
  }
  void add(const std::optional<GridTopology>& grid) {
    add(grid ? 1 : 0);
    if (!grid) return;
    add(grid->rows);
    add(grid->cols);
    for (const GridEdge e : {grid->first_row, grid->last_row, grid->first_col, grid->last_col})
      add(static_cast<int>(e));
  }
  void add(const std::vector<Panel>& panels) {
    add(static_cast<std::uint64_t>(panels.size()));
    for (const Panel& p : panels) {
      add(p.num_vertices);
      for (int v = 0; v < p.num_vertices && v < 4; ++v) add(p.vertices[static_cast<std::size_t>(v)]);
      add(p.centroid);
      add(p.normal);
      add(p.area);
      add(p.diameter);
    }
  }
  [[nodiscard]] std::vector<std::uint64_t> take() { return std::move(words_); }

 private:
  std::vector<std::uint64_t> words_;
};

}  // namespace

std::vector<std::uint64_t> flow_operator_identity(const std::vector<Panel>& body,
                                                  const std::vector<Panel>& free_surface,
                                                  const Symmetry& symmetry,
                                                  const BoundaryProblemOptions& options) {
  IdentityWords w;
  w.add(kFlowOperatorCacheVersion);
  for (const Parity p : {symmetry.x_plane, symmetry.y_plane, symmetry.z_plane}) w.add(static_cast<int>(p));
  w.add(options.integrals.gauss_distance);
  w.add(options.integrals.monopole_distance);
  w.add(static_cast<int>(options.basis));
  w.add(options.body_grid);
  w.add(options.free_surface_grid);
  w.add(static_cast<std::uint64_t>(options.dirichlet_to_neumann_block));
  w.add(options.store_free_surface_dipole ? 1 : 0);
  w.add(body);
  w.add(free_surface);
  return w.take();
}

std::uint64_t flow_operator_key(const std::vector<std::uint64_t>& identity) {
  core::Fnv1a hash;
  hash.add_words(identity.data(), identity.size());
  return hash.value();
}

std::filesystem::path flow_operator_file(const std::filesystem::path& directory, std::uint64_t key) {
  return directory / fmt::format("rankine_{:016x}.operators", key);
}

FlowOperatorLoad load_flow_operators(const std::filesystem::path& directory,
                                     const std::vector<std::uint64_t>& identity, Eigen::Index num_body,
                                     Eigen::Index num_free_surface, bool with_dipole) {
  FlowOperatorLoad result;
  const std::uint64_t key = flow_operator_key(identity);
  core::CacheFileReader in(flow_operator_file(directory, key), kOperatorMagic);
  in.expect_words(&key, 1, "stored under another key");
  const auto fail = [&](const core::CacheFileReader& reader) {
    result.reason = reader.reason();
    result.bad_file = reader.exists();
    return result;
  };
  if (!in.ok()) return fail(in);
  in.expect_words(identity.data(), identity.size(),
                  "written for another mesh, symmetry, integration option or cache version");
  const Eigen::Index n = num_body + num_free_surface;
  FlowOperators ops;
  ops.lu_factors.resize(n, n);
  in.get_doubles(ops.lu_factors.data(), static_cast<std::size_t>(n * n));
  std::vector<double> pivots(static_cast<std::size_t>(n));
  in.get_doubles(pivots.data(), pivots.size());
  if (with_dipole) {
    ops.body_fs_dipole.resize(num_body, num_free_surface);
    in.get_doubles(ops.body_fs_dipole.data(), static_cast<std::size_t>(num_body * num_free_surface));
  }
  auto dtn = std::make_shared<MatrixX>(num_free_surface, num_free_surface);
  in.get_doubles(dtn->data(), static_cast<std::size_t>(num_free_surface * num_free_surface));
  ops.spectral_radius = in.get_double();
  if (!in.finish()) return fail(in);
  // File data that becomes an index: each pivot a whole row number 1 … N.
  ops.pivots.resize(pivots.size());
  for (std::size_t i = 0; i < pivots.size(); ++i) {
    const double p = pivots[i];
    if (!(p >= 1.0 && p <= static_cast<double>(n)) || p != static_cast<double>(static_cast<int>(p))) {
      result.reason =
          fmt::format("{}: pivot {} out of range", flow_operator_file(directory, key).string(), i);
      result.bad_file = true;
      return result;
    }
    ops.pivots[i] = static_cast<int>(p);
  }
  if (!(ops.spectral_radius >= 0.0) || !std::isfinite(ops.spectral_radius)) {
    result.reason = fmt::format("{}: spectral radius {} invalid", flow_operator_file(directory, key).string(),
                                ops.spectral_radius);
    result.bad_file = true;
    return result;
  }
  ops.dirichlet_to_neumann = std::move(dtn);
  result.operators = std::move(ops);
  return result;
}

bool store_flow_operators(const std::filesystem::path& directory, const std::vector<std::uint64_t>& identity,
                          const MatrixX& lu_factors, const std::vector<int>& pivots,
                          const MatrixX& body_fs_dipole, const MatrixX& dirichlet_to_neumann,
                          double spectral_radius) {
  const std::uint64_t key = flow_operator_key(identity);
  core::CacheFileWriter out(flow_operator_file(directory, key), kOperatorMagic, "rankine flow operator");
  out.put(key);
  out.put_words(identity.data(), identity.size());
  out.put_doubles(lu_factors.data(), static_cast<std::size_t>(lu_factors.size()));
  std::vector<double> pivot_values(pivots.begin(), pivots.end());
  out.put_doubles(pivot_values.data(), pivot_values.size());
  if (body_fs_dipole.size() > 0)
    out.put_doubles(body_fs_dipole.data(), static_cast<std::size_t>(body_fs_dipole.size()));
  out.put_doubles(dirichlet_to_neumann.data(), static_cast<std::size_t>(dirichlet_to_neumann.size()));
  out.put(spectral_radius);
  return out.commit();
}

std::optional<FreeSurfaceGrowth> load_growth_probe(const std::filesystem::path& directory, std::uint64_t key,
                                                   Eigen::Index num_free_surface) {
  core::CacheFileReader in(directory / fmt::format("rankine_{:016x}.probe", key), kProbeMagic);
  in.expect_words(&key, 1, "stored under another key");
  FreeSurfaceGrowth growth;
  growth.rate = in.get_double();
  const double panel = in.get_double();
  growth.window = in.get_double();
  if (!in.finish()) return std::nullopt;
  // File data that becomes an index: a free-surface coefficient, or −1.
  if (!(panel >= -1.0 && panel < static_cast<double>(num_free_surface)) ||
      panel != static_cast<double>(static_cast<long long>(panel)) || !std::isfinite(growth.rate) ||
      !(growth.window >= 0.0))
    return std::nullopt;
  growth.panel = static_cast<Eigen::Index>(panel);
  return growth;
}

bool store_growth_probe(const std::filesystem::path& directory, std::uint64_t key,
                        const FreeSurfaceGrowth& growth) {
  core::CacheFileWriter out(directory / fmt::format("rankine_{:016x}.probe", key), kProbeMagic,
                            "rankine growth probe");
  out.put(key);
  out.put(growth.rate);
  out.put(static_cast<double>(growth.panel));
  out.put(growth.window);
  return out.commit();
}

}  // namespace hydroflex::rankine
