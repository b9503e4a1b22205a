// DenseLu: single-right-hand-side solves (plain and transposed) against the multi-right-hand-side
// path and by their residuals.
#include "hydroflex/rankine/dense_lu.hpp"

#include <gtest/gtest.h>

#include <random>

namespace hydroflex::rankine {
namespace {

core::MatrixX random_matrix(Eigen::Index n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  core::MatrixX a(n, n);
  // 2π on the diagonal as in the influence matrix, but off-diagonal sums larger: pivoting is used.
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = 0; i < n; ++i) a(i, j) = u(rng) + (i == j ? 2.0 * core::kPi : 0.0);
  return a;
}

class DenseLuSizes : public ::testing::TestWithParam<Eigen::Index> {};

TEST_P(DenseLuSizes, SingleRightHandSideMatchesDgetrsAndHasASmallResidual) {
  const Eigen::Index n = GetParam();
  const core::MatrixX a = random_matrix(n, static_cast<unsigned>(n));
  const DenseLu lu(a);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  core::VectorX b(n);
  for (Eigen::Index i = 0; i < n; ++i) b[i] = u(rng);
  core::VectorX x = b;
  lu.solve_in_place(x);
  core::MatrixX reference = b;
  lu.solve_in_place(reference);  // the matrix path
  // Backward-stable solves: relative residual at rounding level (n·ε·growth ≈ 1e-13 here).
  const double residual = (a * x - b).norm() / (a.norm() * x.norm());
  EXPECT_LT(residual, 1e-13) << "n = " << n;
  // Same factors; a different summation order would still agree to cond(A)·ε (cond ≈ 1e2–1e4 for
  // these matrices), far below the 1e-9 allowed.
  EXPECT_LT((x - reference.col(0)).norm() / reference.norm(), 1e-9) << "n = " << n;
  // The transposed solve (dgetrs 'T') still solves Aᵀ y = b.
  core::VectorX y = b;
  lu.solve_in_place(y, /*transpose=*/true);
  EXPECT_LT((a.transpose() * y - b).norm() / (a.norm() * y.norm()), 1e-13);
}

// Sizes around and above the blocks of the LAPACK/BLAS kernels.
INSTANTIATE_TEST_SUITE_P(Sizes, DenseLuSizes, ::testing::Values(300, 512, 1000, 1409));

}  // namespace
}  // namespace hydroflex::rankine
