/// @file
/// Test fixture (header-only, tests only): the Cauchy–Poisson problem on a quarter square grid
/// without a body, and its exact linear solution (method.md §3.6).
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "hydroflex/rankine/free_surface_marcher.hpp"

namespace hydroflex::rankine::testing {

using core::kGravity;

/// Marcher options with only the time step (and the forced-instability switch) set.
inline FreeSurfaceMarcherOptions marcher_options(double time_step, bool allow_unstable = false) {
  FreeSurfaceMarcherOptions options;
  options.time_step = time_step;
  options.allow_unstable_time_step = allow_unstable;
  return options;
}

/// Quarter (x ≥ 0, y ≥ 0) square grid of side `length` with panel size h, index = ix·n + iy: grid
/// rows run along x, columns along y (the vertex order of surface_basis.hpp with the normal +z).
inline std::vector<Panel> square_grid(double length, double h) {
  const int n = static_cast<int>(std::lround(length / h));
  std::vector<Panel> panels;
  for (int ix = 0; ix < n; ++ix) {
    for (int iy = 0; iy < n; ++iy) {
      const double x0 = ix * h, y0 = iy * h;
      panels.push_back(Panel::from_vertices(
          {Vec3(x0, y0, 0), Vec3(x0 + h, y0, 0), Vec3(x0 + h, y0 + h, 0), Vec3(x0, y0 + h, 0)}));
    }
  }
  return panels;
}

/// Exact linear Cauchy–Poisson elevation for ζ0 = A exp(−r²/σ²), ψ0 = 0 (deep water):
/// ζ(r, t) = A(σ²/2) ∫₀^∞ k exp(−k²σ²/4) cos(√(gk) t) J0(kr) dk, by Simpson's rule on [0, 14/σ]
/// (the integrand is below 1e-20 beyond) with 20 000 intervals (error far below 1e-8).
inline double cauchy_poisson_exact(double r, double t, double amplitude, double sigma) {
  const int n = 20000;
  const double k_max = 14.0 / sigma;
  const double dk = k_max / n;
  double sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double k = i * dk;
    const double f = k * std::exp(-k * k * sigma * sigma / 4.0) * std::cos(std::sqrt(kGravity * k) * t) *
                     std::cyl_bessel_j(0.0, k * r);
    sum += f * ((i == 0 || i == n) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0));
  }
  return amplitude * sigma * sigma / 2.0 * sum * dk / 3.0;
}

/// Layout of square_grid(): rows along x from the plane x = 0, columns along y from y = 0.
inline GridTopology square_grid_topology(double length, double h) {
  const int n = static_cast<int>(std::lround(length / h));
  return GridTopology{n, n, GridEdge::plane_x, GridEdge::open, GridEdge::plane_y, GridEdge::open};
}

struct CauchyPoissonRun {
  double max_error = 0.0;       ///< max over the probes and times, relative to A
  std::vector<double> samples;  ///< ζ/A at the probes and times (probe-major within each time)
};

/// Marches the Gaussian hump on the quarter square grid of side `length` (default 8 m) and samples
/// ζ at three probes on the diagonal (r ≈ 0.35, 1.4, 2.5 m) every 0.5 s up to 2.5 s. Constant
/// panels: at the centroids of the panels on the diagonal (their value); B-splines: at the fixed
/// points r = 0.35, 1.4, 2.5 m exactly (the spline evaluated there), so that solutions on different
/// grids can be compared point by point.
inline CauchyPoissonRun run_cauchy_poisson(double h, double dt, BasisKind basis = BasisKind::constant,
                                           double length = 8.0) {
  const double sigma = 1.0, amplitude = 1.0;
  const auto panels = square_grid(length, h);
  BoundaryProblemOptions options;
  options.body_normal_data = false;
  options.basis = basis;
  options.free_surface_grid = square_grid_topology(length, h);
  const BoundaryProblem problem({}, panels, Symmetry{Parity::even, Parity::even, Parity::none}, options);
  FreeSurfaceMarcher marcher(problem, marcher_options(dt));
  const auto nf = problem.num_free_surface();
  VectorX zeta0(nf);
  for (Eigen::Index i = 0; i < nf; ++i) {
    const Vec3& c = panels[static_cast<std::size_t>(i)].centroid;
    zeta0[i] = amplitude * std::exp(-(c.x() * c.x() + c.y() * c.y()) / (sigma * sigma));
  }
  const SurfaceBasis& fs_basis = problem.free_surface_basis();
  marcher.initialize(fs_basis.coefficients_from_values(zeta0), VectorX::Zero(nf));
  // Probe panels and their parameter points (row along x: v, column along y: u).
  struct Probe {
    std::size_t panel;
    double u, v, r;
  };
  std::vector<Probe> probes;
  const int n = static_cast<int>(std::lround(length / h));
  for (const double r : {0.35, 1.4, 2.5}) {
    const double x = r / std::sqrt(2.0);
    const int i = static_cast<int>(std::floor(x / h));
    const auto panel =
        static_cast<std::size_t>(i) * static_cast<std::size_t>(n) + static_cast<std::size_t>(i);
    if (basis == BasisKind::constant) {
      const Vec3& c = panels[panel].centroid;
      probes.push_back({panel, 0.0, 0.0, std::hypot(c.x(), c.y())});
    } else {
      const double local = x / h - (i + 0.5);
      probes.push_back({panel, local, local, r});
    }
  }
  CauchyPoissonRun run;
  // Until t = 2.5 s: the fastest significant waves (k ≈ 0.3/σ², c_g ≈ 2.9 m/s) reach the edge at
  // 8 m and their reflection cannot come back to r ≤ 2.5 m before t ≈ 4.5 s.
  const auto steps = static_cast<long long>(std::lround(2.5 / dt));
  for (long long s = 1; s <= steps; ++s) {
    marcher.commit(marcher.compute());
    if (s % static_cast<long long>(std::lround(0.5 / dt)) != 0) continue;
    for (const auto& p : probes) {
      const double value = fs_basis.value_on_panel(p.panel, p.u, p.v, marcher.state().elevation);
      const double exact = cauchy_poisson_exact(p.r, marcher.time(), amplitude, sigma);
      run.max_error = std::max(run.max_error, std::abs(value - exact) / amplitude);
      run.samples.push_back(value / amplitude);
    }
  }
  return run;
}

/// Largest difference of two runs' samples (same probes and times).
inline double max_difference(const CauchyPoissonRun& a, const CauchyPoissonRun& b) {
  double d = 0.0;
  for (std::size_t i = 0; i < std::min(a.samples.size(), b.samples.size()); ++i)
    d = std::max(d, std::abs(a.samples[i] - b.samples[i]));
  return d;
}

}  // namespace hydroflex::rankine::testing
