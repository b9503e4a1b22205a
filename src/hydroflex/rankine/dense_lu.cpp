/// @file
/// LAPACKE wrappers.
#include "hydroflex/rankine/dense_lu.hpp"

#include <lapacke.h>

#include <string>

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

DenseLu DenseLu::from_factors(core::MatrixX factors, std::vector<int> pivots) {
  HYDROFLEX_VERIFY(
      factors.rows() == factors.cols() && static_cast<Eigen::Index>(pivots.size()) == factors.rows(),
      "LU factors of " << factors.rows() << " x " << factors.cols() << " with " << pivots.size()
                       << " pivots");
  for (const int p : pivots)
    HYDROFLEX_VERIFY(p >= 1 && p <= factors.rows(), "LU pivot " << p << " out of range");
  DenseLu lu;
  lu.factors_ = std::move(factors);
  lu.pivots_ = std::move(pivots);
  return lu;
}

// dgetrs without LAPACKE's NaN scan of the N × N factors (checked once, when factorised): for one
// right-hand side that scan costs as much as the solve.
void DenseLu::solve_in_place(core::MatrixX& rhs, bool transpose) const {
  const auto n = static_cast<lapack_int>(factors_.rows());
  HYDROFLEX_VERIFY(rhs.rows() == factors_.rows(),
                   "right-hand side of size " << rhs.rows() << " for an LU of size " << n);
  if (n == 0 || rhs.cols() == 0) return;
  const lapack_int info =
      LAPACKE_dgetrs_work(LAPACK_COL_MAJOR, transpose ? 'T' : 'N', n, static_cast<lapack_int>(rhs.cols()),
                          factors_.data(), n, pivots_.data(), rhs.data(), n);
  HYDROFLEX_VERIFY(info == 0, "dgetrs failed with info = " << info);
}

void DenseLu::solve_in_place(core::VectorX& rhs, bool transpose) const {
  const auto n = static_cast<lapack_int>(factors_.rows());
  HYDROFLEX_VERIFY(rhs.size() == factors_.rows(),
                   "right-hand side of size " << rhs.size() << " for an LU of size " << n);
  if (n == 0) return;
  const lapack_int info = LAPACKE_dgetrs_work(LAPACK_COL_MAJOR, transpose ? 'T' : 'N', n, 1, factors_.data(),
                                              n, pivots_.data(), rhs.data(), n);
  HYDROFLEX_VERIFY(info == 0, "dgetrs failed with info = " << info);
}

double DenseLu::storage_bytes() const {
  return static_cast<double>(factors_.size()) * 8.0 + static_cast<double>(pivots_.size()) * 4.0;
}

}  // namespace hydroflex::rankine
