/// @file
/// The discrete mixed boundary-value problem of the Rankine panel method (method.md §3.2; Kring
/// 1994 eqs. 3.6–3.7): potential unknown on the body (normal derivative given), normal derivative
/// unknown on the free surface (potential given). Every field is expanded in the basis of its part
/// (surface_basis.hpp: constant panels or bi-quadratic B-splines), f(x) = Σ_j f_j B_j(x), and the
/// integral equation is collocated at the panel centroids x_i:
///
///   Σ_j Ψ_j (2π B_j(x_i) + D_ij) − Σ_j (∂Ψ/∂n)_j S_ij = 0,
///   S_ij = ∬ B_j dS/r,  D_ij = ∬ B_j ∂(1/r)/∂n' dS
///
/// Unknown vector (size N = N_b + N_f), basis coefficients (= panel values for constant panels):
///
///   | Ψ on the body, N_b coefficients | ∂Ψ/∂n = Ψ_z on the free surface, N_f coefficients |
///
/// Every vector this class takes or returns holds coefficients; SurfaceBasis converts to and from
/// centroid values (coefficients_from_values / values_at_centroids) and gives force weights
/// (integration_weights). The left-hand matrix is assembled (OpenMP over collocation rows),
/// LU-factorised once (LAPACK) and then only back-substituted. Images (Symmetry) halve or quarter the
/// unknowns; an odd z image gives φ = 0 on the whole plane z = 0 (the local problem of method.md §3.1,
/// without free-surface panels).
///
/// Memory: the LU (N² doubles), the body rows of the free-surface dipole block (N_b × N_f; the
/// free-surface rows are 2π·C_f because coplanar panels have no dipole influence) and, only when
/// asked for, the source block of the body columns (N × N_b) for arbitrary body normal data, or
/// its products with a few fixed body-data patterns (N × P, `body_normal_patterns`).
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "hydroflex/rankine/dense_lu.hpp"
#include "hydroflex/rankine/panel.hpp"
#include "hydroflex/rankine/panel_integrals.hpp"
#include "hydroflex/rankine/surface_basis.hpp"
#include "hydroflex/rankine/symmetry.hpp"

namespace hydroflex::rankine {

using core::MatrixX;
using core::VectorX;

struct BoundaryProblemOptions {
  PanelIntegralOptions integrals;
  /// Keep S of the body columns so that solve() accepts a non-zero body normal derivative.
  bool body_normal_data = true;
  /// Body normal-derivative patterns (N_b × P, coefficients) whose source products S·v are formed
  /// during assembly: solve_patterns() then takes any combination of them without storing S.
  MatrixX body_normal_patterns;
  /// Constant panels or B-splines; B-splines need the grid layout of both parts.
  BasisKind basis = BasisKind::constant;
  std::optional<GridTopology> body_grid;
  std::optional<GridTopology> free_surface_grid;
  /// Columns of the Dirichlet-to-Neumann matrix formed per back-substitution (bounds the memory).
  Eigen::Index dirichlet_to_neumann_block = 256;
  /// Keep the body rows of the free-surface dipole block D_bf (N_b × N_f). false: its columns are
  /// recomputed block by block from the panel integrals whenever needed — cheap for the
  /// explicit-operator path (formed once for the Dirichlet-to-Neumann matrix and the adjoint), slow
  /// for solve() with free-surface data; the peak memory of that path is then LU + N_f².
  bool store_free_surface_dipole = true;
  /// Directory of the on-disk operator cache (flow_operator_cache.hpp; empty: none), used by a
  /// problem without body normal data (the memory problem): the LU and D_bf are read from it when
  /// there, and only the pattern sources are assembled.
  std::filesystem::path cache_directory;
};

/// Body potential and free-surface normal derivative of one solve.
struct BoundarySolution {
  VectorX body_potential;       ///< Ψ on the body panels
  VectorX free_surface_normal;  ///< Ψ_z on the free-surface panels
};

class BoundaryProblem {
 public:
  /// Assembles and factorises. Throws core::NumericalError on a singular matrix.
  BoundaryProblem(std::vector<Panel> body, std::vector<Panel> free_surface, Symmetry symmetry,
                  BoundaryProblemOptions options = {});

  [[nodiscard]] Eigen::Index num_body() const { return static_cast<Eigen::Index>(body_.size()); }
  [[nodiscard]] Eigen::Index num_free_surface() const {
    return static_cast<Eigen::Index>(free_surface_.size());
  }
  [[nodiscard]] const std::vector<Panel>& body() const { return body_; }
  [[nodiscard]] const std::vector<Panel>& free_surface() const { return free_surface_; }
  [[nodiscard]] const Symmetry& symmetry() const { return symmetry_; }
  [[nodiscard]] const SurfaceBasis& body_basis() const { return body_basis_; }
  [[nodiscard]] const SurfaceBasis& free_surface_basis() const { return free_surface_basis_; }

  /// One solve. `body_normal_derivative` (size N_b) may be empty for zero (then no source block is
  /// needed); `free_surface_potential` (size N_f) may be empty for zero.
  [[nodiscard]] BoundarySolution solve(const VectorX& body_normal_derivative,
                                       const VectorX& free_surface_potential) const;
  /// One solve with body normal data Σ_p amplitude_p · pattern_p (options.body_normal_patterns).
  [[nodiscard]] BoundarySolution solve_patterns(const VectorX& pattern_amplitudes,
                                                const VectorX& free_surface_potential) const;
  [[nodiscard]] Eigen::Index num_patterns() const { return pattern_source_.cols(); }
  /// Every pattern alone (unit amplitude, zero free-surface potential): column p is
  /// solve_patterns(e_p, {}) stacked as [body; free surface], by back-substitutions of `block`
  /// columns at a time — fixed blocks, so that a pattern's result does not depend on how many
  /// patterns there are (a resumed run with fewer frequencies stays bitwise the whole run).
  [[nodiscard]] MatrixX solve_each_pattern(Eigen::Index block = 2) const;

  /// The discrete Dirichlet-to-Neumann matrix ψ_f → ψ_z,f for zero body normal data (N_f × N_f),
  /// by one multi-right-hand-side back-substitution (BLAS 3). Per time step a matrix–vector
  /// product with it replaces the back-substitution and streams N_f² instead of N² doubles.
  [[nodiscard]] MatrixX dirichlet_to_neumann_matrix() const;

  /// Adjoint of the map free-surface potential → body potential (zero body normal data):
  /// returns u with u·ψ_f = w·ψ_body for every ψ_f. One transposed back-substitution.
  [[nodiscard]] VectorX adjoint_body_functional(const VectorX& body_weights) const;
  /// The same for several weight vectors (columns) at once (one pass over D_bf).
  [[nodiscard]] MatrixX adjoint_body_functionals(const MatrixX& body_weights) const;

  /// Potential at a point off the boundary (in the fluid) from the boundary values (images included):
  /// 4πΨ(x) = −Σ_j Ψ_j D_j(x) + Σ_j (∂Ψ/∂n)_j S_j(x).
  [[nodiscard]] double potential_at(const Vec3& point, const VectorX& body_potential,
                                    const VectorX& body_normal_derivative,
                                    const VectorX& free_surface_potential,
                                    const VectorX& free_surface_normal) const;

  /// Wall time of assembly and factorisation (s), for the run summary and benchmarks.
  [[nodiscard]] double assembly_seconds() const { return assembly_seconds_; }
  [[nodiscard]] double factorisation_seconds() const { return factorisation_seconds_; }
  [[nodiscard]] double lu_storage_bytes() const { return lu_.storage_bytes(); }

  /// The LU and D_bf were read from options.cache_directory.
  [[nodiscard]] bool from_cache() const { return cached_dirichlet_to_neumann_ != nullptr; }
  /// The Dirichlet-to-Neumann matrix and its spectral radius (1/m) read with them (null, 0 when not
  /// from_cache()).
  [[nodiscard]] std::shared_ptr<const MatrixX> cached_dirichlet_to_neumann() const {
    return cached_dirichlet_to_neumann_;
  }
  [[nodiscard]] double cached_spectral_radius() const { return cached_spectral_radius_; }
  /// The key of this problem in the cache (0 without a cache directory).
  [[nodiscard]] std::uint64_t cache_key() const { return cache_key_; }
  /// Writes the LU, D_bf and the given Dirichlet-to-Neumann matrix and spectral radius to the cache
  /// (nothing without a cache directory or when read from it). A failure warns and returns.
  void store_in_cache(const MatrixX& dirichlet_to_neumann, double spectral_radius) const;

 private:
  std::vector<Panel> body_;
  std::vector<Panel> free_surface_;
  Symmetry symmetry_;
  BoundaryProblemOptions options_;
  DenseLu lu_;
  SurfaceBasis body_basis_;
  SurfaceBasis free_surface_basis_;
  MatrixX body_source_;     ///< S_{:, body}   (N × N_b), only with body_normal_data
  MatrixX pattern_source_;  ///< S_{:, body} · patterns (N × P)
  MatrixX body_fs_dipole_;  ///< D_{body, fs}  (N_b × N_f)
  Eigen::SparseMatrix<double> free_surface_collocation_;  ///< C_f (N_f × N_f)
  [[nodiscard]] VectorX solve_rhs(VectorX rhs, const VectorX& free_surface_potential) const;
  /// D_bf(:, first … first + count − 1): the stored block or recomputed from the integrals.
  [[nodiscard]] MatrixX free_surface_dipole_columns(Eigen::Index first, Eigen::Index count) const;
  double assembly_seconds_ = 0.0;
  double factorisation_seconds_ = 0.0;
  std::vector<std::uint64_t> cache_identity_;  ///< flow_operator_identity (empty: no cache)
  std::uint64_t cache_key_ = 0;
  std::shared_ptr<const MatrixX> cached_dirichlet_to_neumann_;
  double cached_spectral_radius_ = 0.0;
};

/// Source and dipole influence (images included) of panel `j` at `point`: {S, D}.
struct Influence {
  double source = 0.0;
  double dipole = 0.0;
};
[[nodiscard]] Influence panel_influence(const Panel& panel, const Vec3& point,
                                        const std::vector<Symmetry::Image>& images,
                                        const PanelIntegralOptions& options);

/// Full S and D matrices (collocation at every centroid, images included, constant panels), for
/// tests on small meshes.
struct InfluenceMatrices {
  MatrixX source;
  MatrixX dipole;
};
[[nodiscard]] InfluenceMatrices assemble_influence_matrices(const std::vector<Panel>& panels,
                                                            const Symmetry& symmetry,
                                                            const PanelIntegralOptions& options = {});

}  // namespace hydroflex::rankine
