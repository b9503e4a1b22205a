/// @file
/// Time marching of the linearised free-surface conditions at zero speed (method.md §3.3) on the
/// panels of a BoundaryProblem, with the numerical beach of Kring eq. 3.12:
///
///   ∂ζ/∂t = ψ_z − 2νζ + (ν²/g)ψ,   ∂ψ/∂t = −gζ       (ν = 0 outside the beach)
///
/// Scheme: Kring's "emplicit" Euler (explicit kinematic, implicit dynamic condition), written as the
/// equivalent staggered leap-frog with ζ at t_n and ψ at t_{n+½}; starting from ψ^{½} = ψ^0 − ½gΔtζ^0
/// makes it second-order accurate. The damping −2νζ is taken with the trapezoidal rule. One step:
///
///   ψ_z^{n+½} = BVP(ψ^{n+½})                          (one LU back-substitution)
///   ζ^{n+1}   = [(1 − νΔt) ζ^n + Δt (ψ_z + ν²ψ/g)^{n+½}] / (1 + νΔt)
///   ψ^{n+3/2} = ψ^{n+½} − gΔt ζ^{n+1}
///   every filter_interval steps: low-pass filter of ζ and ψ (free_surface_filter.hpp)
///
/// Stability (ν = 0): the scheme is neutrally stable iff Δt ≤ 2/√(g λ_max), λ_max the largest
/// eigenvalue of the discrete Dirichlet-to-Neumann map ψ → ψ_z, estimated by power iteration.
///
/// Forward speed (method.md §3.1; docs/theory/rankine.md §12), with A = W_Φ·∇ (a sparse operator on
/// the free-surface values, surface_gradient.hpp) and Φ_zz of the basis flow:
///
///   (∂t − A) ζ = Φ_zz ζ + ψ_z + (kinematic source),   (∂t − A) ψ = −g ζ + (dynamic source)
///
/// The advection is taken with the trapezoidal rule (Crank–Nicolson) inside the same staggered
/// step, Φ_zz ζ explicitly at t_n:
///
///   [(1 + νΔt) − ½ΔtA] ζ^{n+1} = [(1 − νΔt) + ½ΔtA] ζ^n + Δt (ψ_z + ν²ψ/g + Φ_zz ζ^n + s_k)^{n+½}
///   [1 − ½ΔtA] ψ^{n+3/2}        = [1 + ½ΔtA] ψ^{n+½} + Δt (−g ζ^{n+1} + s_d)
///
/// (two sparse LU factorisations formed once). For constant coefficients the trapezoidal factor
/// has modulus one, so the step stays neutrally stable, now for g λ Δt² ≤ 4 (1 + (½Δt|a|)²), a the
/// advection eigenvalue: the zero-speed limit above is a safe bound at any speed.
#pragma once

#include <Eigen/SparseCore>
#include <memory>
#include <optional>

#include "hydroflex/core/dense_product.hpp"
#include "hydroflex/rankine/boundary_problem.hpp"
#include "hydroflex/rankine/free_surface_filter.hpp"

namespace hydroflex::rankine {

/// The numerical beach: ν(r) = ν_max ((r − r_start)/(r_end − r_start))² for r > r_start (horizontal
/// distance from the origin), zero inside.
struct BeachOptions {
  double start_radius = 1e300;  ///< m (no beach by default)
  double end_radius = 1e300;    ///< m
  double strength = 0.0;        ///< ν_max, 1/s
};

/// The basis-flow terms of the free-surface conditions at forward speed.
struct FreeSurfaceAdvection {
  /// A = W_Φ·∇ on the free-surface values (N_f × N_f, 1/s), W_Φ = W − ∇Φ.
  Eigen::SparseMatrix<double> advection;
  /// Φ_zz at the free-surface centroids (1/s); empty: zero (Neumann–Kelvin).
  VectorX vertical_strain;
};

struct FreeSurfaceMarcherOptions {
  double time_step = 0.05;          ///< Δt, s
  double gravity = core::kGravity;  ///< m/s²
  BeachOptions beach;
  /// Beyond the stability limit: throw (false) or only warn (true, for stability studies).
  bool allow_unstable_time_step = false;
  /// Structured layout of the free-surface panels for the low-pass filter (none: no filter).
  std::optional<StructuredGrid> filter_grid;
  /// Filter ζ and ψ every this many steps (Kring: about 20; every step drains energy).
  int filter_interval = 20;
  /// Form the Dirichlet-to-Neumann matrix once and use a matrix–vector product per step instead
  /// of a back-substitution (faster; N_f² more memory).
  bool explicit_operator = true;
  /// ν per free-surface coefficient (1/s), replacing the radial `beach` when not empty (grids
  /// around ships, whose beach follows the outer boundary of the patches).
  VectorX beach_damping;
  /// Structured patches of a free surface made of several blocks (grids around ships), filtered
  /// like filter_grid, every filter_interval steps.
  std::vector<FilterPatch> filter_patches;
  /// The Dirichlet-to-Neumann matrix of the problem formed once by the caller and shared by several
  /// marchers (explicit_operator; null: the marcher forms its own).
  std::shared_ptr<const MatrixX> dirichlet_to_neumann;
  /// Its spectral radius (1/m) when known (the flow operator cache); 0: estimated here.
  double dirichlet_to_neumann_spectral_radius = 0.0;
  /// Forward speed (null: zero speed, the scheme above without A and Φ_zz, bit for bit).
  std::shared_ptr<const FreeSurfaceAdvection> advection;
};

/// ζ at t_n and ψ at t_{n+½} on the free-surface panels.
struct FreeSurfaceState {
  VectorX elevation;
  VectorX potential;
  VectorX previous_potential;  ///< ψ at t_{n−½} (ψ at t_n ≈ the mean of the two)
  long long step = 0;
  /// ψ_z of `potential` by the Dirichlet-to-Neumann map (body data zero), the next step's first
  /// product: formed once per step, when the state is committed (or before, for several states at
  /// once: FreeSurfaceMarcher::form_normal_derivatives), not in every compute(); empty: not formed.
  VectorX potential_normal_derivative;
};

/// The result of FreeSurfaceMarcher::unfiltered_growth().
struct FreeSurfaceGrowth {
  /// Growth rate of the amplitude (1/s), from the energy g ζ·ζ + |ψ·ψ_z| over the second half of the
  /// steps; about 0 (within the neutral waves' exchange between ζ and ψ) when nothing grows.
  double rate = 0.0;
  Eigen::Index panel = -1;  ///< free-surface coefficient where the final elevation is largest
  double window = 0.0;      ///< s, the time over which the rate was measured
};

class FreeSurfaceMarcher {
 public:
  /// Lends `problem` (must outlive the marcher). Estimates the stability limit; a time step beyond
  /// it throws core::InputError stating the limit (or warns when allow_unstable_time_step).
  FreeSurfaceMarcher(const BoundaryProblem& problem, FreeSurfaceMarcherOptions options);

  /// Start from ζ(0) and ψ(0).
  void initialize(const VectorX& elevation, const VectorX& potential);
  /// The state after one more step (pure; call as often as needed).
  [[nodiscard]] FreeSurfaceState compute() const;
  /// The same step with a known term added to ψ_z^{n+½} in the kinematic condition (size N_f,
  /// free-surface coefficients; empty: none, then bit-identical to compute()). It carries what the
  /// Dirichlet-to-Neumann map of the free-surface data does not: the free-surface response to body
  /// normal data (incident-wave forcing of the diffraction problem) and the local flow's φ_z =
  /// Σ q̇_k ∂N_k/∂z of a moving body, both taken at t_{n+½}.
  [[nodiscard]] FreeSurfaceState compute(const VectorX& normal_velocity_source) const;
  /// The same with a known term added to the dynamic condition (size N_f; empty: none): the
  /// incident-wave interaction −∇Φ·∇φ_I of the double-body linearisation at t_{n+½}.
  [[nodiscard]] FreeSurfaceState compute(const VectorX& normal_velocity_source,
                                         const VectorX& dynamic_source) const;
  /// Accept a computed step (and form its potential_normal_derivative unless it has one).
  void commit(FreeSurfaceState state);
  /// Form FreeSurfaceState::potential_normal_derivative of computed states, each of the marcher beside
  /// it: in one pass over the Dirichlet-to-Neumann matrix for the states of marchers that share it
  /// (twins: ParityGroupFlow::twin), one by one otherwise. Pure but for the states.
  static void form_normal_derivatives(
      const std::vector<std::pair<const FreeSurfaceMarcher*, FreeSurfaceState*>>& states);
  /// Continue from a committed state of this marcher (a checkpoint): throws core::InputError
  /// (key "checkpoint") when its sizes do not fit the free surface.
  void restore(FreeSurfaceState state);

  [[nodiscard]] const FreeSurfaceState& state() const { return state_; }
  [[nodiscard]] double time() const { return static_cast<double>(state_.step) * options_.time_step; }
  /// Largest stable Δt of the undamped scheme (s), 2/√(g λ_max).
  [[nodiscard]] double stable_time_step() const { return stable_time_step_; }
  /// The fastest-growing mode of the unforced step WITHOUT the low-pass filter (body fixed, beach
  /// kept), by power iteration over `steps` steps from a seeded state (pure): a free surface with no
  /// energy source has none, so a positive rate is a defect of the linearised problem or its grid
  /// that the filter may be masking (e.g. a stagnation region of the double-body flow behind a
  /// transom, docs/theory/rankine.md §12.3).
  [[nodiscard]] FreeSurfaceGrowth unfiltered_growth(int steps = 200) const;
  /// A key of unfiltered_growth(steps)'s result for the flow operator cache: the problem's
  /// BoundaryProblem::cache_key() hashed with everything else the probe depends on (Δt, g, the
  /// beach, the advection operator and Φ_zz, the operator form, the steps); 0 when the problem has
  /// no cache key.
  [[nodiscard]] std::uint64_t probe_key(int steps) const;
  [[nodiscard]] const VectorX& beach_damping() const { return nu_; }

 private:
  const BoundaryProblem* problem_;
  FreeSurfaceMarcherOptions options_;
  VectorX nu_;
  FreeSurfaceState state_;
  double stable_time_step_ = 0.0;
  std::shared_ptr<const MatrixX> operator_;  ///< the Dirichlet-to-Neumann matrix (explicit_operator)
  core::AdaptiveProduct operator_product_;   ///< its per-step product, serial or threaded
  /// ψ_z of the free-surface data ψ (body data zero): the Dirichlet-to-Neumann map.
  [[nodiscard]] VectorX normal_derivative(const VectorX& potential) const;
  /// ψ_z of state.potential: its potential_normal_derivative when formed, else the product.
  [[nodiscard]] VectorX normal_derivative_of(const FreeSurfaceState& state) const;
  /// One step from `from` with the given sources; `filter`: apply the low-pass filter when due.
  [[nodiscard]] FreeSurfaceState advance(const FreeSurfaceState& from, const VectorX& normal_velocity_source,
                                         const VectorX& dynamic_source, bool filter) const;
  struct SpeedTerms;
  std::shared_ptr<const SpeedTerms> speed_;  ///< the factorised advection steps (forward speed)
};

/// Largest eigenvalue of the Dirichlet-to-Neumann map of the free-surface panels (1/m), by power
/// iteration (the map is similar to a symmetric positive operator; 60 iterations give ~1e-3).
/// The same from the explicit matrix (N_f² per iteration instead of a back-substitution).
[[nodiscard]] double dirichlet_to_neumann_spectral_radius(const MatrixX& dirichlet_to_neumann,
                                                          int iterations = 60);
[[nodiscard]] double dirichlet_to_neumann_spectral_radius(const BoundaryProblem& problem,
                                                          int iterations = 60);

/// A problem's Dirichlet-to-Neumann matrix with its spectral radius, for the `dirichlet_to_neumann`
/// options of the marchers that share it: read from the flow operator cache when the problem was
/// (BoundaryProblem::from_cache), else formed here and, when the problem has a cache directory,
/// written there with its LU (flow_operator_cache.hpp). The same bits either way as a marcher that
/// forms its own.
struct DirichletToNeumannOperator {
  std::shared_ptr<const MatrixX> matrix;
  double spectral_radius = 0.0;  ///< 1/m
};
[[nodiscard]] DirichletToNeumannOperator dirichlet_to_neumann_operator(const BoundaryProblem& problem);

}  // namespace hydroflex::rankine
