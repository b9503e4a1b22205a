/// @file
/// ModalNonlinearLoads: weakly nonlinear Froude–Krylov and restoring on the deformed hull of the
/// flexible ship (issue 12 item 2, seed eq. 31; method.md §3.4; docs/theory/hydroelastic.md §6).
///
/// At modal coordinates q (rigid dofs first, then elastic modes) every vertex X of the hull mesh up
/// to the deck moves to x = R(ξ)(X + Σ_e q_e h_e(X)) + ξ_T: the elastic deflection of the beam's
/// modes, then the exact rigid pose of the rigid dofs (rankine::NonlinearFroudeKrylov, deformed-hull
/// compute). The incident-wave and hydrostatic pressure p = p_FK + p_hs on the moved mesh below
/// ζ_I and the weight of the moved mass points give, per mode j (and per cut mode),
///   G_j(q, t) = ∬_{S(q,t)} p h_j(x)·n dS − g Σ_i m_i h_j,z(x_i),
/// h_j at the current position x (the definition whose derivative at the calm rest is −C_jk of
/// generalized_restoring.hpp). compute() returns G(q, t) − G(0, calm): the still water (buoyancy
/// minus weight, nonzero on the elastic modes and the cut modes: the still-water bending) is
/// subtracted, because the linear modal equations hold the still-water balance at q = 0.
#pragma once

#include <vector>

#include "hydroflex/geometry/hull_mesh.hpp"
#include "hydroflex/hydroelastic/generalized_restoring.hpp"
#include "hydroflex/rankine/nonlinear_froude_krylov.hpp"
#include "hydroflex/waves/incident_wave.hpp"

namespace hydroflex::hydroelastic {

struct ModalNonlinearOptions {
  double density = core::kSeawaterDensity;  ///< kg/m³
  double gravity = core::kGravity;          ///< m/s²
  rankine::CrestStretching stretching = rankine::CrestStretching::linear;
};

class ModalNonlinearLoads {
 public:
  /// `hull`: the hull up to the deck in the ship's frame at rest (the beam's frame: origin at the
  /// reference point, z = 0 the calm waterplane; a half hull is made full); `modes`: the first
  /// `num_rigid` are rigid dofs (rankine::BodyMode::rigid), the rest deflect the hull; `cut_modes`
  /// only receive generalised forces; `masses`: the mass model (whole ship); `wave`: the incident
  /// wave (lent; null: calm water). Throws core::InputError for invalid options.
  ModalNonlinearLoads(const geometry::HullMesh& hull, std::vector<rankine::BodyMode> modes,
                      std::size_t num_rigid, std::vector<rankine::BodyMode> cut_modes,
                      std::vector<MassPoint> masses, const waves::IncidentWave* wave,
                      const ModalNonlinearOptions& options);

  struct Result {
    core::VectorX modal_force;  ///< per mode, N per unit modal coordinate
    core::VectorX cut_force;    ///< per cut mode (shear N, bending N m)
    double wetted_area = 0.0;   ///< m²
  };
  /// G(q, t) − G(0, calm). Const; its buffers are a cache (one object serves one thread).
  [[nodiscard]] Result compute(double time, const core::VectorX& q) const;
  /// G(q, t) without the still water subtracted; `calm`: no wave.
  [[nodiscard]] Result total(double time, const core::VectorX& q, bool calm = false) const;
  /// G(0, calm).
  [[nodiscard]] const Result& still_water() const { return still_water_; }
  [[nodiscard]] std::size_t num_modes() const { return num_modes_; }
  [[nodiscard]] const rankine::NonlinearFroudeKrylov& integral() const { return integral_; }

 private:
  rankine::NonlinearFroudeKrylov integral_;
  std::vector<rankine::BodyMode> all_modes_;  ///< modes, then cut modes
  std::size_t num_modes_ = 0;
  std::size_t num_rigid_ = 0;
  std::vector<std::size_t> rigid_index_;  ///< the motions index (0…5) of each rigid mode
  std::vector<MassPoint> masses_;
  const waves::IncidentWave* wave_;
  double gravity_;
  Result still_water_;
  mutable rankine::NonlinearFroudeKrylovLoads loads_;  // buffers, a cache
};

}  // namespace hydroflex::hydroelastic
