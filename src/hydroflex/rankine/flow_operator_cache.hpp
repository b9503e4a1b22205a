/// @file
/// On-disk cache of a Rankine flow's dense operators (issue 13): the LU factors of the memory
/// problem (BoundaryProblem without body normal data), the body rows of its free-surface dipole
/// block D_bf, its Dirichlet-to-Neumann matrix and that matrix's spectral radius, so that runs of
/// one mesh (cases at one speed on one hull, the points of a sweep, a resumed run) assemble and
/// factorise once. Also the result of the free-surface growth probe
/// (FreeSurfaceMarcher::unfiltered_growth), keyed by the operators and the time step.
///
/// The key is a 64-bit FNV-1a hash of the identity: kFlowOperatorCacheVersion, the panel counts,
/// every panel's vertices, centroid, normal, area and diameter, the symmetry, the panel-integral
/// switches, the basis and grid layouts and the Dirichlet-to-Neumann block size — everything the
/// operators depend on bit for bit. The file `rankine_<key>.operators` holds the identity again
/// (compared word by word on load: a hash collision is a miss) and a checksum (core/cache_file.hpp).
/// A truncated, corrupt or foreign file is never trusted: the load says why and the caller
/// recomputes and overwrites it.
///
/// Size: 8 (N² + N_b N_f + N_f²) bytes, N = N_b + N_f: 0.24 GB for the DTC's 940 + 3 200
/// half-body panels.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hydroflex/rankine/boundary_problem.hpp"
#include "hydroflex/rankine/free_surface_marcher.hpp"

namespace hydroflex::rankine {

/// Bump when the assembly, the panel integrals or the factorisation change their results.
inline constexpr std::uint64_t kFlowOperatorCacheVersion = 1;

/// The identity words of a memory problem (see the file comment).
[[nodiscard]] std::vector<std::uint64_t> flow_operator_identity(const std::vector<Panel>& body,
                                                                const std::vector<Panel>& free_surface,
                                                                const Symmetry& symmetry,
                                                                const BoundaryProblemOptions& options);
[[nodiscard]] std::uint64_t flow_operator_key(const std::vector<std::uint64_t>& identity);
[[nodiscard]] std::filesystem::path flow_operator_file(const std::filesystem::path& directory,
                                                       std::uint64_t key);

/// The cached operators of one memory problem.
struct FlowOperators {
  MatrixX lu_factors;       ///< N × N, LAPACK dgetrf layout
  std::vector<int> pivots;  ///< N, 1-based
  MatrixX body_fs_dipole;   ///< N_b × N_f (empty when the problem does not store it)
  std::shared_ptr<const MatrixX> dirichlet_to_neumann;  ///< N_f × N_f
  double spectral_radius = 0.0;                         ///< of the Dirichlet-to-Neumann matrix, 1/m
};

/// A look-up: the operators, or why there are none.
struct FlowOperatorLoad {
  std::optional<FlowOperators> operators;
  std::string reason;     ///< empty on a hit
  bool bad_file = false;  ///< a file was there but could not be used
};

/// Reads the operators of the problem of `identity` (N_b, N_f, with or without D_bf) from
/// `directory`. Never throws on a bad file.
[[nodiscard]] FlowOperatorLoad load_flow_operators(const std::filesystem::path& directory,
                                                   const std::vector<std::uint64_t>& identity,
                                                   Eigen::Index num_body, Eigen::Index num_free_surface,
                                                   bool with_dipole);

/// Writes them (D_bf may be empty). false (and a warning) when the file cannot be written.
bool store_flow_operators(const std::filesystem::path& directory, const std::vector<std::uint64_t>& identity,
                          const MatrixX& lu_factors, const std::vector<int>& pivots,
                          const MatrixX& body_fs_dipole, const MatrixX& dirichlet_to_neumann,
                          double spectral_radius);

/// The growth probe's result under `key` (FreeSurfaceMarcher::probe_key) on `num_free_surface`
/// coefficients; nothing on a miss or a bad file.
[[nodiscard]] std::optional<FreeSurfaceGrowth> load_growth_probe(const std::filesystem::path& directory,
                                                                 std::uint64_t key,
                                                                 Eigen::Index num_free_surface);
bool store_growth_probe(const std::filesystem::path& directory, std::uint64_t key,
                        const FreeSurfaceGrowth& growth);

}  // namespace hydroflex::rankine
