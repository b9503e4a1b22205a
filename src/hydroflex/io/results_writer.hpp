/// @file
/// ResultsWriter: one NetCDF-4 `results.nc` per run, plus CSV copies of the time series.
///
/// Layout: named dimensions (time is unlimited; section, sensor, mode, node, frequency, … are
/// fixed), CF-style variables with `units` and `long_name`, string label coordinates, and global
/// attributes (hydroflex version, git hash, resolved case text, start/end time, status).
///
/// Crash safety: records are kept in memory and the whole file is rewritten to `results.nc.part`
/// and atomically renamed onto `results.nc` at least every `flush_interval_s` of wall time. A run
/// killed at any moment (SIGKILL included) therefore leaves a readable results.nc holding every
/// flushed step with `status = "incomplete"`; only finish() writes `status = "complete"`.
/// CSV copies (`time_series.csv` for scalar series, `<variable>.csv` for series over one more
/// dimension) are appended line by line and flushed at the same times.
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
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "hydroflex/core/run_summary.hpp"

namespace hydroflex::io {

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
};

class ResultsWriter {
 public:
  struct Options {
    double flush_interval_s = 2.0;  ///< wall time between two atomic rewrites of results.nc
    bool write_csv = true;          ///< CSV copies of the time series beside results.nc
    /// Keep an earlier results.nc in `directory` until resume_from_existing() has looked at it
    /// (`hydroflex run --resume`). Without it the constructor replaces any earlier file at once.
    bool resume = false;
  };
  using VariableId = std::size_t;

  /// Creates the directory if needed and writes an empty results.nc with status "incomplete".
  ResultsWriter(const std::filesystem::path& directory, RunMetadata metadata);
  ResultsWriter(const std::filesystem::path& directory, RunMetadata metadata, Options options);
  ResultsWriter(const ResultsWriter&) = delete;
  ResultsWriter& operator=(const ResultsWriter&) = delete;
  ResultsWriter(ResultsWriter&&) = delete;
  ResultsWriter& operator=(ResultsWriter&&) = delete;
  /// A writer destroyed without finish() leaves its last flush with status "incomplete"
  /// (it flushes once more first).
  ~ResultsWriter();

  /// A fixed-size dimension. "time" is defined by the writer (unlimited).
  void add_dimension(const std::string& name, std::size_t size);
  /// String labels of a dimension, stored as a coordinate variable of the same name.
  void add_labels(const std::string& dimension, const std::vector<std::string>& labels);
  /// A string variable over one fixed dimension that is not the dimension's label coordinate
  /// (e.g. mode_kind(mode)); spec.units is ignored.
  void add_string_variable(const VariableSpec& spec, const std::vector<std::string>& values);
  /// A variable without time (coordinates, tables, mode shapes): values in row-major order.
  void add_variable(const VariableSpec& spec, std::vector<double> values);
  /// A time series; spec.dimensions must start with "time".
  VariableId add_time_series(const VariableSpec& spec);
  /// An extra global attribute (text).
  void add_attribute(const std::string& name, const std::string& value);

  /// Start the record of time t (s). Every series not set in the step is written as NaN.
  void begin_step(double time);
  void set(VariableId id, double value);
  void set(VariableId id, std::span<const double> values);
  /// Close the record; flushes when flush_interval_s has passed since the last flush.
  void end_step();

  /// Resume an interrupted run: after every dimension and series is defined and before the first
  /// step, load the steps of an earlier results.nc of the **same resolved case** (attribute
  /// `case_text`) with the same variables and status "incomplete". Returns the number of steps
  /// loaded (0, with a warning saying why, when there is nothing to resume); the caller restarts
  /// its time loop after the last loaded step, reading its state back with recorded_value().
  std::size_t resume_from_existing();
  /// A value recorded at `step` (0-based) of series `id` (`index` within the step's values).
  [[nodiscard]] double recorded_value(VariableId id, std::size_t step, std::size_t index = 0) const;
  /// Time of a recorded step (s).
  [[nodiscard]] double recorded_time(std::size_t step) const { return times_.at(step); }

  /// Rewrite results.nc now (status "incomplete").
  void flush();
  /// Final write with status "complete" and the summary as attributes.
  void finish(const core::RunSummary& summary);
  /// Final write with status "failed" and the reason.
  void fail(const std::string& reason);

  [[nodiscard]] std::size_t steps() const { return times_.size(); }
  [[nodiscard]] const std::filesystem::path& path() const { return nc_path_; }
  [[nodiscard]] const std::filesystem::path& directory() const { return directory_; }

 private:
  struct Series {
    VariableSpec spec;
    std::size_t values_per_step = 1;
    std::vector<double> data;  // steps × values_per_step
    std::vector<double> current;
    std::unique_ptr<std::ofstream> csv;  // for series over time or (time, one dim)
  };
  struct StaticVariable {
    VariableSpec spec;
    std::vector<double> values;
  };
  struct StringVariable {
    VariableSpec spec;
    std::vector<std::string> values;
  };
  void write_file(const std::string& status, const std::map<std::string, std::string>& extra_attributes);
  [[nodiscard]] std::size_t dimension_size(const std::string& name) const;
  void open_csv_files();
  void write_csv_row(std::size_t step);

  std::filesystem::path directory_;
  std::filesystem::path nc_path_;
  RunMetadata metadata_;
  Options options_;
  std::string start_time_;
  std::vector<std::pair<std::string, std::size_t>> dimensions_;
  std::map<std::string, std::vector<std::string>> labels_;
  std::vector<StaticVariable> statics_;
  std::vector<StringVariable> string_variables_;
  std::vector<Series> series_;
  std::vector<double> times_;
  std::map<std::string, std::string> attributes_;
  std::unique_ptr<std::ofstream> scalar_csv_;
  bool in_step_ = false;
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
  [[nodiscard]] std::vector<double> values(const std::string& name) const;
  [[nodiscard]] std::vector<std::size_t> shape(const std::string& name) const;
  [[nodiscard]] std::string variable_attribute(const std::string& variable,
                                               const std::string& attribute) const;
  [[nodiscard]] std::string global_attribute(const std::string& attribute) const;
  [[nodiscard]] std::vector<std::string> labels(const std::string& name) const;
  [[nodiscard]] std::size_t dimension(const std::string& name) const;

 private:
  int ncid_ = -1;
  std::string path_;
};

}  // namespace hydroflex::io
