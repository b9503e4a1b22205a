/// @file
/// Weakly nonlinear Froude–Krylov and restoring loads (issue 10 item 4; method.md §3.4): the
/// incident-wave pressure and the hydrostatic pressure integrated over the instantaneous wetted
/// surface of the whole hull up to the deck, the body in its current rigid-body position, clipped
/// by the incident-wave surface z = ζ_I(x, y, t):
///
///   p = p_FK + p_hs,   p_FK = −ρ(∂t − U∂x)φ_I (IncidentWave::dynamic_pressure),   p_hs = −ρ g z
///   F = ∬_{S_B(t)} p n dS,   M = ∬_{S_B(t)} p (x − x_ref) × n dS,   n into the hull
///
/// in the ship frame of method.md §1 (translating with U, not rotating; U and the heading enter
/// through the encounter phase of the IncidentWave). Above z = 0, under a crest, the incident
/// pressure is stretched (docs/theory/rankine.md §11): `linear` holds p_FK at its z = 0 value, so
/// that p = ρ g (ζ_I − z) for linear waves; `wheeler` evaluates p_FK at z − ζ_I (Wheeler 1970,
/// deep water) for every wetted z, so that the total pressure is zero on z = ζ_I for linear waves.
///
/// Usage in a time loop: construct once per hull; compute() is const (it changes nothing the
/// caller can observe; the clipping buffers it reuses are a cache, so one object serves one thread)
/// and does not allocate once its buffers have grown. The wetted panels are integrated in parallel
/// (OpenMP): the IncidentWave's const member functions are called from several threads. With
/// `restoring` and `froude_krylov` the integral replaces the linear restoring C·q and the linear
/// Froude–Krylov force; the weight of the body is the caller's (structure/: the mass distribution).
///
/// A deformed hull (the flexible ship, docs/theory/hydroelastic.md §6): every vertex X of the mesh
/// at rest moves to x = R (X + d(X)) + ξ_T, d the elastic deflection; the moved mesh (flat panels
/// between the moved vertices) is clipped by ζ_I and integrated as above, and the generalised
/// forces F_j = ∬ p h_j(x)·n dS on any body modes h_j, evaluated at the current position x (the
/// definition under the linear generalised restoring, hydroelastic/generalized_restoring.hpp).
#pragma once

#include <array>
#include <functional>
#include <vector>

#include "hydroflex/core/constants.hpp"
#include "hydroflex/geometry/hull_mesh.hpp"
#include "hydroflex/geometry/wetted_surface.hpp"
#include "hydroflex/rankine/rigid_modes.hpp"
#include "hydroflex/waves/incident_wave.hpp"

namespace hydroflex::rankine {

/// Pressure of the incident wave above the calm waterline (z > 0, under a crest).
enum class CrestStretching {
  linear,   ///< p_FK(x, y, z > 0) = p_FK(x, y, 0)
  wheeler,  ///< p_FK(x, y, z) evaluated at z − ζ_I(x, y, t) for every wetted z (deep water)
};

struct NonlinearFroudeKrylovOptions {
  double density = core::kSeawaterDensity;  ///< kg/m³
  double gravity = core::kGravity;          ///< m/s²
  bool froude_krylov = true;                ///< include p_FK and clip by ζ_I (false: clip by z = 0, no p_FK)
  bool restoring = true;                    ///< include the hydrostatic pressure −ρ g z
  CrestStretching stretching = CrestStretching::linear;
  /// Subtract the calm-water integral of the hull at rest (ξ = 0, no wave) from force and moment:
  /// the wave- and motion-induced part, for a linear problem that assumes the still-water balance.
  bool subtract_still_water = false;
  core::Vec3 moment_reference = core::Vec3::Zero();  ///< the moments are about this ship-frame point, m
};

/// Load of the pressure on the wetted part of one hull panel, posed (ship frame).
struct PanelPressureLoad {
  std::size_t source_panel = 0;              ///< index in the hull mesh given to the constructor
  core::Vec3 centroid = core::Vec3::Zero();  ///< of the wetted part, m
  core::Vec3 force = core::Vec3::Zero();     ///< ∬ p n dS over the wetted part, N
  core::Vec3 moment = core::Vec3::Zero();    ///< ∬ p (x − centroid) × n dS, N m
};

struct NonlinearFroudeKrylovLoads {
  /// (F_x, F_y, F_z, M_x, M_y, M_z): the generalised forces of the rigid modes about the moment
  /// reference (still water subtracted when asked), N and N m.
  std::array<double, 6> generalised_force{};
  double wetted_area = 0.0;  ///< m²
  /// Per wetted panel, of the total pressure (the still water is never subtracted here).
  std::vector<PanelPressureLoad> panels;
  /// ∬ p h_j(x)·n dS per body mode of the deformed-hull compute() (empty otherwise), of the total
  /// pressure (the still water is never subtracted here), N per unit modal coordinate.
  core::VectorX modal_force;
};

/// The elastic deflection d(X) of a point X of the hull at rest (ship frame), m; applied before the
/// rigid pose.
using HullDeformation = std::function<core::Vec3(const core::Vec3& point)>;

class NonlinearFroudeKrylov {
 public:
  /// `hull` in the ship frame at rest (ξ = 0: calm-water floating position, z = 0 the waterplane),
  /// meshed up to the deck; a half hull is made full (the instantaneous surface is not symmetric
  /// for oblique waves or roll). @throws core::InputError for invalid options.
  NonlinearFroudeKrylov(const geometry::HullMesh& hull, const NonlinearFroudeKrylovOptions& options);

  /// Loads for the rigid-body position ξ1…ξ6 about the ship-frame origin (RigidTransform::from_motions)
  /// at time t; `wave` may be null (calm water). Results into `loads` (its buffers are reused).
  void compute(const std::array<double, 6>& motions, double time, const waves::IncidentWave* wave,
               NonlinearFroudeKrylovLoads& loads) const;
  [[nodiscard]] NonlinearFroudeKrylovLoads compute(const std::array<double, 6>& motions, double time,
                                                   const waves::IncidentWave* wave) const;
  /// Loads on the deformed hull: each vertex X moved to R (X + deformation(X)) + ξ_T (`deformation`
  /// may be empty: rigid), and the generalised forces on `modes` (loads.modal_force). The panel
  /// loads and generalised_force are those of the moved mesh. Copies the mesh once per call.
  void compute(const std::array<double, 6>& motions, const HullDeformation& deformation,
               const std::vector<BodyMode>& modes, double time, const waves::IncidentWave* wave,
               NonlinearFroudeKrylovLoads& loads) const;

  /// The calm-water integral at rest (never subtracted), as generalised_force.
  [[nodiscard]] const std::array<double, 6>& still_water() const { return still_water_; }
  [[nodiscard]] const geometry::HullMesh& hull() const { return hull_; }
  [[nodiscard]] const NonlinearFroudeKrylovOptions& options() const { return options_; }

 private:
  void integrate(const std::array<double, 6>& motions, double time, const waves::IncidentWave* wave,
                 bool subtract, NonlinearFroudeKrylovLoads& loads) const;
  /// The pressure of `wet` (points in the frame of its mesh, mapped by `pose`) into `loads`, with the
  /// generalised forces on `modes` when given.
  void integrate_wetted(const geometry::WettedSurface& wet, const geometry::RigidTransform& pose, double time,
                        const waves::IncidentWave* incident, const std::vector<BodyMode>* modes,
                        bool subtract, NonlinearFroudeKrylovLoads& loads) const;
  geometry::HullMesh hull_;
  NonlinearFroudeKrylovOptions options_;
  std::array<double, 6> still_water_{};
  mutable geometry::WettedSurfaceBuilder builder_;  // clipping buffers, a cache
  mutable std::vector<double> panel_modal_;         // per wetted panel × mode, a cache
};

}  // namespace hydroflex::rankine
