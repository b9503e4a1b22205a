/// @file
/// Diffraction at zero speed in the time domain: a fixed, doubly symmetric body in a regular
/// incident Airy wave (deep water), and the parity-group flow that the free-body motion solver
/// (motion_solver.hpp) shares. Decomposition of method.md §3.1: ψ = φ_I + ψ_d, ζ = ζ_I + ζ_d.
///
///  - Body condition of the disturbance: ∂ψ_d/∂n = −R(t) ∂φ_I/∂n (n out of the fluid), with
///    ∂φ_I/∂n = cos ωt · a(x) + sin ωt · b(x) (unit wave amplitude) and the ramp R(t) below.
///  - Free surface, homogeneous and damped by the beach (disturbance only):
///      ζ_d,t = ψ_d,z − 2νζ_d + (ν²/g)ψ_d (+ φ_z of a moving body),   ψ_d,t = −gζ_d.
///    ψ_d,z = M ψ_d + Σ_p α_p(t) r_p, M the Dirichlet-to-Neumann matrix and r_p the free-surface
///    response to body pattern p (computed once).
///  - Exciting force F_j = −ρ∬ ∂_t(Rφ_I + ψ_d) n_j dS. On the body ψ_d,t is the adjoint functional
///    of the free-surface data ψ_d,t = −gζ_d plus Σ_p α̇_p s_p, s_p the body potential of pattern p:
///      F_j = ρ g c (u_j·ζ_d) − ρ c Σ_p α̇_p (w_j·s_p) + R F_FK,j − ρ Ṙ ∬ φ_I n_j dS,
///    c the number of copies of the stored quarter, w_j the force weights, u_j the adjoint vector.
///  - Ramp R(t) = ½(1 − cos(πt/T_r)) for t < T_r = ramp_periods·2π/ω, 1 after.
///  - Complex amplitude by a least-squares fit of a cos ωt + b sin ωt + c + d·t over fit_periods whole
///    periods after the ramp; convention F_j(t) = Re[X_j e^{iωt}] with the incident crest at the
///    origin ζ_I(0, 0, t) = A cos ωt, so arg X_j is the lead of the force over the crest.
///
/// a and b are split into their parts of each parity about x = 0 and y = 0 (f_group(x) = ¼ Σ over
/// the four reflections R of parity(R)·f(Rx), evaluated on the stored quarter); each parity group
/// has its own memory problem with the patterns [a_group, b_group] of every frequency.
///
/// Forward speed U (WaveRunOptions::basis_flow; half bodies; method.md §3.1, §3.4, docs/theory/
/// rankine.md §12): the ship frame moves with the ship, the incident wave is seen at the encounter
/// frequency ω_e = ω − kU cos χ (every time function above and every fit use ω_e; the wave's
/// pressure −ρ(∂t − U∂x)φ_I is the earth-frame one), the free surface is advected by W_Φ = W − ∇Φ
/// (FreeSurfaceMarcher), and the pressure of the disturbance is −ρ(∂t − W_Φ·∇)ψ_d: its W_Φ·∇ part is
/// the tangential gradient of ψ_d on the body (surface_gradient.hpp) plus W_Φ·n ∂ψ_d/∂n, linear in
/// the free-surface data through one more adjoint functional per dof. For the double-body flow the
/// interaction terms of the incident wave with ∇Φ enter the free-surface conditions
/// (Φ_zz ζ_I − ∇Φ·∇ζ_I, −∇Φ·∇φ_I) and the Froude–Krylov force (−ρ∇Φ·∇φ_I on the mean hull).
/// A moving body adds the local flow Σ (q̇_k N_k + q_k M_k) (∂M_k/∂n = m_k, basis_flow.hpp) with
/// a0, b0 and c0 (Kring eq. 2.35) for the equation of motion (M + a0) q̈ + b0 q̇ + (C + c0) q = F.
#pragma once

#include <complex>
#include <functional>
#include <memory>
#include <vector>

#include "hydroflex/rankine/basis_flow.hpp"
#include "hydroflex/rankine/free_surface_marcher.hpp"
#include "hydroflex/rankine/radiation_solver.hpp"
#include "hydroflex/rankine/rigid_modes.hpp"
#include "hydroflex/waves/ramped_wave.hpp"
#include "hydroflex/waves/wave_component.hpp"

namespace hydroflex::rankine {

/// How the W_Φ·∇φ part of the hull pressure enters the generalised force of a moving mode j at
/// forward speed with the double-body flow (docs/theory/rankine.md §12):
///  - tuck: integrated by parts on the hull, ∬ n_j (W_Φ·∇φ) dS = ∬ m_j φ dS (Tuck's theorem; no
///    waterline term, since W_Φ is tangent to the hull and horizontal on z = 0), for the local flow
///    (b0 = ρ∬(M_k n_j − N_k m_j), c0 = −ρ∬M_k m_j) and the memory flow alike;
///  - gradient: the least-squares tangential gradient of φ on the hull panels plus (W_Φ·n)∂φ/∂n
///    (the form of the pressure query ParityGroupFlow::disturbance_pressure()).
/// The uniform (Neumann–Kelvin) flow, where W·n ≠ 0 on the hull, and the load-only modes (hinges:
/// a line integral at the cut) always use the gradient. tuck keeps the Timman–Newman antisymmetry
/// of the cross coefficients (docs/validation.md); it is not the default yet because with it the
/// Wigley motions at Fn 0.3 leave the 10 % band at λ/L 1.25 (the damping B55 is still low).
enum class HullAdvectionForm { gradient, tuck };

/// Settings shared by the diffraction and the motion runs.
struct WaveRunOptions {
  double density = core::kSeawaterDensity;  ///< kg/m³
  double gravity = core::kGravity;          ///< m/s²
  double time_step = 0.05;                  ///< s
  double amplitude = 1.0;                   ///< incident-wave amplitude A, m
  double heading = 0.0;                     ///< χ, rad, direction of propagation from +x
  std::vector<double> frequencies;          ///< ω, rad/s (one run each)
  /// Irregular sea (optional): its components (own amplitude, frequency, direction and phase) get
  /// body patterns after those of `frequencies`; ParityGroupFlow::start_sea() runs them all at once,
  /// superposed, ramped over `sea_ramp_time` (docs/theory/rankine.md §15).
  waves::WaveComponents components;
  double sea_ramp_time = 0.0;  ///< s, the half-cosine ramp of the whole sea (0: none)
  double ramp_periods = 3.0;   ///< length of the ramp R(t), wave periods
  double fit_periods = 4.0;    ///< fit window after the ramp, whole wave periods
  /// Echo time constant of the graded free-surface grid (RadiationOptions::echo_time_constant):
  /// a run longer than 0.9·constant/ω gives a warning (0: no check).
  double echo_time_constant = 0.0;
  BeachOptions beach;
  int filter_rings = 0;  ///< rings × sectors of the quarter free-surface grid (0: no filter)
  int filter_sectors = 0;
  int filter_interval = 20;
  /// true: the stored meshes are the quarter x ≥ 0, y ≥ 0 of a doubly symmetric body (hemisphere);
  /// false: the half y ≥ 0 of a port–starboard symmetric hull (ships; the dofs then group by their
  /// parity about y = 0 alone: surge–heave–pitch and sway–roll–yaw).
  bool fore_aft_symmetric = true;
  /// ν per free-surface panel (1/s), replacing the radial `beach` when not empty (ship grids).
  VectorX beach_damping;
  /// Structured patches of a multi-block free surface for the low-pass filter (ship grids).
  std::vector<FilterPatch> filter_patches;
  BoundaryProblemOptions boundary;
  bool allow_unstable_time_step = false;
  /// Step for ∂N/∂z on z = 0 of the local problem (as in RadiationOptions), m.
  double vertical_step = 1e-4;
  /// The waterline junction of the local flow's ∂χ/∂z (as in RadiationOptions).
  bool waterline_ramp = true;
  /// Progress (optional): called after every time step with the steps done and the total of the
  /// whole run (every parity group, every frequency).
  std::function<void(long long done, long long total)> on_step;
  /// Forward speed: the basis flow of the stored half body (built on the same body panels as the
  /// run's); null: zero speed. Needs fore_aft_symmetric false.
  std::shared_ptr<const BasisFlow> basis_flow;
  /// Stencil of the least-squares gradients of the advection terms (surface_gradient.hpp).
  int gradient_neighbours = 12;
  /// c₄ of the free-surface hyperviscosity −c₄|W_Φ|h³∇⁴ at forward speed (h = √panel area): it damps
  /// grid-scale modes that the advection and the Dirichlet-to-Neumann map excite together where the
  /// panel size jumps at patch seams, and resolved waves by well under 1 % per period
  /// (docs/theory/rankine.md §12). 0: none.
  double hyperviscosity = 0.03;
  /// The hull-pressure advection term in the forces at speed (HullAdvectionForm above).
  HullAdvectionForm hull_advection = HullAdvectionForm::gradient;
  /// Forward speed: the fewest steps of the set-up's probe for a free-surface mode that grows
  /// without the low-pass filter (FreeSurfaceMarcher::unfiltered_growth; it runs at least 2√(L/g),
  /// at most 10× this); a growing one is warned about with its place, since the filter can hide
  /// it while it spoils the loads. 0: no probe.
  int growth_probe_steps = 200;
  /// Forward speed, double body: add the steady-pressure restoring C^s of the rigid modes
  /// (steady_pressure_load, basis_flow.hpp: the steady pressure ρ(W·∇Φ − ½|∇Φ|²) at the displaced
  /// hull point, on the turned normal; docs/theory/rankine.md §12.2) to c0 = local_restoring().
  /// Off until validated (docs/validation.md, "Ships at forward speed").
  bool steady_pressure_restoring = false;
  /// Forward speed, double body: the steady force ∬ p_s h_j·n dS of every mode (sinkage force, trim
  /// moment) as a constant load in force(), so that free motions settle to the steady sinkage and
  /// trim (a constant: no change to fitted amplitudes). Off by default.
  bool steady_force = false;

  /// U, m/s (0 without a basis flow).
  [[nodiscard]] double speed() const { return basis_flow ? basis_flow->speed() : 0.0; }
  /// ω_e = ω − kU cos χ, rad/s (signed: negative when a following sea overtakes the ship).
  [[nodiscard]] double encounter_frequency(double omega) const;
  /// The same for a wave of direction `direction` (rad) instead of `heading`.
  [[nodiscard]] double encounter_frequency(double omega, double direction) const;
  void validate() const;
};

/// The free-surface settings of a radiation setup (time step, beach, filter, echo constant,
/// boundary options, gravity, density) as wave-run settings (e.g. from hemisphere_radiation_setup).
[[nodiscard]] WaveRunOptions wave_run_options_from(const RadiationOptions& radiation);

/// A warning when a run of `duration` s at ω outlasts 0.9 × the grid's echo time (see
/// WaveRunOptions::echo_time_constant); `kind` starts the message.
void warn_if_beyond_echo(const WaveRunOptions& options, double omega, double duration, const char* kind);

/// R(t) and Ṙ(t) of the ramp over `ramp_time` (≤ 0: no ramp): waves::half_cosine_ramp, the ramp
/// of waves::RampedWave.
using RampValue = waves::RampValue;
[[nodiscard]] RampValue wave_ramp(double time, double ramp_time);

/// Least-squares fit of samples[i] ≈ a cos ωt_i + b sin ωt_i + c + d·t_i over t_i = first..last (inclusive)
/// indices, t_i = i·Δt; returns X = a − ib, so that the harmonic part is Re[X e^{iωt}].
[[nodiscard]] std::complex<double> harmonic_amplitude(const VectorX& samples, double time_step, double omega,
                                                      Eigen::Index first, Eigen::Index last);

/// Number of steps of one wave run at ω and the first sample of its fit window.
struct WaveRunSteps {
  long long steps = 0;
  Eigen::Index fit_first = 0;
};
[[nodiscard]] WaveRunSteps wave_run_steps(const WaveRunOptions& options, double omega);

/// The linear pressure on the mean wetted body at the centroids of the stored part (rows) and of
/// its images (columns: the stored part, then its reflections y → −y for a half body; x → −x,
/// y → −y and both for a quarter), Pa, without the hydrostatic ρg(−z) (docs/theory/formats.md §4).
struct BodyPressure {
  MatrixX incident;  ///< −ρ(∂t − U∂x)(Rφ_I): the ramped Froude–Krylov pressure of the incident wave
  MatrixX disturbance;  ///< the rest: diffraction, radiation (memory), local flow, double-body interaction
  [[nodiscard]] MatrixX total() const { return incident + disturbance; }
};

/// The flow of one parity group on the stored quarter or half (WaveRunOptions::fore_aft_symmetric): the
/// memory problem with the incident-wave patterns of every frequency, its free-surface marcher, and
/// (optional) the local problem of the group's modes for a moving body (a0 and ∂N_k/∂z on z = 0,
/// radiation_solver.hpp). The modes are rigid dofs or any body modes (rigid_modes.hpp: elastic modes
/// of the hull girder) of the group's parity.
///
/// Steppable (the coupled run's pattern): compute() returns the free surface one step on and the
/// fluid force there without changing the flow (call it as often as a coupling iteration needs, with
/// the body's velocity and displacement at t_{n+½} of each iterate); commit() accepts one.
class ParityGroupFlow {
 public:
  ParityGroupFlow(const std::vector<Panel>& body_part, const std::vector<Panel>& free_surface_part,
                  DofParity parity, std::vector<BodyMode> modes, const WaveRunOptions& options,
                  bool with_local_flow, std::vector<BodyMode> load_modes = {});
  ParityGroupFlow(const std::vector<Panel>& body_part, const std::vector<Panel>& free_surface_part,
                  DofParity parity, const std::vector<RigidDof>& dofs, const WaveRunOptions& options,
                  bool with_local_flow);
  ~ParityGroupFlow();
  ParityGroupFlow& operator=(const ParityGroupFlow&) = delete;
  /// A flow with this one's set-up shared, not recomputed (ShipFlow::twin).
  [[nodiscard]] std::unique_ptr<ParityGroupFlow> twin() const;

  /// The moving modes, then the load-only modes (`load_modes`: their generalised force is computed, they
  /// do not move, e.g. the hinge modes of the sectional loads); num_moving() of them move.
  [[nodiscard]] const std::vector<BodyMode>& modes() const { return modes_; }
  [[nodiscard]] std::size_t num_moving() const { return num_moving_; }
  /// Calm disturbance at t = 0 with the wave of frequency index `frequency` (or none when
  /// `frequency` is negative: free motion only).
  void start(Eigen::Index frequency);
  /// Calm disturbance at t = 0 with the irregular sea of WaveRunOptions::components (every
  /// component at its amplitude and phase, the sum ramped over sea_ramp_time).
  void start_sea();
  [[nodiscard]] double time() const;
  [[nodiscard]] long long step_index() const;
  /// Fluid force on the group modes at the current t_n without the local part −a0 q̈: memory
  /// (ρgc u·ζ), the diffraction body-data term and the ramped Froude–Krylov force.
  [[nodiscard]] VectorX force() const;
  /// Only the incident-wave part of force() (ramped Froude–Krylov), for diagnostics.
  [[nodiscard]] VectorX froude_krylov_force() const;

  /// The pressure of the incident wave on the mean body at the committed t_n (BodyPressure's
  /// layout; the same in every parity group: not split by parity): `incident` the ramped
  /// Froude–Krylov pressure whose integral is froude_krylov_force(), `disturbance` the double-body
  /// interaction −ρR∇Φ·∇φ_I (zero otherwise). A pure query: a few wave evaluations per panel.
  [[nodiscard]] BodyPressure incident_pressure() const;
  /// This group's part of the disturbance pressure on the mean body at the committed t_n
  /// (BodyPressure's layout, the group's parity applied on the images):
  ///   p = −ρ(∂t − W_Φ·∇)ψ_d − ρ(∂t − W_Φ·∇)χ,   χ = Σ_k (q̇_k N_k + q_k M_k) the local flow,
  /// with ψ_d,t on the body solved from the free-surface Dirichlet data ψ_d,t = −gζ_d (+ W_Φ·∇ψ_d
  /// − ∇Φ·∇φ_I at speed) and the patterns' rates Σ α̇_p ∂s_p/∂n (one back-substitution, two at
  /// speed: O(N²), for snapshots, not per step). Σ p n_j dS over the whole body (+ incident_pressure())
  /// is force() − a0 q̈ − b0 q̇ − c0 q of the group modes to round-off for constant panels (without
  /// the steady pressure: neither WaveRunOptions::steady_force nor steady_pressure_restoring; at speed
  /// with hull_advection = gradient: the pressure takes W_Φ·∇φ from the hull gradient; B-splines:
  /// centroid values of the coefficients, the integral then to quadrature). `displacement`,
  /// `velocity`, `acceleration`: q, q̇, q̈ of the moving modes (each empty: zero; ignored without the
  /// local flow).
  [[nodiscard]] MatrixX disturbance_pressure(const VectorX& displacement, const VectorX& velocity,
                                             const VectorX& acceleration) const;

  /// One computed, not yet committed step: the free surface at t_{n+1} and the forces there.
  struct Step {
    FreeSurfaceState free_surface;
    VectorX force;                ///< force() at t_{n+1}
    VectorX froude_krylov_force;  ///< froude_krylov_force() at t_{n+1}
  };
  /// The step from t_n to t_{n+1}; `velocity` are the group modes' q̇ at t_{n+½} (empty: fixed body),
  /// `displacement` their q at t_{n+½} (forward speed: the M_k part of the local flow; empty: 0).
  /// Pure. Throws core::NumericalError when the free surface has blown up (growth detector).
  [[nodiscard]] Step compute(const VectorX& velocity, const VectorX& displacement = VectorX()) const;
  void commit(Step step);
  /// The next step's Dirichlet-to-Neumann product of computed steps, each of the flow beside it, in
  /// one pass over the matrix for twins (FreeSurfaceMarcher::form_normal_derivatives).
  static void form_normal_derivatives(const std::vector<std::pair<const ParityGroupFlow*, Step*>>& steps);
  /// The committed free-surface state (the checkpoint of a resumable run) and its restore; start()
  /// the same frequency first.
  [[nodiscard]] const FreeSurfaceState& free_surface_state() const;
  void restore_free_surface(FreeSurfaceState state);
  /// commit(compute(velocity, displacement)).
  void step(const VectorX& velocity, const VectorX& displacement = VectorX());

  /// a0 of the group modes (zero without the local flow): rows every mode, columns the moving ones.
  [[nodiscard]] const MatrixX& added_mass_infinite() const { return added_mass_infinite_; }
  /// b0 and c0 of the group modes at forward speed (zero at U = 0 or without the local flow):
  /// F_local = −a0 q̈ − b0 q̇ − c0 q.
  [[nodiscard]] const MatrixX& local_damping() const { return local_damping_; }
  /// c0 holds the steady-pressure restoring of the rigid modes too when
  /// WaveRunOptions::steady_pressure_restoring is set.
  [[nodiscard]] const MatrixX& local_restoring() const { return local_restoring_; }
  /// The steady force ∬ p_s h_j·n dS of every mode on the whole mean hull (N, N m; zero at U = 0 and
  /// for the uniform flow), p_s = ρ(W·∇Φ − ½|∇Φ|²); part of force() with WaveRunOptions::steady_force.
  [[nodiscard]] const VectorX& steady_force() const { return steady_force_; }
  [[nodiscard]] double stable_time_step() const;
  [[nodiscard]] long long unknowns() const { return unknowns_; }
  [[nodiscard]] double setup_seconds() const { return setup_seconds_; }

 private:
  [[nodiscard]] VectorX force_at(const FreeSurfaceState& state) const;
  [[nodiscard]] VectorX froude_krylov_force_at(double time) const;

  ParityGroupFlow(const ParityGroupFlow& other);  ///< twin()

  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::vector<BodyMode> modes_;
  std::size_t num_moving_ = 0;
  MatrixX added_mass_infinite_;
  MatrixX local_damping_;
  MatrixX local_restoring_;
  VectorX steady_force_;
  long long unknowns_ = 0;
  double setup_seconds_ = 0.0;
};

/// Checks the stored part of a body mesh for a wave run: below z = 0 with normals into the body
/// (validate_body_panels) and inside the quarter x, y ≥ 0 or the half y ≥ 0. Throws core::InputError.
void validate_stored_part(const std::vector<Panel>& body, bool fore_aft_symmetric, const char* kind);

/// The parity groups of a dof list (dof indices per group, ordered as std::map keys).
struct DofGroup {
  DofParity parity;
  std::vector<Eigen::Index> members;  ///< indices into the dof list
};
/// With fore_aft_symmetric false (half bodies) only the parity about y = 0 separates the groups
/// (the x-plane parity of every group is then Parity::none).
[[nodiscard]] std::vector<DofGroup> group_dofs_by_parity(const std::vector<RigidDof>& dofs,
                                                         bool fore_aft_symmetric = true);
/// The same for body modes (their own parities).
[[nodiscard]] std::vector<DofGroup> group_modes_by_parity(const std::vector<BodyMode>& modes,
                                                          bool fore_aft_symmetric = true);

struct DiffractionResult;

struct DiffractionOptions : WaveRunOptions {
  std::vector<RigidDof> dofs{RigidDof::surge, RigidDof::heave};
  /// Incremental results (optional): called once per frequency, in order, as soon as frequency
  /// index `frequency` is done for every dof (during the last parity group's runs), with the result
  /// so far (exciting_force[frequency] and froude_krylov_force[frequency] are final).
  std::function<void(Eigen::Index frequency, const DiffractionResult& so_far)> on_frequency_done;
};

struct DiffractionResult {
  std::vector<RigidDof> dofs;
  VectorX frequencies;  ///< ω, rad/s
  /// X_j per unit wave amplitude (N/m, N m/m), per frequency × dof, convention above.
  std::vector<std::vector<std::complex<double>>> exciting_force;
  /// Froude–Krylov part alone (same convention), per frequency × dof.
  std::vector<std::vector<std::complex<double>>> froude_krylov_force;
  VectorX times;                      ///< t of the last frequency's run, s
  std::vector<VectorX> force_series;  ///< F_j(t) of the last frequency (per dof, wave amplitude A)
  double stable_time_step = 0.0;
  long long steps = 0;
  long long unknowns = 0;
  double setup_seconds = 0.0;
  double marching_seconds = 0.0;
};

/// Quarter meshes (x ≥ 0, y ≥ 0) of a doubly symmetric body and its free surface.
[[nodiscard]] DiffractionResult compute_diffraction(const std::vector<Panel>& body_quarter,
                                                    const std::vector<Panel>& free_surface_quarter,
                                                    const DiffractionOptions& options);

/// Haskind relation in deep water for an axisymmetric body (unit wave amplitude; Newman 1977
/// §6.18, B_jj = k/(8πρgV_g)∫|X_j(β)|²dβ with V_g = g/2ω): heave B33 = ωk|X3|²/(2ρg²), surge and
/// sway B11 = ωk|X1|²/(4ρg²) (|X1(β)| = |X1(0)| |cos β|). Returns |X| from B for `dof`.
[[nodiscard]] double haskind_exciting_force(RigidDof dof, double damping, double omega, double density,
                                            double gravity);

}  // namespace hydroflex::rankine
