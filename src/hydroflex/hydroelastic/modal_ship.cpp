/// @file
/// The flexible ship in modal coordinates, stepped with the Rankine flow.
#include "hydroflex/hydroelastic/modal_ship.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <utility>

#include "hydroflex/core/error.hpp"
#include "hydroflex/core/log.hpp"
#include "hydroflex/coupling/aitken_relaxation.hpp"
#include "hydroflex/structure/sectional_loads.hpp"

namespace hydroflex::hydroelastic {

using core::MatrixX;
using core::VectorX;

double abm4_undamped_step_limit() {
  // ρ(iy) rises monotonically from 1 up to y ≈ 0.8: bracket the first crossing, then bisect.
  double low = 0.0, high = 0.01;
  while (coupling::abm4_amplification({0.0, high}) <= kAbm4GrowthLimit) {
    low = high;
    high += 0.01;
  }
  for (int i = 0; i < 40; ++i) {
    const double mid = 0.5 * (low + high);
    (coupling::abm4_amplification({0.0, mid}) <= kAbm4GrowthLimit ? low : high) = mid;
  }
  return low;
}

std::vector<MassPoint> beam_mass_points(const structure::TimoshenkoBeam& beam) {
  std::vector<MassPoint> points;
  const auto& x = beam.node_x();
  for (std::size_t e = 0; e < beam.num_elements(); ++e) {
    const auto& p = beam.element_properties(e);
    const double length = x[e + 1] - x[e];
    points.push_back({p.mass_per_length * length, Vec3(0.5 * (x[e] + x[e + 1]), 0.0, p.mass_centre_z)});
  }
  for (const auto& m : beam.definition().point_masses) points.push_back({m.mass, Vec3(m.x, m.y, m.z)});
  return points;
}

ModalShip::ModalShip(const std::vector<rankine::Panel>& body_half,
                     const std::vector<rankine::Panel>& free_surface_half,
                     const rankine::WaveRunOptions& flow, const structure::TimoshenkoBeam& beam,
                     const structure::DryModes& dry_modes, ModalShipOptions options,
                     const rankine::ShipFlow* shared_flow)
    : beam_(&beam),
      options_(std::move(options)),
      density_(flow.density),
      gravity_(flow.gravity),
      time_step_(flow.time_step) {
  if (flow.fore_aft_symmetric)
    throw core::InputError("", 0, "hull", "the flexible ship needs the half-body ship path (a hull file)");
  for (const auto d : options_.rigid_dofs) {
    if (rankine::dof_parity(d).y_plane != rankine::Parity::even) {
      throw core::InputError("", 0, "dofs",
                             fmt::format("expected dofs of the vertical plane (surge, heave, pitch) with the "
                                         "vertical bending modes, found {}",
                                         rankine::dof_name(d)));
    }
  }
  if (!(options_.damping_ratio >= 0.0)) {
    throw core::InputError("", 0, "structure.damping_ratio",
                           fmt::format("expected >= 0, found {}", options_.damping_ratio));
  }
  if (options_.springs.size() > 0 && (options_.springs.rows() != 6 || options_.springs.cols() != 6))
    throw core::InputError("", 0, "springs", "expected a 6 x 6 matrix");
  elastic_index_ = vertical_bending_modes(dry_modes, options_.elastic_modes);

  const auto nr = static_cast<Eigen::Index>(options_.rigid_dofs.size());
  const auto ne = static_cast<Eigen::Index>(elastic_index_.size());
  const Eigen::Index n = nr + ne;
  shapes_.resize(static_cast<Eigen::Index>(beam.num_dofs()), n);
  shapes_.leftCols(nr) = rigid_beam_vectors(beam, options_.rigid_dofs);
  dry_frequencies_.resize(ne);
  for (Eigen::Index k = 0; k < ne; ++k) {
    const auto index = static_cast<Eigen::Index>(elastic_index_[static_cast<std::size_t>(k)]);
    shapes_.col(nr + k) = dry_modes.shapes.col(index);
    dry_frequencies_[k] = dry_modes.angular_frequencies[index];
  }
  const MatrixX m_full(beam.mass()), k_full(beam.stiffness());
  mass_ = shapes_.transpose() * m_full * shapes_;
  stiffness_ = shapes_.transpose() * k_full * shapes_;
  damping_ = MatrixX::Zero(n, n);
  for (Eigen::Index k = 0; k < ne; ++k)
    damping_(nr + k, nr + k) = 2.0 * options_.damping_ratio * dry_frequencies_[k] * mass_(nr + k, nr + k);

  std::vector<rankine::BodyMode> modes = rankine::rigid_body_modes(options_.rigid_dofs);
  for (auto& m : girder_body_modes(beam, dry_modes, elastic_index_)) modes.push_back(std::move(m));
  restoring_ = generalized_restoring(body_half, modes, beam_mass_points(beam), flow.density, flow.gravity);
  springs_ = MatrixX::Zero(n, n);
  if (options_.springs.size() > 0) {
    for (Eigen::Index a = 0; a < nr; ++a) {
      for (Eigen::Index b = 0; b < nr; ++b) {
        springs_(a, b) =
            options_.springs(static_cast<Eigen::Index>(options_.rigid_dofs[static_cast<std::size_t>(a)]),
                             static_cast<Eigen::Index>(options_.rigid_dofs[static_cast<std::size_t>(b)]));
      }
    }
  }
  // Sectional loads: two hinge modes per cut, their restoring and fore-part inertia rows.
  for (const double x : options_.cuts_x) {
    const std::size_t node = beam.nearest_node(x);
    for (auto& m : section_cut_modes(beam.node_x()[node], beam.node_neutral_axis_z(node)))
      cut_modes_.push_back(std::move(m));
  }
  cut_restoring_ =
      generalized_restoring(body_half, cut_modes_, modes, beam_mass_points(beam), flow.density, flow.gravity);
  cut_inertia_ = cut_inertia_rows(beam, options_.cuts_x, shapes_);
  cut_rows_ = {cut_restoring_, cut_inertia_};
  flow_ = rankine::make_ship_flow(body_half, free_surface_half, std::move(modes), flow, true, cut_modes_,
                                  shared_flow);
  const MatrixX lhs = mass_ + flow_->added_mass_infinite();
  // The constant matrices of the step, formed once.
  total_stiffness_ = stiffness_ + restoring_ + flow_->local_restoring() + springs_;
  MatrixX local_damping = flow_->local_damping();
  if (options_.antisymmetric_elastic_local_damping) {
    // Tuck's theorem: b0 is antisymmetric; its symmetric part between elastic and any modes is
    // discretisation error (ModalShipOptions::antisymmetric_elastic_local_damping).
    const auto rigid = static_cast<Eigen::Index>(num_rigid());
    for (Eigen::Index i = 0; i < n; ++i) {
      for (Eigen::Index j = i; j < n; ++j) {
        if (i < rigid && j < rigid) continue;
        const double skew = 0.5 * (local_damping(i, j) - local_damping(j, i));
        local_damping(i, j) = skew;
        local_damping(j, i) = -skew;
      }
    }
  }
  total_damping_ = damping_ + local_damping;
  {
    const MatrixX& k = total_stiffness_;
    const Eigen::GeneralizedSelfAdjointEigenSolver<MatrixX> eig(0.5 * (k + k.transpose()),
                                                                0.5 * (lhs + lhs.transpose()));
    if (eig.info() != Eigen::Success) {
      throw core::NumericalError(
          "hydroelastic: the wet eigenproblem (M_s + a0 not positive definite?) failed");
    }
    wet_frequencies_ = VectorX::Zero(n);
    double highest = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) {
      Eigen::Index dominant = 0;
      (void)eig.eigenvectors().col(i).cwiseAbs().maxCoeff(&dominant);
      const double omega = std::sqrt(std::max(0.0, eig.eigenvalues()[i]));
      wet_frequencies_[dominant] = std::max(wet_frequencies_[dominant], omega);
      highest = std::max(highest, omega);
    }
    local_damping_ratios_ = VectorX::Zero(n);
    for (Eigen::Index m = 0; m < n; ++m) {
      const double omega = wet_frequencies_[m];
      local_damping_ratios_[m] = omega > 0.0 ? flow_->local_damping()(m, m) / (2.0 * omega * lhs(m, m))
                                             : std::numeric_limits<double>::quiet_NaN();
    }
    if (options_.integrator == StructureIntegrator::abm4) {
      // The eigenvalues of y' = S y, y = (q, q̇), and ρ(Δt λ) of PECE ABM4 at each.
      const Eigen::PartialPivLU<MatrixX> inverse(lhs);
      MatrixX system = MatrixX::Zero(2 * n, 2 * n);
      system.topRightCorner(n, n).setIdentity();
      system.bottomLeftCorner(n, n) = -inverse.solve(total_stiffness_);
      system.bottomRightCorner(n, n) = -inverse.solve(total_damping_);
      const Eigen::EigenSolver<MatrixX> spectrum(system, false);
      for (Eigen::Index i = 0; i < spectrum.eigenvalues().size(); ++i) {
        amplification_ =
            std::max(amplification_, coupling::abm4_amplification(time_step_ * spectrum.eigenvalues()[i]));
      }
      if (amplification_ > kAbm4GrowthLimit) {
        throw core::InputError(
            "", 0, "time.time_step",
            fmt::format("expected a time step that ABM4 keeps stable (growth at most {:.2g} % per step for "
                        "every mode: PECE ABM4 is stable on the real axis for dt lambda > -1.285 and weakly "
                        "unstable on the imaginary one, dt omega < {:.3g} at this bound), found {:.4g} s "
                        "with a growth of {:.3g} % per step (dt omega_max = {:.3g}); lower it or retain "
                        "fewer modes",
                        100.0 * (kAbm4GrowthLimit - 1.0), abm4_undamped_step_limit(), time_step_,
                        100.0 * (amplification_ - 1.0), highest * time_step_));
      }
      if (highest * time_step_ > kAbm4RecommendedStep) {
        core::warn(
            "hydroelastic: dt omega_max = {:.3g} > {} for the highest mode ({:.4g} Hz wet): ABM4's weak "
            "instability on the imaginary axis grows there unless damped (method.md 5.3); take at most "
            "{:.4g} s",
            highest * time_step_, kAbm4RecommendedStep, highest / (2.0 * core::kPi),
            kAbm4RecommendedStep / highest);
      }
    } else if (highest * time_step_ >= 2.0) {
      throw core::InputError(
          "", 0, "time.time_step",
          fmt::format(
              "expected a time step below {:.4g} s (2 / the highest wet natural frequency {:.4g} Hz of the "
              "modes retained: the explicit scheme is unstable beyond), found {:.4g} s; lower it or "
              "retain fewer modes",
              2.0 / highest, highest / (2.0 * core::kPi), time_step_));
    } else if (highest * time_step_ > 2.0 * core::kPi / 20.0) {
      const double wdt = highest * time_step_;
      core::warn(
          "hydroelastic: {:.3g} steps per period of the highest mode ({:.4g} Hz wet): its period is off by "
          "{:.2g} % (the Verlet error (omega dt)^2/24, 0.41 % at 20 steps per period); 20 steps need at most "
          "{:.4g} s",
          2.0 * core::kPi / wdt, highest / (2.0 * core::kPi), 100.0 * wdt * wdt / 24.0,
          2.0 * core::kPi / (20.0 * highest));
    }
  }
  start_inertia_.compute(lhs);
  inertia_.compute(lhs + 0.5 * time_step_ * total_damping_);
  inertia_symmetric_ = 0.5 * (lhs + lhs.transpose());
  inertia_skew_ = 0.5 * (lhs - lhs.transpose());
}

ModalShip::~ModalShip() = default;

const std::vector<rankine::BodyMode>& ModalShip::modes() const { return flow_->modes(); }

VectorX ModalShip::dry_frequencies() const { return dry_frequencies_; }

VectorX ModalShip::acceleration(const VectorX& force, const VectorX& q, const VectorX& v_half,
                                bool start) const {
  const VectorX rhs = force - total_stiffness_ * q - total_damping_ * v_half;
  return start ? start_inertia_.solve(rhs) : inertia_.solve(rhs);
}

void ModalShip::use_nonlinear_loads(const geometry::HullMesh& hull, const waves::IncidentWave* wave,
                                    rankine::CrestStretching stretching) {
  HYDROFLEX_VERIFY(state_.displacement.size() == 0, "use_nonlinear_loads after start()");
  ModalNonlinearOptions o;
  o.density = density_;
  o.gravity = gravity_;
  o.stretching = stretching;
  nonlinear_ = std::make_unique<ModalNonlinearLoads>(hull, modes(), num_rigid(), cut_modes_,
                                                     beam_mass_points(*beam_), wave, o);
  // C q is now inside the nonlinear loads (on the modes and on the cut modes).
  total_stiffness_ = stiffness_ + flow_->local_restoring() + springs_;
  cut_rows_.restoring.setZero();
}

void ModalShip::fluid_forces(double time, const VectorX& q, const VectorX& flow_force,
                             const VectorX& flow_froude_krylov, const VectorX& load_force,
                             const VectorX& load_froude_krylov, VectorX& force, VectorX& cut_force) const {
  if (!nonlinear_) {
    force = flow_force;
    cut_force = load_force;
    return;
  }
  const auto nl = nonlinear_->compute(time, q);
  force = flow_force - flow_froude_krylov + nl.modal_force;
  cut_force = load_force - load_froude_krylov + nl.cut_force;
}

void ModalShip::start(Eigen::Index frequency, const VectorX& q0, const VectorX& v0,
                      const ModalLoad& external) {
  flow_->start(frequency);
  begin(q0, v0, external);
}

void ModalShip::start_sea(const VectorX& q0, const VectorX& v0, const ModalLoad& external) {
  flow_->start_sea();
  begin(q0, v0, external);
}

void ModalShip::begin(const VectorX& q0, const VectorX& v0, const ModalLoad& external) {
  const Eigen::Index n = flow_->num_modes();
  HYDROFLEX_VERIFY(q0.size() == 0 || q0.size() == n, "initial q of " << q0.size() << " modes");
  HYDROFLEX_VERIFY(v0.size() == 0 || v0.size() == n, "initial v of " << v0.size() << " modes");
  state_.time = 0.0;
  state_.displacement = q0.size() > 0 ? q0 : VectorX::Zero(n);
  state_.velocity = v0.size() > 0 ? v0 : VectorX::Zero(n);
  VectorX force;
  fluid_forces(0.0, state_.displacement, flow_->force(), flow_->froude_krylov_force(), flow_->load_force(),
               flow_->load_froude_krylov_force(), force, state_.load_force);
  if (options_.integrator == StructureIntegrator::abm4) {
    coupling::Abm4Options o;
    o.time_step = time_step_;
    o.startup = coupling::Abm4Startup::ramped;  // every evaluation at t_{n+1} (modal_ship.hpp)
    o.acceleration = coupling::Abm4Acceleration::iterated;
    o.acceleration_tolerance = options_.coupling_tolerance;
    o.max_acceleration_iterations = options_.coupling_iterations > 1 ? options_.coupling_iterations : 20;
    o.throw_unconverged = false;
    abm4_ =
        std::make_unique<coupling::Abm4Integrator>(inertia_symmetric_, total_damping_, total_stiffness_, o);
    abm4_->initialize(0.0, state_.displacement, state_.velocity,
                      [&](double t, const VectorX& q, const VectorX& v, const VectorX& a) {
                        VectorX f = force - inertia_skew_ * a;
                        if (external) f += external(t, q, v, a);
                        return f;
                      });
    state_.acceleration = abm4_->state().acceleration;
    return;
  }
  abm4_.reset();
  if (external) force += external(0.0, state_.displacement, state_.velocity, VectorX::Zero(n));
  state_.acceleration = acceleration(force, state_.displacement, state_.velocity, true);
}

rankine::ShipFlow::Step ModalShip::flow_step(const VectorX& v_half, const VectorX& q_half) const {
  if (options_.elastic_wave_radiation) return flow_->compute(v_half, q_half);
  // The elastic modes force the free surface not at all (ModalShipOptions::elastic_wave_radiation).
  const auto rigid = static_cast<Eigen::Index>(num_rigid());
  VectorX v_flow = v_half, q_flow = q_half;
  v_flow.tail(v_flow.size() - rigid).setZero();
  q_flow.tail(q_flow.size() - rigid).setZero();
  return flow_->compute(v_flow, q_flow);
}

ModalShip::Step ModalShip::compute_abm4(const ModalLoad& external) const {
  const double dt = time_step_;
  const VectorX& q_n = state_.displacement;
  const VectorX& v_n = state_.velocity;
  // The flow's step and the fluid forces of the last trial state (q, q̇) at t_{n+1}: the iterations
  // of q̈ in one evaluation share them.
  struct Trial {
    VectorX q, v;
    rankine::ShipFlow::Step flow;
    VectorX fluid, cut;
  };
  std::optional<Trial> trial;
  const coupling::ForceFunction force = [&](double t, const VectorX& q, const VectorX& v, const VectorX& a) {
    if (!trial || trial->q != q || trial->v != v) {
      Trial next{q, v, {}, {}, {}};
      // The body state at t_{n+½}: the midpoint of the cubic Hermite through (q_n, q̇_n), (q, q̇).
      const VectorX q_half = 0.5 * (q_n + q) + (dt / 8.0) * (v_n - v);
      const VectorX v_half = (1.5 / dt) * (q - q_n) - 0.25 * (v_n + v);
      next.flow = flow_step(v_half, q_half);
      fluid_forces(next.flow.time, q, next.flow.force, next.flow.froude_krylov_force, next.flow.load_force,
                   next.flow.load_froude_krylov_force, next.fluid, next.cut);
      trial = std::move(next);
    }
    VectorX f = trial->fluid - inertia_skew_ * a;
    if (external) f += external(t, q, v, a);
    return f;
  };
  coupling::Abm4Step abm = abm4_->compute(force);
  HYDROFLEX_VERIFY(trial && trial->q == abm.state.displacement && trial->v == abm.state.velocity,
                   "ABM4: the last evaluation is not the corrected state");
  Step step;
  step.state.time = trial->flow.time;
  step.state.displacement = abm.state.displacement;
  step.state.velocity = abm.state.velocity;
  step.state.acceleration = abm.state.acceleration;
  step.state.load_force = std::move(trial->cut);
  step.flow = std::move(trial->flow);
  step.iterations = abm.force_evaluations;
  step.residual = abm.acceleration_residual;
  if (!step.state.displacement.allFinite() || !step.state.velocity.allFinite()) {
    throw core::NumericalError(
        fmt::format("hydroelastic: the modal coordinates are not finite at t = {:.4g} s", step.state.time));
  }
  step.abm4 = std::move(abm);
  return step;
}

ModalShip::Step ModalShip::compute(const ModalLoad& external) const {
  if (abm4_) return compute_abm4(external);
  const double dt = time_step_;
  Step step;
  const VectorX v_half = state_.velocity + 0.5 * dt * state_.acceleration;
  const VectorX q_half = state_.displacement + 0.5 * dt * v_half;
  State& next = step.state;
  next.displacement = state_.displacement + dt * v_half;
  step.flow = flow_step(v_half, q_half);
  next.time = step.flow.time;
  VectorX fluid;
  fluid_forces(next.time, next.displacement, step.flow.force, step.flow.froude_krylov_force,
               step.flow.load_force, step.flow.load_froude_krylov_force, fluid, next.load_force);
  if (!external) {
    next.acceleration = acceleration(fluid, next.displacement, v_half, false);
  } else {
    // q̈^{n+1} = G(q̈): the load at the velocity v½ + ½Δt q̈ and acceleration q̈; a fixed point when
    // options_.coupling_iterations > 1 (Aitken), explicit (q̈ = a^n in the load) otherwise.
    VectorX estimate = state_.acceleration;
    coupling::AitkenRelaxation relaxation(1.0, true);
    relaxation.begin_step();
    const int limit = std::max(1, options_.coupling_iterations);
    for (int it = 1;; ++it) {
      const VectorX v_estimate = v_half + 0.5 * dt * estimate;
      const VectorX force = fluid + external(next.time, next.displacement, v_estimate, estimate);
      const VectorX updated = acceleration(force, next.displacement, v_half, false);
      step.iterations = it;
      if (limit == 1) {
        next.acceleration = updated;
        break;
      }
      const VectorX residual = updated - estimate;
      step.residual = residual.norm() / std::max(updated.norm(), 1e-300);
      if (step.residual <= options_.coupling_tolerance || it == limit) {
        next.acceleration = updated;
        break;
      }
      estimate = relaxation.next(estimate, residual);
    }
  }
  next.velocity = v_half + 0.5 * dt * next.acceleration;
  if (!next.displacement.allFinite() || !next.velocity.allFinite()) {
    throw core::NumericalError(
        fmt::format("hydroelastic: the modal coordinates are not finite at t = {:.4g} s", next.time));
  }
  return step;
}

void ModalShip::commit(Step step) {
  if (abm4_) {
    HYDROFLEX_VERIFY(step.abm4.has_value(), "ModalShip: commit of a step without its ABM4 step");
    abm4_->commit(*step.abm4);
  }
  flow_->commit(std::move(step.flow));
  state_ = std::move(step.state);
}

void ModalShip::append_state(core::StateWriter& out) const {
  out.put(state_.time);
  out.put(state_.displacement);
  out.put(state_.velocity);
  out.put(state_.acceleration);
  out.put(state_.load_force);
  flow_->append_state(out);
  if (abm4_) abm4_->append_state(out);
}

void ModalShip::restore_state(core::StateReader& in) {
  const Eigen::Index n = flow_->num_modes();
  State s;
  s.time = in.get();
  s.displacement = in.get_vector(n);
  s.velocity = in.get_vector(n);
  s.acceleration = in.get_vector(n);
  s.load_force = in.get_vector(static_cast<Eigen::Index>(cut_modes_.size()));
  flow_->restore_state(in);
  if (abm4_) abm4_->restore_state(in);
  state_ = std::move(s);
}

double ModalShip::mode_deflection(std::size_t mode, double x) const {
  return modes()[mode].displacement(Vec3(x, 0.0, 0.0)).z();
}

double ModalShip::mode_slope(std::size_t mode, double x) const {
  return modes()[mode].displacement_gradient(Vec3(x, 0.0, 0.0))(2, 0);
}

std::vector<CutLoads> ModalShip::section_loads(const State& s, const VectorX& external) const {
  VectorX g =
      rankine::load_mode_forces(*flow_, cut_rows_, s.load_force, s.displacement, s.velocity, s.acceleration);
  if (external.size() > 0) g += external;
  std::vector<CutLoads> loads(options_.cuts_x.size());
  for (std::size_t c = 0; c < loads.size(); ++c) {
    loads[c].vertical_shear_force = g[static_cast<Eigen::Index>(2 * c)];
    loads[c].vertical_bending_moment = g[static_cast<Eigen::Index>(2 * c + 1)];
  }
  return loads;
}

VectorX ModalShip::elastic_beam_vector(const VectorX& q) const {
  const auto ne = static_cast<Eigen::Index>(num_elastic());
  return shapes_.rightCols(ne) * q.tail(ne);
}

double ModalShip::vertical_bending_moment(const VectorX& q, std::size_t cut_node) const {
  structure::BeamDynamicState s;
  s.displacement = elastic_beam_vector(q);
  s.velocity = VectorX::Zero(s.displacement.size());
  s.acceleration = s.velocity;
  s.external_force = s.velocity;
  return structure::beam_section_loads_from_element_forces(*beam_, s, cut_node).vertical_bending_moment();
}

ShipPairStep compute_ship_pair(const ModalShip& first, const ModalLoad& first_load, const ModalShip* second) {
  std::optional<ModalShip::Step> a, b;
  std::exception_ptr failed_a, failed_b;
  // Two threads pay only for a step of some milliseconds: below kPairUnknowns memory unknowns a
  // thread's wait at the end of the region (long on a loaded machine) costs more than the step.
  constexpr long long kPairUnknowns = 1500;
  const bool together = second != nullptr && omp_get_max_threads() >= 2 && omp_get_level() == 0 &&
                        first.flow().unknowns() >= kPairUnknowns;
#pragma omp parallel sections num_threads(2) if (together)
  {
#pragma omp section
    {
      try {
        a.emplace(first.compute(first_load));
      } catch (...) {
        failed_a = std::current_exception();
      }
    }
#pragma omp section
    {
      try {
        if (second != nullptr) b.emplace(second->compute());
      } catch (...) {
        failed_b = std::current_exception();
      }
    }
  }
  if (failed_a) std::rethrow_exception(failed_a);
  if (failed_b) std::rethrow_exception(failed_b);
  // The next step's free-surface product of both ships, in one pass over the shared matrix when
  // they are twins (ShipFlow::twin): half the memory traffic of forming it in each commit.
  if (b) rankine::ShipFlow::form_normal_derivatives({{&first.flow(), &a->flow}, {&second->flow(), &b->flow}});
  return {std::move(*a), std::move(b)};
}

}  // namespace hydroflex::hydroelastic
