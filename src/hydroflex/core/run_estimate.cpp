#include "hydroflex/core/run_estimate.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "hydroflex/core/error.hpp"

namespace hydroflex::core {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// Physical memory, or the cgroup (v2, then v1) limit when it is smaller.
double physical_memory_bytes() {
  double bytes = static_cast<double>(sysconf(_SC_PHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGE_SIZE));
  for (const char* path : {"/sys/fs/cgroup/memory.max", "/sys/fs/cgroup/memory/memory.limit_in_bytes"}) {
    std::ifstream in(path);
    double limit = 0.0;
    if (in >> limit && limit > 0.0) bytes = std::min(bytes, limit);  // "max" fails to parse: no limit
  }
  return bytes;
}

/// Best of three passes reading a 64 MiB array with eight partial sums.
double read_bandwidth() {
  const std::size_t n = std::size_t{8} << 20;
  std::vector<double> data(n, 1.0);
  double best = 1e300, sink = 0.0;
  for (int pass = 0; pass < 3; ++pass) {
    const auto start = Clock::now();
    double s[8] = {};
    for (std::size_t i = 0; i + 8 <= n; i += 8)
      for (std::size_t k = 0; k < 8; ++k) s[k] += data[i + k];
    best = std::min(best, seconds_since(start));
    for (const double v : s) sink += v;
  }
  if (sink != static_cast<double>(3 * n)) return 1e9;  // cannot happen; keeps the loop alive
  return static_cast<double>(n * sizeof(double)) / std::max(best, 1e-6);
}

/// Best of five 512 × 512 products.
double product_flop_rate() {
  constexpr Eigen::Index n = 512;
  const Eigen::MatrixXd a = Eigen::MatrixXd::Constant(n, n, 0.5), b = Eigen::MatrixXd::Constant(n, n, 0.25);
  Eigen::MatrixXd c(n, n);
  double best = 1e300;
  for (int pass = 0; pass < 5; ++pass) {
    const auto start = Clock::now();
    c.noalias() = a * b;
    best = std::min(best, seconds_since(start));
  }
  if (!(c(0, 0) > 0.0)) return 1e9;
  return 2.0 * static_cast<double>(n * n * n) / std::max(best, 1e-6);
}

}  // namespace

const MachineCapacity& machine_capacity() {
  static const MachineCapacity capacity = [] {
    MachineCapacity m;
    m.memory_bytes = physical_memory_bytes();
    if (const char* gb = std::getenv("HYDROFLEX_MACHINE_MEMORY_GB")) {
      char* end = nullptr;
      const double value = std::strtod(gb, &end);
      if (end != gb && value > 0.0) m.memory_bytes = value * 1e9;
    }
    m.bandwidth = read_bandwidth();
    m.flop_rate = product_flop_rate();
    return m;
  }();
  return capacity;
}

void RunEstimate::add(std::string what, double seconds_of_part, double bytes, bool held_together) {
  seconds += seconds_of_part;
  memory_bytes = held_together ? memory_bytes + bytes : std::max(memory_bytes, bytes);
  parts.push_back(std::move(what));
}

std::string describe_duration(double seconds) {
  if (seconds < 90.0) return fmt::format("{:.2g} s", std::max(seconds, 0.01));
  if (seconds < 5400.0) return fmt::format("{:.2g} min", seconds / 60.0);
  if (seconds < 2.0 * 86400.0) return fmt::format("{:.2g} h", seconds / 3600.0);
  return fmt::format("{:.2g} days", seconds / 86400.0);
}

std::string describe(const RunEstimate& estimate) {
  const auto& m = machine_capacity();
  std::string text =
      fmt::format("estimate: memory about {:.2g} GB of this machine's {:.3g} GB; wall time about {}",
                  estimate.memory_bytes / 1e9, m.memory_bytes / 1e9, describe_duration(estimate.seconds));
  if (!estimate.parts.empty()) text += fmt::format(" ({})", fmt::join(estimate.parts, "; "));
  return text;
}

void check_fits_machine(const RunEstimate& estimate, bool forced, const std::string& case_file) {
  const double available = machine_capacity().memory_bytes;
  if (forced || !(estimate.memory_bytes > available)) return;
  throw InputError(
      case_file, 0, "case",
      fmt::format("expected a run that fits this machine's {:.3g} GB of memory, found an estimate of "
                  "{:.3g} GB ({}): reduce the panels or the free surface, or run with --force",
                  available / 1e9, estimate.memory_bytes / 1e9, fmt::join(estimate.parts, "; ")));
}

}  // namespace hydroflex::core
