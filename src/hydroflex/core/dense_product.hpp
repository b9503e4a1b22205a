/// @file
/// y = A x for the large dense operators of a time step (the free surface's Dirichlet-to-Neumann
/// matrix), with the rows split across the OpenMP threads. Eigen's matrix–vector product runs on
/// one thread; a step that streams a 100 MB operator is then bound by one core's share of the
/// memory bandwidth (docs/performance.md, "rankine at forward speed"). Each thread multiplies a
/// contiguous block of rows (for a column-major A: a strided block whose column pieces are still
/// contiguous, so each thread reads its part at full speed) and writes its own slice of y, so the
/// result is bitwise the same for any thread count.
#pragma once

#include <omp.h>

#include <Eigen/Dense>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstddef>

#include "hydroflex/core/constants.hpp"
#include "hydroflex/core/error.hpp"

namespace hydroflex::core {

/// Below this many matrix entries (8 MB) the product stays on the calling thread: a parallel
/// region costs tens of microseconds, and far more on a loaded machine where a thread has to wait
/// for a core.
inline constexpr Eigen::Index kParallelProductEntries = Eigen::Index{1} << 20;

/// y = A x (y resized) on `threads` threads (0: the OpenMP default), one when called inside a
/// parallel region.
inline void multiply_threaded(const MatrixX& a, const VectorX& x, VectorX& y, int threads = 0) {
  y.resize(a.rows());
  if (threads <= 0) threads = omp_get_max_threads();
  if (omp_in_parallel() != 0) threads = 1;
  if (threads <= 1 || a.size() < kParallelProductEntries || a.rows() < 64) {
    y.noalias() = a * x;
    return;
  }
  // Blocks of whole cache lines (8 doubles), at most one per thread.
  const Eigen::Index rows = a.rows();
  const Eigen::Index per_thread = ((rows + threads - 1) / threads + 7) / 8 * 8;
#pragma omp parallel for num_threads(threads) schedule(static)
  for (int t = 0; t < threads; ++t) {
    const Eigen::Index first = std::min<Eigen::Index>(rows, t * per_thread);
    const Eigen::Index count = std::min<Eigen::Index>(rows - first, per_thread);
    if (count > 0) y.segment(first, count).noalias() = a.middleRows(first, count) * x;
  }
}

namespace detail {

/// Rows [first, first + count) of Y = A X, X and Y of K columns (leading dimensions ldx, ldy): each
/// element the sum over the columns of A in their order, so that a column of Y is the same to the
/// bit whatever the other columns, the row split or K (stream_product).
template <int K>
void stream_rows(const MatrixX& a, const double* x, Eigen::Index ldx, double* y, Eigen::Index ldy,
                 Eigen::Index first, Eigen::Index count) {
  const Eigen::Index n = a.cols();
  const Eigen::Index lda = a.outerStride();
  for (int k = 0; k < K; ++k)
    for (Eigen::Index i = 0; i < count; ++i) y[k * ldy + first + i] = 0.0;
  Eigen::Index j = 0;
  for (; j + 4 <= n; j += 4) {  // four columns of A per pass over the block of Y
    const double* c0 = a.data() + j * lda + first;
    const double* c1 = c0 + lda;
    const double* c2 = c1 + lda;
    const double* c3 = c2 + lda;
    for (int k = 0; k < K; ++k) {
      const double x0 = x[k * ldx + j], x1 = x[k * ldx + j + 1], x2 = x[k * ldx + j + 2],
                   x3 = x[k * ldx + j + 3];
      double* yk = y + k * ldy + first;
      for (Eigen::Index i = 0; i < count; ++i) {
        double sum = yk[i];
        sum += c0[i] * x0;
        sum += c1[i] * x1;
        sum += c2[i] * x2;
        sum += c3[i] * x3;
        yk[i] = sum;
      }
    }
  }
  for (; j < n; ++j) {
    const double* c0 = a.data() + j * lda + first;
    for (int k = 0; k < K; ++k) {
      const double xj = x[k * ldx + j];
      double* yk = y + k * ldy + first;
      for (Eigen::Index i = 0; i < count; ++i) yk[i] += c0[i] * xj;
    }
  }
}

}  // namespace detail

/// Y = A X (Y resized) for a few columns of X, A read from memory once for all of them, on `threads`
/// threads (0: the OpenMP default; one inside a parallel region or below kParallelProductEntries).
/// Each element of Y is the sum over the columns of A in their order: a column of Y is bitwise the
/// same whatever the thread count and whether it is formed alone or beside others (the steps of two
/// ships sharing one Dirichlet-to-Neumann matrix, rankine::ShipFlow::form_normal_derivatives). It
/// rounds differently from Eigen's product (by a few units in the last place). Eigen's general
/// product would first copy A into packed blocks, and two matrix–vector products read A twice.
/// `Dense`: VectorX or MatrixX (contiguous columns).
template <class Dense>
void stream_product(const MatrixX& a, const Dense& x, Dense& y, int threads = 0) {
  HYDROFLEX_VERIFY(x.rows() == a.cols(),
                   "product of " << a.cols() << " columns with " << x.rows() << " rows");
  y.resize(a.rows(), x.cols());
  if (a.rows() == 0 || x.cols() == 0) return;
  if (threads <= 0) threads = omp_get_max_threads();
  if (omp_in_parallel() != 0 || a.size() < kParallelProductEntries || a.rows() < 64) threads = 1;
  const Eigen::Index rows = a.rows();
  const Eigen::Index per_thread = ((rows + threads - 1) / threads + 7) / 8 * 8;
#pragma omp parallel for num_threads(threads) schedule(static) if (threads > 1)
  for (int t = 0; t < threads; ++t) {
    const Eigen::Index first = std::min<Eigen::Index>(rows, t * per_thread);
    const Eigen::Index count = std::min<Eigen::Index>(rows - first, per_thread);
    if (count <= 0) continue;
    Eigen::Index k = 0;
    for (; k + 2 <= x.cols(); k += 2)
      detail::stream_rows<2>(a, x.data() + k * x.rows(), x.rows(), y.data() + k * rows, rows, first, count);
    if (k < x.cols())
      detail::stream_rows<1>(a, x.data() + k * x.rows(), x.rows(), y.data() + k * rows, rows, first, count);
  }
}

[[nodiscard]] inline VectorX multiply_threaded(const MatrixX& a, const VectorX& x) {
  VectorX y;
  multiply_threaded(a, x, y);
  return y;
}

/// The product of one operator that is applied every step, on one thread or on all, whichever the
/// last calls measured faster. On an idle machine the threads share the memory bandwidth and win;
/// on a loaded one (other runs, a build, a sweep's ranks) a thread that waits for a core makes the
/// split product slower than the serial one (docs/performance.md). Mostly the faster way runs; every
/// kProbeInterval-th call runs the other, so that a change of load is followed. The choice never
/// changes the result (stream_product's row split is bitwise its serial product). Safe to call from several
/// threads at once (the timings are atomics; a lost update only delays the choice).
class AdaptiveProduct {
 public:
  static constexpr unsigned kProbeInterval = 32;

  AdaptiveProduct() = default;
  AdaptiveProduct(const AdaptiveProduct& other) { *this = other; }
  AdaptiveProduct& operator=(const AdaptiveProduct& other) {
    if (this != &other) {
      calls_.store(other.calls_.load(std::memory_order_relaxed), std::memory_order_relaxed);
      serial_seconds_.store(other.serial_seconds_.load(std::memory_order_relaxed), std::memory_order_relaxed);
      split_seconds_.store(other.split_seconds_.load(std::memory_order_relaxed), std::memory_order_relaxed);
    }
    return *this;
  }
  ~AdaptiveProduct() = default;

  /// y = A x by stream_product (bitwise the same on one thread or all). `Dense`: VectorX or MatrixX
  /// (a few columns, A read once for all of them).
  template <class Dense>
  void multiply(const MatrixX& a, const Dense& x, Dense& y) const {
    const int all = omp_in_parallel() != 0 ? 1 : omp_get_max_threads();
    if (all <= 1 || a.size() < kParallelProductEntries) {
      stream_product(a, x, y, 1);
      return;
    }
    const unsigned call = calls_.fetch_add(1, std::memory_order_relaxed);
    const double serial = serial_seconds_.load(std::memory_order_relaxed);
    const double split = split_seconds_.load(std::memory_order_relaxed);
    bool use_split = split < serial;
    if (call < 2) {
      use_split = false;  // first measure each way
    } else if (call < 4) {
      use_split = true;
    } else if (call % kProbeInterval == 0) {
      use_split = !use_split;
    }
    const auto t0 = std::chrono::steady_clock::now();
    stream_product(a, x, y, use_split ? all : 1);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    auto& average = use_split ? split_seconds_ : serial_seconds_;
    const double old = average.load(std::memory_order_relaxed);
    average.store(old > 1e299 ? seconds : 0.7 * old + 0.3 * seconds, std::memory_order_relaxed);
  }
  [[nodiscard]] VectorX multiply(const MatrixX& a, const VectorX& x) const {
    VectorX y;
    multiply(a, x, y);
    return y;
  }
  [[nodiscard]] MatrixX multiply(const MatrixX& a, const MatrixX& x) const {
    MatrixX y;
    multiply(a, x, y);
    return y;
  }
  /// True while the split product is the faster of the two measured.
  [[nodiscard]] bool prefers_threads() const {
    return split_seconds_.load(std::memory_order_relaxed) < serial_seconds_.load(std::memory_order_relaxed);
  }

 private:
  mutable std::atomic<unsigned> calls_{0};
  mutable std::atomic<double> serial_seconds_{1e300};  ///< running average of the serial product, s
  mutable std::atomic<double> split_seconds_{1e300};   ///< running average of the split product, s
};

}  // namespace hydroflex::core
