#include "hydroflex/slamming/water_entry_motion.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "hydroflex/core/error.hpp"

namespace hydroflex::slamming {

CubicSpline::CubicSpline(std::vector<double> t, std::vector<double> y) : t_(std::move(t)), y_(std::move(y)) {
  const std::size_t n = t_.size();
  if (n < 2 || y_.size() != n) {
    throw core::InputError("", 0, "rows", fmt::format("need at least 2 rows of (t, value), found {}", n));
  }
  for (std::size_t i = 1; i < n; ++i) {
    if (!(t_[i] > t_[i - 1])) {
      throw core::InputError(
          "", 0, fmt::format("row {}", i + 1),
          fmt::format("time {} is not greater than the previous row's time {} (time must increase "
                      "strictly)",
                      t_[i], t_[i - 1]));
    }
  }
  // Natural spline: tridiagonal system for the knot second derivatives (Thomas algorithm).
  m_.assign(n, 0.0);
  if (n > 2) {
    std::vector<double> a(n, 0.0), b(n, 0.0), c(n, 0.0), d(n, 0.0);
    for (std::size_t i = 1; i + 1 < n; ++i) {
      const double h0 = t_[i] - t_[i - 1];
      const double h1 = t_[i + 1] - t_[i];
      a[i] = h0 / 6.0;
      b[i] = (h0 + h1) / 3.0;
      c[i] = h1 / 6.0;
      d[i] = (y_[i + 1] - y_[i]) / h1 - (y_[i] - y_[i - 1]) / h0;
    }
    for (std::size_t i = 2; i + 1 < n; ++i) {
      const double w = a[i] / b[i - 1];
      b[i] -= w * c[i - 1];
      d[i] -= w * d[i - 1];
    }
    for (std::size_t i = n - 2; i >= 1; --i) {
      m_[i] = (d[i] - c[i] * m_[i + 1]) / b[i];
      if (i == 1) break;
    }
  }
  cumulative_.assign(n, 0.0);
  for (std::size_t i = 1; i < n; ++i) {
    const double h = t_[i] - t_[i - 1];
    cumulative_[i] =
        cumulative_[i - 1] + 0.5 * h * (y_[i - 1] + y_[i]) - h * h * h / 24.0 * (m_[i - 1] + m_[i]);
  }
}

std::size_t CubicSpline::interval(double t) const {
  const auto it = std::upper_bound(t_.begin(), t_.end(), t);
  const auto i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - t_.begin(), 1));
  return std::min(i, t_.size() - 1);  // t in [t_{i-1}, t_i]
}

double CubicSpline::value(double t) const {
  const std::size_t i = interval(t);
  const double h = t_[i] - t_[i - 1];
  const double a = (t_[i] - t) / h;
  const double b = (t - t_[i - 1]) / h;
  return a * y_[i - 1] + b * y_[i] + ((a * a * a - a) * m_[i - 1] + (b * b * b - b) * m_[i]) * h * h / 6.0;
}

double CubicSpline::derivative(double t) const {
  const std::size_t i = interval(t);
  const double h = t_[i] - t_[i - 1];
  const double a = (t_[i] - t) / h;
  const double b = (t - t_[i - 1]) / h;
  return (y_[i] - y_[i - 1]) / h + ((1.0 - 3.0 * a * a) * m_[i - 1] + (3.0 * b * b - 1.0) * m_[i]) * h / 6.0;
}

double CubicSpline::second_derivative(double t) const {
  const std::size_t i = interval(t);
  const double h = t_[i] - t_[i - 1];
  const double a = (t_[i] - t) / h;
  const double b = (t - t_[i - 1]) / h;
  return a * m_[i - 1] + b * m_[i];
}

double CubicSpline::integral(double t) const {
  const std::size_t i = interval(t);
  const double h = t_[i] - t_[i - 1];
  const double b = (t - t_[i - 1]) / h;  // ∫ from t_{i-1} to t of the cubic piece
  const double a = 1.0 - b;
  const double linear = h * (y_[i - 1] * (1.0 - a * a) / 2.0 + y_[i] * b * b / 2.0);
  const double cubic = h * h * h / 6.0 *
                       (m_[i - 1] * ((1.0 - a * a * a * a) / 4.0 - (1.0 - a * a) / 2.0) +
                        m_[i] * (b * b * b * b / 4.0 - b * b / 2.0));
  return cumulative_[i - 1] + linear + cubic;
}

namespace {

void check_finite(const SectionState& s, double t) {
  if (!std::isfinite(s.penetration) || !std::isfinite(s.velocity) || !std::isfinite(s.acceleration)) {
    throw core::NumericalError(
        fmt::format("water entry: non-finite state at t = {} s (h = {}, v = {}, a = {})", t, s.penetration,
                    s.velocity, s.acceleration));
  }
}

/// Mechanical energy per unit mass of the falling body, J/kg (h positive downwards).
double free_fall_energy(const SectionState& s, double gravity) {
  return 0.5 * s.velocity * s.velocity - gravity * s.penetration;
}

/// Out of the water the body can have at most the energy it had at t = 0: the water's impact
/// loads only take energy and the buoyancy returns what it stored. More means the integration has
/// created energy (a body thrown above its drop height): a numerical failure, with its state.
void check_free_fall_energy(const SectionState& s, double initial_energy, double t, std::size_t step,
                            const WaterEntryMotion& motion) {
  if (s.penetration >= 0.0) return;
  const double energy = free_fall_energy(s, motion.gravity);
  const double scale = std::max(std::abs(initial_energy), 0.5 * motion.velocity * motion.velocity);
  if (energy > initial_energy + 1e-6 * scale + 1e-12) {
    throw core::NumericalError(fmt::format(
        "water entry (slamming, free fall): at t = {} s (step {}) the body is {:.4g} m above the water "
        "moving at {:.4g} m/s, with {:.4g} J/kg of energy against {:.4g} J/kg at the start: it was thrown "
        "above its drop height, which the water cannot do. The time step ({} s) is too large for a body "
        "of {} kg/m; reduce motion.time_step",
        t, step, -s.penetration, -s.velocity, energy, initial_energy, motion.time_step,
        motion.mass_per_length));
  }
}

}  // namespace

std::size_t run_water_entry(SlammingSection& section, const WaterEntryMotion& motion,
                            const std::function<void(const WaterEntrySample&)>& record,
                            const std::optional<WaterEntryCheckpoint>& resume_from) {
  HYDROFLEX_VERIFY(motion.time_step > 0.0 && motion.duration >= 0.0, "bad time step or duration");
  const auto num_steps = static_cast<std::size_t>(std::ceil(motion.duration / motion.time_step - 1e-9));
  SectionLoads loads;
  std::optional<CubicSpline> spline;
  if (motion.type == MotionType::prescribed_penetration || motion.type == MotionType::prescribed_velocity) {
    spline.emplace(motion.samples_time, motion.samples_value);
  }
  auto kinematic_state = [&](double t) {
    SectionState s;
    switch (motion.type) {
      case MotionType::constant_velocity:
      case MotionType::free_fall:
        s = {motion.initial_penetration + motion.velocity * t, motion.velocity, 0.0};
        break;
      case MotionType::prescribed_penetration: {
        const double tc = std::clamp(t + spline->front(), spline->front(), spline->back());
        s = {spline->value(tc), spline->derivative(tc), spline->second_derivative(tc)};
        break;
      }
      case MotionType::prescribed_velocity: {
        const double tc = std::clamp(t + spline->front(), spline->front(), spline->back());
        s = {motion.initial_penetration + spline->integral(tc), spline->value(tc), spline->derivative(tc)};
        break;
      }
    }
    return s;
  };
  // Free fall: acceleration consistent with the loads it produces (the p > 0 region depends on ḧ).
  const double mass = motion.mass_per_length;
  auto free_fall_acceleration = [&](double h, double v, double guess) {
    double a = guess;
    for (int iteration = 0; iteration < 4; ++iteration) {
      section.compute({h, v, a}, loads);
      const double rhs =
          mass * motion.gravity - loads.vertical_force_impact - loads.vertical_force_hydrostatic;
      a = rhs / (mass + loads.added_mass);
    }
    return a;
  };
  SectionState state;
  std::size_t first_step = 1;
  if (resume_from) {
    HYDROFLEX_VERIFY(resume_from->step <= num_steps, "checkpoint after the last step");
    state = resume_from->state;
    section.restore(resume_from->event);
    first_step = resume_from->step + 1;
  } else {
    state = kinematic_state(0.0);
    if (motion.type == MotionType::free_fall) {
      HYDROFLEX_VERIFY(mass > 0.0, "free fall needs a positive mass per length");
      state.acceleration = free_fall_acceleration(state.penetration, state.velocity, motion.gravity);
    }
    section.compute(state, loads);
    section.commit(state);
    record({0, 0.0, state, &loads});
  }
  // The energy bound refers to the start of the drop (also after a resume).
  const double initial_energy = free_fall_energy(kinematic_state(0.0), motion.gravity);
  for (std::size_t step = first_step; step <= num_steps; ++step) {
    const double t = std::min(static_cast<double>(step) * motion.time_step, motion.duration);
    if (motion.type == MotionType::free_fall) {
      const double dt = t - static_cast<double>(step - 1) * motion.time_step;
      const double h0 = state.penetration;
      const double v0 = state.velocity;
      const double a1 = state.acceleration;
      const double a2 = free_fall_acceleration(h0 + 0.5 * dt * v0, v0 + 0.5 * dt * a1, a1);
      const double a3 =
          free_fall_acceleration(h0 + 0.5 * dt * v0 + 0.25 * dt * dt * a1, v0 + 0.5 * dt * a2, a2);
      const double a4 = free_fall_acceleration(h0 + dt * v0 + 0.5 * dt * dt * a2, v0 + dt * a3, a3);
      state.penetration = h0 + dt * v0 + dt * dt / 6.0 * (a1 + a2 + a3);
      state.velocity = v0 + dt / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
      state.acceleration = free_fall_acceleration(state.penetration, state.velocity, a4);
    } else {
      state = kinematic_state(t);
    }
    check_finite(state, t);
    if (motion.type == MotionType::free_fall) check_free_fall_energy(state, initial_energy, t, step, motion);
    section.compute(state, loads);
    section.commit(state);
    record({step, t, state, &loads});
  }
  return num_steps;
}

void add_water_entry_estimate(core::RunEstimate& estimate, double steps) {
  constexpr double kSecondsPerStep = 3e-6;  // calibrated: docs/performance.md "Run estimates"
  estimate.add(fmt::format("{:.3g} steps {}", steps, core::describe_duration(steps * kSecondsPerStep)),
               steps * kSecondsPerStep, 0.0);
}

}  // namespace hydroflex::slamming
