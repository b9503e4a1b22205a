/// @file
/// The half-cosine ramp of an incident wave.
#include "hydroflex/waves/ramped_wave.hpp"

#include <cmath>

#include "hydroflex/core/constants.hpp"

namespace hydroflex::waves {

RampValue half_cosine_ramp(double time, double ramp_time) {
  if (!(ramp_time > 0.0) || time >= ramp_time) return {1.0, 0.0};
  if (time <= 0.0) return {0.0, 0.0};
  const double s = core::kPi * time / ramp_time;
  return {0.5 * (1.0 - std::cos(s)), 0.5 * core::kPi / ramp_time * std::sin(s)};
}

double RampedWave::elevation(double x, double y, double t) const {
  return half_cosine_ramp(t, ramp_time_).value * base_->elevation(x, y, t);
}

double RampedWave::potential(const Vec3& point, double t) const {
  return half_cosine_ramp(t, ramp_time_).value * base_->potential(point, t);
}

Vec3 RampedWave::velocity(const Vec3& point, double t) const {
  return half_cosine_ramp(t, ramp_time_).value * base_->velocity(point, t);
}

double RampedWave::dynamic_pressure(const Vec3& point, double t, double density) const {
  const RampValue r = half_cosine_ramp(t, ramp_time_);
  double p = r.value * base_->dynamic_pressure(point, t, density);
  if (r.rate != 0.0) p -= density * r.rate * base_->potential(point, t);
  return p;
}

}  // namespace hydroflex::waves
