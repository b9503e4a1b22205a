/// @file
/// BeamShip: the flexible ship with the beam's nodal DOFs as its structural coordinates, coupled in
/// time with the Rankine flow (issue 12 Variant A; seed eqs. 30–35, Fig. 4; method.md §5.2, §6;
/// docs/theory/hydroelastic.md §10). The coordinates u are the vertical-plane free DOFs of the beam
/// (w and θy of every node, and u where the beam models the axial family and surge is a dof); the
/// flow sees each of them as a body mode (the hull field of the unit nodal vector, Hermite between
/// the nodes: girder_modes.hpp), so that the panels follow the beam nodes. In these coordinates
///   (M + a0) ü + (D + b0) u̇ + (K + C + c0 + K_springs) u = F_flow + F_external,
/// M and K the beam's (restricted to the coordinates), C the generalised hydrostatic and gravity
/// restoring of the nodal modes, a0, b0, c0 and F_flow from rankine::ShipFlow, and the structural
/// damping D = M Φ diag(2ζω_k) Φᵀ M over every elastic dry mode Φ (mass-normalised) of (K, M), so
/// that each elastic mode has the ratio ζ of ModalShip's.
///
/// Time scheme: Newmark-β, average acceleration (γ = ½, β = ¼; unconditionally stable, period
/// error (ωΔt)²/12), a0, b0, c0 on the left in the effective matrix. Per step a fixed-point
/// iteration on u^{n+1}, Aitken-relaxed: the trial u_k gives u̇_k, ü_k (Newmark), the flow's step
/// from (u̇^n + u̇_k)/2 and (u^n + u_k)/2 at t_{n+½} and the external load at the trial state; the
/// Newmark solve with their force gives ũ, and r = ũ − u_k; it stops when ‖r‖ ≤ tolerance ‖ũ‖.
/// compute() returns the step without changing anything; commit() accepts it.
///
/// Outputs in ModalShip's coordinates: q = (Ψᵀ M Ψ)⁻¹ Ψᵀ M u, Ψ = [the rigid motions, the lowest
/// `elastic_modes` vertical bending dry modes], and generalised forces Ψᵀ f.
///
/// With use_nonlinear_loads() the weakly nonlinear Froude–Krylov and restoring on the deformed hull
/// replace C u and the flow's linear FK force, as in ModalShip (docs/theory/hydroelastic.md §6, §10):
/// u is split into its rigid part r = (Rᵀ M R)⁻¹ Rᵀ M u (R the rigid motions), applied as the exact
/// rigid pose, and the rest e = u − R r, the Hermite deflection of the nodes; the pressure on the
/// instantaneous wetted hull and the weight are projected on the nodal fields h_i (the consistent
/// nodal forces ∬ p h_i·n dS − g Σ m h_i,z), still water subtracted, inside the fixed point (at the
/// iterate's u^{n+1}, t_{n+1}).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hydroflex/hydroelastic/modal_ship.hpp"

namespace hydroflex::hydroelastic {

/// The hull fields of the unit vectors of the beam's free DOFs `dofs` (girder_body_modes of those
/// unit vectors, the same values bit for bit), named "w@x", "theta_y@x", "u@x", sharing one
/// evaluation per point: the element and its shape functions at the last point are cached per
/// thread, so that all nodal fields at one point (a pressure projection on the nodes) cost one
/// element search. Self-contained (copies what it needs from the beam).
[[nodiscard]] std::vector<rankine::BodyMode> nodal_body_modes(const structure::TimoshenkoBeam& beam,
                                                              const std::vector<int>& dofs);

struct BeamShipOptions {
  /// The rigid dofs of the outputs (modal_coordinate); surge also brings in the axial DOFs.
  std::vector<rankine::RigidDof> rigid_dofs{rankine::RigidDof::heave, rankine::RigidDof::pitch};
  std::size_t elastic_modes = 2;  ///< vertical bending dry modes of the outputs
  double damping_ratio = 0.02;    ///< ζ of every elastic dry mode (structural damping)
  core::MatrixX springs;          ///< on the rigid dofs, 6 × 6 about the origin (empty: none)
  std::vector<double> cuts_x;     ///< x of the sectional-load cuts (beam nodes)
  /// The fixed-point iteration per step: at most `coupling_iterations` force evaluations, until the
  /// relative change of u^{n+1} is below `coupling_tolerance`. A step that reaches the limit is
  /// accepted (Step::converged false: the caller warns); one whose relative change is 1 or more
  /// (diverging) throws core::NumericalError with the state.
  int coupling_iterations = 20;
  double coupling_tolerance = 1e-8;
  /// false: the flow sees only the rigid part of the motion (the projection on the rigid motions),
  /// as ModalShipOptions::elastic_wave_radiation: the deformation then radiates no waves.
  bool elastic_wave_radiation = true;
  /// true: the forward-speed b0 keeps only its antisymmetric part between an elastic mode and any
  /// mode (ModalShipOptions::antisymmetric_elastic_local_damping), in the modal basis of all dry
  /// modes of (K, M).
  bool antisymmetric_elastic_local_damping = true;
};

class BeamShip {
 public:
  /// As ModalShip's constructor; `dry_modes` give the output modes (the beam's, as for ModalShip).
  /// Throws core::InputError for an unknown setting, a beam that does not cover the wetted hull
  /// (key "structure.beam"), or a flow that is not the half-body ship path. `shared_flow`: as for
  /// ModalShip.
  BeamShip(const std::vector<rankine::Panel>& body_half, const std::vector<rankine::Panel>& free_surface_half,
           const rankine::WaveRunOptions& flow, const structure::TimoshenkoBeam& beam,
           const structure::DryModes& dry_modes, BeamShipOptions options,
           const rankine::ShipFlow* shared_flow = nullptr);
  ~BeamShip();
  BeamShip(const BeamShip&) = delete;
  BeamShip& operator=(const BeamShip&) = delete;

  /// The output modes (rigid dofs, then the elastic dry modes), as ModalShip::modes().
  [[nodiscard]] const std::vector<rankine::BodyMode>& modes() const { return output_modes_; }
  /// The body modes the flow sees: one per structural coordinate, named "w@x", "theta_y@x", "u@x".
  [[nodiscard]] const std::vector<rankine::BodyMode>& nodal_modes() const { return flow_->modes(); }
  [[nodiscard]] std::size_t num_coordinates() const { return dofs_.size(); }
  [[nodiscard]] std::size_t num_rigid() const { return options_.rigid_dofs.size(); }
  [[nodiscard]] std::size_t num_elastic() const { return static_cast<std::size_t>(dry_frequencies_.size()); }
  /// The beam free DOF of each coordinate.
  [[nodiscard]] const std::vector<int>& beam_dofs() const { return dofs_; }
  [[nodiscard]] core::VectorX dry_frequencies() const { return dry_frequencies_; }
  [[nodiscard]] const core::MatrixX& mass() const { return mass_; }
  [[nodiscard]] const core::MatrixX& structural_stiffness() const { return stiffness_; }
  [[nodiscard]] const core::MatrixX& structural_damping() const { return damping_; }
  [[nodiscard]] const core::MatrixX& restoring() const { return restoring_; }
  [[nodiscard]] const rankine::ShipFlow& flow() const { return *flow_; }
  /// Ψ: coordinates × output modes, and the projection (Ψᵀ M Ψ)⁻¹ Ψᵀ M.
  [[nodiscard]] const core::MatrixX& output_shapes() const { return shapes_; }
  [[nodiscard]] core::VectorX modal_coordinates(const core::VectorX& u) const { return projection_ * u; }
  /// The generalised force Ψᵀ f of a force on the coordinates, per output mode.
  [[nodiscard]] core::VectorX modal_force(const core::VectorX& f) const { return shapes_.transpose() * f; }
  /// Ψᵀ a0 Ψ.
  [[nodiscard]] core::MatrixX modal_added_mass() const;
  /// Wet natural frequencies, rad/s: eig(K + C + c0 + K_springs, M + a0) of the symmetric parts in the
  /// nodal coordinates, each assigned to the output mode holding most of its eigenvector's kinetic
  /// energy (when the output modes hold more than half of it; 0 for a mode no eigenvector is assigned to).
  [[nodiscard]] const core::VectorX& wet_frequencies() const { return wet_frequencies_; }
  /// As ModalShip::local_damping_ratios, for the output modes (b0 projected: Ψᵀ b0 Ψ).
  [[nodiscard]] const core::VectorX& local_damping_ratios() const { return local_damping_ratios_; }

  /// Weakly nonlinear FK and restoring on the deformed hull in place of C u and the linear FK force
  /// (file comment; as ModalShip::use_nonlinear_loads); call before start(). `hull`: the hull up to
  /// the deck in the ship's frame at rest; `wave`: the incident wave the flow sees (lent; null: calm).
  void use_nonlinear_loads(const geometry::HullMesh& hull, const waves::IncidentWave* wave,
                           rankine::CrestStretching stretching = rankine::CrestStretching::linear);
  /// The nonlinear loads in use (null: linear); their modes are the rigid dofs, then the nodal fields.
  [[nodiscard]] const ModalNonlinearLoads* nonlinear_loads() const { return nonlinear_.get(); }
  /// The coordinates of the nonlinear loads for u: (r, u − R r), r the rigid part (file comment).
  [[nodiscard]] core::VectorX nonlinear_coordinates(const core::VectorX& u) const;
  /// The hull displacement of u at a point of the hull at rest (Σ u_i h_i, the flow's linear field),
  /// and its rigid part (Σ r_k of the rigid motions): what the ParaView snapshots draw.
  [[nodiscard]] core::Vec3 displacement(const core::VectorX& u, const core::Vec3& point) const;
  [[nodiscard]] core::Vec3 rigid_displacement(const core::VectorX& u, const core::Vec3& point) const;

  struct State {
    double time = 0.0;
    core::VectorX displacement;  ///< u (coordinates)
    core::VectorX velocity;
    core::VectorX acceleration;
    core::VectorX previous_acceleration;  ///< ü^{n−1}, for the predictor
    core::VectorX load_force;             ///< the flow's on the cut modes (as ModalShip::State)
    long long step = 0;
  };
  struct Step {
    State state;
    rankine::ShipFlow::Step flow;
    int iterations = 0;      ///< flow and external-load evaluations
    double residual = 0.0;   ///< ‖r‖ / ‖ũ‖ of the last iteration
    bool converged = false;  ///< residual ≤ coupling_tolerance
  };
  /// Calm water at t = 0 with the wave of frequency index `frequency` (negative: none), the output
  /// modal coordinates q0 and velocities v0 (empty: 0; u = Ψ q0); `external` as in compute().
  void start(Eigen::Index frequency, const core::VectorX& q0 = {}, const core::VectorX& v0 = {},
             const ModalLoad& external = {});
  void start_sea(const core::VectorX& q0 = {}, const core::VectorX& v0 = {}, const ModalLoad& external = {});
  /// The next step. `external`: a force on the coordinates at (t, u, u̇, ü), called once per iterate.
  [[nodiscard]] Step compute(const ModalLoad& external = {}) const;
  void commit(Step step);
  [[nodiscard]] const State& state() const { return state_; }
  void append_state(core::StateWriter& out) const;
  void restore_state(core::StateReader& in);

  /// Vertical displacement of output mode k per unit coordinate at x on the centreline.
  [[nodiscard]] double mode_deflection(std::size_t mode, double x) const;
  [[nodiscard]] const std::vector<rankine::BodyMode>& cut_modes() const { return cut_modes_; }
  /// Sectional loads by force summation, as ModalShip::section_loads (the cut modes' rows against the
  /// nodal modes); `external` the generalised force of further loads on the cut modes.
  [[nodiscard]] std::vector<CutLoads> section_loads(const State& state,
                                                    const core::VectorX& external = {}) const;
  /// Vertical bending moment at beam node `cut_node` from the beam's element forces of u (N m,
  /// hogging positive, structure/sectional_loads.hpp).
  [[nodiscard]] double vertical_bending_moment(const core::VectorX& u, std::size_t cut_node) const;
  /// The beam vector (free DOFs) of coordinates u.
  [[nodiscard]] core::VectorX beam_vector(const core::VectorX& u) const;

 private:
  void begin(const core::VectorX& q0, const core::VectorX& v0, const ModalLoad& external);
  /// Newmark: the state at t_{n+1} for the trial displacement u.
  void from_displacement(const core::VectorX& u, State& next) const;
  /// The fluid's forces (coordinates, cut modes) from the flow's at time t and the displacement u:
  /// the flow's own (linear), or with its FK replaced by the nonlinear loads.
  void fluid_forces(double time, const core::VectorX& u, const core::VectorX& flow_force,
                    const core::VectorX& flow_froude_krylov, const core::VectorX& load_force,
                    const core::VectorX& load_froude_krylov, core::VectorX& force,
                    core::VectorX& cut_force) const;

  const structure::TimoshenkoBeam* beam_;
  BeamShipOptions options_;
  std::vector<int> dofs_;
  core::MatrixX selection_;  ///< beam free DOFs × coordinates (unit columns)
  core::MatrixX shapes_, projection_;
  std::vector<rankine::BodyMode> output_modes_;
  core::VectorX dry_frequencies_, wet_frequencies_, local_damping_ratios_;
  core::MatrixX mass_, stiffness_, damping_, restoring_, springs_;
  core::MatrixX rigid_projection_;  ///< onto the rigid motions (elastic_wave_radiation false)
  core::MatrixX rigid_, to_rigid_;  ///< R (coordinates × rigid dofs) and (Rᵀ M R)⁻¹ Rᵀ M
  core::MatrixX total_mass_, total_damping_, total_stiffness_;
  std::vector<rankine::BodyMode> cut_modes_;
  rankine::LoadModeRows cut_rows_;
  std::unique_ptr<rankine::ShipFlow> flow_;
  std::unique_ptr<ModalNonlinearLoads> nonlinear_;
  double density_ = 0.0, gravity_ = 0.0;
  Eigen::PartialPivLU<core::MatrixX> effective_;  ///< K + 2/Δt (D + b0) + 4/Δt² (M + a0)
  Eigen::PartialPivLU<core::MatrixX> start_inertia_;
  State state_;
  double time_step_ = 0.0;
};

/// The steps of two independent beam ships (split_whipping), one after the other; as
/// compute_ship_pair of ModalShip.
struct BeamShipPairStep {
  BeamShip::Step first;
  std::optional<BeamShip::Step> second;
};
[[nodiscard]] BeamShipPairStep compute_ship_pair(const BeamShip& first, const ModalLoad& first_load,
                                                 const BeamShip* second);

}  // namespace hydroflex::hydroelastic
