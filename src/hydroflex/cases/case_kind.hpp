/// @file
/// Case kinds: the value of `case:` in a case file selects one. Each kind reads and validates its
/// keys (collecting every problem), then runs: case file → model objects → time loop → writers.
///
/// To add a kind: write `<kind>_case.{hpp,cpp}` in this folder with a `prepare` function and add
/// one line to the table in case_kinds.cpp.
#pragma once

#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "hydroflex/core/log.hpp"
#include "hydroflex/core/run_estimate.hpp"
#include "hydroflex/core/run_summary.hpp"
#include "hydroflex/io/case_reader.hpp"
#include "hydroflex/io/results_writer.hpp"

namespace hydroflex::cases {

/// What the CLI passes to a run.
struct RunContext {
  std::filesystem::path output_directory;  ///< results.nc and CSV files go here
  int threads = 0;                         ///< OpenMP threads (0 = library default)
  core::Verbosity verbosity = core::Verbosity::normal;
  std::string case_file;  ///< path as the user gave it
  /// `hydroflex run --resume`: continue an interrupted run from its results.nc when the kind can
  /// (PreparedRun::can_resume; ResultsWriter::Options::resume + resume_from_existing() + the
  /// checkpoint); kinds that cannot start over.
  bool resume = false;
};

/// A validated case, ready to run.
class PreparedRun {
 public:
  PreparedRun() = default;
  PreparedRun(const PreparedRun&) = delete;
  PreparedRun& operator=(const PreparedRun&) = delete;
  PreparedRun(PreparedRun&&) = delete;
  PreparedRun& operator=(PreparedRun&&) = delete;
  virtual ~PreparedRun() = default;
  /// Run and write results; throws core::NumericalError on NaN/divergence.
  virtual core::RunSummary run(const RunContext& context) = 0;
  /// Whether run() continues an interrupted run when RunContext::resume is set (else it starts over).
  [[nodiscard]] virtual bool can_resume() const { return false; }
  /// Lines `hydroflex check` prints after validating (to stderr, before "is valid"): estimates
  /// worth knowing before a run, and warnings (lines starting with "warning:"). Cheap: no solve.
  [[nodiscard]] virtual std::vector<std::string> check_report() const { return {}; }
  /// The run's memory and wall-time estimate (core/run_estimate.hpp): printed by `hydroflex check`;
  /// `run` refuses a run whose memory does not fit the machine unless `--force`. Cheap: meshes, no
  /// solve. Nothing for kinds that take seconds.
  [[nodiscard]] virtual std::optional<core::RunEstimate> estimate() const { return std::nullopt; }
  /// Reads and validates every file the run reads later (hull files), exactly as `run` does, and
  /// the checks that need them (draft against the hull); no solve. `hydroflex check` calls it, so
  /// that a case it calls valid does not fail on its inputs in `run`. Throws core::InputError.
  virtual void check_inputs() const {}

  /// The files the case refers to (hull, tables, motion records; set by prepare_case): the run
  /// stores their SHA-256 in results.nc (io::RunMetadata::input_files).
  [[nodiscard]] const std::vector<std::filesystem::path>& input_files() const { return input_files_; }
  void set_input_files(std::vector<std::filesystem::path> files) { input_files_ = std::move(files); }

 private:
  std::vector<std::filesystem::path> input_files_;
};

/// Reads the kind's keys from the document (recording problems, filling defaults in the resolved
/// tree). Returns nullptr or a partial object when problems were recorded; the caller checks
/// `doc.ok()`. Must not do heavy computation.
using PrepareFunction = std::unique_ptr<PreparedRun> (*)(io::CaseDocument& doc, io::CaseNode root);

struct CaseKind {
  std::string_view name;     ///< value of `case:`
  std::string_view summary;  ///< one line for `hydroflex --help` and docs
  PrepareFunction prepare;
};

/// Most time steps a run may take unless its block sets `allow_many_steps: true` (10⁹: a
/// mistyped time step or duration is refused before it hangs; docs/user/case-file.md).
inline constexpr double kMaxTimeSteps = 1e9;

/// Checks a time-stepping block: `time_step` no larger than `duration` and at most kMaxTimeSteps
/// steps unless the block's boolean `allow_many_steps` is true (read here). Problems are recorded
/// at `time_step`. NaN inputs (already reported) are skipped.
void check_time_steps(io::CaseNode& block, double duration, double time_step);

/// The end of every kind's run: the wall time since `start` and the warning count into `summary`,
/// the final results.nc (io::ResultsWriter::finish), and with `note_path` a last note naming it.
core::RunSummary finish_run(io::ResultsWriter& writer, core::RunSummary summary,
                            std::chrono::steady_clock::time_point start, bool note_path = true);

/// Every case kind, in the order of the table in case_kinds.cpp.
const std::vector<CaseKind>& case_kinds();

/// Reads `case:`, validates the whole document with that kind, and returns the prepared run.
/// Throws core::InputError with every problem when the document has any.
std::unique_ptr<PreparedRun> prepare_case(io::CaseDocument& doc);

}  // namespace hydroflex::cases
