/// @file
/// Regular linear (Airy) wave in deep water, seen from a frame moving at speed U along +x
/// (method.md §1.6): θ = k x cosχ + k y sinχ − ω_e t + ε, ω_e = ω − kU cosχ, k = ω²/g,
/// ζ_I = A cos θ, φ_I = (gA/ω) e^{kz} sin θ, p_FK = ρ g A e^{kz} cos θ. χ = π is head seas.
#pragma once

#include "hydroflex/waves/incident_wave.hpp"

namespace hydroflex::waves {

struct AiryWaveOptions {
  double amplitude = 1.0;        ///< A, m
  double frequency = 1.0;        ///< absolute (earth-frame) ω, rad/s
  double direction = core::kPi;  ///< χ, rad, direction of propagation from +x (π = head seas)
  double phase = 0.0;            ///< ε, rad
  double forward_speed = 0.0;    ///< U, m/s, of the observing frame
  double gravity = core::kGravity;

  /// Throws core::InputError for a non-positive frequency or a negative amplitude.
  void validate() const;
};

class AiryWave final : public IncidentWave {
 public:
  explicit AiryWave(const AiryWaveOptions& options);

  [[nodiscard]] double elevation(double x, double y, double t) const override;
  [[nodiscard]] double potential(const Vec3& point, double t) const override;
  [[nodiscard]] Vec3 velocity(const Vec3& point, double t) const override;
  [[nodiscard]] double dynamic_pressure(const Vec3& point, double t, double density) const override;

  [[nodiscard]] double wavenumber() const { return wavenumber_; }
  [[nodiscard]] double wavelength() const { return 2.0 * core::kPi / wavenumber_; }
  [[nodiscard]] double encounter_frequency() const { return encounter_frequency_; }
  [[nodiscard]] const AiryWaveOptions& options() const { return options_; }

 private:
  [[nodiscard]] double phase_at(double x, double y, double t) const;
  AiryWaveOptions options_;
  double wavenumber_;
  double encounter_frequency_;
  double wavenumber_x_ = 0.0;  ///< k cos χ (cached: the phase is evaluated per vertex and quadrature point)
  double wavenumber_y_ = 0.0;  ///< k sin χ
};

}  // namespace hydroflex::waves
