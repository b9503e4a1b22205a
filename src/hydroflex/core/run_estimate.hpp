/// @file
/// What a run will cost before it starts (`hydroflex check` prints it; `hydroflex run` refuses a
/// run whose memory cannot fit unless forced): a cost model of the run's dominant parts, evaluated
/// with this machine's memory, streaming bandwidth and dense floating-point rate, the last two
/// measured in a few milliseconds. The models and their calibration are in docs/performance.md
/// ("Run estimates"); they are estimates to a factor of about 2, not measurements.
#pragma once

#include <string>
#include <vector>

namespace hydroflex::core {

/// This machine, as a run sees it.
struct MachineCapacity {
  double memory_bytes = 0.0;  ///< physical memory, or the cgroup limit when smaller
  double bandwidth = 0.0;     ///< bytes/s reading a 64 MiB array (one thread)
  double flop_rate = 0.0;     ///< flop/s of a dense matrix product (Eigen, the run's threads)
};

/// Measured once per process (about 30 ms); HYDROFLEX_MACHINE_MEMORY_GB replaces the memory (tests).
[[nodiscard]] const MachineCapacity& machine_capacity();

/// The estimate of one run: the largest memory held at once and the wall time, with what each
/// part counts (one phrase per part, for the report).
struct RunEstimate {
  double memory_bytes = 0.0;
  double seconds = 0.0;
  std::vector<std::string> parts;
  /// Adds a part: its time adds to the run's; its memory adds when `held_together` (else the
  /// largest part counts: parts that are built one after the other).
  void add(std::string what, double seconds_of_part, double bytes, bool held_together = true);
};

/// "memory about 1.3 GB of this machine's 24 GB; wall time about 4 min (…parts…)".
[[nodiscard]] std::string describe(const RunEstimate& estimate);
/// "45 s", "4.2 min", "3.1 h", "2.5 days".
[[nodiscard]] std::string describe_duration(double seconds);

/// Throws core::InputError (file `case_file`, key "case") when the estimate's memory exceeds the
/// machine's, unless `forced` (`hydroflex run --force`), naming both and what to reduce.
void check_fits_machine(const RunEstimate& estimate, bool forced, const std::string& case_file);

}  // namespace hydroflex::core
