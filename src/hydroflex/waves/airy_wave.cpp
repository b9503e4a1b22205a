/// @file
/// Airy wave kinematics (deep water). The ship-frame time derivative (∂t − U∂x) of any field
/// ∝ f(θ) is −ω f'(θ) because ∂θ/∂t = −ω_e and ∂θ/∂x = k cosχ, −ω_e − U k cosχ = −ω.
#include "hydroflex/waves/airy_wave.hpp"

#include <cmath>
#include <string>

#include "hydroflex/core/error.hpp"

namespace hydroflex::waves {

void AiryWaveOptions::validate() const {
  std::vector<core::InputProblem> problems;
  if (!(frequency > 0.0)) {
    problems.push_back(
        {"", 0, 0, "wave.frequency", "expected ω > 0 rad/s, found " + std::to_string(frequency)});
  }
  if (!(amplitude >= 0.0)) {
    problems.push_back({"", 0, 0, "wave.amplitude", "expected A ≥ 0 m, found " + std::to_string(amplitude)});
  }
  if (!(gravity > 0.0)) problems.push_back({"", 0, 0, "gravity", "expected g > 0"});
  if (!problems.empty()) throw core::InputError(std::move(problems));
}

AiryWave::AiryWave(const AiryWaveOptions& options) : options_(options) {
  options_.validate();
  wavenumber_ = options_.frequency * options_.frequency / options_.gravity;
  encounter_frequency_ =
      options_.frequency - wavenumber_ * options_.forward_speed * std::cos(options_.direction);
  wavenumber_x_ = wavenumber_ * std::cos(options_.direction);
  wavenumber_y_ = wavenumber_ * std::sin(options_.direction);
}

double AiryWave::phase_at(double x, double y, double t) const {
  return wavenumber_x_ * x + wavenumber_y_ * y - encounter_frequency_ * t + options_.phase;
}

double AiryWave::elevation(double x, double y, double t) const {
  return options_.amplitude * std::cos(phase_at(x, y, t));
}

double AiryWave::potential(const Vec3& point, double t) const {
  const double decay = std::exp(wavenumber_ * std::min(point.z(), 0.0));
  return options_.gravity * options_.amplitude / options_.frequency * decay *
         std::sin(phase_at(point.x(), point.y(), t));
}

Vec3 AiryWave::velocity(const Vec3& point, double t) const {
  const double theta = phase_at(point.x(), point.y(), t);
  // gA/ω · k = ωA (deep water).
  const double magnitude =
      options_.frequency * options_.amplitude * std::exp(wavenumber_ * std::min(point.z(), 0.0));
  const double horizontal = magnitude * std::cos(theta);
  return {horizontal * std::cos(options_.direction), horizontal * std::sin(options_.direction),
          magnitude * std::sin(theta)};
}

double AiryWave::dynamic_pressure(const Vec3& point, double t, double density) const {
  const double decay = std::exp(wavenumber_ * std::min(point.z(), 0.0));
  return density * options_.gravity * options_.amplitude * decay *
         std::cos(phase_at(point.x(), point.y(), t));
}

}  // namespace hydroflex::waves
