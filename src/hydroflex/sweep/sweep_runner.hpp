/// @file
/// Running a sweep (docs/user/sweep.md): every case of a SweepPlan into DIR/cases/<case id>/, run in
/// process exactly as `hydroflex run` runs a case file (cases::run_case), one case per rank at a
/// time with dynamic scheduling (ParallelSession), then the summary table
/// DIR/sweep_summary.{nc,csv} with one row per case.
///
/// Before any case starts, rank 0 sorts the cases: a case whose results.nc says "complete" and
/// whose case.yaml is the one expanded now (its SHA-256 is in the results' input_files_sha256) is
/// skipped, its results kept (a killed sweep restarted goes on where it stopped); a case that
/// `hydroflex check` would refuse is recorded as failed with every problem; the others are run. A
/// case that fails while it runs (an input error found at run time, a numerical failure, an
/// internal error) is recorded as failed with its message and the sweep goes on. Each case's
/// outcome is a small file DIR/cases/<id>/sweep_record.yaml written by the rank that ran it; after
/// the last case rank 0 reads them and the results files and writes the summary.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "hydroflex/core/log.hpp"
#include "hydroflex/sweep/parallel_session.hpp"
#include "hydroflex/sweep/sweep_plan.hpp"

namespace hydroflex::sweep {

struct SweepOptions {
  std::filesystem::path output_directory;  ///< DIR
  /// OpenMP threads of each rank's cases; 0: the node's cores divided by its ranks (at least 1,
  /// and no more than the cores this rank may run on).
  int threads = 0;
  core::Verbosity verbosity = core::Verbosity::normal;
  bool force = false;  ///< `run --force` for every case
};

/// The outcome of one case, a row of the summary.
struct CaseRecord {
  std::string id;
  std::string status;  ///< "complete" (run now), "skipped" (complete from an earlier run), "failed"
  std::string error;   ///< why it failed ("" otherwise)
  double wall_time_s = 0.0;
  std::vector<double> summary;  ///< one value per SweepPlan::summary column (NaN when not available)
};

struct SweepOutcome {
  std::vector<CaseRecord> records;  ///< every case, in plan order (rank 0 only; empty elsewhere)
  std::size_t complete = 0;
  std::size_t skipped = 0;
  std::size_t failed = 0;
  double wall_time_s = 0.0;
  [[nodiscard]] std::string brief_report() const;
};

/// The folder of the slamming-table cache every case of a sweep into `output_directory` shares.
[[nodiscard]] std::filesystem::path sweep_cache_directory(const std::filesystem::path& output_directory);
/// The folder of the flow-operator cache (rankine/flow_operator_cache.hpp) of such a sweep.
[[nodiscard]] std::filesystem::path sweep_flow_cache_directory(const std::filesystem::path& output_directory);

/// Runs the sweep on the session's ranks (collective: every rank calls it with the same plan).
/// Rank 0 locks DIR for the whole sweep (a second sweep into it is refused) and writes the summary.
SweepOutcome run_sweep(const SweepPlan& plan, const SweepOptions& options, ParallelSession& session);

/// Whether the case folder holds a complete run of `text` (the restart rule above).
[[nodiscard]] bool case_is_complete(const std::filesystem::path& case_directory, const std::string& text);

}  // namespace hydroflex::sweep
