/// @file
/// ModalShip: the flexible ship as rigid dofs plus the hull girder's elastic modes, coupled in time
/// with the Rankine flow (issue 12 Variant B; seed eqs. 30–34; method.md §5.2, §6). The structural
/// system in the modal coordinates q = (rigid dofs, elastic modes) is
///   (M_s + a0) q̈ + (D_s + b0) q̇ + (K_s + C + c0 + K_springs) q = F_flow + F_external,
/// M_s = Ψᵀ M Ψ and K_s = Ψᵀ K Ψ from the beam (Ψ = [rigid motions about the origin, dry modes]),
/// D_s = 2ζΩ on the elastic modes, C the generalised hydrostatic and gravity restoring
/// (generalized_restoring.hpp), a0, b0, c0 and F_flow from rankine::ShipFlow with the modes as
/// body modes (girder_modes.hpp); F_external is any further load (slamming, issue 12 item 4).
/// With use_nonlinear_loads() the weakly nonlinear Froude–Krylov and restoring on the deformed hull
/// (modal_nonlinear_loads.hpp, still water subtracted) replace C q and the flow's linear FK force,
/// on the modes and on the cut modes (docs/theory/hydroelastic.md §6).
///
/// Time scheme: the velocity Verlet of the rigid motions (rankine/motion_solver.hpp), staggered with
/// the free surface, a0 on the left and the velocity terms implicit:
///   v½ = v + ½Δt a;  q' = q + Δt v½;  flow step with (v½, q + ½Δt v½);
///   (M_s + a0 + ½Δt(D_s + b0)) a' = F' − (K_s + C + c0 + K_springs) q' − (D_s + b0) v½;  v' = v½ + ½Δt a'.
/// compute() returns the next state without changing anything; commit() accepts it.
///
/// Time-step limits: the explicit scheme is stable for ω_max Δt < 2, ω_max the highest wet natural
/// frequency with a0 (wet_frequencies()); a larger step is refused (core::InputError on
/// time.time_step), and fewer than 20 steps per period of the highest mode are warned about (the
/// Verlet period error (ωΔt)²/24 exceeds 4 % there).
///
/// ABM4 (ModalShipOptions::integrator, seed eq. 34; method.md §5.3; docs/theory/hydroelastic.md §3):
/// y = (q, q̇) stepped by coupling::Abm4Integrator in PECE mode with (M_s + a0) on the left (its
/// symmetric part; the antisymmetric rest of a0, discretisation error, stays on the right with the
/// iterate's q̈), the acceleration iterated (Abm4Acceleration::iterated) and the ramped start-up
/// (AB1/AM2, AB2/AM3, AB3/AM4: every evaluation is at t_{n+1}, the one time the flow can reach from
/// its committed t_n). Each evaluation at t_{n+1} with the trial (q, q̇) calls the flow's pure
/// compute() with the body state at t_{n+½} that the trial implies, the midpoint of the cubic
/// Hermite through (q_n, q̇_n) and (q, q̇):
///   q^{n+½} = ½(q_n + q) + (Δt/8)(q̇_n − q̇),   q̇^{n+½} = (3/(2Δt))(q − q_n) − ¼(q̇_n + q̇)
/// (O(Δt⁴) and O(Δt³) off; the flow's free surface is staggered with its source at t_{n+½}), so the
/// flow is inside the coupling iteration: two flow steps per time step (predictor, corrector), each
/// reused by the iterations of q̈ at the same trial state; the corrector's is committed. Stability:
/// a step is refused when ρ(Δt λ) > kAbm4GrowthLimit (coupling::abm4_amplification) for an eigenvalue
/// λ of the first-order modal system (from Δtλ ≈ −1.29 on the real axis, abm4_undamped_step_limit()
/// on the imaginary one), and Δt ω_max > kAbm4RecommendedStep is warned about (method.md §5.3: the
/// weak instability of the imaginary axis grows there unless damped).
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "hydroflex/coupling/abm4_integrator.hpp"
#include "hydroflex/hydroelastic/generalized_restoring.hpp"
#include "hydroflex/hydroelastic/girder_modes.hpp"
#include "hydroflex/hydroelastic/modal_nonlinear_loads.hpp"
#include "hydroflex/rankine/load_modes.hpp"
#include "hydroflex/rankine/ship_flow.hpp"

namespace hydroflex::hydroelastic {

/// The time scheme of the modal equations (file comment).
enum class StructureIntegrator { verlet, abm4 };

/// ABM4: the largest growth per step ρ(Δt λ) accepted for a mode, and Δt ω_max above which the step
/// is warned about (method.md §5.3; file comment).
inline constexpr double kAbm4GrowthLimit = 1.005;
inline constexpr double kAbm4RecommendedStep = 0.3;
/// Δt ω where an undamped mode (λ = iω) first grows by more than kAbm4GrowthLimit per step.
[[nodiscard]] double abm4_undamped_step_limit();

struct ModalShipOptions {
  StructureIntegrator integrator = StructureIntegrator::verlet;
  std::vector<rankine::RigidDof> rigid_dofs{rankine::RigidDof::heave, rankine::RigidDof::pitch};
  std::size_t elastic_modes = 2;  ///< lowest vertical bending dry modes
  double damping_ratio = 0.02;    ///< ζ of every elastic mode (structural damping)
  /// External springs on the rigid dofs (6 × 6 about the origin; empty: none), e.g. a tank model's
  /// soft mooring.
  core::MatrixX springs;
  /// x of the sectional-load cuts (ship frame; beam nodes), for section_loads().
  std::vector<double> cuts_x;
  /// Fixed-point iterations on the acceleration per step (Aitken-relaxed) for external loads that
  /// depend on it (the slamming's added-mass part ρḧPw): 1 = explicit (the load sees a^n); more
  /// iterate until the relative change of q̈ is below coupling_tolerance. The flow's step is computed
  /// once per step (it depends on v^{n+½} and q^{n+½} only).
  /// ABM4: the acceleration is always iterated in every evaluation (at least the call that confirms
  /// the first); coupling_iterations (when > 1, else 20) is the limit of force calls per evaluation
  /// and coupling_tolerance that of ‖G(q̈) − q̈‖ relative to the size of the force terms. An
  /// evaluation that does not converge goes on (Step::residual reports it).
  int coupling_iterations = 1;
  double coupling_tolerance = 1e-8;
  /// false: the elastic modes move the fluid through their local flow alone (the infinite-frequency
  /// added mass a0 and, at speed, b0 and c0) and do not force the free surface, i.e. they radiate no
  /// waves; the waves' pressure still loads them. docs/theory/hydroelastic.md §8: the wave damping of
  /// the 2-node mode is of order e^{−2kT} (kT ≈ 10 for a containership), while on a free-surface grid
  /// coarser than its waves the forcing only excites grid modes that the filter removes.
  bool elastic_wave_radiation = true;
  /// true: of the forward-speed local damping b0 only its antisymmetric part acts between an elastic
  /// mode and any mode. By Tuck's theorem b0_jk = ρ∬(M_k n_j − N_k m_j) dS is antisymmetric for the
  /// double-body flow (its diagonal vanishes by Green's reciprocity: the local flow does no net work
  /// on a mode), so the symmetric part of the discrete b0 is discretisation error; on the elastic
  /// modes, whose true damping is the structure's alone, it is of the size of that damping (docs/
  /// theory/hydroelastic.md §9). false: b0 as computed. The rigid block is always as computed.
  bool antisymmetric_elastic_local_damping = true;
};

/// Vertical shear force and bending moment at a cut (structure/sectional_loads.hpp convention: what
/// the fore part exerts on the aft part; M_y > 0 hogging).
struct CutLoads {
  double vertical_shear_force = 0.0;     ///< N
  double vertical_bending_moment = 0.0;  ///< N m
};

/// Extra generalised forces (per mode) at time t for the motions q, velocities v and accelerations a.
/// In a step the ship passes q^{n+1}, the estimate v^{n+½} + ½Δt a^n of v^{n+1} and a^n (the
/// acceleration being solved for is not known yet: an explicit coupling, as for the flow). With ABM4
/// it gets each evaluation's trial state at t_{n+1} and the iterate of q̈ (ModalShipOptions).
using ModalLoad = std::function<core::VectorX(double time, const core::VectorX& q, const core::VectorX& v,
                                              const core::VectorX& a)>;

class ModalShip {
 public:
  /// `body_half`, `free_surface_half`: the ship path's half meshes (rankine::ship_mesh) in the frame
  /// of the beam (origin at the reference point); `flow` their wave-run settings (half body).
  /// Throws core::InputError for an unknown setting (keys of the hydroelastic case). `shared_flow`
  /// (optional): the flow of another ship made with the same arguments, whose set-up this ship's
  /// flow shares instead of repeating it (rankine::ShipFlow::twin; `split_whipping`'s ship
  /// without slamming); it must not have been started.
  ModalShip(const std::vector<rankine::Panel>& body_half,
            const std::vector<rankine::Panel>& free_surface_half, const rankine::WaveRunOptions& flow,
            const structure::TimoshenkoBeam& beam, const structure::DryModes& dry_modes,
            ModalShipOptions options, const rankine::ShipFlow* shared_flow = nullptr);
  ~ModalShip();
  ModalShip(const ModalShip&) = delete;
  ModalShip& operator=(const ModalShip&) = delete;

  [[nodiscard]] const std::vector<rankine::BodyMode>& modes() const;
  [[nodiscard]] std::size_t num_rigid() const { return options_.rigid_dofs.size(); }
  [[nodiscard]] std::size_t num_elastic() const { return elastic_index_.size(); }
  /// Dry angular frequencies of the elastic modes, rad/s.
  [[nodiscard]] core::VectorX dry_frequencies() const;
  [[nodiscard]] const core::MatrixX& mass() const { return mass_; }
  [[nodiscard]] const core::MatrixX& structural_stiffness() const { return stiffness_; }
  [[nodiscard]] const core::MatrixX& structural_damping() const { return damping_; }
  [[nodiscard]] const core::MatrixX& restoring() const { return restoring_; }
  [[nodiscard]] const rankine::ShipFlow& flow() const { return *flow_; }
  /// Wet natural frequencies with the infinite-frequency added mass, rad/s: eig(K_s + C + c0,
  /// M_s + a0) of the symmetric parts, each assigned to the mode that dominates its eigenvector
  /// (per mode; 0 where no eigenvector is dominated by it).
  [[nodiscard]] const core::VectorX& wet_frequencies() const { return wet_frequencies_; }
  /// The diagonal of the computed forward-speed local damping b0 of each mode as a damping ratio of
  /// its wet mode, b0_kk / (2 ω_k (M + a0)_kk) (0 at zero speed; before the antisymmetric part is
  /// kept, ModalShipOptions::antisymmetric_elastic_local_damping; NaN for a rigid mode without
  /// a natural frequency).
  [[nodiscard]] const core::VectorX& local_damping_ratios() const { return local_damping_ratios_; }
  /// The largest ρ(Δt λ) of the time scheme over the eigenvalues λ of the first-order modal system
  /// (ABM4: abm4_amplification; Verlet: 0, its limit is ω_max Δt < 2).
  [[nodiscard]] double amplification() const { return amplification_; }
  [[nodiscard]] StructureIntegrator integrator() const { return options_.integrator; }

  struct State {
    double time = 0.0;
    core::VectorX displacement;  ///< q
    core::VectorX velocity;      ///< q̇
    core::VectorX acceleration;  ///< q̈
    /// The fluid's generalised force on the cut modes without the local part: ShipFlow::load_force,
    /// with the nonlinear loads its linear FK replaced by the nonlinear FK, restoring and weight.
    core::VectorX load_force;
  };
  struct Step {
    State state;
    rankine::ShipFlow::Step flow;
    int iterations = 1;     ///< evaluations of the external load (ABM4: force calls of the step)
    double residual = 0.0;  ///< relative change of q̈ in the last iteration (0 when explicit)
    std::optional<coupling::Abm4Step> abm4;  ///< the integrator's step (ABM4 only)
  };
  /// Weakly nonlinear FK and restoring on the deformed hull in place of C q and the linear FK force
  /// (docs/theory/hydroelastic.md §6); call before start(). `hull`: the hull up to the deck in the
  /// ship's frame at rest; `wave`: the incident wave the flow sees (the same amplitude, frequency,
  /// heading and ramp; lent; null: calm water).
  void use_nonlinear_loads(const geometry::HullMesh& hull, const waves::IncidentWave* wave,
                           rankine::CrestStretching stretching = rankine::CrestStretching::linear);
  /// The nonlinear loads in use (null: linear).
  [[nodiscard]] const ModalNonlinearLoads* nonlinear_loads() const { return nonlinear_.get(); }
  /// Calm water at t = 0 with the wave of frequency index `frequency` (negative: none), q(0) = q0
  /// and q̇(0) = v0 (empty: 0).
  void start(Eigen::Index frequency, const core::VectorX& q0 = {}, const core::VectorX& v0 = {},
             const ModalLoad& external = {});
  /// The same with the irregular sea of the flow options' `components` (rankine::WaveRunOptions).
  void start_sea(const core::VectorX& q0 = {}, const core::VectorX& v0 = {}, const ModalLoad& external = {});
  [[nodiscard]] Step compute(const ModalLoad& external = {}) const;
  void commit(Step step);
  [[nodiscard]] const State& state() const { return state_; }
  /// The committed state (structure and flow) appended to `out`; restore_state() continues from it
  /// after start() with the same frequency (core::InputError "checkpoint" when it does not fit).
  void append_state(core::StateWriter& out) const;
  void restore_state(core::StateReader& in);

  /// Vertical displacement of mode k per unit coordinate at x on the centreline (rigid heave 1,
  /// pitch −x, surge 0; elastic: the beam's w) and its slope and curvature along x.
  [[nodiscard]] double mode_deflection(std::size_t mode, double x) const;
  [[nodiscard]] double mode_slope(std::size_t mode, double x) const;
  /// The elastic part of q as a beam vector (free DOFs): Σ_k q_k φ_k over the elastic modes.
  [[nodiscard]] core::VectorX elastic_beam_vector(const core::VectorX& q) const;
  /// Vertical bending moment at beam node `cut_node` by modal superposition, M_y (N m, hogging
  /// positive, structure/sectional_loads.hpp): the element forces of the elastic deflection.
  [[nodiscard]] double vertical_bending_moment(const core::VectorX& q, std::size_t cut_node) const;
  /// The cut modes (two per cut of options.cuts_x: shear, bending; section_cut_modes).
  [[nodiscard]] const std::vector<rankine::BodyMode>& cut_modes() const { return cut_modes_; }
  /// Sectional loads at every cut by force summation on the part forward of it (docs/theory/
  /// hydroelastic.md §5): the flow's generalised force on the cut modes, minus their local-flow rows
  /// (a0 q̈ + b0 q̇ + c0 q) and restoring rows (C q), minus the inertia of the fore part (M q̈), plus
  /// `external` (the generalised force of further loads on the cut modes, e.g. slamming; empty:
  /// none). Wave-induced part only (the still-water loads are not included).
  [[nodiscard]] std::vector<CutLoads> section_loads(const State& state,
                                                    const core::VectorX& external = {}) const;

 private:
  /// The state at t = 0 after the flow's start: q0, v0 and q̈(0) from the forces there.
  void begin(const core::VectorX& q0, const core::VectorX& v0, const ModalLoad& external);
  [[nodiscard]] core::VectorX acceleration(const core::VectorX& force, const core::VectorX& q,
                                           const core::VectorX& v_half, bool start) const;
  /// The ABM4 step (ModalShipOptions::integrator).
  [[nodiscard]] Step compute_abm4(const ModalLoad& external) const;
  /// The flow's step for the body velocity and displacement at t_{n+½} (elastic parts dropped when
  /// the elastic modes radiate no waves).
  [[nodiscard]] rankine::ShipFlow::Step flow_step(const core::VectorX& v_half,
                                                  const core::VectorX& q_half) const;
  /// The fluid's generalised forces (modes, cut modes) from the flow's at time t and the motions q:
  /// the flow's own (linear), or with its FK replaced by the nonlinear loads.
  void fluid_forces(double time, const core::VectorX& q, const core::VectorX& flow_force,
                    const core::VectorX& flow_froude_krylov, const core::VectorX& load_force,
                    const core::VectorX& load_froude_krylov, core::VectorX& force,
                    core::VectorX& cut_force) const;

  const structure::TimoshenkoBeam* beam_;
  ModalShipOptions options_;
  std::vector<std::size_t> elastic_index_;
  core::MatrixX shapes_;  ///< beam free DOFs × modes (Ψ)
  core::VectorX dry_frequencies_;
  core::VectorX wet_frequencies_;
  core::MatrixX mass_, stiffness_, damping_, restoring_, springs_;
  core::VectorX local_damping_ratios_;
  core::MatrixX total_stiffness_;  ///< K_s + C + c0 + K_springs
  core::MatrixX total_damping_;    ///< D_s + b0
  std::vector<rankine::BodyMode> cut_modes_;
  core::MatrixX cut_restoring_;  ///< cut modes × modes
  core::MatrixX cut_inertia_;    ///< cut modes × modes: ∫_fore h_cut · φ_k dm
  /// The rows of the force summation (rankine::load_mode_forces): C_cut (zero with the nonlinear
  /// loads, whose pressure integral holds the restoring) and M_cut.
  rankine::LoadModeRows cut_rows_;
  std::unique_ptr<rankine::ShipFlow> flow_;
  std::unique_ptr<ModalNonlinearLoads> nonlinear_;
  double density_ = 0.0, gravity_ = 0.0;
  Eigen::PartialPivLU<core::MatrixX> start_inertia_;
  Eigen::PartialPivLU<core::MatrixX> inertia_;
  State state_;
  double time_step_ = 0.0;
  double amplification_ = 0.0;
  /// ABM4: (M_s + a0) split into its symmetric part (the integrator's mass) and the rest.
  core::MatrixX inertia_symmetric_, inertia_skew_;
  std::unique_ptr<coupling::Abm4Integrator> abm4_;
};

/// The steps of two independent ships computed at once (`split_whipping`: the ship with slamming
/// and the same ship without): ModalShip::compute() of each, on two OpenMP threads when the run has
/// them and the flow is large enough to pay for it (1 500 memory unknowns; their inner loops then
/// run on one thread each; the results are those of the calls made one after the other, but for the
/// round-off of the next step's free-surface product, formed for both at once:
/// rankine::ShipFlow::form_normal_derivatives). `second` may be null. Rethrows the first ship's
/// exception, then the second's.
struct ShipPairStep {
  ModalShip::Step first;
  std::optional<ModalShip::Step> second;
};
[[nodiscard]] ShipPairStep compute_ship_pair(const ModalShip& first, const ModalLoad& first_load,
                                             const ModalShip* second);

/// The mass model of a beam as points (element masses at their midpoints and sectional mass centres,
/// point masses), for the weight's restoring.
[[nodiscard]] std::vector<MassPoint> beam_mass_points(const structure::TimoshenkoBeam& beam);

}  // namespace hydroflex::hydroelastic
