/// @file
/// LAPACKE wrappers.
#include "hydroflex/rankine/dense_lu.hpp"

#include <lapacke.h>

#include <algorithm>
#include <string>
#include <utility>

#include "hydroflex/core/error.hpp"

static_assert(sizeof(lapack_int) == sizeof(int), "DenseLu stores pivots as int");

namespace hydroflex::rankine {

DenseLu::DenseLu(core::MatrixX matrix) : factors_(std::move(matrix)) {
  HYDROFLEX_VERIFY(factors_.rows() == factors_.cols(), "LU needs a square matrix");
  const auto n = static_cast<lapack_int>(factors_.rows());
  pivots_.assign(static_cast<std::size_t>(n), 0);
  if (n == 0) return;
  const lapack_int info = LAPACKE_dgetrf(LAPACK_COL_MAJOR, n, n, factors_.data(), n, pivots_.data());
  if (info > 0) {
    throw core::NumericalError("rankine: the influence matrix is singular (dgetrf: U(" +
                               std::to_string(info) + "," + std::to_string(info) +
                               ") = 0); check the mesh for duplicate or degenerate panels");
  }
  HYDROFLEX_VERIFY(info == 0, "dgetrf failed with info = " << info);
}

void DenseLu::solve_in_place(core::MatrixX& rhs, bool transpose) const {
  const auto n = static_cast<lapack_int>(factors_.rows());
  HYDROFLEX_VERIFY(rhs.rows() == factors_.rows(),
                   "right-hand side of size " << rhs.rows() << " for an LU of size " << n);
  if (n == 0 || rhs.cols() == 0) return;
  const lapack_int info =
      LAPACKE_dgetrs(LAPACK_COL_MAJOR, transpose ? 'T' : 'N', n, static_cast<lapack_int>(rhs.cols()),
                     factors_.data(), n, pivots_.data(), rhs.data(), n);
  HYDROFLEX_VERIFY(info == 0, "dgetrs failed with info = " << info);
}

void DenseLu::solve_in_place(core::VectorX& rhs, bool transpose) const {
  const auto n = static_cast<lapack_int>(factors_.rows());
  HYDROFLEX_VERIFY(rhs.size() == factors_.rows(),
                   "right-hand side of size " << rhs.size() << " for an LU of size " << n);
  if (n == 0) return;
  if (!transpose && factors_.rows() >= kBlockedSolveMinSize) {
    blocked_solve(rhs);
    return;
  }
  const lapack_int info = LAPACKE_dgetrs(LAPACK_COL_MAJOR, transpose ? 'T' : 'N', n, 1, factors_.data(), n,
                                         pivots_.data(), rhs.data(), n);
  HYDROFLEX_VERIFY(info == 0, "dgetrs failed with info = " << info);
}

void DenseLu::blocked_solve(core::VectorX& b) const {
  const Eigen::Index n = factors_.rows();
  // P: the row interchanges of dgetrf, in order (1-based pivots).
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Index p = pivots_[static_cast<std::size_t>(i)] - 1;
    if (p != i) std::swap(b[i], b[p]);
  }
  // Rows [begin, end) of `b` minus the panel of the factors times x (Eigen's column-major gemv,
  // one pass over the panel). Serial on purpose: an OpenMP split of these products took 7× longer
  // on the loaded 2-core machine (two synchronisations per block column; docs/performance.md).
  auto update = [&](Eigen::Index begin, Eigen::Index end, Eigen::Index col, Eigen::Index width,
                    const core::VectorX& x) {
    if (end > begin)
      b.segment(begin, end - begin).noalias() -= factors_.block(begin, col, end - begin, width) * x;
  };
  const Eigen::Index block = kSolveBlock;
  core::VectorX x;
  // L y = P b (unit lower), block column by block column.
  for (Eigen::Index j0 = 0; j0 < n; j0 += block) {
    const Eigen::Index m = std::min(block, n - j0);
    factors_.block(j0, j0, m, m).triangularView<Eigen::UnitLower>().solveInPlace(b.segment(j0, m));
    x = b.segment(j0, m);
    update(j0 + m, n, j0, m, x);
  }
  // U x = y (upper), from the last block column up.
  for (Eigen::Index j1 = n; j1 > 0; j1 -= block) {
    const Eigen::Index m = std::min(block, j1);
    const Eigen::Index j0 = j1 - m;
    factors_.block(j0, j0, m, m).triangularView<Eigen::Upper>().solveInPlace(b.segment(j0, m));
    x = b.segment(j0, m);
    update(0, j0, j0, m, x);
  }
}

double DenseLu::storage_bytes() const {
  return static_cast<double>(factors_.size()) * 8.0 + static_cast<double>(pivots_.size()) * 4.0;
}

}  // namespace hydroflex::rankine
