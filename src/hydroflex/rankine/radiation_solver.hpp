/// @file
/// Radiation by forced impulsive motion in the time domain (zero speed), after Kring (1994) and the
/// local/memory split of method.md §3.1:
///
///  1. Local problem (φ = 0 on z = 0; odd z image): N_k on the body, a0_jk = ρ∬ N_k n_j dS (= A∞).
///  2. Impulsive unit velocity q̇_k = δ(t): the local flow lifts the free surface at once,
///     ζ(0⁺) = ∂N_k/∂z on z = 0, ψ(0⁺) = 0; the memory flow then evolves freely (FreeSurfaceMarcher,
///     ∂ψ/∂n = 0 on the body).
///  3. Impulse response K_jk(t) = ρ∬ ψ_t n_j dS with ψ_t the solution for ψ_t = −gζ on the free
///     surface, evaluated as an adjoint functional of ζ (no extra solve per step).
///  4. Cummins: F_j = −a0_jk q̈_k − ∫K_jk(t−τ) q̇_k(τ)dτ ⇒
///       B_jk(ω) = ∫₀^T K_jk(t) cos ωt w(t) dt,   A_jk(ω) = a0_jk − (1/ω) ∫₀^T K_jk(t) sin ωt w(t) dt
///     with a cosine taper w over the last part of the record.
///
/// The body must be symmetric about y = 0 and, with fore_aft_symmetric (the default), also about
/// x = 0: only the half y ≥ 0 (or the quarter x ≥ 0, y ≥ 0) is stored and each dof uses the images
/// of its parity (two LU factorisations per parity group).
#pragma once

#include <functional>
#include <map>
#include <vector>

#include "hydroflex/rankine/free_surface_marcher.hpp"
#include "hydroflex/rankine/rigid_modes.hpp"

namespace hydroflex::rankine {

struct RadiationOptions {
  std::vector<RigidDof> dofs{RigidDof::surge, RigidDof::heave};
  double density = core::kSeawaterDensity;  ///< kg/m³
  double gravity = core::kGravity;          ///< m/s²
  double time_step = 0.05;                  ///< s
  double duration = 30.0;                   ///< length of the impulse-response record, s
  double taper_fraction = 0.3;              ///< cosine taper over this last fraction of the record
  /// Echo time of the free-surface grid, t_echo(ω) = echo_time_constant/ω (0: none): a wave of
  /// frequency ω is partly reflected where the graded grid stops resolving it and returns after
  /// t_echo; the record used at ω is cut to min(duration, 0.9 t_echo) (docs/theory/rankine.md §5).
  double echo_time_constant = 0.0;
  BeachOptions beach;
  /// ν per free-surface panel (1/s), replacing the radial `beach` when not empty.
  VectorX beach_damping;
  /// Structured patches of a multi-block free surface for the low-pass filter (ships).
  std::vector<FilterPatch> filter_patches;
  /// true: the stored meshes are the quarter x ≥ 0, y ≥ 0 (hemisphere); false: the half y ≥ 0 (ships).
  bool fore_aft_symmetric = true;
  /// Rings × sectors of the quarter free-surface grid for the low-pass filter (0 rings: no filter).
  int filter_rings = 0;
  int filter_sectors = 0;
  int filter_interval = 20;
  std::vector<double> frequencies;  ///< ω, rad/s, at which A and B are evaluated
  BoundaryProblemOptions boundary;
  bool allow_unstable_time_step = false;
  /// Step for ∂N/∂z on z = 0 by the odd-symmetric difference −N(z = −ε)/ε (error O(ε²)), m.
  double vertical_step = 1e-4;
  /// ∂N/∂z next to constant waterline panels with their dipole ramped to zero at the waterline
  /// (local_vertical_derivative.hpp); false: the constant panel value up to the waterline.
  bool waterline_ramp = true;

  /// Free-surface snapshots (optional): called with the dof of the impulse, t_n and ζ(t_n) at the
  /// centroids of the quarter free-surface panels (centroid values, converted from the basis
  /// coefficients), every `snapshot_every_steps` steps from t = 0 (0 or no callback: never).
  std::function<void(RigidDof dof, double time, const VectorX& elevation)> on_free_surface_state;
  int snapshot_every_steps = 0;
  /// Progress (optional): called after every time step of every impulse with the steps done and
  /// the total (dofs × steps).
  std::function<void(long long done, long long total)> on_step;
  /// Incremental results (optional): called once the impulse response of `dof` is complete with
  /// its column K_{i,dof}(t_n): rows t_0 … t_N (num_steps() + 1), columns the dofs i of `dofs`.
  std::function<void(RigidDof dof, const MatrixX& column)> on_impulse_done;
  /// Columns of a resumed run, as on_impulse_done gave them: the marching of these dofs is skipped
  /// (the parity groups are still assembled and factorised) and the result is the same.
  std::map<RigidDof, MatrixX> finished_impulses;

  /// Time steps of each impulse response, round(duration / time_step).
  [[nodiscard]] long long num_steps() const;
  void validate() const;
};

struct RadiationResult {
  std::vector<RigidDof> dofs;
  VectorX frequencies;                    ///< ω, rad/s
  std::vector<MatrixX> added_mass;        ///< per frequency, dofs × dofs (kg, kg m, kg m²)
  std::vector<MatrixX> damping;           ///< per frequency, dofs × dofs (kg/s, …)
  MatrixX added_mass_infinite;            ///< a0 = A(∞)
  VectorX times;                          ///< t_n of the impulse responses, s
  std::vector<MatrixX> impulse_response;  ///< per time, K_jk(t_n)
  double stable_time_step = 0.0;          ///< smallest over the parity groups, s
  long long steps = 0;                    ///< time steps done (all groups)
  long long unknowns = 0;                 ///< largest memory-problem size
  double assembly_seconds = 0.0;
  double factorisation_seconds = 0.0;
  double marching_seconds = 0.0;
};

/// Quarter meshes (x ≥ 0, y ≥ 0) of the body and the free surface.
[[nodiscard]] RadiationResult compute_radiation(const std::vector<Panel>& body_quarter,
                                                const std::vector<Panel>& free_surface_quarter,
                                                const RadiationOptions& options);

/// Fourier transform of one impulse response (Cummins relations above) at ω > 0.
struct FrequencyCoefficients {
  double added_mass = 0.0;
  double damping = 0.0;
};
[[nodiscard]] FrequencyCoefficients impulse_response_transform(const VectorX& response, double time_step,
                                                               double added_mass_infinite, double omega,
                                                               double taper_fraction);

}  // namespace hydroflex::rankine
