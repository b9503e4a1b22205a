/// @file
/// An incident wave switched on smoothly: the field R(t)·(base wave) with the half-cosine ramp
/// R(t) = ½(1 − cos(πt/T_r)) for 0 ≤ t < T_r and 1 after (0 before t = 0). The potential is R φ_I,
/// so the dynamic pressure −ρ ∂t(R φ_I) = R p_FK − ρ Ṙ φ_I keeps the body condition, the linear
/// Froude–Krylov force and a weakly nonlinear pressure integral consistent during the ramp
/// (docs/theory/rankine.md §8).
#pragma once

#include "hydroflex/waves/incident_wave.hpp"

namespace hydroflex::waves {

/// R(t) and Ṙ(t) of the half-cosine ramp over `ramp_time` (≤ 0: no ramp, R = 1).
struct RampValue {
  double value = 1.0;
  double rate = 0.0;
};
[[nodiscard]] RampValue half_cosine_ramp(double time, double ramp_time);

class RampedWave final : public IncidentWave {
 public:
  /// Lends `base` (must outlive this object).
  RampedWave(const IncidentWave& base, double ramp_time) : base_(&base), ramp_time_(ramp_time) {}

  [[nodiscard]] double elevation(double x, double y, double t) const override;
  [[nodiscard]] double potential(const Vec3& point, double t) const override;
  [[nodiscard]] Vec3 velocity(const Vec3& point, double t) const override;
  [[nodiscard]] double dynamic_pressure(const Vec3& point, double t, double density) const override;

 private:
  const IncidentWave* base_;
  double ramp_time_;
};

}  // namespace hydroflex::waves
