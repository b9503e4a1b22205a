/// @file
/// ResultsWriter: one NetCDF-4 `results.nc` per run, plus CSV copies of the record series.
///
/// Layout: named dimensions (time is unlimited; other record dimensions such as `omega` may be
/// unlimited too; section, sensor, mode, node, … are fixed), CF-style variables with `units` and
/// `long_name`, string label coordinates, and global attributes (hydroflex version, git hash,
/// resolved case text, SHA-256 of every input file, start/end time, status; counts and times as
/// numbers).
///
/// Crash safety with output I/O linear in the run length (docs/developer/results-file.md): two
/// complete NetCDF-4 files take turns. `results.nc` is always a file that was closed by the
/// library and is not written while it carries that name; the other one (`.results.nc.shadow`)
/// receives only the records it lacks, is closed, and is swapped in by renames (atomic on POSIX).
/// Every record is therefore written twice and never rewritten, and only the records of the last
/// two flushes stay in memory. A run killed at any moment (SIGKILL included) leaves a readable
/// results.nc holding every record of the last completed flush with `status = "incomplete"`; only
/// finish() writes `status = "complete"` (and checks that the final file opens). CSV copies
/// (`time_series.csv` / `<dimension>_series.csv` for scalar series, `<variable>.csv` for series over
/// more dimensions) are appended line by line and flushed at the same times.
///
/// The output directory is locked (io/output_lock.hpp) for the writer's lifetime: a second run into
/// the same folder is refused with an InputError. A results.nc of an earlier run is moved aside to
/// `results.previous.nc` at start (unless it is to be resumed).
///
/// Use:
/// @code
///   ResultsWriter writer(out_dir, {.case_kind = "water_entry", .case_text = doc.resolved_text()});
///   writer.add_dimension("sensor", 2);
///   writer.add_labels("sensor", {"P1", "P2"});
///   const auto h = writer.add_time_series({"penetration", {"time"}, "m", "penetration depth"});
///   const auto p = writer.add_time_series({"sensor_pressure", {"time", "sensor"}, "Pa", "pressure"});
///   for (...) { writer.begin_step(t); writer.set(h, depth); writer.set(p, pressures); writer.end_step(); }
///   writer.finish(summary);
/// @endcode
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "hydroflex/core/run_summary.hpp"

namespace hydroflex::io {

class OutputDirectoryLock;

/// A variable: its name, dimensions (outermost first), units and long name.
struct VariableSpec {
  std::string name;
  std::vector<std::string> dimensions;
  std::string units;      ///< UDUNITS string: "m", "N m-1", "Pa", "s", "1" (dimensionless)
  std::string long_name;  ///< human-readable description, used in plot labels
};

/// Run metadata stored as global attributes.
struct RunMetadata {
  std::string case_kind;  ///< value of `case:`
  std::string case_file;  ///< path of the case file as given
  std::string case_text;  ///< resolved case (YAML)
  std::string title;      ///< optional title
  /// Files the run read besides the case file (hull, tables, motion records): their SHA-256 is
  /// stored with the case file's in the attribute `input_files_sha256` (sha256sum format).
  std::vector<std::filesystem::path> input_files;
};

class ResultsWriter {
 public:
  struct Options {
    /// Wall time between two flushes of results.nc; the environment variable
    /// HYDROFLEX_FLUSH_INTERVAL_S, when set, replaces it (kill tests of whole runs).
    double flush_interval_s = 2.0;
    bool write_csv = true;  ///< CSV copies of the record series beside results.nc
    /// Keep an earlier results.nc in `directory` until resume_from_existing() has looked at it
    /// (`hydroflex run --resume`). Without it the constructor moves any earlier file aside at once.
    bool resume = false;
  };
  using VariableId = std::size_t;
  using AttributeValue = std::variant<std::string, double, std::int64_t, std::vector<double>>;

  /// Locks the directory (creating it if needed) and writes an empty results.nc with status
  /// "incomplete".
  ResultsWriter(const std::filesystem::path& directory, RunMetadata metadata);
  ResultsWriter(const std::filesystem::path& directory, RunMetadata metadata, Options options);
  ResultsWriter(const ResultsWriter&) = delete;
  ResultsWriter& operator=(const ResultsWriter&) = delete;
  ResultsWriter(ResultsWriter&&) = delete;
  ResultsWriter& operator=(ResultsWriter&&) = delete;
  /// A writer destroyed without finish() leaves its last flush with status "incomplete"
  /// (it flushes once more first) and removes its shadow file.
  ~ResultsWriter();

  /// A fixed-size dimension. "time" is defined by the writer (unlimited).
  void add_dimension(const std::string& name, std::size_t size);
  /// An unlimited record dimension besides time (e.g. `omega`, one record per frequency); its
  /// coordinate variable is described by `coordinate` (name = dimension, dimensions = {name}).
  void add_record_dimension(const VariableSpec& coordinate);
  /// String labels of a dimension, stored as a coordinate variable of the same name.
  void add_labels(const std::string& dimension, const std::vector<std::string>& labels);
  /// A string variable over one fixed dimension that is not the dimension's label coordinate
  /// (e.g. mode_kind(mode)); spec.units is ignored. Before the first record, like labels.
  void add_string_variable(const VariableSpec& spec, const std::vector<std::string>& values);
  /// A variable without a record dimension (coordinates, tables, mode shapes): values in row-major
  /// order. May come after the first record (a result known only at the end): it is then added
  /// to the files at the next flush.
  void add_variable(const VariableSpec& spec, std::vector<double> values);
  /// A record series; spec.dimensions must start with "time" or a record dimension.
  VariableId add_time_series(const VariableSpec& spec);
  struct SeriesOptions {
    bool csv = true;  ///< false: no CSV copy (a checkpoint series, e.g. a whole impulse response per record)
  };
  VariableId add_time_series(const VariableSpec& spec, SeriesOptions series_options);
  /// Replace the resolved case text (defaults known only once the run has built its model, e.g. a
  /// hull's time step); before the first record or flush.
  void set_case_text(std::string case_text);
  /// An extra global attribute: text, or a number (stored as NC_DOUBLE / NC_INT64).
  void add_attribute(const std::string& name, const std::string& value);
  void add_number_attribute(const std::string& name, double value);
  void add_integer_attribute(const std::string& name, std::int64_t value);

  /// Start the record of time t (s). Every series not set in the step is written as NaN.
  void begin_step(double time) { begin_record("time", time); }
  /// Start a record of `dimension` ("time" or a record dimension) at the coordinate value given.
  void begin_record(const std::string& dimension, double coordinate);
  void set(VariableId id, double value);
  void set(VariableId id, std::span<const double> values);
  /// Close the record; flushes when flush_interval_s has passed since the last flush.
  void end_step() { end_record(); }
  void end_record();

  /// The run's state after the time step being recorded (call between begin_step and end_step):
  /// written with the records at every flush (attributes `checkpoint`, NC_DOUBLE array, and
  /// `checkpoint_step`), so results.nc always holds a state that matches its last steps.
  void set_checkpoint(std::vector<double> state);
  /// Whether the record being written will be flushed when it ends (the flush interval has passed):
  /// a large checkpoint need only be built then (the file keeps the last one set, and a resumed run
  /// drops the steps written after it).
  [[nodiscard]] bool flush_due() const;

  /// Resume an interrupted run: after every dimension and series is defined and before the first
  /// step, load the records of an earlier results.nc with the same variables and status
  /// "incomplete". An earlier file of another resolved case (attribute `case_text`) is refused:
  /// core::InputError naming every key that differs. Returns the number of time steps loaded (0,
  /// with a warning saying why, when there is nothing to resume); with a checkpoint in the file,
  /// the steps after it are dropped and resumed_checkpoint() holds it. The caller restarts its
  /// time loop after the last loaded step. The records of the dimensions in `restart` are not
  /// loaded: the resumed run writes them again from the first (e.g. the time series of the last
  /// frequency of a frequency kind, written once all frequencies are done).
  std::size_t resume_from_existing(const std::vector<std::string>& restart = {});
  /// The checkpoint stored with the last loaded step (empty when the earlier file had none).
  [[nodiscard]] const std::vector<double>& resumed_checkpoint() const { return resumed_checkpoint_; }
  /// A value recorded at record `step` (0-based) of series `id` (`index` within the record's
  /// values); only records still in memory (those of the last two flushes, and every resumed one
  /// until the first new record).
  [[nodiscard]] double recorded_value(VariableId id, std::size_t step, std::size_t index = 0) const;
  /// Time of a recorded step (s), with the same availability as recorded_value().
  [[nodiscard]] double recorded_time(std::size_t step) const;
  /// Coordinate of record `record` of a record dimension, with the same availability.
  [[nodiscard]] double recorded_coordinate(const std::string& dimension, std::size_t record) const;

  /// Append the new records to results.nc now (status "incomplete").
  void flush();
  /// Final write with status "complete", the summary as attributes, the wall time from the
  /// writer's construction and the process's warning count; then reopens results.nc to check it.
  void finish(const core::RunSummary& summary);
  /// Final write with status "failed" and the reason.
  void fail(const std::string& reason);

  /// Completed time steps.
  [[nodiscard]] std::size_t steps() const;
  /// Completed records of a record dimension.
  [[nodiscard]] std::size_t records(const std::string& dimension) const;
  [[nodiscard]] const std::filesystem::path& path() const { return nc_path_; }
  [[nodiscard]] const std::filesystem::path& directory() const { return directory_; }

 private:
  struct RecordDimension {
    VariableSpec coordinate;
    std::size_t total = 0;         // completed records
    std::size_t base = 0;          // record index of the first buffered record
    std::vector<double> buffered;  // coordinate values of records base … total−1
    std::size_t in_visible = 0;    // records held by results.nc
    std::size_t in_shadow = 0;     // records held by the shadow file
    std::unique_ptr<std::ofstream> scalar_csv;
  };
  struct Series {
    VariableSpec spec;
    std::size_t record = 0;  // index into records_
    std::size_t values_per_step = 1;
    std::vector<double> buffered;  // (total − base) × values_per_step
    std::vector<double> current;
    std::unique_ptr<std::ofstream> csv;  // for series over a record dimension and more
    bool csv_copy = true;                // false: no CSV copy at all
  };
  struct StaticVariable {
    VariableSpec spec;
    std::vector<double> values;
    bool in_visible = false;  // defined and written in results.nc
    bool in_shadow = false;   // … in the shadow file
  };
  using Attributes = std::map<std::string, AttributeValue>;

  [[nodiscard]] std::size_t dimension_size(const std::string& name) const;
  [[nodiscard]] std::size_t record_index(const std::string& name) const;
  void write_placeholder();
  void create_file(const std::filesystem::path& file, const std::string& status);
  /// nc_def_var with units, long_name, NaN fill and (for record variables) chunking.
  int define_variable(int ncid, const std::map<std::string, int>& dim_ids, const VariableSpec& spec,
                      bool record, const std::filesystem::path& path) const;
  void append_to_shadow(const std::string& status, const Attributes& extra);
  void swap_shadow_in();
  void write(const std::string& status, const Attributes& extra);
  void materialise();
  void move_earlier_results_aside();
  void open_csv_files();
  void write_csv_row(std::size_t record, std::size_t position);
  void flush_csv();
  void remove_shadow() noexcept;
  void verify_final_file(const std::string& status) const;
  [[nodiscard]] Attributes run_attributes(const std::string& status) const;

  std::filesystem::path directory_;
  std::filesystem::path nc_path_;
  std::filesystem::path shadow_path_;
  std::shared_ptr<OutputDirectoryLock> lock_;
  RunMetadata metadata_;
  Options options_;
  std::string start_time_;
  std::chrono::steady_clock::time_point started_;
  std::string input_digests_;
  std::vector<std::pair<std::string, std::size_t>> dimensions_;
  std::vector<RecordDimension> records_;
  std::map<std::string, std::vector<std::string>> labels_;
  struct StringVariable {
    VariableSpec spec;
    std::vector<std::string> values;
  };
  std::vector<StringVariable> string_variables_;
  std::vector<StaticVariable> statics_;
  std::vector<Series> series_;
  Attributes attributes_;
  std::vector<double> checkpoint_;
  std::int64_t checkpoint_step_ = -1;
  std::vector<double> resumed_checkpoint_;
  std::size_t open_record_ = 0;
  bool in_record_ = false;
  bool materialised_ = false;
  bool csv_opened_ = false;
  bool resume_checked_ = false;
  bool finished_ = false;
  std::chrono::steady_clock::time_point last_flush_;
  double last_write_seconds_ = 0.0;
};

/// Minimal reader for tests and tools: values and attributes of a results file.
class ResultsFile {
 public:
  explicit ResultsFile(const std::filesystem::path& path);  ///< throws core::InputError if unreadable
  ResultsFile(const ResultsFile&) = delete;
  ResultsFile& operator=(const ResultsFile&) = delete;
  ResultsFile(ResultsFile&&) = delete;
  ResultsFile& operator=(ResultsFile&&) = delete;
  ~ResultsFile();
  [[nodiscard]] bool has_variable(const std::string& name) const;
  [[nodiscard]] bool has_global_attribute(const std::string& name) const;
  [[nodiscard]] std::vector<double> values(const std::string& name) const;
  [[nodiscard]] std::vector<std::size_t> shape(const std::string& name) const;
  [[nodiscard]] std::string variable_attribute(const std::string& variable,
                                               const std::string& attribute) const;
  [[nodiscard]] std::string global_attribute(const std::string& attribute) const;
  /// A numeric global attribute (any numeric NetCDF type), as double.
  [[nodiscard]] double global_number(const std::string& attribute) const;
  /// A numeric global attribute of any length, as doubles.
  [[nodiscard]] std::vector<double> global_numbers(const std::string& attribute) const;
  [[nodiscard]] std::vector<std::string> labels(const std::string& name) const;
  [[nodiscard]] std::size_t dimension(const std::string& name) const;

 private:
  int ncid_ = -1;
  std::string path_;
};

/// The keys (dotted paths) whose values differ between two resolved case texts, each with a
/// message "was …, now …" (empty when the cases agree).
[[nodiscard]] std::vector<std::pair<std::string, std::string>> changed_case_keys(const std::string& before,
                                                                                 const std::string& now);

/// SHA-256 of a file's bytes as 64 lower-case hex digits (OpenSSL); InputError if unreadable.
[[nodiscard]] std::string sha256_of_file(const std::filesystem::path& path);

}  // namespace hydroflex::io
