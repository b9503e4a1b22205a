#include "hydroflex/sweep/sweep_runner.hpp"

#include <fmt/format.h>
#include <netcdf.h>
#include <omp.h>
#include <spdlog/spdlog.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <exception>
#include <fstream>
#include <limits>
#include <new>
#include <optional>
#include <sstream>
#include <thread>
#include <utility>

#include "hydroflex/cases/case_kind.hpp"
#include "hydroflex/cases/run_case.hpp"
#include "hydroflex/core/error.hpp"
#include "hydroflex/core/run_estimate.hpp"
#include "hydroflex/core/version.hpp"
#include "hydroflex/io/case_reader.hpp"
#include "hydroflex/io/output_directory.hpp"
#include "hydroflex/io/results_writer.hpp"

namespace hydroflex::sweep {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr const char* kCaseFile = "case.yaml";
constexpr const char* kRecordFile = "sweep_record.yaml";

std::string describe_input_error(const core::InputError& error) {
  std::string text;
  for (const auto& problem : error.problems()) {
    if (!text.empty()) text += "; ";
    text += problem.to_string();
  }
  return text;
}

/// The message of the exception being handled, as the CLI words it for `hydroflex run`.
std::string describe_current_exception() {
  try {
    throw;
  } catch (const core::InputError& e) {
    return "input error: " + describe_input_error(e);
  } catch (const core::NumericalError& e) {
    return std::string("numerical failure: ") + e.what();
  } catch (const fs::filesystem_error& e) {
    return cases::describe_filesystem_error(e);
  } catch (const std::bad_alloc&) {
    return "out of memory: this case needs more memory than the machine gives it";
  } catch (const std::exception& e) {
    return std::string("internal error (please report it): ") + e.what();
  }
}

int threads_per_rank(int requested, const ParallelSession& session) {
  if (requested > 0) return requested;
  const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  const int share = std::max(1, cores / std::max(1, session.ranks_on_node()));
  return std::max(1, std::min(share, omp_get_num_procs()));
}

void write_record(const fs::path& directory, const CaseRecord& record) {
  YAML::Emitter out;
  out << YAML::BeginMap << YAML::Key << "id" << YAML::Value << record.id << YAML::Key << "status"
      << YAML::Value << record.status << YAML::Key << "error" << YAML::Value << record.error << YAML::Key
      << "wall_time_s" << YAML::Value << record.wall_time_s << YAML::EndMap;
  const fs::path temporary = directory / (std::string(kRecordFile) + ".tmp");
  cases::write_text_file(temporary, std::string(out.c_str()) + "\n");
  fs::rename(temporary, directory / kRecordFile);
}

std::optional<CaseRecord> read_record(const fs::path& directory) {
  try {
    const YAML::Node node = YAML::LoadFile((directory / kRecordFile).string());
    CaseRecord record;
    record.id = node["id"].as<std::string>();
    record.status = node["status"].as<std::string>();
    record.error = node["error"] ? node["error"].as<std::string>() : "";
    record.wall_time_s = node["wall_time_s"].as<double>();
    return record;
  } catch (const YAML::Exception&) {
    return std::nullopt;
  }
}

/// The problems `hydroflex check` would report for the case text ("" when it is valid).
std::string check_case(const std::string& text, const fs::path& directory, bool force) {
  try {
    const fs::path file = directory / kCaseFile;
    auto doc = io::CaseDocument::parse(text, file.string(), directory);
    auto prepared = cases::prepare_case(doc);
    prepared->check_inputs();
    if (const auto estimate = prepared->estimate()) core::check_fits_machine(*estimate, force, file.string());
    return "";
  } catch (...) {
    return describe_current_exception();
  }
}

/// Runs one case as `hydroflex run DIR/cases/<id>/case.yaml -o DIR/cases/<id>` would.
CaseRecord run_one(const ExpandedCase& expanded, const fs::path& directory, const SweepOptions& options,
                   int threads) {
  CaseRecord record;
  record.id = expanded.id;
  const auto started = Clock::now();
  try {
    fs::create_directories(directory);
    const fs::path file = directory / kCaseFile;
    cases::write_text_file(file, expanded.text);
    core::reset_warning_count();
    auto doc = io::CaseDocument::load(file);
    (void)cases::run_case(doc, file.string(), {directory, threads, options.verbosity, false, options.force});
    record.status = "complete";
  } catch (...) {
    record.status = "failed";
    record.error = describe_current_exception();
  }
  record.wall_time_s = std::chrono::duration<double>(Clock::now() - started).count();
  return record;
}

/// The summary values of a case from its results.nc (NaN when a variable is missing); the units of
/// each column from the first results file that has the variable.
std::vector<double> summary_values(const SweepPlan& plan, const fs::path& results,
                                   std::vector<std::string>& units, std::vector<bool>& missing_warned,
                                   const std::string& id) {
  std::vector<double> values(plan.summary.size(), kNaN);
  if (plan.summary.empty()) return values;
  try {
    const io::ResultsFile file(results);
    for (std::size_t c = 0; c < plan.summary.size(); ++c) {
      const auto& column = plan.summary[c];
      if (!file.has_variable(column.variable)) {
        if (!missing_warned[c]) {
          spdlog::warn("sweep summary: no variable '{}' in {} (its column is NaN where it is missing)",
                       column.variable, results.string());
          missing_warned[c] = true;
        }
        continue;
      }
      values[c] = reduce(column.reduction, file.values(column.variable));
      if (units[c].empty()) units[c] = file.variable_attribute(column.variable, "units");
    }
  } catch (const core::InputError& e) {
    spdlog::warn("sweep summary: cannot read the results of {}: {}", id, describe_input_error(e));
  }
  return values;
}

/// A text field of the CSV (RFC 4180: quoted when it holds a comma, quote or line break).
std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + "\"";
}

std::string csv_number(double value) { return std::isnan(value) ? "" : fmt::format("{:.10g}", value); }

void write_summary_csv(const fs::path& path, const SweepPlan& plan, const std::vector<CaseRecord>& records) {
  std::ostringstream out;
  out << "case";
  for (const auto& p : plan.parameters) out << "," << csv_field(p.key);
  out << ",status,error,wall_time_s";
  for (const auto& c : plan.summary) out << "," << c.name();
  out << "\n";
  for (std::size_t i = 0; i < records.size(); ++i) {
    const auto& r = records[i];
    out << r.id;
    for (const auto& v : plan.cases[i].values) out << "," << csv_field(v);
    out << "," << r.status << "," << csv_field(r.error) << "," << fmt::format("{:.3f}", r.wall_time_s);
    for (const double v : r.summary) out << "," << csv_number(v);
    out << "\n";
  }
  const fs::path temporary = path.string() + ".tmp";
  cases::write_text_file(temporary, out.str());
  fs::rename(temporary, path);
}

/// A parameter's values as numbers when every one is a number.
std::optional<std::vector<double>> numeric_values(const Parameter& parameter, const SweepPlan& plan,
                                                  std::size_t index) {
  std::vector<double> values;
  for (const auto& expanded : plan.cases) {
    const std::string& text = expanded.values[index];
    double v = 0.0;
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || ptr != text.data() + text.size()) return std::nullopt;
    values.push_back(v);
  }
  (void)parameter;
  return values;
}

/// A NetCDF variable name for a key path: characters NetCDF does not allow in names (`[`, `]`)
/// become `_` (the key itself is in the variable's long_name).
std::string netcdf_name(const std::string& key) {
  std::string name = key;
  for (char& c : name) {
    const bool allowed = std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '.' ||
                         c == '-' || c == '+' || c == '@';
    if (!allowed) c = '_';
  }
  if (name.empty() || std::isalpha(static_cast<unsigned char>(name.front())) == 0) name.insert(0, "p_");
  return name;
}

class NetcdfFile {
 public:
  explicit NetcdfFile(const fs::path& path) : path_(path) {
    check(nc_create(path.c_str(), NC_NETCDF4 | NC_CLOBBER, &id_), "creating");
  }
  NetcdfFile(const NetcdfFile&) = delete;
  NetcdfFile& operator=(const NetcdfFile&) = delete;
  NetcdfFile(NetcdfFile&&) = delete;
  NetcdfFile& operator=(NetcdfFile&&) = delete;
  ~NetcdfFile() {
    if (id_ >= 0) nc_close(id_);
  }
  void check(int status, const std::string& what) const {
    if (status != NC_NOERR) {
      throw core::InternalError(fmt::format("NetCDF: {} {}: {}", what, path_.string(), nc_strerror(status)));
    }
  }
  [[nodiscard]] int id() const { return id_; }
  void text_attribute(int variable, const std::string& name, const std::string& value) const {
    check(nc_put_att_text(id_, variable, name.c_str(), value.size(), value.c_str()), "writing " + name);
  }
  int define(const std::string& name, nc_type type, int dimension, const std::string& long_name,
             const std::string& units) const {
    int variable = -1;
    check(nc_def_var(id_, name.c_str(), type, 1, &dimension, &variable), "defining " + name);
    if (!long_name.empty()) text_attribute(variable, "long_name", long_name);
    if (!units.empty()) text_attribute(variable, "units", units);
    return variable;
  }
  void put_strings(int variable, const std::vector<std::string>& values) const {
    std::vector<const char*> pointers;
    pointers.reserve(values.size());
    for (const auto& v : values) pointers.push_back(v.c_str());
    check(nc_put_var_string(id_, variable, pointers.data()), "writing strings");
  }
  void close() {
    check(nc_close(id_), "closing");
    id_ = -1;
  }

 private:
  fs::path path_;
  int id_ = -1;
};

void write_summary_netcdf(const fs::path& path, const SweepPlan& plan, const std::vector<CaseRecord>& records,
                          const std::vector<std::string>& units) {
  const fs::path temporary = path.string() + ".tmp";
  {
    NetcdfFile nc(temporary);
    int dim = -1;
    nc.check(nc_def_dim(nc.id(), "case", records.size(), &dim), "defining dimension case");
    const int case_var = nc.define("case", NC_STRING, dim, "case id (folder under cases/)", "");
    std::vector<std::pair<int, std::vector<double>>> numbers;
    std::vector<std::pair<int, std::vector<std::string>>> texts;
    for (std::size_t p = 0; p < plan.parameters.size(); ++p) {
      const auto& parameter = plan.parameters[p];
      const std::string long_name = "sweep parameter " + parameter.key + " of the base case";
      if (auto numeric = numeric_values(parameter, plan, p)) {
        numbers.emplace_back(nc.define(netcdf_name(parameter.key), NC_DOUBLE, dim, long_name, ""),
                             std::move(*numeric));
      } else {
        std::vector<std::string> values;
        for (const auto& expanded : plan.cases) values.push_back(expanded.values[p]);
        texts.emplace_back(nc.define(netcdf_name(parameter.key), NC_STRING, dim, long_name, ""),
                           std::move(values));
      }
    }
    std::vector<std::string> ids;
    std::vector<std::string> status;
    std::vector<std::string> errors;
    std::vector<double> wall;
    for (const auto& r : records) {
      ids.push_back(r.id);
      status.push_back(r.status);
      errors.push_back(r.error);
      wall.push_back(r.wall_time_s);
    }
    texts.emplace_back(
        nc.define("status", NC_STRING, dim, "complete, skipped (complete earlier) or failed", ""), status);
    texts.emplace_back(nc.define("error", NC_STRING, dim, "why the case failed", ""), errors);
    numbers.emplace_back(nc.define("wall_time_s", NC_DOUBLE, dim, "wall time of the case's run", "s"), wall);
    for (std::size_t c = 0; c < plan.summary.size(); ++c) {
      const auto& column = plan.summary[c];
      std::vector<double> values;
      values.reserve(records.size());
      for (const auto& r : records) values.push_back(r.summary[c]);
      const std::string long_name =
          fmt::format("{} of {} over the case's results", reduction_name(column.reduction), column.variable);
      const int variable = nc.define(column.name(), NC_DOUBLE, dim, long_name, units[c]);
      const double fill = kNaN;
      nc.check(nc_def_var_fill(nc.id(), variable, 0, &fill), "defining the fill value of " + column.name());
      numbers.emplace_back(variable, std::move(values));
    }
    nc.text_attribute(NC_GLOBAL, "hydroflex_version", std::string(core::version()));
    nc.text_attribute(NC_GLOBAL, "git_hash", std::string(core::git_hash()));
    nc.text_attribute(NC_GLOBAL, "sweep_file", plan.sweep_file.string());
    nc.text_attribute(NC_GLOBAL, "sweep_text", plan.sweep_text);
    nc.text_attribute(NC_GLOBAL, "base_file", plan.base_file.string());
    nc.text_attribute(NC_GLOBAL, "mode", plan.mode == Mode::zip ? "zip" : "product");
    nc.check(nc_enddef(nc.id()), "ending the definitions");
    nc.put_strings(case_var, ids);
    for (const auto& [variable, values] : texts) nc.put_strings(variable, values);
    for (const auto& [variable, values] : numbers)
      nc.check(nc_put_var_double(nc.id(), variable, values.data()), "writing values");
    nc.close();
  }
  fs::rename(temporary, path);
}

/// Rank 0 before any case starts: which cases to run (indices into plan.cases); the skipped and
/// invalid ones get their record (kept in `records`, written for the invalid ones).
std::vector<std::int64_t> sort_cases(const SweepPlan& plan, const SweepOptions& options,
                                     std::vector<std::optional<CaseRecord>>& records) {
  std::vector<std::int64_t> todo;
  std::size_t skipped = 0;
  std::size_t invalid = 0;
  for (std::size_t i = 0; i < plan.cases.size(); ++i) {
    const auto& expanded = plan.cases[i];
    const fs::path directory = options.output_directory / "cases" / expanded.id;
    if (case_is_complete(directory, expanded.text)) {
      CaseRecord record{expanded.id, "skipped", "", kNaN, {}};
      try {
        record.wall_time_s = io::ResultsFile(directory / "results.nc").global_number("wall_time_s");
      } catch (const core::Error&) {
        // the wall time is only informative
      }
      records[i] = std::move(record);
      ++skipped;
      continue;
    }
    const std::string problems = check_case(expanded.text, directory, options.force);
    if (!problems.empty()) {
      fs::create_directories(directory);
      cases::write_text_file(directory / kCaseFile, expanded.text);
      CaseRecord record{expanded.id, "failed", problems, 0.0, {}};
      write_record(directory, record);
      spdlog::warn("sweep: {} is invalid and will not run: {}", expanded.id, problems);
      records[i] = std::move(record);
      ++invalid;
      continue;
    }
    todo.push_back(static_cast<std::int64_t>(i));
  }
  spdlog::info("sweep: {} cases: {} to run, {} complete from an earlier run (skipped), {} invalid",
               plan.cases.size(), todo.size(), skipped, invalid);
  return todo;
}

}  // namespace

std::string SweepOutcome::brief_report() const {
  return fmt::format("sweep: {} cases: {} complete, {} skipped (complete earlier), {} failed ({:.1f} s)",
                     records.size(), complete, skipped, failed, wall_time_s);
}

fs::path sweep_cache_directory(const fs::path& output_directory) {
  return output_directory / "slamming_cache";
}

fs::path sweep_flow_cache_directory(const fs::path& output_directory) {
  return output_directory / "flow_cache";
}

bool case_is_complete(const fs::path& case_directory, const std::string& text) {
  const fs::path file = case_directory / kCaseFile;
  const fs::path results = case_directory / "results.nc";
  std::error_code ec;
  if (!fs::is_regular_file(file, ec) || !fs::is_regular_file(results, ec)) return false;
  std::ifstream in(file, std::ios::binary);
  const std::string written((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (written != text) return false;
  try {
    const io::ResultsFile file_nc(results);
    if (file_nc.global_attribute("status") != "complete") return false;
    // The results must be of this very case file (it is rewritten before each run of the case).
    const std::string digests = file_nc.global_attribute("input_files_sha256");
    return digests.find(io::sha256_of_file(file) + "  ") != std::string::npos;
  } catch (const core::Error&) {
    return false;
  }
}

SweepOutcome run_sweep(const SweepPlan& plan, const SweepOptions& options, ParallelSession& session) {
  const auto started = Clock::now();
  const bool primary = session.rank() == 0;
  const int threads = threads_per_rank(options.threads, session);
  omp_set_num_threads(threads);
  std::shared_ptr<io::OutputDirectoryLock> lock;
  std::vector<std::optional<CaseRecord>> records(plan.cases.size());
  std::vector<std::int64_t> todo;
  if (primary) {
    try {
      lock = io::lock_output_directory(options.output_directory);
      fs::create_directories(options.output_directory / "cases");
      spdlog::info("sweep: {} rank(s), {} OpenMP thread(s) per rank{}", session.size(), threads,
                   session.uses_mpi() ? " (MPI)" : "");
      todo = sort_cases(plan, options, records);
    } catch (...) {
      std::vector<std::int64_t> stop{-1};
      session.broadcast(stop);
      throw;
    }
  }
  session.broadcast(todo);
  if (!primary && todo.size() == 1 && todo.front() < 0) {
    throw core::InputError("", 0, "",
                           "the sweep stopped on rank 0 before any case started (see its message)");
  }

  for (std::size_t task = session.next_task(); task < todo.size(); task = session.next_task()) {
    const auto& expanded = plan.cases[static_cast<std::size_t>(todo[task])];
    const fs::path directory = options.output_directory / "cases" / expanded.id;
    spdlog::info("sweep: {} started", expanded.id);
    const CaseRecord record = run_one(expanded, directory, options, threads);
    try {
      write_record(directory, record);
    } catch (...) {
      // The other ranks wait for this one at the barrier below: a record that cannot be written
      // (disk full) leaves the case without one (rank 0 then records it as failed), never a hang.
      spdlog::error("sweep: cannot write the record of {}: {}", record.id, describe_current_exception());
    }
    if (record.status == "complete") {
      spdlog::info("sweep: {} complete ({:.2f} s)", record.id, record.wall_time_s);
    } else {
      spdlog::warn("sweep: {} failed ({:.2f} s): {}", record.id, record.wall_time_s, record.error);
    }
  }
  session.barrier();

  SweepOutcome outcome;
  if (!primary) return outcome;
  std::vector<std::string> units(plan.summary.size());
  std::vector<bool> missing_warned(plan.summary.size(), false);
  for (std::size_t i = 0; i < plan.cases.size(); ++i) {
    const auto& expanded = plan.cases[i];
    const fs::path directory = options.output_directory / "cases" / expanded.id;
    CaseRecord record;
    if (records[i]) {
      record = *records[i];
    } else if (auto read = read_record(directory)) {
      record = std::move(*read);
    } else {
      record = {expanded.id, "failed", "no record of this case's run (its rank stopped?)", kNaN, {}};
    }
    record.summary.assign(plan.summary.size(), kNaN);
    if (record.status != "failed")
      record.summary = summary_values(plan, directory / "results.nc", units, missing_warned, record.id);
    if (record.status == "complete") ++outcome.complete;
    if (record.status == "skipped") ++outcome.skipped;
    if (record.status == "failed") ++outcome.failed;
    outcome.records.push_back(std::move(record));
  }
  write_summary_csv(options.output_directory / "sweep_summary.csv", plan, outcome.records);
  write_summary_netcdf(options.output_directory / "sweep_summary.nc", plan, outcome.records, units);
  outcome.wall_time_s = std::chrono::duration<double>(Clock::now() - started).count();
  return outcome;
}

}  // namespace hydroflex::sweep
