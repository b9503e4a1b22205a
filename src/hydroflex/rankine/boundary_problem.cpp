/// @file
/// Assembly, factorisation and solves of the mixed boundary-value problem.
#include "hydroflex/rankine/boundary_problem.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <string>

#include "hydroflex/core/error.hpp"
#include "hydroflex/core/log.hpp"
#include "hydroflex/rankine/flow_operator_cache.hpp"

namespace hydroflex::rankine {

using core::kPi;

Influence panel_influence(const Panel& panel, const Vec3& point, const std::vector<Symmetry::Image>& images,
                          const PanelIntegralOptions& options) {
  Influence influence;
  for (const auto& image : images) {
    // Image panel seen from x = panel seen from the mirrored point (method: symmetry.hpp).
    const Vec3 mirrored = point.cwiseProduct(image.reflection);
    const PanelIntegral integral = panel_integral(panel, mirrored, options);
    influence.source += image.sign * integral.potential;
    influence.dipole -= image.sign * panel.normal.dot(integral.gradient);
  }
  return influence;
}

InfluenceMatrices assemble_influence_matrices(const std::vector<Panel>& panels, const Symmetry& symmetry,
                                              const PanelIntegralOptions& options) {
  const auto n = static_cast<Eigen::Index>(panels.size());
  InfluenceMatrices m{MatrixX(n, n), MatrixX(n, n)};
  const auto images = symmetry.images();
#pragma omp parallel for schedule(dynamic, 16)
  for (Eigen::Index j = 0; j < n; ++j) {
    for (Eigen::Index i = 0; i < n; ++i) {
      const auto inf = panel_influence(panels[static_cast<std::size_t>(j)],
                                       panels[static_cast<std::size_t>(i)].centroid, images, options);
      m.source(i, j) = inf.source;
      m.dipole(i, j) = inf.dipole;
    }
  }
  return m;
}

namespace {

SurfaceBasis make_basis(const std::vector<Panel>& panels, BasisKind kind,
                        const std::optional<GridTopology>& grid, const Symmetry& symmetry, const char* part) {
  if (kind == BasisKind::constant || panels.empty()) return SurfaceBasis::constant(panels);
  if (!grid) {
    throw core::InputError("", 0, "panels.basis",
                           std::string("B-splines need the structured grid layout of the ") + part);
  }
  return SurfaceBasis::bspline(panels, *grid, symmetry);
}

}  // namespace

BoundaryProblem::BoundaryProblem(std::vector<Panel> body, std::vector<Panel> free_surface, Symmetry symmetry,
                                 BoundaryProblemOptions options)
    : body_(std::move(body)),
      free_surface_(std::move(free_surface)),
      symmetry_(symmetry),
      options_(std::move(options)) {
  const auto start = std::chrono::steady_clock::now();
  body_basis_ = make_basis(body_, options_.basis, options_.body_grid, symmetry_, "body");
  free_surface_basis_ =
      make_basis(free_surface_, options_.basis, options_.free_surface_grid, symmetry_, "free surface");
  free_surface_collocation_ = free_surface_basis_.collocation();
  const Eigen::Index nb = num_body();
  const Eigen::Index nf = num_free_surface();
  const Eigen::Index n = nb + nf;
  const Eigen::Index np = options_.body_normal_patterns.cols();
  if (np > 0) {
    HYDROFLEX_VERIFY(options_.body_normal_patterns.rows() == nb,
                     "body normal patterns of " << options_.body_normal_patterns.rows() << " rows");
  }
  const auto images = symmetry_.images();
  // The cache: the LU and D_bf of this very problem (flow_operator_cache.hpp).
  std::optional<FlowOperators> cached;
  if (!options_.cache_directory.empty() && !options_.body_normal_data) {
    cache_identity_ = flow_operator_identity(body_, free_surface_, symmetry_, options_);
    cache_key_ = flow_operator_key(cache_identity_);
    FlowOperatorLoad load = load_flow_operators(options_.cache_directory, cache_identity_, nb, nf,
                                                options_.store_free_surface_dipole);
    if (load.bad_file) {
      core::warn("rankine: flow operator cache: {}; assembling and factorising (the file is rewritten)",
                 load.reason);
    }
    cached = std::move(load.operators);
  }
  const bool assemble = !cached;
  // Transposed assembly: column i of `lhs_t` is row i of the matrix (collocation point i), so that
  // each thread fills whole contiguous columns; one in-place transpose at the end. From the cache
  // only the pattern sources are summed (the same loop and order: the same bits).
  MatrixX lhs_t;
  if (assemble) lhs_t = MatrixX::Zero(n, n);
  MatrixX body_source_t;
  if (options_.body_normal_data) body_source_t = MatrixX::Zero(nb, n);
  pattern_source_ = MatrixX::Zero(n, np);
  const bool store_dipole = options_.store_free_surface_dipole && assemble;
  if (store_dipole) body_fs_dipole_ = MatrixX::Zero(nb, nf);
  const Eigen::SparseMatrix<double>& body_collocation = body_basis_.collocation();
  double max_fs_fs_dipole = 0.0;
  if (assemble || np > 0) {
#pragma omp parallel reduction(max : max_fs_fs_dipole)
    {
      std::vector<CoefficientInfluence> influences;
      VectorX pattern_row(np);
#pragma omp for schedule(dynamic, 4)
      for (Eigen::Index i = 0; i < n; ++i) {
        const bool body_row = i < nb;
        const Vec3& x = body_row ? body_[static_cast<std::size_t>(i)].centroid
                                 : free_surface_[static_cast<std::size_t>(i - nb)].centroid;
        pattern_row.setZero();
        for (std::size_t p = 0; p < body_.size(); ++p) {
          body_basis_.panel_influences(p, x, images, options_.integrals, influences);
          for (const auto& c : influences) {
            if (assemble) lhs_t(c.coefficient, i) += c.dipole;
            if (options_.body_normal_data) body_source_t(c.coefficient, i) += c.source;
            if (np > 0)
              pattern_row += c.source * options_.body_normal_patterns.row(c.coefficient).transpose();
          }
        }
        for (std::size_t p = 0; p < free_surface_.size() && assemble; ++p) {
          free_surface_basis_.panel_influences(p, x, images, options_.integrals, influences);
          for (const auto& c : influences) {
            lhs_t(nb + c.coefficient, i) -= c.source;
            if (body_row) {
              if (store_dipole) body_fs_dipole_(i, c.coefficient) += c.dipole;
            } else {
              max_fs_fs_dipole = std::max(max_fs_fs_dipole, std::abs(c.dipole));
            }
          }
        }
        if (np > 0) pattern_source_.row(i) = pattern_row.transpose();
      }
    }
  }
  if (options_.body_normal_data) body_source_ = body_source_t.transpose();
  if (cached) {
    lu_ = DenseLu::from_factors(std::move(cached->lu_factors), std::move(cached->pivots));
    body_fs_dipole_ = std::move(cached->body_fs_dipole);
    cached_dirichlet_to_neumann_ = std::move(cached->dirichlet_to_neumann);
    cached_spectral_radius_ = cached->spectral_radius;
    assembly_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    spdlog::info("rankine: flow operators of {} unknowns read from the cache {} ({:.2f} s)", n,
                 flow_operator_file(options_.cache_directory, cache_key_).string(), assembly_seconds_);
    return;
  }
  // 2π B_j(x_i) on the body rows (the free-surface rows' 2π term multiplies known data).
  for (Eigen::Index k = 0; k < body_collocation.outerSize(); ++k) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(body_collocation, k); it; ++it)
      lhs_t(it.col(), it.row()) += 2.0 * kPi * it.value();
  }
  // The free-surface rows of the dipole block are dropped: valid only for a flat z = 0 sheet.
  HYDROFLEX_VERIFY(max_fs_fs_dipole < 1e-10,
                   "free-surface panels must lie in z = 0 (dipole " << max_fs_fs_dipole << ")");
  lhs_t.transposeInPlace();
  const auto assembled = std::chrono::steady_clock::now();
  lu_ = DenseLu(std::move(lhs_t));
  const auto factorised = std::chrono::steady_clock::now();
  assembly_seconds_ = std::chrono::duration<double>(assembled - start).count();
  factorisation_seconds_ = std::chrono::duration<double>(factorised - assembled).count();
}

void BoundaryProblem::store_in_cache(const MatrixX& dirichlet_to_neumann, double spectral_radius) const {
  if (cache_identity_.empty() || from_cache()) return;
  const auto start = std::chrono::steady_clock::now();
  if (store_flow_operators(options_.cache_directory, cache_identity_, lu_.factors(), lu_.pivots(),
                           body_fs_dipole_, dirichlet_to_neumann, spectral_radius)) {
    spdlog::info("rankine: flow operators of {} unknowns written to the cache {} ({:.2f} s)",
                 num_body() + num_free_surface(),
                 flow_operator_file(options_.cache_directory, cache_key_).string(),
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
}

VectorX BoundaryProblem::solve_rhs(VectorX rhs, const VectorX& free_surface_potential) const {
  const Eigen::Index nb = num_body();
  const Eigen::Index nf = num_free_surface();
  if (free_surface_potential.size() > 0) {
    HYDROFLEX_VERIFY(free_surface_potential.size() == nf,
                     "free-surface data of size " << free_surface_potential.size());
    if (options_.store_free_surface_dipole) {
      rhs.head(nb).noalias() -= body_fs_dipole_ * free_surface_potential;
    } else {
      const Eigen::Index block = std::max<Eigen::Index>(1, options_.dirichlet_to_neumann_block);
      for (Eigen::Index j0 = 0; j0 < nf; j0 += block) {
        const Eigen::Index m = std::min(block, nf - j0);
        rhs.head(nb).noalias() -= free_surface_dipole_columns(j0, m) * free_surface_potential.segment(j0, m);
      }
    }
    rhs.tail(nf) -= 2.0 * kPi * (free_surface_collocation_ * free_surface_potential);
  }
  lu_.solve_in_place(rhs);
  return rhs;
}

BoundarySolution BoundaryProblem::solve(const VectorX& body_normal_derivative,
                                        const VectorX& free_surface_potential) const {
  const Eigen::Index nb = num_body();
  const Eigen::Index nf = num_free_surface();
  VectorX rhs = VectorX::Zero(nb + nf);
  if (body_normal_derivative.size() > 0) {
    HYDROFLEX_VERIFY(body_normal_derivative.size() == nb,
                     "body data of size " << body_normal_derivative.size());
    HYDROFLEX_VERIFY(options_.body_normal_data, "BoundaryProblem built without body_normal_data");
    rhs.noalias() += body_source_ * body_normal_derivative;
  }
  const VectorX x = solve_rhs(std::move(rhs), free_surface_potential);
  return {x.head(nb), x.tail(nf)};
}

BoundarySolution BoundaryProblem::solve_patterns(const VectorX& pattern_amplitudes,
                                                 const VectorX& free_surface_potential) const {
  const Eigen::Index nb = num_body();
  const Eigen::Index nf = num_free_surface();
  HYDROFLEX_VERIFY(pattern_amplitudes.size() == pattern_source_.cols(),
                   pattern_amplitudes.size()
                       << " pattern amplitudes for " << pattern_source_.cols() << " patterns");
  VectorX rhs = pattern_source_ * pattern_amplitudes;
  const VectorX x = solve_rhs(std::move(rhs), free_surface_potential);
  return {x.head(nb), x.tail(nf)};
}

MatrixX BoundaryProblem::solve_each_pattern(Eigen::Index block) const {
  HYDROFLEX_VERIFY(block > 0, "pattern block of " << block);
  MatrixX x(pattern_source_.rows(), pattern_source_.cols());
  for (Eigen::Index j0 = 0; j0 < pattern_source_.cols(); j0 += block) {
    const Eigen::Index m = std::min(block, pattern_source_.cols() - j0);
    MatrixX columns = pattern_source_.middleCols(j0, m);
    lu_.solve_in_place(columns);
    x.middleCols(j0, m) = columns;
  }
  return x;
}

MatrixX BoundaryProblem::dirichlet_to_neumann_matrix() const {
  const Eigen::Index nb = num_body();
  const Eigen::Index nf = num_free_surface();
  MatrixX result(nf, nf);
  // In column blocks: the work space is (N × block), not N × N_f.
  const Eigen::Index block = std::max<Eigen::Index>(1, options_.dirichlet_to_neumann_block);
  for (Eigen::Index j0 = 0; j0 < nf; j0 += block) {
    const Eigen::Index m = std::min(block, nf - j0);
    MatrixX rhs(nb + nf, m);
    rhs.topRows(nb) = -free_surface_dipole_columns(j0, m);
    // The block's columns of the sparse C_f (no dense copy of the whole N_f × N_f matrix).
    rhs.bottomRows(nf) = -2.0 * kPi * MatrixX(free_surface_collocation_.middleCols(j0, m));
    lu_.solve_in_place(rhs);
    result.middleCols(j0, m) = rhs.bottomRows(nf);
  }
  return result;
}

VectorX BoundaryProblem::adjoint_body_functional(const VectorX& body_weights) const {
  return adjoint_body_functionals(body_weights).col(0);
}

MatrixX BoundaryProblem::adjoint_body_functionals(const MatrixX& body_weights) const {
  const Eigen::Index nb = num_body();
  const Eigen::Index nf = num_free_surface();
  HYDROFLEX_VERIFY(body_weights.rows() == nb, "body weights of size " << body_weights.rows());
  // w·ψ_b = wᵀ E_b A⁻¹ (−F ψ_f) with F = [D_bf; 2π C_f]  ⇒  u = −Fᵀ A⁻ᵀ E_bᵀ w.
  MatrixX y = MatrixX::Zero(nb + nf, body_weights.cols());
  y.topRows(nb) = body_weights;
  lu_.solve_in_place(y, /*transpose=*/true);
  MatrixX u = -2.0 * kPi * (free_surface_collocation_.transpose() * y.bottomRows(nf));
  if (options_.store_free_surface_dipole) {
    u.noalias() -= body_fs_dipole_.transpose() * y.topRows(nb);
  } else {
    const Eigen::Index block = std::max<Eigen::Index>(1, options_.dirichlet_to_neumann_block);
    for (Eigen::Index j0 = 0; j0 < nf; j0 += block) {
      const Eigen::Index m = std::min(block, nf - j0);
      u.middleRows(j0, m).noalias() -= free_surface_dipole_columns(j0, m).transpose() * y.topRows(nb);
    }
  }
  return u;
}

MatrixX BoundaryProblem::free_surface_dipole_columns(Eigen::Index first, Eigen::Index count) const {
  if (options_.store_free_surface_dipole) return body_fs_dipole_.middleCols(first, count);
  const Eigen::Index nb = num_body();
  MatrixX block = MatrixX::Zero(nb, count);
  const auto images = symmetry_.images();
  // Only the free-surface panels that carry a coefficient of the block contribute.
  std::vector<std::size_t> panels;
  for (std::size_t p = 0; p < free_surface_.size(); ++p) {
    const auto [lo, hi] = free_surface_basis_.coefficient_range(p);
    if (hi >= first && lo < first + count) panels.push_back(p);
  }
#pragma omp parallel
  {
    std::vector<CoefficientInfluence> influences;
#pragma omp for schedule(dynamic, 8)
    for (Eigen::Index i = 0; i < nb; ++i) {
      const Vec3& x = body_[static_cast<std::size_t>(i)].centroid;
      for (const std::size_t p : panels) {
        free_surface_basis_.panel_influences(p, x, images, options_.integrals, influences);
        for (const auto& c : influences) {
          if (c.coefficient >= first && c.coefficient < first + count)
            block(i, c.coefficient - first) += c.dipole;
        }
      }
    }
  }
  return block;
}

double BoundaryProblem::potential_at(const Vec3& point, const VectorX& body_potential,
                                     const VectorX& body_normal_derivative,
                                     const VectorX& free_surface_potential,
                                     const VectorX& free_surface_normal) const {
  const auto images = symmetry_.images();
  std::vector<CoefficientInfluence> influences;
  double sum = 0.0;
  for (std::size_t p = 0; p < body_.size(); ++p) {
    body_basis_.panel_influences(p, point, images, options_.integrals, influences);
    for (const auto& c : influences) {
      sum += -body_potential[c.coefficient] * c.dipole +
             (body_normal_derivative.size() > 0 ? body_normal_derivative[c.coefficient] * c.source : 0.0);
    }
  }
  for (std::size_t p = 0; p < free_surface_.size(); ++p) {
    free_surface_basis_.panel_influences(p, point, images, options_.integrals, influences);
    for (const auto& c : influences) {
      sum += -(free_surface_potential.size() > 0 ? free_surface_potential[c.coefficient] : 0.0) * c.dipole +
             (free_surface_normal.size() > 0 ? free_surface_normal[c.coefficient] * c.source : 0.0);
    }
  }
  return sum / (4.0 * kPi);
}

}  // namespace hydroflex::rankine
