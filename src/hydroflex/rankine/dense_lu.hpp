/// @file
/// Dense LU factorisation with partial pivoting (LAPACK dgetrf, OpenBLAS), factorised once and
/// reused for any number of back-substitutions (dgetrs), plain or transposed.
#pragma once

#include <vector>

#include "hydroflex/core/constants.hpp"

namespace hydroflex::rankine {

class DenseLu {
 public:
  DenseLu() = default;
  /// Takes the matrix (column-major, square) and factorises it in place.
  /// Throws core::NumericalError when the matrix is singular.
  explicit DenseLu(core::MatrixX matrix);
  /// Factors and 1-based pivots of dgetrf (a cached factorisation): checked for size and range.
  static DenseLu from_factors(core::MatrixX factors, std::vector<int> pivots);

  /// Solves A x = b (or Aᵀ x = b) in place; b holds one or more right-hand sides as columns.
  void solve_in_place(core::MatrixX& rhs, bool transpose = false) const;
  void solve_in_place(core::VectorX& rhs, bool transpose = false) const;

  [[nodiscard]] Eigen::Index size() const { return factors_.rows(); }
  /// Bytes held by the factors (N² doubles) and pivots.
  [[nodiscard]] double storage_bytes() const;
  [[nodiscard]] const core::MatrixX& factors() const { return factors_; }
  [[nodiscard]] const std::vector<int>& pivots() const { return pivots_; }

 private:
  core::MatrixX factors_;
  std::vector<int> pivots_;
};

}  // namespace hydroflex::rankine
