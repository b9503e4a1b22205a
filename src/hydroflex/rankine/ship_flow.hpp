/// @file
/// ShipFlow: the steppable Rankine flow around a ship (or any body whose stored part is a half or a
/// quarter, WaveRunOptions::fore_aft_symmetric) for a list of body modes — rigid dofs and elastic
/// modes alike (rigid_modes.hpp) — in every parity group they fall into (diffraction_solver.hpp:
/// ParityGroupFlow per group, both parities of a half body for any heading). It owns the LU /
/// Dirichlet-to-Neumann data and the free-surface state and is the one time loop element that the
/// batch solvers (compute_diffraction, compute_motions, compute_forced_radiation) and the coupled
/// hydroelastic run share.
///
/// Time levels (the staggered free-surface scheme, free_surface_marcher.hpp): the committed state is
/// at t_n; compute(q̇^{n+½}, q^{n+½}) returns the free surface at t_{n+1} and the fluid force there,
///   F^{n+1} = F_memory + F_exciting (+ F_FK),   without the local part −a0 q̈ − b0 q̇ − c0 q,
/// which the structural equation takes on its left side with added_mass_infinite(), local_damping()
/// and local_restoring(). compute() has no side effects (call it once per coupling iteration);
/// commit() accepts one computed step.
#pragma once

#include <memory>
#include <vector>

#include "hydroflex/core/state_buffer.hpp"
#include "hydroflex/rankine/diffraction_solver.hpp"

namespace hydroflex::rankine {

class ShipFlow {
 public:
  /// `body_part`, `free_surface_part`: the stored part of the mean wetted body and its free surface;
  /// `with_local_flow` false: a fixed body (diffraction; no local problems, no a0). `load_modes` do
  /// not move: only their generalised forces are computed (load_force(), Step::load_force) with their
  /// rows of a0, b0, c0 against the moving modes — the hinge modes of sectional loads, whose
  /// generalised force is the bending moment or shear force of the pressure on the part of the hull
  /// forward of a cut. One adjoint solve per load mode (two at speed), no local problem.
  ShipFlow(const std::vector<Panel>& body_part, const std::vector<Panel>& free_surface_part,
           std::vector<BodyMode> modes, const WaveRunOptions& options, bool with_local_flow = true,
           std::vector<BodyMode> load_modes = {});
  ~ShipFlow();
  ShipFlow& operator=(const ShipFlow&) = delete;

  /// A second flow of the same body, modes and options whose set-up is this one's, not recomputed:
  /// the LU and Dirichlet-to-Neumann matrix of every parity group and the factorised advection
  /// steps are shared (read-only after construction, so the two may be computed on two threads at
  /// once); the wave patterns and the local-flow data are copied. Its state starts as a copy of this one's
  /// and is stepped independently (`split_whipping`: the same ship without slamming). The shared
  /// data is reference-counted: either flow may be destroyed first.
  [[nodiscard]] std::unique_ptr<ShipFlow> twin() const;

  [[nodiscard]] const std::vector<BodyMode>& modes() const { return modes_; }
  [[nodiscard]] Eigen::Index num_modes() const { return static_cast<Eigen::Index>(modes_.size()); }
  [[nodiscard]] const std::vector<DofGroup>& groups() const { return groups_; }
  /// The committed free-surface state of parity group `group` (index into groups()).
  [[nodiscard]] const FreeSurfaceState& free_surface_state(std::size_t group) const {
    return flows_.at(group)->free_surface_state();
  }
  [[nodiscard]] const std::vector<BodyMode>& load_modes() const { return load_modes_; }

  /// Calm water at t = 0 with the wave of frequency index `frequency` (negative: none).
  void start(Eigen::Index frequency);
  /// Calm water at t = 0 with the irregular sea of WaveRunOptions::components.
  void start_sea();
  [[nodiscard]] double time() const;
  [[nodiscard]] long long step_index() const;
  /// At the committed t_n, per mode (ParityGroupFlow::force / froude_krylov_force).
  [[nodiscard]] VectorX force() const;
  [[nodiscard]] VectorX froude_krylov_force() const;
  /// Generalised force of every load mode at t_n (as force(): without the local part).
  [[nodiscard]] VectorX load_force() const;
  /// The linear Froude–Krylov part of load_force() at t_n.
  [[nodiscard]] VectorX load_froude_krylov_force() const;

  /// The linear pressure on the mean body at the committed t_n (BodyPressure: the stored part and
  /// its images): the incident wave's once, every parity group's disturbance summed (a group that
  /// no mode falls into is not computed: in oblique waves a ship of even modes alone has no odd
  /// diffraction). q, q̇, q̈ of every mode (empty: zero) give the local flow's pressure, so that
  /// Σ p n_j dS = force() − (a0 q̈ + b0 q̇ + c0 q)_j to round-off (constant panels; at speed with
  /// WaveRunOptions::hull_advection = gradient, the default and the pressure's form of W_Φ·∇φ;
  /// with tuck the two differ by the discretisation error of that term).
  /// ParityGroupFlow::disturbance_pressure: one or two back-substitutions per group.
  [[nodiscard]] BodyPressure body_pressure(const VectorX& displacement = VectorX(),
                                           const VectorX& velocity = VectorX(),
                                           const VectorX& acceleration = VectorX()) const;

  struct Step {
    std::vector<ParityGroupFlow::Step> groups;
    VectorX force;                     ///< at t_{n+1}, per mode
    VectorX froude_krylov_force;       ///< at t_{n+1}, per mode
    VectorX load_force;                ///< at t_{n+1}, per load mode
    VectorX load_froude_krylov_force;  ///< its linear Froude–Krylov part
    double time = 0.0;                 ///< t_{n+1}, s
  };
  /// q̇ and q of every mode at t_{n+½} (empty velocity: fixed body; empty displacement: 0). Pure.
  [[nodiscard]] Step compute(const VectorX& velocity, const VectorX& displacement = VectorX()) const;
  void commit(Step step);
  /// Form the next step's Dirichlet-to-Neumann product of computed steps (each of the flow beside it)
  /// before they are committed: for twins (twin()) in one pass over each group's matrix for all of
  /// them, half the memory traffic of two commits. Optional: commit() forms what is missing.
  static void form_normal_derivatives(const std::vector<std::pair<const ShipFlow*, Step*>>& steps);
  /// The committed state (every group's free surface and step) appended to `out`, and its restore
  /// after start() of the same frequency (core::InputError "checkpoint" when it does not fit).
  void append_state(core::StateWriter& out) const;
  void restore_state(core::StateReader& in);

  /// Modes × modes (zero across parity groups).
  [[nodiscard]] const MatrixX& added_mass_infinite() const { return added_mass_infinite_; }
  [[nodiscard]] const MatrixX& local_damping() const { return local_damping_; }
  [[nodiscard]] const MatrixX& local_restoring() const { return local_restoring_; }
  /// Load modes × modes: the local flow's a0, b0, c0 rows of the load modes.
  [[nodiscard]] const MatrixX& load_added_mass_infinite() const { return load_added_mass_infinite_; }
  [[nodiscard]] const MatrixX& load_local_damping() const { return load_local_damping_; }
  [[nodiscard]] const MatrixX& load_local_restoring() const { return load_local_restoring_; }
  /// The steady force of the double body's steady pressure on every mode and load mode (N, N m;
  /// ParityGroupFlow::steady_force).
  [[nodiscard]] const VectorX& steady_force() const { return steady_force_; }
  [[nodiscard]] const VectorX& load_steady_force() const { return load_steady_force_; }
  [[nodiscard]] double stable_time_step() const;
  [[nodiscard]] double time_step() const { return time_step_; }
  [[nodiscard]] long long unknowns() const;
  [[nodiscard]] double setup_seconds() const;

 private:
  ShipFlow(const ShipFlow& other);  ///< twin()
  void gather(const std::vector<VectorX>& per_group, VectorX& moving, VectorX& loads) const;
  /// A per-group quantity at t_n gathered over the moving modes (or the load modes).
  [[nodiscard]] VectorX gathered(VectorX (ParityGroupFlow::*per_group)() const, bool of_loads) const;

  std::vector<BodyMode> modes_;
  std::vector<BodyMode> load_modes_;
  std::vector<std::vector<Eigen::Index>> load_members_;  ///< per group: indices into load_modes_
  double time_step_ = 0.0;
  std::vector<DofGroup> groups_;
  std::vector<std::unique_ptr<ParityGroupFlow>> flows_;
  MatrixX added_mass_infinite_;
  MatrixX local_damping_;
  MatrixX local_restoring_;
  MatrixX load_added_mass_infinite_;
  MatrixX load_local_damping_;
  MatrixX load_local_restoring_;
  VectorX steady_force_;
  VectorX load_steady_force_;
};

/// A ShipFlow of these arguments (its constructor's), or, when `set_up` is not null, set_up's
/// twin (ShipFlow::twin): the set-up of another ship of the same body, modes and options, reused
/// (its mode and load-mode names are checked against these).
[[nodiscard]] std::unique_ptr<ShipFlow> make_ship_flow(const std::vector<Panel>& body_part,
                                                       const std::vector<Panel>& free_surface_part,
                                                       std::vector<BodyMode> modes,
                                                       const WaveRunOptions& options, bool with_local_flow,
                                                       std::vector<BodyMode> load_modes,
                                                       const ShipFlow* set_up);

}  // namespace hydroflex::rankine
