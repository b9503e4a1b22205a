#include "hydroflex/core/dense_product.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <vector>

namespace hydroflex::core {
namespace {

// The row split must not change a single bit of the product (runs resumed from a checkpoint and
// the batch solvers' regression values rely on it), at any size and thread count.
TEST(DenseProduct, RowSplitIsBitwiseTheSingleThreadProduct) {
  const int saved = omp_get_max_threads();
  for (const Eigen::Index rows : {1031, 1024, 2053}) {
    const Eigen::Index cols = kParallelProductEntries / rows + 3;  // just above the threshold
    const MatrixX a = MatrixX::Random(rows, cols);
    const VectorX x = VectorX::Random(cols);
    const VectorX reference = a * x;
    for (const int threads : {1, 2, 3, 7}) {
      omp_set_num_threads(threads);
      const VectorX y = multiply_threaded(a, x);
      ASSERT_EQ(y.size(), rows);
      EXPECT_EQ((y - reference).cwiseAbs().maxCoeff(), 0.0) << rows << " rows, " << threads << " threads";
    }
  }
  omp_set_num_threads(saved);
}

TEST(DenseProduct, SmallAndEmptyOperatorsStaySerialAndExact) {
  const MatrixX a = MatrixX::Random(5, 7);
  const VectorX x = VectorX::Random(7);
  EXPECT_EQ((multiply_threaded(a, x) - a * x).cwiseAbs().maxCoeff(), 0.0);
  const MatrixX empty(0, 0);
  EXPECT_EQ(multiply_threaded(empty, VectorX()).size(), 0);
}

TEST(DenseProduct, InsideAParallelRegionTheProductIsSerial) {
  const Eigen::Index n = 1100;
  const MatrixX a = MatrixX::Random(n, n);
  const VectorX x = VectorX::Random(n);
  const VectorX reference = a * x;
  VectorX y0, y1;
#pragma omp parallel sections num_threads(2)
  {
#pragma omp section
    multiply_threaded(a, x, y0);
#pragma omp section
    multiply_threaded(a, x, y1);
  }
  EXPECT_EQ((y0 - reference).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((y1 - reference).cwiseAbs().maxCoeff(), 0.0);
}

// The streaming product: a column of the result is the same to the bit formed alone or beside
// others, on any number of threads (a resumed run of two ships that share one matrix relies on it),
// and it is the matrix product to round-off.
TEST(DenseProduct, StreamProductColumnsAreBitwiseIndependentOfTheirCompany) {
  const int saved = omp_get_max_threads();
  for (const Eigen::Index rows : {1031, 2053}) {
    const Eigen::Index cols = kParallelProductEntries / rows + 3;  // just above the threshold
    const MatrixX a = MatrixX::Random(rows, cols);
    const MatrixX x = MatrixX::Random(cols, 3);
    omp_set_num_threads(1);
    std::vector<VectorX> alone;
    for (Eigen::Index k = 0; k < 3; ++k) {
      VectorX y;
      stream_product(a, VectorX(x.col(k)), y);
      alone.push_back(y);
      const VectorX eigen = a * x.col(k);
      // Two orders of summation of ~1 000 terms of order 1: a few 1e-14 of the largest element.
      EXPECT_LE((y - eigen).cwiseAbs().maxCoeff(), 1e-12 * eigen.cwiseAbs().maxCoeff());
    }
    for (const int threads : {1, 2, 3, 7}) {
      omp_set_num_threads(threads);
      MatrixX together;
      stream_product(a, x, together);
      ASSERT_EQ(together.rows(), rows);
      ASSERT_EQ(together.cols(), 3);
      for (Eigen::Index k = 0; k < 3; ++k)
        EXPECT_EQ((together.col(k) - alone[static_cast<std::size_t>(k)]).cwiseAbs().maxCoeff(), 0.0)
            << rows << " rows, " << threads << " threads, column " << k;
    }
  }
  omp_set_num_threads(saved);
}

// Whichever way the adaptive product chooses (it measures both in its first calls and probes the
// other every kProbeInterval calls), the result is the serial product; a copy keeps its timings.
TEST(DenseProduct, AdaptiveProductIsExactOnEveryCall) {
  const int saved = omp_get_max_threads();
  omp_set_num_threads(2);
  const Eigen::Index n = 1100;
  const MatrixX a = MatrixX::Random(n, n);
  const VectorX x = VectorX::Random(n);
  VectorX reference;
  stream_product(a, x, reference, 1);
  AdaptiveProduct product;
  for (unsigned call = 0; call < 2 * AdaptiveProduct::kProbeInterval + 3; ++call)
    ASSERT_EQ((product.multiply(a, x) - reference).cwiseAbs().maxCoeff(), 0.0) << "call " << call;
  const AdaptiveProduct copy = product;  // NOLINT(performance-unnecessary-copy-initialization): under test
  EXPECT_EQ(copy.prefers_threads(), product.prefers_threads());
  EXPECT_EQ((copy.multiply(a, x) - reference).cwiseAbs().maxCoeff(), 0.0);
  omp_set_num_threads(saved);
}

}  // namespace
}  // namespace hydroflex::core
