/// @file
/// Leap-frog form of the emplicit Euler scheme with beach, and its stability limit.
#include "hydroflex/rankine/free_surface_marcher.hpp"

#include <fmt/format.h>

#include <Eigen/SparseLU>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "hydroflex/core/cache_file.hpp"
#include "hydroflex/core/dense_product.hpp"
#include "hydroflex/core/error.hpp"
#include "hydroflex/core/log.hpp"

namespace hydroflex::rankine {

namespace {

/// Power iteration on ψ → ψ_z given as a function.
template <typename Apply>
double power_iteration(Eigen::Index nf, int iterations, Apply&& apply) {
  if (nf == 0) return 0.0;
  // A smooth-free start: alternating signs excite the saw-tooth mode, which carries λ_max.
  VectorX v(nf);
  for (Eigen::Index i = 0; i < nf; ++i)
    v[i] = (i % 2 == 0 ? 1.0 : -1.0) * (1.0 + 0.1 * std::sin(static_cast<double>(i)));
  double lambda = 0.0;
  for (int k = 0; k < iterations; ++k) {
    v.normalize();
    const VectorX w = apply(v);
    lambda = v.dot(w);
    v = w;
  }
  return std::abs(lambda);
}

}  // namespace

/// The two Crank–Nicolson advection steps of the forward-speed scheme. Their right-hand operators
/// are 2 − left: (1 − νΔt) + ½ΔtA = 2 − [(1 + νΔt) − ½ΔtA] and 1 + ½ΔtA = 2 − [1 − ½ΔtA], so that
/// left⁻¹(right x + r) = left⁻¹(2x + r) − x and a step needs no product with A (whose hyperviscosity
/// part, ∇⁴ from two gradient stencils, has some 270 entries per row).
struct FreeSurfaceMarcher::SpeedTerms {
  using Sparse = Eigen::SparseMatrix<double>;
  Eigen::SparseLU<Sparse> kinematic_left;  ///< (1 + νΔt) − ½ΔtA
  Eigen::SparseLU<Sparse> dynamic_left;    ///< 1 − ½ΔtA
  VectorX vertical_strain;
};

double dirichlet_to_neumann_spectral_radius(const BoundaryProblem& problem, int iterations) {
  return power_iteration(problem.num_free_surface(), iterations,
                         [&](const VectorX& v) { return problem.solve(VectorX(), v).free_surface_normal; });
}

double dirichlet_to_neumann_spectral_radius(const MatrixX& dirichlet_to_neumann, int iterations) {
  return power_iteration(dirichlet_to_neumann.rows(), iterations,
                         [&](const VectorX& v) { return core::multiply_threaded(dirichlet_to_neumann, v); });
}

FreeSurfaceMarcher::FreeSurfaceMarcher(const BoundaryProblem& problem, FreeSurfaceMarcherOptions options)
    : problem_(&problem), options_(options) {
  const Eigen::Index nf = problem.num_free_surface();
  nu_ = VectorX::Zero(nf);
  const auto& beach = options_.beach;
  for (Eigen::Index i = 0; i < nf; ++i) {
    const Vec3& c = problem.free_surface()[static_cast<std::size_t>(i)].centroid;
    const double r = std::hypot(c.x(), c.y());
    if (r > beach.start_radius) {
      const double s = std::min(1.0, (r - beach.start_radius) / (beach.end_radius - beach.start_radius));
      nu_[i] = beach.strength * s * s;
    }
  }
  if (options_.beach_damping.size() > 0) {
    HYDROFLEX_VERIFY(options_.beach_damping.size() == nf,
                     "beach damping of size " << options_.beach_damping.size() << " for " << nf << " panels");
    nu_ = options_.beach_damping;
  }
  double lambda = 0.0;
  if (options_.explicit_operator) {
    if (options_.dirichlet_to_neumann) {
      HYDROFLEX_VERIFY(
          options_.dirichlet_to_neumann->rows() == nf && options_.dirichlet_to_neumann->cols() == nf,
          "shared Dirichlet-to-Neumann matrix of " << options_.dirichlet_to_neumann->rows() << " rows");
      operator_ = options_.dirichlet_to_neumann;
    } else {
      operator_ = std::make_shared<const MatrixX>(problem.dirichlet_to_neumann_matrix());
    }
    lambda = options_.dirichlet_to_neumann && options_.dirichlet_to_neumann_spectral_radius > 0.0
                 ? options_.dirichlet_to_neumann_spectral_radius
                 : dirichlet_to_neumann_spectral_radius(*operator_);
  } else {
    lambda = dirichlet_to_neumann_spectral_radius(problem);
  }
  stable_time_step_ = lambda > 0.0 ? 2.0 / std::sqrt(options_.gravity * lambda) : 1e300;
  if (!(options_.time_step > 0.0)) {
    throw core::InputError("", 0, "time_step",
                           "expected a time step > 0 s, found " + std::to_string(options_.time_step));
  }
  if (options_.time_step > stable_time_step_) {
    const std::string message =
        "time step " + std::to_string(options_.time_step) + " s is beyond the stability limit " +
        std::to_string(stable_time_step_) +
        " s of the free-surface scheme (2/sqrt(g*lambda_max), lambda_max = " + std::to_string(lambda) +
        " 1/m of the finest panels)";
    if (!options_.allow_unstable_time_step) throw core::InputError("", 0, "time_step", message);
    core::warn("rankine: {} (forced: expect growth of the saw-tooth mode)", message);
  }
  state_.elevation = VectorX::Zero(nf);
  state_.potential = VectorX::Zero(nf);
  state_.previous_potential = VectorX::Zero(nf);
  if (options_.advection) {
    const auto& a = options_.advection->advection;
    HYDROFLEX_VERIFY(a.rows() == nf && a.cols() == nf,
                     "advection operator of " << a.rows() << " rows for " << nf);
    auto terms = std::make_shared<SpeedTerms>();
    const double dt = options_.time_step;
    SpeedTerms::Sparse identity(nf, nf);
    identity.setIdentity();
    SpeedTerms::Sparse damping(nf, nf);
    damping.reserve(Eigen::VectorXi::Constant(nf, 1));
    for (Eigen::Index i = 0; i < nf; ++i) damping.insert(i, i) = dt * nu_[i];
    const SpeedTerms::Sparse kinematic_left = identity + damping - 0.5 * dt * a;
    const SpeedTerms::Sparse dynamic_left = identity - 0.5 * dt * a;
    const auto factorise = [dt](Eigen::SparseLU<SpeedTerms::Sparse>& lu, const SpeedTerms::Sparse& matrix) {
      lu.analyzePattern(matrix);
      lu.factorize(matrix);
      if (lu.info() != Eigen::Success) {
        throw core::NumericalError("rankine: the free-surface advection step is singular (time step " +
                                   std::to_string(dt) + " s)");
      }
    };
    factorise(terms->kinematic_left, kinematic_left);
    factorise(terms->dynamic_left, dynamic_left);
    terms->vertical_strain = options_.advection->vertical_strain;
    HYDROFLEX_VERIFY(terms->vertical_strain.size() == 0 || terms->vertical_strain.size() == nf,
                     "vertical strain of " << terms->vertical_strain.size() << " panels");
    speed_ = std::move(terms);
  }
}

void FreeSurfaceMarcher::restore(FreeSurfaceState state) {
  if (state.elevation.size() != nu_.size() || state.potential.size() != nu_.size() ||
      state.previous_potential.size() != nu_.size() || state.step < 0)
    throw core::InputError("", 0, "checkpoint",
                           fmt::format("expected a free-surface state of {} panels, found {}: run without "
                                       "--resume to start over",
                                       nu_.size(), state.elevation.size()));
  state.potential_normal_derivative = normal_derivative(state.potential);
  state_ = std::move(state);
}

void FreeSurfaceMarcher::initialize(const VectorX& elevation, const VectorX& potential) {
  HYDROFLEX_VERIFY(elevation.size() == nu_.size() && potential.size() == nu_.size(),
                   "free-surface state size");
  state_.elevation = elevation;
  // ψ at t_{½} from ψ(0) and ψ_t(0) = −gζ(0) (+ Aψ(0) at speed): second-order start of the
  // staggered scheme; ψ at t_{−½} by the same rate.
  if (speed_) {
    const VectorX rate = VectorX(options_.advection->advection * potential) - options_.gravity * elevation;
    state_.potential = potential + 0.5 * options_.time_step * rate;
    state_.previous_potential = potential - 0.5 * options_.time_step * rate;
  } else {
    state_.potential = potential - 0.5 * options_.gravity * options_.time_step * elevation;
    state_.previous_potential = potential + 0.5 * options_.gravity * options_.time_step * elevation;
  }
  state_.step = 0;
  state_.potential_normal_derivative = normal_derivative(state_.potential);
}

FreeSurfaceState FreeSurfaceMarcher::compute() const { return compute(VectorX(), VectorX()); }

FreeSurfaceState FreeSurfaceMarcher::compute(const VectorX& normal_velocity_source) const {
  return compute(normal_velocity_source, VectorX());
}

FreeSurfaceState FreeSurfaceMarcher::compute(const VectorX& normal_velocity_source,
                                             const VectorX& dynamic_source) const {
  return advance(state_, normal_velocity_source, dynamic_source, true);
}

VectorX FreeSurfaceMarcher::normal_derivative(const VectorX& potential) const {
  return options_.explicit_operator ? operator_product_.multiply(*operator_, potential)
                                    : problem_->solve(VectorX(), potential).free_surface_normal;
}

VectorX FreeSurfaceMarcher::normal_derivative_of(const FreeSurfaceState& state) const {
  if (state.potential_normal_derivative.size() == state.potential.size() && state.potential.size() > 0)
    return state.potential_normal_derivative;
  return normal_derivative(state.potential);
}

void FreeSurfaceMarcher::form_normal_derivatives(
    const std::vector<std::pair<const FreeSurfaceMarcher*, FreeSurfaceState*>>& states) {
  std::vector<bool> done(states.size(), false);
  for (std::size_t i = 0; i < states.size(); ++i) {
    if (done[i]) continue;
    const FreeSurfaceMarcher& marcher = *states[i].first;
    std::vector<std::size_t> together{i};
    if (marcher.options_.explicit_operator) {
      for (std::size_t j = i + 1; j < states.size(); ++j) {
        if (!done[j] && states[j].first->options_.explicit_operator &&
            states[j].first->operator_ == marcher.operator_) {
          together.push_back(j);
        }
      }
    }
    if (together.size() == 1) {
      states[i].second->potential_normal_derivative = marcher.normal_derivative(states[i].second->potential);
      done[i] = true;
      continue;
    }
    MatrixX potentials(marcher.operator_->cols(), static_cast<Eigen::Index>(together.size()));
    for (std::size_t c = 0; c < together.size(); ++c) {
      const VectorX& psi = states[together[c]].second->potential;
      HYDROFLEX_VERIFY(psi.size() == potentials.rows(), "free-surface state of " << psi.size() << " panels");
      potentials.col(static_cast<Eigen::Index>(c)) = psi;
    }
    const MatrixX products = marcher.operator_product_.multiply(*marcher.operator_, potentials);
    for (std::size_t c = 0; c < together.size(); ++c) {
      states[together[c]].second->potential_normal_derivative = products.col(static_cast<Eigen::Index>(c));
      done[together[c]] = true;
    }
  }
}

DirichletToNeumannOperator dirichlet_to_neumann_operator(const BoundaryProblem& problem) {
  if (problem.from_cache()) return {problem.cached_dirichlet_to_neumann(), problem.cached_spectral_radius()};
  DirichletToNeumannOperator op;
  op.matrix = std::make_shared<const MatrixX>(problem.dirichlet_to_neumann_matrix());
  op.spectral_radius = dirichlet_to_neumann_spectral_radius(*op.matrix);
  problem.store_in_cache(*op.matrix, op.spectral_radius);
  return op;
}

std::uint64_t FreeSurfaceMarcher::probe_key(int steps) const {
  if (problem_->cache_key() == 0) return 0;
  core::Fnv1a hash;
  hash.add_word(problem_->cache_key());
  hash.add_word(static_cast<std::uint64_t>(steps));
  hash.add_word(options_.explicit_operator ? 1 : 0);
  hash.add_double(options_.time_step);
  hash.add_double(options_.gravity);
  for (Eigen::Index i = 0; i < nu_.size(); ++i) hash.add_double(nu_[i]);
  if (options_.advection) {
    const auto& a = options_.advection->advection;
    hash.add_word(static_cast<std::uint64_t>(a.nonZeros()));
    for (Eigen::Index k = 0; k < a.outerSize(); ++k) {
      for (SpeedTerms::Sparse::InnerIterator it(a, k); it; ++it) {
        hash.add_word(static_cast<std::uint64_t>(it.row()));
        hash.add_word(static_cast<std::uint64_t>(it.col()));
        hash.add_double(it.value());
      }
    }
    const VectorX& strain = options_.advection->vertical_strain;
    hash.add_word(static_cast<std::uint64_t>(strain.size()));
    for (Eigen::Index i = 0; i < strain.size(); ++i) hash.add_double(strain[i]);
  }
  return hash.value() == 0 ? 1 : hash.value();
}

FreeSurfaceGrowth FreeSurfaceMarcher::unfiltered_growth(int steps) const {
  FreeSurfaceGrowth growth;
  const Eigen::Index n = nu_.size();
  if (n == 0 || steps < 4) return growth;
  // A deterministic start with every scale in it (the growing mode need not be smooth).
  FreeSurfaceState s;
  s.elevation.resize(n);
  s.potential.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto x = static_cast<double>(i);
    s.elevation[i] = std::sin(1.7 * x) + 0.5 * std::cos(0.37 * x);
    s.potential[i] = std::cos(2.3 * x) - 0.5 * std::sin(0.61 * x);
  }
  s.previous_potential = s.potential;
  const double g = options_.gravity;
  const auto energy = [&](const FreeSurfaceState& state) {
    return g * state.elevation.squaredNorm() +
           std::abs(state.potential.dot(normal_derivative(state.potential)));
  };
  const auto scale = [](FreeSurfaceState& state, double factor) {
    state.elevation *= factor;
    state.potential *= factor;
    state.previous_potential *= factor;
  };
  const int half = steps / 2;
  double log_energy = 0.0;  // ln E since the middle, with the renormalisations added back
  for (int k = 1; k <= steps; ++k) {
    s = advance(s, VectorX(), VectorX(), false);
    if (k == half || (k < half && k % 20 == 0)) {
      scale(s, 1.0 / std::sqrt(energy(s)));  // against overflow; E = 1 at the middle
    } else if (k > half && (k - half) % 20 == 0) {
      const double e = energy(s);
      if (!(e > 0.0) || !std::isfinite(e)) break;
      log_energy += std::log(e);
      scale(s, 1.0 / std::sqrt(e));
    }
  }
  if ((steps - half) % 20 != 0) log_energy += std::log(energy(s));
  growth.window = static_cast<double>(steps - half) * options_.time_step;
  growth.rate = 0.5 * log_energy / growth.window;
  s.elevation.cwiseAbs().maxCoeff(&growth.panel);
  return growth;
}

FreeSurfaceState FreeSurfaceMarcher::advance(const FreeSurfaceState& from,
                                             const VectorX& normal_velocity_source,
                                             const VectorX& dynamic_source, bool filter) const {
  const double dt = options_.time_step;
  const double g = options_.gravity;
  VectorX psi_z = normal_derivative_of(from);
  if (normal_velocity_source.size() > 0) {
    HYDROFLEX_VERIFY(normal_velocity_source.size() == psi_z.size(),
                     "free-surface source of size " << normal_velocity_source.size());
    psi_z += normal_velocity_source;
  }
  if (dynamic_source.size() > 0) {
    HYDROFLEX_VERIFY(dynamic_source.size() == psi_z.size(),
                     "dynamic source of size " << dynamic_source.size());
  }
  FreeSurfaceState next;
  if (speed_) {
    VectorX kinematic = psi_z + (nu_.array().square() / g * from.potential.array()).matrix();
    if (speed_->vertical_strain.size() > 0) kinematic += speed_->vertical_strain.cwiseProduct(from.elevation);
    // left⁻¹(right ζ + Δt k) = left⁻¹(2ζ + Δt k) − ζ (SpeedTerms).
    const VectorX rhs_zeta = 2.0 * from.elevation + dt * kinematic;
    next.elevation = VectorX(speed_->kinematic_left.solve(rhs_zeta)) - from.elevation;
    VectorX rhs_psi = 2.0 * from.potential - g * dt * next.elevation;
    if (dynamic_source.size() > 0) rhs_psi += dt * dynamic_source;
    next.potential = VectorX(speed_->dynamic_left.solve(rhs_psi)) - from.potential;
  } else {
    next.elevation = ((1.0 - dt * nu_.array()) * from.elevation.array() +
                      dt * (psi_z.array() + nu_.array().square() / g * from.potential.array())) /
                     (1.0 + dt * nu_.array());
    next.potential = from.potential - g * dt * next.elevation;
    if (dynamic_source.size() > 0) next.potential += dt * dynamic_source;
  }
  next.previous_potential = from.potential;
  next.step = from.step + 1;
  if (filter && !options_.filter_patches.empty() && options_.filter_interval > 0 &&
      next.step % options_.filter_interval == 0) {
    low_pass_filter(options_.filter_patches, next.elevation);
    low_pass_filter(options_.filter_patches, next.potential);
  }
  if (filter && options_.filter_grid && options_.filter_interval > 0 &&
      next.step % options_.filter_interval == 0) {
    low_pass_filter(*options_.filter_grid, next.elevation);
    low_pass_filter(*options_.filter_grid, next.potential);
  }
  return next;
}

void FreeSurfaceMarcher::commit(FreeSurfaceState state) {
  HYDROFLEX_VERIFY(state.step == state_.step + 1,
                   "commit of step " << state.step << " after " << state_.step);
  if (!state.elevation.allFinite()) {
    throw core::NumericalError(
        "rankine: free-surface elevation is not finite at step " + std::to_string(state.step) +
        " (t = " + std::to_string(static_cast<double>(state.step) * options_.time_step) + " s)");
  }
  if (state.potential_normal_derivative.size() != state.potential.size())
    state.potential_normal_derivative = normal_derivative(state.potential);
  state_ = std::move(state);
}

}  // namespace hydroflex::rankine
