/// @file
/// Dense LU factorisation with partial pivoting (LAPACK dgetrf, OpenBLAS), factorised once and
/// reused for any number of back-substitutions (dgetrs), plain or transposed.
///
/// One right-hand side, not transposed (the time step of the back-substitution form): a blocked
/// substitution, triangular solves of 512 × 512 diagonal blocks and one matrix–vector product per
/// block column, which streams the factors once. OpenBLAS's dgetrs/dtrsv took 2.5× the time to
/// stream the factors on one core (docs/performance.md); this path 2.0×.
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

  /// Solves A x = b (or Aᵀ x = b) in place; b holds one or more right-hand sides as columns.
  void solve_in_place(core::MatrixX& rhs, bool transpose = false) const;
  void solve_in_place(core::VectorX& rhs, bool transpose = false) const;

  [[nodiscard]] Eigen::Index size() const { return factors_.rows(); }
  /// Bytes held by the factors (N² doubles) and pivots.
  [[nodiscard]] double storage_bytes() const;

 private:
  /// Single right-hand sides of this size or more take the blocked substitution.
  static constexpr Eigen::Index kBlockedSolveMinSize = 512;
  static constexpr Eigen::Index kSolveBlock = 512;  ///< block columns
  void blocked_solve(core::VectorX& b) const;
  core::MatrixX factors_;
  std::vector<int> pivots_;
};

}  // namespace hydroflex::rankine
