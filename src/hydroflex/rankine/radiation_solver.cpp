/// @file
/// Impulse-response radiation solver.
#include "hydroflex/rankine/radiation_solver.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <utility>

#include "hydroflex/core/error.hpp"
#include "hydroflex/rankine/hemisphere_mesh.hpp"
#include "hydroflex/rankine/local_vertical_derivative.hpp"

namespace hydroflex::rankine {

using core::kPi;

long long RadiationOptions::num_steps() const {
  return static_cast<long long>(std::llround(duration / time_step));
}

void RadiationOptions::validate() const {
  std::vector<core::InputProblem> problems;
  if (dofs.empty()) problems.push_back({"", 0, 0, "dofs", "expected at least one dof"});
  if (!(density > 0.0)) problems.push_back({"", 0, 0, "water.density", "expected > 0 kg/m3"});
  if (!(time_step > 0.0)) problems.push_back({"", 0, 0, "time_step", "expected > 0 s"});
  if (!(duration > 10.0 * time_step)) problems.push_back({"", 0, 0, "duration", "expected > 10 time steps"});
  if (!(taper_fraction >= 0.0 && taper_fraction < 1.0))
    problems.push_back({"", 0, 0, "taper_fraction", "expected in [0, 1)"});
  for (const double w : frequencies) {
    if (!(w > 0.0))
      problems.push_back({"", 0, 0, "frequencies", "expected every ω > 0 rad/s, found " + std::to_string(w)});
  }
  if (!problems.empty()) throw core::InputError(std::move(problems));
}

FrequencyCoefficients impulse_response_transform(const VectorX& response, double time_step,
                                                 double added_mass_infinite, double omega,
                                                 double taper_fraction) {
  const Eigen::Index n = response.size();
  const double duration = static_cast<double>(n - 1) * time_step;
  const double taper_start = (1.0 - taper_fraction) * duration;
  double cosine = 0.0;
  double sine = 0.0;
  for (Eigen::Index k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * time_step;
    double weight = (k == 0 || k == n - 1) ? 0.5 : 1.0;  // trapezoidal rule
    if (t > taper_start && taper_fraction > 0.0) {
      weight *= 0.5 * (1.0 + std::cos(kPi * (t - taper_start) / (duration - taper_start)));
    }
    cosine += weight * response[k] * std::cos(omega * t);
    sine += weight * response[k] * std::sin(omega * t);
  }
  return {added_mass_infinite - time_step * sine / omega, time_step * cosine};
}

RadiationResult compute_radiation(const std::vector<Panel>& body_quarter,
                                  const std::vector<Panel>& free_surface_quarter,
                                  const RadiationOptions& options) {
  options.validate();
  const bool quarter = options.fore_aft_symmetric;
  const double copies = quarter ? 4.0 : 2.0;  // stored part → whole body
  validate_body_panels(body_quarter, copies);
  // Vertices may lie a little across a symmetry plane where warped quadrilaterals were projected
  // onto their mean plane: tolerance 1e-5 of the largest panel.
  double largest_panel = 0.0;
  for (const auto& p : body_quarter) largest_panel = std::max(largest_panel, p.diameter);
  const double tolerance = 1e-9 + 1e-5 * largest_panel;
  for (const auto& p : body_quarter) {
    for (int k = 0; k < p.num_vertices; ++k) {
      const Vec3& v = p.vertices[static_cast<std::size_t>(k)];
      if ((quarter && v.x() < -tolerance) || v.y() < -tolerance) {
        throw core::InputError("", 0, "body",
                               quarter
                                   ? "radiation needs the quarter x >= 0, y >= 0 of a doubly symmetric body"
                                   : "radiation needs the half y >= 0 of a port-starboard symmetric body");
      }
    }
  }
  const auto ndof = static_cast<Eigen::Index>(options.dofs.size());
  RadiationResult result;
  result.dofs = options.dofs;
  result.frequencies = Eigen::Map<const VectorX>(options.frequencies.data(),
                                                 static_cast<Eigen::Index>(options.frequencies.size()));
  result.added_mass_infinite = MatrixX::Zero(ndof, ndof);
  const long long num_steps = options.num_steps();
  result.times = VectorX::LinSpaced(num_steps + 1, 0.0, static_cast<double>(num_steps) * options.time_step);
  result.impulse_response.assign(static_cast<std::size_t>(num_steps + 1), MatrixX::Zero(ndof, ndof));
  result.stable_time_step = 1e300;

  // Group the dofs by parity: cross terms between groups vanish by symmetry.
  std::map<std::pair<int, int>, std::vector<Eigen::Index>> groups;
  for (Eigen::Index d = 0; d < ndof; ++d) {
    auto parity = dof_parity(options.dofs[static_cast<std::size_t>(d)]);
    if (!quarter) parity.x_plane = Parity::none;  // no fore-aft symmetry: x parity not used
    groups[{static_cast<int>(parity.x_plane), static_cast<int>(parity.y_plane)}].push_back(d);
  }
  const auto nf = static_cast<Eigen::Index>(free_surface_quarter.size());
  double body_length = 0.0;  // largest extent of the body along x (whole body), m
  {
    double x_min = 1e300, x_max = -1e300;
    for (const auto& p : body_quarter) {
      x_min = std::min(x_min, p.centroid.x());
      x_max = std::max(x_max, p.centroid.x());
    }
    body_length = quarter ? 2.0 * x_max : x_max - x_min;
  }

  for (const auto& [parity, members] : groups) {
    const Symmetry local_symmetry{static_cast<Parity>(parity.first), static_cast<Parity>(parity.second),
                                  Parity::odd};
    const Symmetry memory_symmetry{static_cast<Parity>(parity.first), static_cast<Parity>(parity.second),
                                   Parity::none};
    // 1. Memory problem, factorised once for the group (its bases also serve the local problem's
    //    free-surface data).
    BoundaryProblemOptions memory_options = options.boundary;
    memory_options.body_normal_data = false;
    // The explicit-operator path: D_bf is needed only to form the Dirichlet-to-Neumann matrix and
    // the adjoint weights, so it is recomputed by blocks instead of held (peak memory LU + N_f²).
    memory_options.store_free_surface_dipole = false;
    const BoundaryProblem memory(body_quarter, free_surface_quarter, memory_symmetry, memory_options);
    result.assembly_seconds += memory.assembly_seconds();
    result.factorisation_seconds += memory.factorisation_seconds();
    result.unknowns = std::max<long long>(result.unknowns, memory.num_body() + memory.num_free_surface());
    // 2. Local problem: N_k, a0, ∂N_k/∂z on the free surface.
    const BoundaryProblem local(body_quarter, {}, local_symmetry, options.boundary);
    std::vector<VectorX> normals;  // n_k at the body centroids
    std::vector<VectorX> initial_elevation;
    for (const Eigen::Index d : members)
      normals.push_back(generalized_normal(body_quarter, options.dofs[static_cast<std::size_t>(d)]));
    std::vector<VectorX> force_weights;  // ∬ n_j B_c dS over the stored quarter
    for (const auto& nj : normals) force_weights.push_back(local.body_basis().integration_weights(nj));
    std::vector<Vec3> fs_centroids;
    fs_centroids.reserve(free_surface_quarter.size());
    for (const auto& p : free_surface_quarter) fs_centroids.push_back(p.centroid);
    const LocalVerticalDerivative local_vertical(local, fs_centroids, options.vertical_step,
                                                 options.waterline_ramp);
    for (std::size_t a = 0; a < members.size(); ++a) {
      const VectorX body_data = local.body_basis().coefficients_from_values(normals[a]);
      const VectorX local_potential = local.solve(body_data, VectorX()).body_potential;
      for (std::size_t b = 0; b < members.size(); ++b) {
        result.added_mass_infinite(members[b], members[a]) =
            options.density * copies * force_weights[b].dot(local_potential);
      }
      // ∂N/∂z = −N(z = −ε)/ε + O(ε²) at the free-surface centroids (N is odd in z).
      initial_elevation.push_back(
          memory.free_surface_basis().coefficients_from_values(local_vertical(local_potential, body_data)));
    }
    result.assembly_seconds += local.assembly_seconds();
    result.factorisation_seconds += local.factorisation_seconds();

    // 3. Adjoint weights: K_jk(t) = −gρ·copies·(u_j · ζ(t)).
    MatrixX weights(memory.num_body(), static_cast<Eigen::Index>(members.size()));
    for (std::size_t b = 0; b < members.size(); ++b)
      weights.col(static_cast<Eigen::Index>(b)) = memory.body_basis().integration_weights(normals[b]);
    const MatrixX adjoint_matrix = memory.adjoint_body_functionals(weights);
    std::vector<VectorX> adjoint;
    for (std::size_t b = 0; b < members.size(); ++b)
      adjoint.emplace_back(adjoint_matrix.col(static_cast<Eigen::Index>(b)));
    FreeSurfaceMarcherOptions marcher_options{options.time_step, options.gravity,
                                              options.beach,     options.allow_unstable_time_step,
                                              std::nullopt,      options.filter_interval};
    marcher_options.beach_damping = options.beach_damping;
    // One Dirichlet-to-Neumann matrix for every dof of the group (from the operator cache or formed,
    // and then cached).
    const DirichletToNeumannOperator dtn = dirichlet_to_neumann_operator(memory);
    marcher_options.dirichlet_to_neumann = dtn.matrix;
    marcher_options.dirichlet_to_neumann_spectral_radius = dtn.spectral_radius;
    marcher_options.filter_patches = options.filter_patches;
    if (options.filter_rings > 0) {
      // Quarter grid: sector 0 borders the plane y = 0, the last sector the plane x = 0; half grid:
      // both end sectors border the plane y = 0.
      marcher_options.filter_grid =
          StructuredGrid{options.filter_rings, options.filter_sectors, static_cast<Parity>(parity.second),
                         static_cast<Parity>(quarter ? parity.first : parity.second), false};
    }
    const auto march_start = std::chrono::steady_clock::now();
    for (std::size_t a = 0; a < members.size(); ++a) {
      FreeSurfaceMarcher marcher(memory, marcher_options);
      result.stable_time_step = std::min(result.stable_time_step, marcher.stable_time_step());
      const RigidDof dof = options.dofs[static_cast<std::size_t>(members[a])];
      if (const auto finished = options.finished_impulses.find(dof);
          finished != options.finished_impulses.end()) {
        HYDROFLEX_VERIFY(finished->second.rows() == num_steps + 1 && finished->second.cols() == ndof,
                         "finished impulse response of " << dof_name(dof) << " has another shape");
        for (long long n = 0; n <= num_steps; ++n) {
          result.impulse_response[static_cast<std::size_t>(n)].col(members[a]) =
              finished->second.row(n).transpose();
        }
        result.steps += num_steps;
        continue;
      }
      marcher.initialize(initial_elevation[a], VectorX::Zero(nf));
      for (long long n = 0; n <= num_steps; ++n) {
        const VectorX& zeta = marcher.state().elevation;
        for (std::size_t b = 0; b < members.size(); ++b) {
          result.impulse_response[static_cast<std::size_t>(n)](members[b], members[a]) =
              -options.gravity * options.density * copies * adjoint[b].dot(zeta);
        }
        if (options.on_free_surface_state && options.snapshot_every_steps > 0 &&
            n % options.snapshot_every_steps == 0) {
          options.on_free_surface_state(options.dofs[static_cast<std::size_t>(members[a])], result.times[n],
                                        memory.free_surface_basis().values_at_centroids(zeta));
        }
        if (n < num_steps) {
          marcher.commit(marcher.compute());
          // Growth detector: the elevation after a unit impulse of velocity is of the order of
          // ∂N/∂z ≤ O(1) s; a thousand body lengths per (m/s) is an instability, not a wave.
          const double highest = marcher.state().elevation.cwiseAbs().maxCoeff();
          if (highest > 1e3 * body_length) {
            throw core::NumericalError(
                "radiation: the free surface of the " +
                std::string(dof_name(options.dofs[static_cast<std::size_t>(members[a])])) +
                " impulse grew to " + std::to_string(highest) +
                " m per m/s at t = " + std::to_string(static_cast<double>(n + 1) * options.time_step) +
                " s: the free-surface scheme is unstable (time step beyond the stability limit?)");
          }
          if (options.on_step) options.on_step(result.steps + n + 1, ndof * num_steps);
        }
      }
      result.steps += num_steps;
      if (options.on_impulse_done) {
        MatrixX column(num_steps + 1, ndof);
        for (long long n = 0; n <= num_steps; ++n)
          column.row(n) = result.impulse_response[static_cast<std::size_t>(n)].col(members[a]).transpose();
        options.on_impulse_done(dof, column);
      }
    }
    result.marching_seconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - march_start).count();
  }

  // 4. Fourier transforms.
  for (Eigen::Index w = 0; w < result.frequencies.size(); ++w) {
    MatrixX a = result.added_mass_infinite;
    MatrixX b = MatrixX::Zero(ndof, ndof);
    for (Eigen::Index i = 0; i < ndof; ++i) {
      for (Eigen::Index j = 0; j < ndof; ++j) {
        VectorX k(num_steps + 1);
        for (long long n = 0; n <= num_steps; ++n)
          k[n] = result.impulse_response[static_cast<std::size_t>(n)](i, j);
        if (k.cwiseAbs().maxCoeff() == 0.0) continue;  // uncoupled by symmetry
        // Record length at this frequency: cut before the grid's echo returns (at least 20 steps).
        Eigen::Index samples = k.size();
        if (options.echo_time_constant > 0.0) {
          const double usable = 0.9 * options.echo_time_constant / result.frequencies[w];
          samples = std::clamp<Eigen::Index>(static_cast<Eigen::Index>(usable / options.time_step) + 1, 21,
                                             k.size());
        }
        const auto c =
            impulse_response_transform(k.head(samples), options.time_step, result.added_mass_infinite(i, j),
                                       result.frequencies[w], options.taper_fraction);
        a(i, j) = c.added_mass;
        b(i, j) = c.damping;
      }
    }
    result.added_mass.push_back(a);
    result.damping.push_back(b);
  }
  return result;
}

}  // namespace hydroflex::rankine
