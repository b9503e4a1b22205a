/// @file
/// Time-domain diffraction at zero speed and the parity-group flow shared with the motion solver.
#include "hydroflex/rankine/diffraction_solver.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <array>
#include <chrono>
#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <utility>

#include "hydroflex/core/error.hpp"
#include "hydroflex/core/log.hpp"
#include "hydroflex/rankine/flow_operator_cache.hpp"
#include "hydroflex/rankine/hemisphere_mesh.hpp"
#include "hydroflex/rankine/local_vertical_derivative.hpp"
#include "hydroflex/rankine/ship_flow.hpp"
#include "hydroflex/rankine/surface_gradient.hpp"
#include "hydroflex/waves/airy_wave.hpp"

namespace hydroflex::rankine {

using core::kPi;

namespace {

/// The reflections of the stored part onto the whole body as diagonal (x, y) factors: the four of
/// a quarter about x = 0 and y = 0, or the two of a half about y = 0.
std::vector<std::array<double, 2>> part_reflections(bool fore_aft_symmetric) {
  if (fore_aft_symmetric) return {{1.0, 1.0}, {-1.0, 1.0}, {1.0, -1.0}, {-1.0, -1.0}};
  return {{1.0, 1.0}, {1.0, -1.0}};
}

/// m-term of a general body mode at the body centroids (basis_flow.hpp).
VectorX general_m_terms(const BasisFlow& flow, const std::vector<Panel>& body, const BodyMode& mode) {
  std::vector<Vec3> displacement;
  std::vector<Matrix3> gradient;
  displacement.reserve(body.size());
  gradient.reserve(body.size());
  for (const auto& p : body) {
    displacement.push_back(mode.displacement(p.centroid));
    gradient.push_back(mode.displacement_gradient(p.centroid));
  }
  return mode_m_terms(flow, displacement, gradient);
}

double sign_of(Parity parity, double reflection) {
  return reflection < 0.0 ? static_cast<double>(static_cast<int>(parity)) : 1.0;
}

}  // namespace

void WaveRunOptions::validate() const {
  std::vector<core::InputProblem> problems;
  if (!(density > 0.0)) problems.push_back({"", 0, 0, "water.density", "expected > 0 kg/m3"});
  if (!(gravity > 0.0)) problems.push_back({"", 0, 0, "water.gravity", "expected > 0 m/s2"});
  if (!(time_step > 0.0))
    problems.push_back({"", 0, 0, "time.time_step", fmt::format("expected > 0 s, found {}", time_step)});
  if (!(amplitude >= 0.0))
    problems.push_back({"", 0, 0, "waves.amplitude", fmt::format("expected >= 0 m, found {}", amplitude)});
  if (!(ramp_periods >= 0.0))
    problems.push_back(
        {"", 0, 0, "waves.ramp_periods", fmt::format("expected >= 0 periods, found {}", ramp_periods)});
  if (!(fit_periods >= 1.0))
    problems.push_back(
        {"", 0, 0, "waves.fit_periods", fmt::format("expected >= 1 period, found {}", fit_periods)});
  for (const double w : frequencies) {
    if (!(w > 0.0)) {
      problems.push_back(
          {"", 0, 0, "waves.frequencies", fmt::format("expected every omega > 0 rad/s, found {}", w)});
    } else if (basis_flow && std::abs(encounter_frequency(w)) < 0.05 * w) {
      problems.push_back(
          {"", 0, 0, "waves.frequencies",
           fmt::format("the wave of omega = {:.4g} rad/s is met at the encounter frequency {:.3g} rad/s "
                       "(|omega_e| < 0.05 omega: the ship rides with it, no periodic response to fit)",
                       w, encounter_frequency(w))});
    }
  }
  for (std::size_t i = 0; i < components.size(); ++i) {
    const auto& c = components[i];
    if (!(c.frequency > 0.0) || !(c.amplitude >= 0.0) || !std::isfinite(c.direction) ||
        !std::isfinite(c.phase)) {
      problems.push_back(
          {"", 0, 0, "waves.components",
           fmt::format("expected component {} with omega > 0 rad/s, amplitude >= 0 m and finite "
                       "direction and phase, found omega = {}, amplitude = {}",
                       i, c.frequency, c.amplitude)});
    }
  }
  if (!(sea_ramp_time >= 0.0))
    problems.push_back(
        {"", 0, 0, "waves.ramp_time", fmt::format("expected a sea ramp >= 0 s, found {}", sea_ramp_time)});
  if (basis_flow && fore_aft_symmetric)
    problems.push_back(
        {"", 0, 0, "speed", "forward speed needs the half-body (ship) path, not a quarter mesh"});
  if (!problems.empty()) throw core::InputError(std::move(problems));
}

double WaveRunOptions::encounter_frequency(double omega) const { return encounter_frequency(omega, heading); }

double WaveRunOptions::encounter_frequency(double omega, double direction) const {
  return omega - omega * omega / gravity * speed() * std::cos(direction);
}

WaveRunOptions wave_run_options_from(const RadiationOptions& radiation) {
  WaveRunOptions o;
  o.density = radiation.density;
  o.gravity = radiation.gravity;
  o.time_step = radiation.time_step;
  o.echo_time_constant = radiation.echo_time_constant;
  o.beach = radiation.beach;
  o.filter_rings = radiation.filter_rings;
  o.filter_sectors = radiation.filter_sectors;
  o.filter_interval = radiation.filter_interval;
  o.boundary = radiation.boundary;
  o.allow_unstable_time_step = radiation.allow_unstable_time_step;
  o.vertical_step = radiation.vertical_step;
  o.waterline_ramp = radiation.waterline_ramp;
  o.fore_aft_symmetric = radiation.fore_aft_symmetric;
  o.beach_damping = radiation.beach_damping;
  o.filter_patches = radiation.filter_patches;
  return o;
}

void warn_if_beyond_echo(const WaveRunOptions& options, double omega, double duration, const char* kind) {
  if (options.echo_time_constant > 0.0 && duration > 0.9 * options.echo_time_constant / omega) {
    core::warn(
        "{}: the run at omega = {:.4g} rad/s lasts {:.4g} s, beyond 0.9 x the echo time {:.4g} s of the "
        "graded "
        "free-surface grid: expect a few % error (fewer periods, or a finer free_surface.radial_size_ratio)",
        kind, omega, duration, options.echo_time_constant / omega);
  }
}

RampValue wave_ramp(double time, double ramp_time) { return waves::half_cosine_ramp(time, ramp_time); }

std::complex<double> harmonic_amplitude(const VectorX& samples, double time_step, double omega,
                                        Eigen::Index first, Eigen::Index last) {
  HYDROFLEX_VERIFY(first >= 0 && last < samples.size() && last - first >= 4, "harmonic fit window");
  // a cos ωt + b sin ωt + c + d(t − t_mid): the linear term takes a slow drift (a free surge of a
  // body without restoring) out of the harmonic part.
  const double t_mid = 0.5 * static_cast<double>(first + last) * time_step;
  Eigen::Matrix4d normal = Eigen::Matrix4d::Zero();
  Eigen::Vector4d rhs = Eigen::Vector4d::Zero();
  for (Eigen::Index i = first; i <= last; ++i) {
    const double t = static_cast<double>(i) * time_step;
    const Eigen::Vector4d basis(std::cos(omega * t), std::sin(omega * t), 1.0, t - t_mid);
    normal += basis * basis.transpose();
    rhs += basis * samples[i];
  }
  const Eigen::Vector4d c = normal.ldlt().solve(rhs);
  return {c[0], -c[1]};
}

WaveRunSteps wave_run_steps(const WaveRunOptions& options, double omega) {
  const double period = 2.0 * kPi / std::abs(options.encounter_frequency(omega));
  WaveRunSteps s;
  s.fit_first = static_cast<Eigen::Index>(std::llround(options.ramp_periods * period / options.time_step));
  const auto fit = static_cast<long long>(std::llround(options.fit_periods * period / options.time_step));
  s.steps = s.fit_first + fit;
  return s;
}

void validate_stored_part(const std::vector<Panel>& body, bool fore_aft_symmetric, const char* kind) {
  validate_body_panels(body, fore_aft_symmetric ? 4.0 : 2.0);
  for (const auto& p : body) {
    for (int k = 0; k < p.num_vertices; ++k) {
      const Vec3& v = p.vertices[static_cast<std::size_t>(k)];
      if ((fore_aft_symmetric && v.x() < -1e-9) || v.y() < -1e-9) {
        throw core::InputError(
            "", 0, "body",
            fmt::format("{} needs {}", kind,
                        fore_aft_symmetric ? "the quarter x >= 0, y >= 0 of a doubly symmetric body"
                                           : "the half y >= 0 of a port-starboard symmetric body"));
      }
    }
  }
}

std::vector<DofGroup> group_modes_by_parity(const std::vector<BodyMode>& modes, bool fore_aft_symmetric) {
  std::map<std::pair<int, int>, std::vector<Eigen::Index>> groups;
  for (std::size_t d = 0; d < modes.size(); ++d) {
    auto parity = modes[d].parity();
    if (!fore_aft_symmetric) parity.x_plane = Parity::none;
    groups[{static_cast<int>(parity.x_plane), static_cast<int>(parity.y_plane)}].push_back(
        static_cast<Eigen::Index>(d));
  }
  std::vector<DofGroup> result;
  for (auto& [key, members] : groups)
    result.push_back({DofParity{static_cast<Parity>(key.first), static_cast<Parity>(key.second)}, members});
  return result;
}

std::vector<DofGroup> group_dofs_by_parity(const std::vector<RigidDof>& dofs, bool fore_aft_symmetric) {
  return group_modes_by_parity(rigid_body_modes(dofs), fore_aft_symmetric);
}

double haskind_exciting_force(RigidDof dof, double damping, double omega, double density, double gravity) {
  const double k = omega * omega / gravity;
  switch (dof) {
    case RigidDof::heave:
      return std::sqrt(2.0 * density * gravity * gravity * damping / (omega * k));
    case RigidDof::surge:
    case RigidDof::sway:
      return std::sqrt(4.0 * density * gravity * gravity * damping / (omega * k));
    default:
      throw core::InputError(
          "", 0, "dofs",
          fmt::format("the Haskind check is implemented for surge, sway and heave, not {}", dof_name(dof)));
  }
}

// ----------------------------------------------------------------------------------------------
// ParityGroupFlow

struct ParityGroupFlow::Impl {
  WaveRunOptions options;
  /// Shared with a twin (ParityGroupFlow::twin), as is every operator the marcher holds; the
  /// marcher's state is the flow's own.
  std::shared_ptr<const BoundaryProblem> memory;
  std::optional<FreeSurfaceMarcher> marcher;
  std::vector<VectorX> adjoint;         ///< u_j per group dof
  MatrixX pattern_free_surface;         ///< r_p as columns (N_f × P)
  MatrixX pattern_body_force;           ///< w_j·s_p (dofs × P)
  std::vector<VectorX> vertical_local;  ///< ∂N_k/∂z on z = 0 (free-surface coefficients) per dof
  /// Froude–Krylov integrals per frequency (unit amplitude, full body): columns P_c, P_s, Q_c, Q_s
  /// with ∬p_FK n_j at ω_e t = 0 and π/2 and ∬φ_I n_j at ω_e t = 0 and π/2, then (double body) the
  /// interaction −ρ∬∇Φ·∇φ_I n_j at the same phases (dofs × 6; part of the diffraction force, not of
  /// the Froude–Krylov force that a weakly nonlinear load replaces).
  std::vector<MatrixX> froude_krylov;
  // Forward speed (empty at U = 0).
  bool at_speed = false;
  std::vector<VectorX> speed_adjoint;  ///< e_j = ũ_j − A_fᵀ u_j (free-surface values) per dof
  MatrixX pattern_speed_force;         ///< t_j·s_p + Σ_i w_j,i (W_Φ·n)_i d_p,i (dofs × P)
  /// Double body, per frequency: the incident-wave interaction of the free-surface conditions at
  /// ω_e t = 0 and π/2 (unit amplitude): columns kinematic (Φ_zz ζ_I − ∇Φ·∇ζ_I) c, s and dynamic
  /// (−∇Φ·∇φ_I) c, s (N_f × 4).
  std::vector<MatrixX> incident_free_surface;
  std::vector<VectorX> displacement_local;  ///< ∂M_k/∂z on z = 0 per dof
  /// A wave of the running sea: its patterns (index into the pattern waves: `frequencies`, then
  /// `components`), amplitude, signed ω_e and phase; the time functions are cos(ω_e t − ε), sin(ω_e t − ε).
  struct ActiveWave {
    Eigen::Index wave = 0;
    double amplitude = 0.0;  ///< m
    double omega = 0.0;      ///< ω_e, rad/s
    double phase = 0.0;      ///< ε, rad
  };
  std::vector<ActiveWave> active;  ///< empty: calm (free motion only)
  double ramp_time = 0.0;
  double elevation_factor = 0.0;   ///< ρ g c
  double copies = 4.0;             ///< c, copies of the stored part in the whole body
  double elevation_limit = 1e300;  ///< |ζ| beyond which the free surface has blown up, m
  // The data of the pressure queries (incident_pressure, disturbance_pressure).
  DofParity parity{};
  std::vector<std::array<double, 2>> pattern_waves;       ///< ω (rad/s) and χ (rad) of each pattern wave
  MatrixX pattern_body_potential;                         ///< s_p, body coefficients (N_b × P)
  MatrixX pattern_body_normal;                            ///< ∂s_p/∂n, body coefficients (speed only)
  std::shared_ptr<const FreeSurfaceAdvection> advection;  ///< speed only
  Eigen::SparseMatrix<double> body_advection;             ///< tangential W_Φ·∇ on the body (speed)
  VectorX body_flow_normal;                               ///< W_Φ·n on the body (speed)
  /// Local-flow pressure −ρ Σ_k (q̈_k X_k + q̇_k Y_k + q_k Z_k) per moving mode, centroid values:
  /// X = N_k, Y = M_k − W_Φ·∇N_k, Z = −W_Φ·∇M_k (the integrands of a0, b0, c0).
  std::vector<VectorX> local_acceleration_pressure, local_velocity_pressure, local_displacement_pressure;

  [[nodiscard]] double now() const { return marcher->time(); }
  /// The ramped incident-wave interaction terms at t: kinematic and dynamic (empty: none).
  [[nodiscard]] std::pair<VectorX, VectorX> incident_terms(double t) const {
    if (active.empty() || incident_free_surface.empty()) return {};
    const auto r = wave_ramp(t, ramp_time);
    std::pair<VectorX, VectorX> terms;
    for (const auto& wave : active) {
      const double a = wave.amplitude * r.value;
      const double arg = wave.omega * t - wave.phase;
      const double c = a * std::cos(arg), s = a * std::sin(arg);
      const auto& f = incident_free_surface[static_cast<std::size_t>(wave.wave)];
      if (terms.first.size() == 0) {
        terms = {c * f.col(0) + s * f.col(1), c * f.col(2) + s * f.col(3)};
      } else {
        terms.first += c * f.col(0) + s * f.col(1);
        terms.second += c * f.col(2) + s * f.col(3);
      }
    }
    return terms;
  }
  /// α_cos, α_sin and their rates at t of one running wave (its amplitude included).
  [[nodiscard]] std::array<double, 4> amplitudes(const ActiveWave& wave, double t) const {
    const auto r = wave_ramp(t, ramp_time);
    const double a = wave.amplitude;
    const double omega = wave.omega;
    const double arg = omega * t - wave.phase;
    const double c = std::cos(arg), s = std::sin(arg);
    return {-a * r.value * c, -a * r.value * s, -a * (r.rate * c - r.value * omega * s),
            -a * (r.rate * s + r.value * omega * c)};
  }
};

ParityGroupFlow::ParityGroupFlow(const std::vector<Panel>& body_quarter,
                                 const std::vector<Panel>& free_surface_quarter, DofParity parity,
                                 const std::vector<RigidDof>& dofs, const WaveRunOptions& options,
                                 bool with_local_flow)
    : ParityGroupFlow(body_quarter, free_surface_quarter, parity, rigid_body_modes(dofs), options,
                      with_local_flow, {}) {}

ParityGroupFlow::ParityGroupFlow(const std::vector<Panel>& body_quarter,
                                 const std::vector<Panel>& free_surface_quarter, DofParity parity,
                                 std::vector<BodyMode> modes, const WaveRunOptions& options,
                                 bool with_local_flow, std::vector<BodyMode> load_modes)
    : impl_(std::make_unique<Impl>()), modes_(std::move(modes)), num_moving_(modes_.size()) {
  for (auto& mode : load_modes) modes_.push_back(std::move(mode));
  const auto start = std::chrono::steady_clock::now();
  auto& m = *impl_;
  m.options = options;
  const auto nd = static_cast<Eigen::Index>(modes_.size());
  const auto nb = static_cast<Eigen::Index>(body_quarter.size());
  const auto nf = static_cast<Eigen::Index>(free_surface_quarter.size());
  // The pattern waves: every frequency at the heading, then the components of an irregular sea.
  struct PatternWave {
    double omega;      ///< absolute ω, rad/s
    double direction;  ///< χ, rad
  };
  std::vector<PatternWave> pattern_waves;
  for (const double w : options.frequencies) pattern_waves.push_back({w, options.heading});
  for (const auto& c : options.components) pattern_waves.push_back({c.frequency, c.direction});
  const auto nw = static_cast<Eigen::Index>(pattern_waves.size());
  if (!options.fore_aft_symmetric) parity.x_plane = Parity::none;
  const auto reflections = part_reflections(options.fore_aft_symmetric);
  const double copies = static_cast<double>(reflections.size());  // the stored part → the whole body
  const double part_weight = 1.0 / copies;
  m.copies = copies;
  m.parity = parity;
  for (const auto& pw : pattern_waves) m.pattern_waves.push_back({pw.omega, pw.direction});
  m.elevation_factor = options.density * options.gravity * copies;
  const bool basis_flow_terms = options.basis_flow != nullptr;
  m.at_speed = basis_flow_terms;
  if (basis_flow_terms) {
    HYDROFLEX_VERIFY(options.basis_flow->body().size() == body_quarter.size(),
                     "basis flow of " << options.basis_flow->body().size() << " panels for a body of "
                                      << body_quarter.size());
    HYDROFLEX_VERIFY(options.boundary.basis == BasisKind::constant,
                     "forward speed is implemented for constant panels");
  }
  // With HullAdvectionForm::tuck the force on moving mode d takes ∬ n_d (W_Φ·∇φ) dS by Tuck's
  // theorem (double body only; the load-only modes, e.g. hinges, keep the hull gradient).
  const bool tuck_flow = basis_flow_terms && options.basis_flow->kind() == BasisFlowKind::double_body &&
                         options.hull_advection == HullAdvectionForm::tuck;
  const auto tuck_mode = [&](Eigen::Index d) {
    return tuck_flow && static_cast<std::size_t>(d) < num_moving_;
  };
  std::vector<VectorX> m_term_cache(modes_.size());  // m_d at the body centroids, formed on first use
  const auto mode_m_term = [&](Eigen::Index d) -> const VectorX& {
    VectorX& cached = m_term_cache[static_cast<std::size_t>(d)];
    if (cached.size() == 0) {
      const BodyMode& mode = modes_[static_cast<std::size_t>(d)];
      cached =
          mode.rigid_dof()
              ? VectorX(rigid_m_terms(*options.basis_flow).col(static_cast<Eigen::Index>(*mode.rigid_dof())))
              : general_m_terms(*options.basis_flow, body_quarter, mode);
    }
    return cached;
  };

  // Incident-wave body data of this parity group for every frequency (centroid values), and the
  // Froude–Krylov integrals over the whole body.
  MatrixX patterns_values = MatrixX::Zero(nb, 2 * nw);
  m.froude_krylov.assign(static_cast<std::size_t>(nw), MatrixX::Zero(nd, 6));
  for (Eigen::Index w = 0; w < nw; ++w) {
    const PatternWave& pw = pattern_waves[static_cast<std::size_t>(w)];
    // Phases ω_e t = 0 and π/2 (signed ω_e: the time functions are cos ω_e t, sin ω_e t): the wave at
    // t = 0 and, for the second, with the phase −π/2 (any ω_e, also one near 0 in a following sea).
    const waves::AiryWave wave(
        waves::AiryWaveOptions{1.0, pw.omega, pw.direction, 0.0, options.speed(), options.gravity});
    const waves::AiryWave wave_s(
        waves::AiryWaveOptions{1.0, pw.omega, pw.direction, -0.5 * kPi, options.speed(), options.gravity});
    const bool double_body = basis_flow_terms && options.basis_flow->kind() == BasisFlowKind::double_body;
    for (Eigen::Index i = 0; i < nb; ++i) {
      const Panel& p = body_quarter[static_cast<std::size_t>(i)];
      for (const auto& r : reflections) {
        const Vec3 point(r[0] * p.centroid.x(), r[1] * p.centroid.y(), p.centroid.z());
        const Vec3 normal(r[0] * p.normal.x(), r[1] * p.normal.y(), p.normal.z());
        const double sign = sign_of(parity.x_plane, r[0]) * sign_of(parity.y_plane, r[1]);
        const double a = wave.velocity(point, 0.0).dot(normal);
        const double b = wave_s.velocity(point, 0.0).dot(normal);
        patterns_values(i, 2 * w) += part_weight * sign * a;
        patterns_values(i, 2 * w + 1) += part_weight * sign * b;
        // Double body: −ρ∇Φ·∇φ_I on the mean hull joins the incident-wave pressure.
        double interaction_c = 0.0, interaction_s = 0.0;
        if (double_body) {
          const Vec3 grad = options.basis_flow->on_body()[static_cast<std::size_t>(i)].velocity;
          const Vec3 reflected(r[0] * grad.x(), r[1] * grad.y(), grad.z());
          interaction_c = -options.density * reflected.dot(wave.velocity(point, 0.0));
          interaction_s = -options.density * reflected.dot(wave_s.velocity(point, 0.0));
        }
        for (Eigen::Index d = 0; d < nd; ++d) {
          const double nj = modes_[static_cast<std::size_t>(d)].normal_component(point, normal) * p.area;
          auto& fk = m.froude_krylov[static_cast<std::size_t>(w)];
          fk(d, 0) += wave.dynamic_pressure(point, 0.0, options.density) * nj;
          fk(d, 1) += wave_s.dynamic_pressure(point, 0.0, options.density) * nj;
          fk(d, 4) += interaction_c * nj;
          fk(d, 5) += interaction_s * nj;
          fk(d, 2) += wave.potential(point, 0.0) * nj;
          fk(d, 3) += wave_s.potential(point, 0.0) * nj;
        }
      }
    }
  }

  // Memory problem with the patterns (coefficients of the body basis).
  const Symmetry memory_symmetry{parity.x_plane, parity.y_plane, Parity::none};
  BoundaryProblemOptions memory_options = options.boundary;
  memory_options.body_normal_data = false;
  {
    // The patterns are basis coefficients, needed before assembly: convert the centroid values
    // with a stand-alone basis of the kind the problem will build.
    SurfaceBasis basis =
        memory_options.basis == BasisKind::constant || !memory_options.body_grid
            ? SurfaceBasis::constant(body_quarter)
            : SurfaceBasis::bspline(body_quarter, *memory_options.body_grid, memory_symmetry);
    MatrixX coefficients(nb, 2 * nw);
    for (Eigen::Index p = 0; p < 2 * nw; ++p)
      coefficients.col(p) = basis.coefficients_from_values(patterns_values.col(p));
    memory_options.body_normal_patterns = coefficients;
  }
  m.memory = std::make_shared<const BoundaryProblem>(body_quarter, free_surface_quarter, memory_symmetry,
                                                     memory_options);
  unknowns_ = m.memory->num_body() + m.memory->num_free_surface();
  const SurfaceBasis& body_basis = m.memory->body_basis();

  std::vector<VectorX> weights;  // ∬ n_j B_c dS over the quarter
  for (const auto& mode : modes_)
    weights.push_back(body_basis.integration_weights(generalized_normal(body_quarter, mode)));
  for (const auto& w : weights) m.adjoint.push_back(m.memory->adjoint_body_functional(w));
  m.pattern_free_surface = MatrixX::Zero(nf, 2 * nw);
  m.pattern_body_force = MatrixX::Zero(nd, 2 * nw);
  MatrixX pattern_body_potential(nb, 2 * nw);
  if (nw > 0) {
    const MatrixX solutions = m.memory->solve_each_pattern();  // [body; free surface] per pattern
    pattern_body_potential = solutions.topRows(nb);
    m.pattern_body_potential = pattern_body_potential;
    m.pattern_free_surface = solutions.bottomRows(nf);
    // Column by column (a product over all columns could round differently with their number).
    for (Eigen::Index d = 0; d < nd; ++d)
      for (Eigen::Index p = 0; p < 2 * nw; ++p)
        m.pattern_body_force(d, p) = weights[static_cast<std::size_t>(d)].dot(pattern_body_potential.col(p));
  }

  // Forward speed: advection operators, the adjoint of the W_Φ·∇ψ_d pressure, incident terms.
  std::shared_ptr<FreeSurfaceAdvection> advection;
  SurfaceGradient body_gradient;
  std::vector<Vec3> body_flow(static_cast<std::size_t>(nb));  // W_Φ at the body centroids
  VectorX body_flow_normal = VectorX::Zero(nb);               // W_Φ·n
  Eigen::SparseMatrix<double> body_advection;                 // W_Φ·∇ tangential, body values
  if (basis_flow_terms) {
    const BasisFlow& flow = *options.basis_flow;
    const Symmetry field_symmetry{Parity::none, parity.y_plane, Parity::none};
    body_gradient = surface_gradient(body_quarter, field_symmetry, options.gradient_neighbours);
    for (Eigen::Index i = 0; i < nb; ++i) {
      const auto k = static_cast<std::size_t>(i);
      body_flow[k] = flow.ship_velocity() - flow.on_body()[k].velocity;
      body_flow_normal[i] = body_flow[k].dot(body_quarter[k].normal);
    }
    body_advection = advection_operator(body_gradient, body_flow);
    m.body_advection = body_advection;
    m.body_flow_normal = body_flow_normal;
    m.pattern_body_normal = memory_options.body_normal_patterns;
    std::vector<Vec3> fs_points;
    fs_points.reserve(free_surface_quarter.size());
    for (const auto& p : free_surface_quarter) fs_points.push_back(p.centroid);
    const auto fs_samples = flow.samples(fs_points);
    std::vector<Vec3> fs_flow;
    advection = std::make_shared<FreeSurfaceAdvection>();
    advection->vertical_strain = VectorX::Zero(nf);
    for (Eigen::Index i = 0; i < nf; ++i) {
      const auto& sample = fs_samples[static_cast<std::size_t>(i)];
      fs_flow.push_back(flow.ship_velocity() - sample.velocity);
      fs_flow.back().z() = 0.0;
      advection->vertical_strain[i] = sample.hessian(2, 2);
    }
    // The upstream edge of the free surface (the stream enters there undisturbed).
    double upstream_edge = -1e300;
    for (const auto& p : free_surface_quarter) {
      for (int v = 0; v < p.num_vertices; ++v)
        upstream_edge = std::max(upstream_edge, p.vertices[static_cast<std::size_t>(v)].x());
    }
    // The energy-conserving form: W_Φ·∇ = S − ½∇_h·W_Φ with ∇_h·W_Φ = Φ_zz on z = 0, plus the
    // grid-scale hyperviscosity −c₄|W_Φ|h³∇⁴ in a form that cannot add energy (docs/theory/rankine.md §12).
    const SurfaceGradient fs_gradient =
        surface_gradient(free_surface_quarter, field_symmetry, options.gradient_neighbours, upstream_edge);
    advection->advection =
        skew_advection_operator(fs_gradient, fs_flow, free_surface_quarter, advection->vertical_strain);
    if (options.hyperviscosity > 0.0) {
      VectorX coefficient(nf);  // c₄|W_Φ|h³
      for (Eigen::Index i = 0; i < nf; ++i) {
        const double h = std::sqrt(free_surface_quarter[static_cast<std::size_t>(i)].area);
        coefficient[i] = options.hyperviscosity * fs_flow[static_cast<std::size_t>(i)].norm() * h * h * h;
      }
      advection->advection += surface_hyperviscosity(fs_gradient, free_surface_quarter, coefficient);
    }
    m.pattern_speed_force = MatrixX::Zero(nd, 2 * nw);
    for (Eigen::Index d = 0; d < nd; ++d) {
      const VectorX& wj = weights[static_cast<std::size_t>(d)];
      // ∬ n_j (W_Φ·∇ψ) dS as t_j·ψ: the hull gradient's adjoint, or Tuck's ∬ m_j ψ dS.
      const bool tuck = tuck_mode(d);
      const VectorX tj = tuck ? VectorX(body_basis.integration_weights(mode_m_term(d)))
                              : VectorX(body_advection.transpose() * wj);
      const VectorX adjoint_t = m.memory->adjoint_body_functional(tj);
      m.speed_adjoint.push_back(adjoint_t -
                                advection->advection.transpose() * m.adjoint[static_cast<std::size_t>(d)]);
      for (Eigen::Index p = 0; p < 2 * nw; ++p) {
        m.pattern_speed_force(d, p) = tj.dot(pattern_body_potential.col(p));
        if (!tuck) {
          m.pattern_speed_force(d, p) +=
              wj.cwiseProduct(body_flow_normal).dot(memory_options.body_normal_patterns.col(p));
        }
      }
    }
    if (flow.kind() == BasisFlowKind::double_body) {
      const auto fs_reflections = part_reflections(false);
      for (Eigen::Index w = 0; w < nw; ++w) {
        const PatternWave& pw = pattern_waves[static_cast<std::size_t>(w)];
        const double k = pw.omega * pw.omega / options.gravity;
        const Vec3 direction(std::cos(pw.direction), std::sin(pw.direction), 0.0);
        MatrixX terms = MatrixX::Zero(nf, 4);
        for (Eigen::Index i = 0; i < nf; ++i) {
          const auto& sample = fs_samples[static_cast<std::size_t>(i)];
          const Vec3& c = free_surface_quarter[static_cast<std::size_t>(i)].centroid;
          for (const auto& r : fs_reflections) {
            const Vec3 point(c.x(), r[1] * c.y(), 0.0);
            const Vec3 grad(sample.velocity.x(), r[1] * sample.velocity.y(), 0.0);
            const double sign = sign_of(parity.y_plane, r[1]);
            for (int phase = 0; phase < 2; ++phase) {
              // Unit wave at t = 0 with the phase 0 (cos part) and −π/2 (sin part).
              const double epsilon = phase == 0 ? 0.0 : -0.5 * kPi;
              const waves::AiryWave wave(waves::AiryWaveOptions{1.0, pw.omega, pw.direction, epsilon,
                                                                options.speed(), options.gravity});
              const double zeta = wave.elevation(point.x(), point.y(), 0.0);
              // ∇ζ_I = −A k ê sin θ, θ = k ê·x + ε at t = 0.
              const double theta = k * direction.dot(point) + epsilon;
              const Vec3 grad_zeta = -k * std::sin(theta) * direction;
              terms(i, phase) += 0.5 * sign * (sample.hessian(2, 2) * zeta - grad.dot(grad_zeta));
              terms(i, 2 + phase) += 0.5 * sign * (-grad.dot(wave.velocity(point, 0.0)));
            }
          }
        }
        m.incident_free_surface.push_back(terms);
      }
    }
  }

  // Local problem (φ = 0 on z = 0 by the odd z image): a0 and ∂N_k/∂z, as in compute_radiation.
  // Rows: every mode (moving, then load-only); columns: the moving modes (only they have a local flow).
  const auto nm = static_cast<Eigen::Index>(num_moving_);
  added_mass_infinite_ = MatrixX::Zero(nd, nm);
  local_damping_ = MatrixX::Zero(nd, nm);
  local_restoring_ = MatrixX::Zero(nd, nm);
  if (with_local_flow) {
    BoundaryProblemOptions local_options = options.boundary;
    local_options.body_normal_data = true;
    const BoundaryProblem local(body_quarter, {}, Symmetry{parity.x_plane, parity.y_plane, Parity::odd},
                                local_options);
    std::vector<VectorX> local_weights;
    for (const auto& mode : modes_)
      local_weights.push_back(local.body_basis().integration_weights(generalized_normal(body_quarter, mode)));
    // ∂χ/∂z on z = 0 of a local potential χ (odd in z): −χ(z = −ε)/ε + O(ε²).
    std::vector<Vec3> fs_centroids;
    fs_centroids.reserve(free_surface_quarter.size());
    for (const auto& p : free_surface_quarter) fs_centroids.push_back(p.centroid);
    const LocalVerticalDerivative local_vertical(local, fs_centroids, options.vertical_step,
                                                 options.waterline_ramp);
    const auto vertical_derivative = [&](const VectorX& potential, const VectorX& data) {
      return VectorX(
          m.memory->free_surface_basis().coefficients_from_values(local_vertical(potential, data)));
    };
    const MatrixX m_terms = basis_flow_terms ? rigid_m_terms(*options.basis_flow) : MatrixX();
    const double factor = options.density * copies;
    for (Eigen::Index k = 0; k < nm; ++k) {
      const BodyMode& mode_k = modes_[static_cast<std::size_t>(k)];
      const VectorX normal_k = generalized_normal(body_quarter, mode_k);
      const VectorX data = local.body_basis().coefficients_from_values(normal_k);
      const VectorX potential = local.solve(data, VectorX()).body_potential;
      for (Eigen::Index j = 0; j < nd; ++j)
        added_mass_infinite_(j, k) = factor * local_weights[static_cast<std::size_t>(j)].dot(potential);
      m.vertical_local.push_back(vertical_derivative(potential, data));
      m.local_acceleration_pressure.push_back(local.body_basis().values_at_centroids(potential));
      m.local_velocity_pressure.push_back(VectorX::Zero(nb));
      m.local_displacement_pressure.push_back(VectorX::Zero(nb));
      if (!basis_flow_terms) continue;
      // Forward speed: M_k (∂M_k/∂n = m_k), b0 = ρ∬(M_k − W_Φ·∇N_k) n_j, c0 = −ρ∬(W_Φ·∇M_k) n_j with
      // W_Φ·∇χ = tangential part + (W_Φ·n) ∂χ/∂n.
      const VectorX m_k = mode_k.rigid_dof()
                              ? VectorX(m_terms.col(static_cast<Eigen::Index>(*mode_k.rigid_dof())))
                              : general_m_terms(*options.basis_flow, body_quarter, mode_k);
      const VectorX m_potential = local.solve(m_k, VectorX()).body_potential;
      const VectorX advected_n = body_advection * potential + body_flow_normal.cwiseProduct(normal_k);
      const VectorX advected_m = body_advection * m_potential + body_flow_normal.cwiseProduct(m_k);
      for (Eigen::Index j = 0; j < nd; ++j) {
        const VectorX& wj = local_weights[static_cast<std::size_t>(j)];
        local_damping_(j, k) = factor * (wj.dot(m_potential) - wj.dot(advected_n));
        local_restoring_(j, k) = -factor * wj.dot(advected_m);
        if (tuck_mode(j)) {  // Tuck: ∬ n_j W_Φ·∇χ = ∬ m_j χ
          const VectorX tj = local.body_basis().integration_weights(mode_m_term(j));
          local_damping_(j, k) = factor * (wj.dot(m_potential) - tj.dot(potential));
          local_restoring_(j, k) = -factor * tj.dot(m_potential);
        }
      }
      m.displacement_local.push_back(vertical_derivative(m_potential, m_k));
      m.local_velocity_pressure.back() = m_potential - advected_n;  // constant panels at speed
      m.local_displacement_pressure.back() = -advected_m;
    }
  }

  // The steady pressure p_s = ρ(W·∇Φ − ½|∇Φ|²) of the double body on the mean hull: its force on
  // every mode and (option) its rigid-mode restoring in c0 (docs/theory/rankine.md §12.2).
  steady_force_ = VectorX::Zero(nd);
  if (basis_flow_terms && options.basis_flow->kind() == BasisFlowKind::double_body) {
    const SteadyPressure steady = steady_pressure(*options.basis_flow, options.density);
    for (Eigen::Index i = 0; i < nb; ++i) {
      const Panel& p = body_quarter[static_cast<std::size_t>(i)];
      for (const auto& r : reflections) {
        const Vec3 point(r[0] * p.centroid.x(), r[1] * p.centroid.y(), p.centroid.z());
        const Vec3 normal(r[0] * p.normal.x(), r[1] * p.normal.y(), p.normal.z());
        for (Eigen::Index d = 0; d < nd; ++d) {
          steady_force_[d] += steady.pressure[i] * p.area *
                              modes_[static_cast<std::size_t>(d)].normal_component(point, normal);
        }
      }
    }
    if (options.steady_pressure_restoring) {
      Symmetry images;
      images.y_plane = Parity::even;
      if (options.fore_aft_symmetric) images.x_plane = Parity::even;
      const MatrixX restoring =
          rigid_pressure_load(body_quarter, images, steady.pressure, steady.gradient).restoring;
      for (Eigen::Index j = 0; j < nd; ++j) {
        const auto dof_j = modes_[static_cast<std::size_t>(j)].rigid_dof();
        for (Eigen::Index k = 0; k < nm && dof_j; ++k) {
          const auto dof_k = modes_[static_cast<std::size_t>(k)].rigid_dof();
          if (dof_k)
            local_restoring_(j, k) +=
                restoring(static_cast<Eigen::Index>(*dof_j), static_cast<Eigen::Index>(*dof_k));
        }
      }
    }
  }

  FreeSurfaceMarcherOptions marcher_options{options.time_step, options.gravity,
                                            options.beach,     options.allow_unstable_time_step,
                                            std::nullopt,      options.filter_interval};
  marcher_options.beach_damping = options.beach_damping;
  marcher_options.filter_patches = options.filter_patches;
  marcher_options.advection = advection;
  m.advection = advection;
  if (options.filter_rings > 0 && options.fore_aft_symmetric) {
    // Quarter grid: sector 0 borders the plane y = 0, the last sector the plane x = 0.
    marcher_options.filter_grid =
        StructuredGrid{options.filter_rings, options.filter_sectors, parity.y_plane, parity.x_plane, false};
  }
  // The Dirichlet-to-Neumann matrix and its spectral radius, from the operator cache or formed
  // (and then cached).
  const DirichletToNeumannOperator dtn = dirichlet_to_neumann_operator(*m.memory);
  marcher_options.dirichlet_to_neumann = dtn.matrix;
  marcher_options.dirichlet_to_neumann_spectral_radius = dtn.spectral_radius;
  m.marcher.emplace(*m.memory, marcher_options);
  {
    double x_min = 1e300, x_max = -1e300;
    for (const auto& p : body_quarter) {
      x_min = std::min(x_min, p.centroid.x());
      x_max = std::max(x_max, p.centroid.x());
    }
    const double length = options.fore_aft_symmetric ? 2.0 * x_max : x_max - x_min;
    if (length > 0.0) m.elevation_limit = length;
  }
  if (basis_flow_terms && options.growth_probe_steps > 0) {
    // A linear free surface without an energy source has no growing mode; one that grows by more
    // than a factor 2 over the probe's window is a defect that the filter may hide.
    // At least growth_probe_steps steps and 2√(L/g) of time (a slow mode needs the time), at most 10×.
    const double span = 2.0 * std::sqrt(m.elevation_limit / options.gravity) / options.time_step;
    const int steps = static_cast<int>(std::clamp(
        std::ceil(span), static_cast<double>(options.growth_probe_steps), 10.0 * options.growth_probe_steps));
    const std::uint64_t probe_key = m.marcher->probe_key(steps);
    std::optional<FreeSurfaceGrowth> cached_growth;
    if (probe_key != 0) cached_growth = load_growth_probe(options.boundary.cache_directory, probe_key, nf);
    const FreeSurfaceGrowth growth = cached_growth ? *cached_growth : m.marcher->unfiltered_growth(steps);
    if (probe_key != 0 && !cached_growth)
      store_growth_probe(options.boundary.cache_directory, probe_key, growth);
    if (growth.window > 0.0 && growth.rate * growth.window > std::log(2.0) && growth.panel >= 0) {
      const Vec3& at = free_surface_quarter[static_cast<std::size_t>(growth.panel)].centroid;
      core::warn(
          "rankine: without the low-pass filter this free surface at speed has a growing mode (amplitude x e "
          "every {:.3g} s) largest near (x, y) = ({:.4g}, {:.4g}) m; the filter (every {} steps) may hide it "
          "while it spoils the loads. Behind a transom stern the double-body flow's stagnation region is the "
          "usual cause: `basis_flow: uniform` is the robust alternative there (docs/theory/rankine.md §12.3)",
          1.0 / growth.rate, at.x(), at.y(), options.filter_interval);
    }
  }
  setup_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

ParityGroupFlow::~ParityGroupFlow() = default;

ParityGroupFlow::ParityGroupFlow(const ParityGroupFlow& other)
    : impl_(std::make_unique<Impl>(*other.impl_)),
      modes_(other.modes_),
      num_moving_(other.num_moving_),
      added_mass_infinite_(other.added_mass_infinite_),
      local_damping_(other.local_damping_),
      local_restoring_(other.local_restoring_),
      steady_force_(other.steady_force_),
      unknowns_(other.unknowns_) {}

std::unique_ptr<ParityGroupFlow> ParityGroupFlow::twin() const {
  return std::unique_ptr<ParityGroupFlow>(new ParityGroupFlow(*this));
}

void ParityGroupFlow::start(Eigen::Index frequency) {
  auto& m = *impl_;
  HYDROFLEX_VERIFY(frequency < static_cast<Eigen::Index>(m.options.frequencies.size()),
                   "frequency index " << frequency);
  m.active.clear();
  m.ramp_time = 0.0;
  if (frequency >= 0) {
    const double omega =
        m.options.encounter_frequency(m.options.frequencies[static_cast<std::size_t>(frequency)]);
    m.active.push_back({frequency, m.options.amplitude, omega, 0.0});
    m.ramp_time = m.options.ramp_periods * 2.0 * kPi / std::abs(omega);
  }
  const Eigen::Index nf = m.memory->num_free_surface();
  m.marcher->initialize(VectorX::Zero(nf), VectorX::Zero(nf));
}

void ParityGroupFlow::start_sea() {
  auto& m = *impl_;
  HYDROFLEX_VERIFY(!m.options.components.empty(), "start_sea() without the sea's components");
  m.active.clear();
  const auto first = static_cast<Eigen::Index>(m.options.frequencies.size());
  for (std::size_t i = 0; i < m.options.components.size(); ++i) {
    const auto& c = m.options.components[i];
    m.active.push_back({first + static_cast<Eigen::Index>(i), c.amplitude,
                        m.options.encounter_frequency(c.frequency, c.direction), c.phase});
  }
  m.ramp_time = m.options.sea_ramp_time;
  const Eigen::Index nf = m.memory->num_free_surface();
  m.marcher->initialize(VectorX::Zero(nf), VectorX::Zero(nf));
}

double ParityGroupFlow::time() const { return impl_->now(); }
long long ParityGroupFlow::step_index() const { return impl_->marcher->state().step; }
double ParityGroupFlow::stable_time_step() const { return impl_->marcher->stable_time_step(); }

VectorX ParityGroupFlow::froude_krylov_force() const { return froude_krylov_force_at(impl_->now()); }

VectorX ParityGroupFlow::froude_krylov_force_at(double t) const {
  const auto& m = *impl_;
  const auto nd = static_cast<Eigen::Index>(modes_.size());
  VectorX f = VectorX::Zero(nd);
  if (m.active.empty()) return f;
  const auto r = wave_ramp(t, m.ramp_time);
  for (const auto& wave : m.active) {
    const double arg = wave.omega * t - wave.phase;
    const double c = std::cos(arg), s = std::sin(arg);
    const auto& fk = m.froude_krylov[static_cast<std::size_t>(wave.wave)];
    // −ρ∬∂_t(Rφ_I) n_j = R ∬p_FK n_j − ρṘ∬φ_I n_j.
    for (Eigen::Index d = 0; d < nd; ++d) {
      f[d] += wave.amplitude * (r.value * (c * fk(d, 0) + s * fk(d, 1)) -
                                m.options.density * r.rate * (c * fk(d, 2) + s * fk(d, 3)));
    }
  }
  return f;
}

VectorX ParityGroupFlow::force() const { return force_at(impl_->marcher->state()); }

VectorX ParityGroupFlow::force_at(const FreeSurfaceState& state) const {
  const auto& m = *impl_;
  const auto nd = static_cast<Eigen::Index>(modes_.size());
  const double now = static_cast<double>(state.step) * m.options.time_step;
  const VectorX& zeta = state.elevation;
  VectorX f = froude_krylov_force_at(now);
  if (m.options.steady_force) f += steady_force_;
  for (Eigen::Index d = 0; d < nd; ++d)
    f[d] += m.elevation_factor * m.adjoint[static_cast<std::size_t>(d)].dot(zeta);
  for (const auto& wave : m.active) {
    const auto a = m.amplitudes(wave, now);
    const Eigen::Index p = 2 * wave.wave;
    for (Eigen::Index d = 0; d < nd; ++d) {
      f[d] -= m.options.density * m.copies *
              (a[2] * m.pattern_body_force(d, p) + a[3] * m.pattern_body_force(d, p + 1));
      if (m.at_speed) {
        f[d] += m.options.density * m.copies *
                (a[0] * m.pattern_speed_force(d, p) + a[1] * m.pattern_speed_force(d, p + 1));
      }
    }
  }
  if (m.at_speed && !m.active.empty()) {
    const double t = now;
    const auto r = wave_ramp(t, m.ramp_time);
    for (const auto& wave : m.active) {
      const double arg = wave.omega * t - wave.phase;
      const double c = std::cos(arg), s = std::sin(arg);
      const auto& fk = m.froude_krylov[static_cast<std::size_t>(wave.wave)];
      for (Eigen::Index d = 0; d < nd; ++d) f[d] += wave.amplitude * r.value * (c * fk(d, 4) + s * fk(d, 5));
    }
  }
  if (m.at_speed) {
    // +ρ∬(W_Φ·∇ψ_d) n_j and the W_Φ·∇ψ_d, −∇Φ·∇φ_I parts of ψ_d,t on the free surface, at t_n.
    const VectorX psi = 0.5 * (state.potential + state.previous_potential);
    const auto incident = m.incident_terms(now);
    for (Eigen::Index d = 0; d < nd; ++d) {
      f[d] += m.options.density * m.copies * m.speed_adjoint[static_cast<std::size_t>(d)].dot(psi);
      if (incident.second.size() > 0)
        f[d] -= m.options.density * m.copies * m.adjoint[static_cast<std::size_t>(d)].dot(incident.second);
    }
  }
  return f;
}

BodyPressure ParityGroupFlow::incident_pressure() const {
  const auto& m = *impl_;
  const auto& body = m.memory->body();
  const auto nb = static_cast<Eigen::Index>(body.size());
  const auto reflections = part_reflections(m.options.fore_aft_symmetric);
  const auto nr = static_cast<Eigen::Index>(reflections.size());
  BodyPressure p{MatrixX::Zero(nb, nr), MatrixX::Zero(nb, nr)};
  if (m.active.empty()) return p;
  const double t = m.now();
  const double rho = m.options.density;
  const auto r = wave_ramp(t, m.ramp_time);
  const bool double_body = m.at_speed && m.options.basis_flow->kind() == BasisFlowKind::double_body;
  for (const auto& active : m.active) {
    // The unit waves of the Froude–Krylov integrals (phases 0 and −π/2 at t = 0), combined as there.
    const auto& pw = m.pattern_waves[static_cast<std::size_t>(active.wave)];
    const waves::AiryWave wave(
        waves::AiryWaveOptions{1.0, pw[0], pw[1], 0.0, m.options.speed(), m.options.gravity});
    const waves::AiryWave wave_s(
        waves::AiryWaveOptions{1.0, pw[0], pw[1], -0.5 * kPi, m.options.speed(), m.options.gravity});
    const double arg = active.omega * t - active.phase;
    const double c = active.amplitude * std::cos(arg), s = active.amplitude * std::sin(arg);
    for (Eigen::Index i = 0; i < nb; ++i) {
      const Panel& panel = body[static_cast<std::size_t>(i)];
      for (Eigen::Index k = 0; k < nr; ++k) {
        const auto& f = reflections[static_cast<std::size_t>(k)];
        const Vec3 point(f[0] * panel.centroid.x(), f[1] * panel.centroid.y(), panel.centroid.z());
        p.incident(i, k) +=
            r.value *
                (c * wave.dynamic_pressure(point, 0.0, rho) + s * wave_s.dynamic_pressure(point, 0.0, rho)) -
            rho * r.rate * (c * wave.potential(point, 0.0) + s * wave_s.potential(point, 0.0));
        if (double_body) {
          const Vec3 grad = m.options.basis_flow->on_body()[static_cast<std::size_t>(i)].velocity;
          const Vec3 reflected(f[0] * grad.x(), f[1] * grad.y(), grad.z());
          p.disturbance(i, k) -=
              rho * r.value *
              (c * reflected.dot(wave.velocity(point, 0.0)) + s * reflected.dot(wave_s.velocity(point, 0.0)));
        }
      }
    }
  }
  return p;
}

MatrixX ParityGroupFlow::disturbance_pressure(const VectorX& displacement, const VectorX& velocity,
                                              const VectorX& acceleration) const {
  const auto& m = *impl_;
  const FreeSurfaceState& state = m.marcher->state();
  const double now = m.now();
  const double rho = m.options.density;
  const Eigen::Index nb = m.memory->num_body();
  // ψ_d,t on the free surface (the marcher's dynamic condition) and its body potential.
  VectorX dirichlet = -m.options.gravity * state.elevation;
  VectorX psi;
  if (m.at_speed) {
    psi = 0.5 * (state.potential + state.previous_potential);
    dirichlet += m.advection->advection * psi;
    const auto incident = m.incident_terms(now);
    if (incident.second.size() > 0) dirichlet += incident.second;
  }
  VectorX coefficients = -rho * m.memory->solve(VectorX(), dirichlet).body_potential;
  // The body data of the patterns: −ρ Σ α̇_p s_p, and at speed ψ_d's own body part Σ α_p s_p.
  VectorX pattern_potential = VectorX::Zero(nb), pattern_normal = VectorX::Zero(nb);
  for (const auto& wave : m.active) {
    const auto a = m.amplitudes(wave, now);
    const Eigen::Index p = 2 * wave.wave;
    coefficients -=
        rho * (a[2] * m.pattern_body_potential.col(p) + a[3] * m.pattern_body_potential.col(p + 1));
    if (m.at_speed) {
      pattern_potential +=
          a[0] * m.pattern_body_potential.col(p) + a[1] * m.pattern_body_potential.col(p + 1);
      pattern_normal += a[0] * m.pattern_body_normal.col(p) + a[1] * m.pattern_body_normal.col(p + 1);
    }
  }
  if (m.at_speed) {
    // +ρ W_Φ·∇ψ_d: tangential gradient of ψ_d on the body plus (W_Φ·n) ∂ψ_d/∂n (constant panels).
    const VectorX body_psi = m.memory->solve(VectorX(), psi).body_potential + pattern_potential;
    coefficients += rho * (m.body_advection * body_psi + m.body_flow_normal.cwiseProduct(pattern_normal));
  }
  VectorX values = m.memory->body_basis().values_at_centroids(coefficients);
  const auto nm = static_cast<Eigen::Index>(m.local_acceleration_pressure.size());
  const auto add_local = [&](const VectorX& amplitudes, const std::vector<VectorX>& shapes,
                             const char* what) {
    if (amplitudes.size() == 0 || nm == 0) return;
    HYDROFLEX_VERIFY(amplitudes.size() == nm, what << " of " << amplitudes.size() << " modes for " << nm);
    for (Eigen::Index k = 0; k < nm; ++k) values -= rho * amplitudes[k] * shapes[static_cast<std::size_t>(k)];
  };
  add_local(acceleration, m.local_acceleration_pressure, "acceleration");
  add_local(velocity, m.local_velocity_pressure, "velocity");
  add_local(displacement, m.local_displacement_pressure, "displacement");
  const auto reflections = part_reflections(m.options.fore_aft_symmetric);
  MatrixX p(nb, static_cast<Eigen::Index>(reflections.size()));
  for (std::size_t k = 0; k < reflections.size(); ++k) {
    const auto& f = reflections[k];
    p.col(static_cast<Eigen::Index>(k)) =
        sign_of(m.parity.x_plane, f[0]) * sign_of(m.parity.y_plane, f[1]) * values;
  }
  return p;
}

ParityGroupFlow::Step ParityGroupFlow::compute(const VectorX& velocity, const VectorX& displacement) const {
  const auto& m = *impl_;
  VectorX source;
  for (const auto& wave : m.active) {
    const auto a = m.amplitudes(wave, m.now() + 0.5 * m.options.time_step);
    const Eigen::Index p = 2 * wave.wave;
    if (source.size() == 0) {
      source = a[0] * m.pattern_free_surface.col(p) + a[1] * m.pattern_free_surface.col(p + 1);
    } else {
      source += a[0] * m.pattern_free_surface.col(p) + a[1] * m.pattern_free_surface.col(p + 1);
    }
  }
  if (velocity.size() > 0) {
    HYDROFLEX_VERIFY(velocity.size() == static_cast<Eigen::Index>(m.vertical_local.size()),
                     "velocity of " << velocity.size() << " dofs without the local flow of each");
    if (source.size() == 0) source = VectorX::Zero(m.memory->num_free_surface());
    for (Eigen::Index k = 0; k < velocity.size(); ++k)
      source += velocity[k] * m.vertical_local[static_cast<std::size_t>(k)];
  }
  if (displacement.size() > 0 && !m.displacement_local.empty()) {
    HYDROFLEX_VERIFY(displacement.size() == static_cast<Eigen::Index>(m.displacement_local.size()),
                     "displacement of " << displacement.size() << " dofs");
    if (source.size() == 0) source = VectorX::Zero(m.memory->num_free_surface());
    for (Eigen::Index k = 0; k < displacement.size(); ++k)
      source += displacement[k] * m.displacement_local[static_cast<std::size_t>(k)];
  }
  const auto incident = m.incident_terms(m.now() + 0.5 * m.options.time_step);
  if (incident.first.size() > 0) {
    if (source.size() == 0) source = VectorX::Zero(m.memory->num_free_surface());
    source += incident.first;
  }
  Step next;
  next.free_surface = m.marcher->compute(source, incident.second);
  // Growth detector: a linear run whose free surface rises higher than the body is long has blown
  // up (an instability of the scheme), long before the numbers overflow.
  const VectorX& zeta = next.free_surface.elevation;
  Eigen::Index worst = 0;
  const double highest = zeta.size() > 0 ? zeta.cwiseAbs().maxCoeff(&worst) : 0.0;
  if (highest > m.elevation_limit) {
    const Vec3& where = m.memory->free_surface()[static_cast<std::size_t>(worst)].centroid;
    throw core::NumericalError(
        fmt::format("rankine: the free-surface elevation reached {:.3g} m at t = {:.4g} s near (x, y) = "
                    "({:.4g}, {:.4g}) m, more "
                    "than the body's length {:.4g} m: the free-surface scheme is unstable here (time step, "
                    "grid, or at speed "
                    "the panel-size jumps of the grid)",
                    highest, m.now() + m.options.time_step, where.x(), where.y(), m.elevation_limit));
  }
  next.force = force_at(next.free_surface);
  next.froude_krylov_force =
      froude_krylov_force_at(static_cast<double>(next.free_surface.step) * m.options.time_step);
  return next;
}

void ParityGroupFlow::commit(Step step) {
  HYDROFLEX_VERIFY(
      step.free_surface.step == impl_->marcher->state().step + 1,
      "commit of step " << step.free_surface.step << " after step " << impl_->marcher->state().step);
  impl_->marcher->commit(std::move(step.free_surface));
}

const FreeSurfaceState& ParityGroupFlow::free_surface_state() const { return impl_->marcher->state(); }

void ParityGroupFlow::form_normal_derivatives(
    const std::vector<std::pair<const ParityGroupFlow*, Step*>>& steps) {
  std::vector<std::pair<const FreeSurfaceMarcher*, FreeSurfaceState*>> states;
  states.reserve(steps.size());
  for (const auto& [flow, step] : steps) states.emplace_back(&*flow->impl_->marcher, &step->free_surface);
  FreeSurfaceMarcher::form_normal_derivatives(states);
}

void ParityGroupFlow::restore_free_surface(FreeSurfaceState state) {
  impl_->marcher->restore(std::move(state));
}

void ParityGroupFlow::step(const VectorX& velocity, const VectorX& displacement) {
  commit(compute(velocity, displacement));
}

// ----------------------------------------------------------------------------------------------
// compute_diffraction

DiffractionResult compute_diffraction(const std::vector<Panel>& body_quarter,
                                      const std::vector<Panel>& free_surface_quarter,
                                      const DiffractionOptions& options) {
  options.validate();
  if (options.dofs.empty()) throw core::InputError("", 0, "dofs", "expected at least one dof");
  if (options.frequencies.empty())
    throw core::InputError("", 0, "waves.frequencies", "expected at least one frequency");
  if (!(options.amplitude > 0.0))
    throw core::InputError("", 0, "waves.amplitude",
                           fmt::format("expected a wave amplitude > 0 m, found {}", options.amplitude));
  validate_stored_part(body_quarter, options.fore_aft_symmetric, "diffraction");
  const auto nd = static_cast<Eigen::Index>(options.dofs.size());
  const auto nw = static_cast<Eigen::Index>(options.frequencies.size());
  DiffractionResult result;
  result.dofs = options.dofs;
  result.frequencies = Eigen::Map<const VectorX>(options.frequencies.data(), nw);
  result.exciting_force.assign(static_cast<std::size_t>(nw),
                               std::vector<std::complex<double>>(static_cast<std::size_t>(nd)));
  result.froude_krylov_force = result.exciting_force;
  result.force_series.assign(static_cast<std::size_t>(nd), VectorX());
  result.stable_time_step = 1e300;
  long long steps_per_group = 0;
  for (Eigen::Index w = 0; w < nw; ++w) {
    const double omega = result.frequencies[w];
    const auto s = wave_run_steps(options, omega);
    steps_per_group += s.steps;
    warn_if_beyond_echo(options, omega, static_cast<double>(s.steps) * options.time_step, "diffraction");
  }

  const auto groups = group_dofs_by_parity(options.dofs, options.fore_aft_symmetric);
  const long long total_steps = steps_per_group * static_cast<long long>(groups.size());
  for (const auto& group : groups) {
    std::vector<RigidDof> dofs;
    for (const auto d : group.members) dofs.push_back(options.dofs[static_cast<std::size_t>(d)]);
    ShipFlow flow(body_quarter, free_surface_quarter, rigid_body_modes(dofs), options, false);
    result.setup_seconds += flow.setup_seconds();
    result.unknowns = std::max(result.unknowns, flow.unknowns());
    result.stable_time_step = std::min(result.stable_time_step, flow.stable_time_step());
    const auto march_start = std::chrono::steady_clock::now();
    for (Eigen::Index w = 0; w < nw; ++w) {
      const double omega = result.frequencies[w];
      const auto s = wave_run_steps(options, omega);
      const auto ng = static_cast<Eigen::Index>(dofs.size());
      MatrixX total(ng, s.steps + 1), fk(ng, s.steps + 1);
      flow.start(w);
      for (long long n = 0; n <= s.steps; ++n) {
        total.col(n) = flow.force();
        fk.col(n) = flow.froude_krylov_force();
        if (n < s.steps) {
          flow.commit(flow.compute(VectorX()));
          if (options.on_step) options.on_step(result.steps + n + 1, total_steps);
        }
      }
      result.steps += s.steps;
      for (Eigen::Index d = 0; d < ng; ++d) {
        const auto j = static_cast<std::size_t>(group.members[static_cast<std::size_t>(d)]);
        const VectorX series = total.row(d).transpose();
        const VectorX fk_series = fk.row(d).transpose();
        result.exciting_force[static_cast<std::size_t>(w)][j] =
            harmonic_amplitude(series, options.time_step, options.encounter_frequency(omega), s.fit_first,
                               s.steps) /
            options.amplitude;
        result.froude_krylov_force[static_cast<std::size_t>(w)][j] =
            harmonic_amplitude(fk_series, options.time_step, options.encounter_frequency(omega), s.fit_first,
                               s.steps) /
            options.amplitude;
        if (w == nw - 1) result.force_series[j] = series;
      }
      if (options.on_frequency_done && &group == &groups.back()) options.on_frequency_done(w, result);
    }
    result.marching_seconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - march_start).count();
  }
  const auto last = wave_run_steps(options, result.frequencies[nw - 1]);
  result.times = VectorX::LinSpaced(last.steps + 1, 0.0, static_cast<double>(last.steps) * options.time_step);
  return result;
}

}  // namespace hydroflex::rankine
