#include "hydroflex/io/results_writer.hpp"

#include <fmt/format.h>
#include <netcdf.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <limits>

#include "hydroflex/core/error.hpp"
#include "hydroflex/core/log.hpp"
#include "hydroflex/core/version.hpp"

namespace hydroflex::io {

namespace {

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buffer[32];
  std::strftime(buffer, sizeof(buffer), "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buffer;
}

void check_nc(int status, const std::string& what, const std::filesystem::path& path) {
  if (status != NC_NOERR) {
    throw core::InternalError(
        fmt::format("NetCDF error while {} ({}): {}", what, path.string(), nc_strerror(status)));
  }
}

void put_text_attribute(int ncid, int varid, const std::string& name, const std::string& value,
                        const std::filesystem::path& path) {
  check_nc(nc_put_att_text(ncid, varid, name.c_str(), value.size(), value.c_str()),
           "writing attribute " + name, path);
}

std::string csv_escape(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

}  // namespace

ResultsWriter::ResultsWriter(const std::filesystem::path& directory, RunMetadata metadata)
    : ResultsWriter(directory, std::move(metadata), Options{}) {}

ResultsWriter::ResultsWriter(const std::filesystem::path& directory, RunMetadata metadata, Options options)
    : directory_(directory),
      nc_path_(directory / "results.nc"),
      metadata_(std::move(metadata)),
      options_(options),
      start_time_(utc_now()),
      last_flush_(std::chrono::steady_clock::now()) {
  std::error_code ec;
  std::filesystem::create_directories(directory_, ec);
  if (ec) {
    throw core::InputError(directory_.string(), 0, "", "cannot create the output directory: " + ec.message());
  }
  // A results.nc left by an earlier run must not look like this run's result: replace it now
  // (unless it may be resumed; resume_from_existing() decides).
  if (!options_.resume) write_file("incomplete", {});
}

ResultsWriter::~ResultsWriter() {
  if (finished_) return;
  try {
    write_file("incomplete", {});
  } catch (...) {  // a destructor must not throw; the last flushed file stays
  }
}

void ResultsWriter::add_dimension(const std::string& name, std::size_t size) {
  HYDROFLEX_VERIFY(name != "time", "the time dimension is defined by the writer");
  HYDROFLEX_VERIFY(times_.empty(), "dimensions must be defined before the first step");
  for (const auto& [existing, existing_size] : dimensions_) {
    HYDROFLEX_VERIFY(existing != name, "dimension " << name << " defined twice");
  }
  dimensions_.emplace_back(name, size);
}

std::size_t ResultsWriter::dimension_size(const std::string& name) const {
  if (name == "time") return times_.size();
  for (const auto& [existing, size] : dimensions_) {
    if (existing == name) return size;
  }
  throw core::InternalError("results variable uses undefined dimension '" + name + "'");
}

void ResultsWriter::add_labels(const std::string& dimension, const std::vector<std::string>& labels) {
  HYDROFLEX_VERIFY(dimension_size(dimension) == labels.size(),
                   "dimension " << dimension << " has " << dimension_size(dimension) << " entries, "
                                << labels.size() << " labels given");
  labels_[dimension] = labels;
}

void ResultsWriter::add_string_variable(const VariableSpec& spec, const std::vector<std::string>& values) {
  HYDROFLEX_VERIFY(spec.dimensions.size() == 1 && spec.dimensions.front() != "time",
                   "string variable " << spec.name << " needs exactly one fixed dimension");
  HYDROFLEX_VERIFY(dimension_size(spec.dimensions.front()) == values.size(),
                   "string variable " << spec.name << " expects " << dimension_size(spec.dimensions.front())
                                      << " values, got " << values.size());
  string_variables_.push_back(StringVariable{spec, values});
}

void ResultsWriter::add_variable(const VariableSpec& spec, std::vector<double> values) {
  std::size_t expected = 1;
  for (const auto& d : spec.dimensions) {
    HYDROFLEX_VERIFY(d != "time", "static variable " << spec.name << " cannot use the time dimension");
    expected *= dimension_size(d);
  }
  HYDROFLEX_VERIFY(values.size() == expected,
                   "variable " << spec.name << " expects " << expected << " values, got " << values.size());
  statics_.push_back(StaticVariable{spec, std::move(values)});
}

ResultsWriter::VariableId ResultsWriter::add_time_series(const VariableSpec& spec) {
  HYDROFLEX_VERIFY(!spec.dimensions.empty() && spec.dimensions.front() == "time",
                   "time series " << spec.name << " must have 'time' as its first dimension");
  HYDROFLEX_VERIFY(times_.empty(), "time series must be defined before the first step");
  Series series;
  series.spec = spec;
  for (std::size_t i = 1; i < spec.dimensions.size(); ++i)
    series.values_per_step *= dimension_size(spec.dimensions[i]);
  series.current.assign(series.values_per_step, std::numeric_limits<double>::quiet_NaN());
  series_.push_back(std::move(series));
  return series_.size() - 1;
}

void ResultsWriter::add_attribute(const std::string& name, const std::string& value) {
  attributes_[name] = value;
}

void ResultsWriter::open_csv_files() {
  csv_opened_ = true;
  if (!options_.write_csv) return;
  bool any_scalar = false;
  for (const auto& s : series_) any_scalar = any_scalar || s.spec.dimensions.size() == 1;
  if (any_scalar) {
    scalar_csv_ = std::make_unique<std::ofstream>(directory_ / "time_series.csv");
    *scalar_csv_ << "time [s]";
    for (const auto& s : series_) {
      if (s.spec.dimensions.size() == 1)
        *scalar_csv_ << ',' << csv_escape(s.spec.name + " [" + s.spec.units + "]");
    }
    *scalar_csv_ << '\n';
  }
  for (auto& s : series_) {
    if (s.spec.dimensions.size() != 2) continue;  // 3-D and higher series are in results.nc only
    s.csv = std::make_unique<std::ofstream>(directory_ / (s.spec.name + ".csv"));
    const auto& dim = s.spec.dimensions[1];
    const auto labels = labels_.find(dim);
    *s.csv << "time [s]";
    for (std::size_t j = 0; j < s.values_per_step; ++j) {
      const std::string column = labels != labels_.end() ? labels->second[j] : dim + "_" + std::to_string(j);
      *s.csv << ',' << csv_escape(fmt::format("{} {} [{}]", s.spec.name, column, s.spec.units));
    }
    *s.csv << '\n';
  }
}

void ResultsWriter::begin_step(double time) {
  HYDROFLEX_VERIFY(!in_step_, "begin_step called twice without end_step");
  HYDROFLEX_VERIFY(!finished_, "step after finish()");
  if (options_.resume && !resume_checked_) {  // resume asked but never tried: start over cleanly
    resume_checked_ = true;
    write_file("incomplete", {});
  }
  if (!csv_opened_) open_csv_files();
  in_step_ = true;
  times_.push_back(time);
  for (auto& s : series_)
    std::fill(s.current.begin(), s.current.end(), std::numeric_limits<double>::quiet_NaN());
}

void ResultsWriter::set(VariableId id, double value) {
  HYDROFLEX_VERIFY(in_step_ && id < series_.size() && series_[id].values_per_step == 1,
                   "set(scalar) outside a step or on a non-scalar series");
  series_[id].current[0] = value;
}

void ResultsWriter::set(VariableId id, std::span<const double> values) {
  HYDROFLEX_VERIFY(in_step_ && id < series_.size(), "set outside a step");
  HYDROFLEX_VERIFY(values.size() == series_[id].values_per_step,
                   "series " << series_[id].spec.name << " expects " << series_[id].values_per_step
                             << " values, got " << values.size());
  std::copy(values.begin(), values.end(), series_[id].current.begin());
}

void ResultsWriter::end_step() {
  HYDROFLEX_VERIFY(in_step_, "end_step without begin_step");
  in_step_ = false;
  for (auto& s : series_) s.data.insert(s.data.end(), s.current.begin(), s.current.end());
  write_csv_row(times_.size() - 1);
  const double since = std::chrono::duration<double>(std::chrono::steady_clock::now() - last_flush_).count();
  // Rewriting costs grow with the data: never spend more than ~20 % of the wall time on flushes.
  if (since >= std::max(options_.flush_interval_s, 5.0 * last_write_seconds_)) flush();
}

void ResultsWriter::write_csv_row(std::size_t step) {
  const double t = times_[step];
  if (scalar_csv_) *scalar_csv_ << fmt::format("{}", t);
  for (auto& s : series_) {
    const double* row = s.data.data() + step * s.values_per_step;
    if (s.spec.dimensions.size() == 1 && scalar_csv_) *scalar_csv_ << fmt::format(",{}", row[0]);
    if (s.csv) {
      *s.csv << fmt::format("{}", t);
      for (std::size_t j = 0; j < s.values_per_step; ++j) *s.csv << fmt::format(",{}", row[j]);
      *s.csv << '\n';
    }
  }
  if (scalar_csv_) *scalar_csv_ << '\n';
}

double ResultsWriter::recorded_value(VariableId id, std::size_t step, std::size_t index) const {
  HYDROFLEX_VERIFY(id < series_.size() && index < series_[id].values_per_step && step < steps(),
                   "recorded_value out of range");
  return series_[id].data[step * series_[id].values_per_step + index];
}

std::size_t ResultsWriter::resume_from_existing() {
  HYDROFLEX_VERIFY(times_.empty() && !resume_checked_,
                   "resume_from_existing must come before the first step, once");
  resume_checked_ = true;
  const auto start_over = [this](const std::string& why) -> std::size_t {
    if (std::filesystem::exists(nc_path_))
      core::warn("cannot resume from {}: {}; starting over", nc_path_.string(), why);
    write_file("incomplete", {});
    return 0;
  };
  if (!std::filesystem::exists(nc_path_)) return start_over("no earlier results");
  std::vector<double> times;
  std::vector<std::vector<double>> data(series_.size());
  try {
    ResultsFile earlier(nc_path_);
    if (earlier.global_attribute("case_text") != metadata_.case_text) {
      return start_over("it was written for a different case (the resolved case text differs)");
    }
    const std::string status = earlier.global_attribute("status");
    if (status != "incomplete") return start_over("its status is '" + status + "', not 'incomplete'");
    times = earlier.values("time");
    for (std::size_t i = 0; i < series_.size(); ++i) {
      const auto& spec = series_[i].spec;
      if (!earlier.has_variable(spec.name)) return start_over("it has no variable " + spec.name);
      const auto shape = earlier.shape(spec.name);
      std::size_t per_step = 1;
      for (std::size_t d = 1; d < shape.size(); ++d) per_step *= shape[d];
      if (shape.size() != spec.dimensions.size() || per_step != series_[i].values_per_step) {
        return start_over("variable " + spec.name + " has another shape");
      }
      data[i] = earlier.values(spec.name);
    }
  } catch (const core::Error& e) {
    return start_over(e.what());
  }
  times_ = std::move(times);
  for (std::size_t i = 0; i < series_.size(); ++i) series_[i].data = std::move(data[i]);
  open_csv_files();
  for (std::size_t step = 0; step < times_.size(); ++step) write_csv_row(step);
  add_attribute("resumed_at_step", std::to_string(times_.size()));
  write_file("incomplete", {});
  spdlog::info("resuming from {} after step {} (t = {} s)", nc_path_.string(), times_.size(),
               times_.empty() ? 0.0 : times_.back());
  return times_.size();
}

void ResultsWriter::flush() { write_file("incomplete", {}); }

void ResultsWriter::finish(const core::RunSummary& summary) {
  HYDROFLEX_VERIFY(!in_step_, "finish inside a step");
  std::map<std::string, std::string> extra{{"termination", summary.termination},
                                           {"steps", std::to_string(summary.steps)},
                                           {"wall_time_s", fmt::format("{:.3f}", summary.wall_time_s)},
                                           {"warnings", std::to_string(summary.warnings)},
                                           {"end_time", utc_now()},
                                           {"summary", summary.brief_report()}};
  write_file("complete", extra);
  finished_ = true;
}

void ResultsWriter::fail(const std::string& reason) {
  if (in_step_) {  // drop the half-written step
    in_step_ = false;
    times_.pop_back();
  }
  write_file("failed", {{"termination", reason}, {"end_time", utc_now()}});
  finished_ = true;
}

void ResultsWriter::write_file(const std::string& status,
                               const std::map<std::string, std::string>& extra_attributes) {
  const auto started = std::chrono::steady_clock::now();
  if (scalar_csv_) scalar_csv_->flush();
  for (auto& s : series_) {
    if (s.csv) s.csv->flush();
  }
  const std::size_t steps = in_step_ ? times_.size() - 1 : times_.size();
  const auto part = directory_ / "results.nc.part";
  int ncid = -1;
  check_nc(nc_create(part.c_str(), NC_NETCDF4 | NC_CLOBBER, &ncid), "creating", part);
  try {
    std::map<std::string, int> dim_ids;
    int time_dim = -1;
    check_nc(nc_def_dim(ncid, "time", NC_UNLIMITED, &time_dim), "defining time", part);
    dim_ids["time"] = time_dim;
    for (const auto& [name, size] : dimensions_) {
      int id = -1;
      check_nc(nc_def_dim(ncid, name.c_str(), size, &id), "defining dimension " + name, part);
      dim_ids[name] = id;
    }
    int time_var = -1;
    check_nc(nc_def_var(ncid, "time", NC_DOUBLE, 1, &time_dim, &time_var), "defining time", part);
    put_text_attribute(ncid, time_var, "units", "s", part);
    put_text_attribute(ncid, time_var, "long_name", "time", part);
    put_text_attribute(ncid, time_var, "standard_name", "time", part);

    std::map<std::string, int> label_vars;
    for (const auto& [dim, labels] : labels_) {
      int id = -1;
      const int d = dim_ids.at(dim);
      check_nc(nc_def_var(ncid, dim.c_str(), NC_STRING, 1, &d, &id), "defining labels " + dim, part);
      label_vars[dim] = id;
    }
    std::vector<int> string_ids;
    for (const auto& v : string_variables_) {
      int id = -1;
      const int d = dim_ids.at(v.spec.dimensions.front());
      check_nc(nc_def_var(ncid, v.spec.name.c_str(), NC_STRING, 1, &d, &id), "defining " + v.spec.name, part);
      put_text_attribute(ncid, id, "long_name", v.spec.long_name, part);
      string_ids.push_back(id);
    }
    const auto define = [&](const VariableSpec& spec) {
      std::vector<int> dims;
      for (const auto& d : spec.dimensions) dims.push_back(dim_ids.at(d));
      int id = -1;
      check_nc(
          nc_def_var(ncid, spec.name.c_str(), NC_DOUBLE, static_cast<int>(dims.size()), dims.data(), &id),
          "defining variable " + spec.name, part);
      put_text_attribute(ncid, id, "units", spec.units, part);
      put_text_attribute(ncid, id, "long_name", spec.long_name, part);
      const double fill = std::numeric_limits<double>::quiet_NaN();
      check_nc(nc_put_att_double(ncid, id, "_FillValue", NC_DOUBLE, 1, &fill), "fill value", part);
      return id;
    };
    std::vector<int> static_ids;
    for (const auto& v : statics_) static_ids.push_back(define(v.spec));
    std::vector<int> series_ids;
    for (const auto& s : series_) series_ids.push_back(define(s.spec));

    put_text_attribute(ncid, NC_GLOBAL, "Conventions", "CF-1.8", part);
    put_text_attribute(
        ncid, NC_GLOBAL, "title",
        metadata_.title.empty() ? "hydroflex " + metadata_.case_kind + " results" : metadata_.title, part);
    put_text_attribute(ncid, NC_GLOBAL, "source", fmt::format("hydroflex {}", core::version()), part);
    put_text_attribute(ncid, NC_GLOBAL, "hydroflex_version", std::string(core::version()), part);
    put_text_attribute(ncid, NC_GLOBAL, "git_hash", std::string(core::git_hash()), part);
    put_text_attribute(ncid, NC_GLOBAL, "case_kind", metadata_.case_kind, part);
    put_text_attribute(ncid, NC_GLOBAL, "case_file", metadata_.case_file, part);
    put_text_attribute(ncid, NC_GLOBAL, "case_text", metadata_.case_text, part);
    put_text_attribute(ncid, NC_GLOBAL, "start_time", start_time_, part);
    put_text_attribute(ncid, NC_GLOBAL, "last_write_time", utc_now(), part);
    put_text_attribute(ncid, NC_GLOBAL, "status", status, part);
    put_text_attribute(ncid, NC_GLOBAL, "steps_written", std::to_string(steps), part);
    for (const auto& [name, value] : attributes_) put_text_attribute(ncid, NC_GLOBAL, name, value, part);
    for (const auto& [name, value] : extra_attributes) put_text_attribute(ncid, NC_GLOBAL, name, value, part);
    check_nc(nc_enddef(ncid), "ending definitions", part);

    for (const auto& [dim, labels] : labels_) {
      std::vector<const char*> pointers;
      for (const auto& l : labels) pointers.push_back(l.c_str());
      if (!pointers.empty()) {
        check_nc(nc_put_var_string(ncid, label_vars.at(dim), pointers.data()), "writing labels " + dim, part);
      }
    }
    for (std::size_t i = 0; i < string_variables_.size(); ++i) {
      std::vector<const char*> pointers;
      for (const auto& text : string_variables_[i].values) pointers.push_back(text.c_str());
      if (!pointers.empty()) {
        check_nc(nc_put_var_string(ncid, string_ids[i], pointers.data()),
                 "writing " + string_variables_[i].spec.name, part);
      }
    }
    for (std::size_t i = 0; i < statics_.size(); ++i) {
      if (!statics_[i].values.empty()) {
        check_nc(nc_put_var_double(ncid, static_ids[i], statics_[i].values.data()),
                 "writing " + statics_[i].spec.name, part);
      }
    }
    if (steps > 0) {
      const std::size_t start0 = 0;
      check_nc(nc_put_vara_double(ncid, time_var, &start0, &steps, times_.data()), "writing time", part);
      for (std::size_t i = 0; i < series_.size(); ++i) {
        const auto& s = series_[i];
        if (s.values_per_step == 0) continue;
        std::vector<std::size_t> start(s.spec.dimensions.size(), 0);
        std::vector<std::size_t> count;
        count.push_back(steps);
        for (std::size_t d = 1; d < s.spec.dimensions.size(); ++d)
          count.push_back(dimension_size(s.spec.dimensions[d]));
        check_nc(nc_put_vara_double(ncid, series_ids[i], start.data(), count.data(), s.data.data()),
                 "writing " + s.spec.name, part);
      }
    }
  } catch (...) {
    nc_close(ncid);
    throw;
  }
  check_nc(nc_close(ncid), "closing", part);
  std::error_code ec;
  std::filesystem::rename(part, nc_path_, ec);  // atomic on POSIX: readers see the old or the new file
  if (ec)
    throw core::InternalError("cannot rename " + part.string() + " to " + nc_path_.string() + ": " +
                              ec.message());
  last_flush_ = std::chrono::steady_clock::now();
  last_write_seconds_ = std::chrono::duration<double>(last_flush_ - started).count();
}

// ------------------------------------------------------------------------------------ reader

ResultsFile::ResultsFile(const std::filesystem::path& path) : path_(path.string()) {
  const int status = nc_open(path.c_str(), NC_NOWRITE, &ncid_);
  if (status != NC_NOERR) {
    ncid_ = -1;
    throw core::InputError(path.string(), 0, "",
                           std::string("cannot open as NetCDF: ") + nc_strerror(status));
  }
}

ResultsFile::~ResultsFile() {
  if (ncid_ >= 0) nc_close(ncid_);
}

bool ResultsFile::has_variable(const std::string& name) const {
  int id = -1;
  return nc_inq_varid(ncid_, name.c_str(), &id) == NC_NOERR;
}

std::vector<std::size_t> ResultsFile::shape(const std::string& name) const {
  int id = -1;
  check_nc(nc_inq_varid(ncid_, name.c_str(), &id), "finding " + name, path_);
  int ndims = 0;
  check_nc(nc_inq_varndims(ncid_, id, &ndims), "dims of " + name, path_);
  std::vector<int> dims(static_cast<std::size_t>(ndims));
  check_nc(nc_inq_vardimid(ncid_, id, dims.data()), "dims of " + name, path_);
  std::vector<std::size_t> result;
  for (int d : dims) {
    std::size_t len = 0;
    check_nc(nc_inq_dimlen(ncid_, d, &len), "dimension length", path_);
    result.push_back(len);
  }
  return result;
}

std::vector<double> ResultsFile::values(const std::string& name) const {
  int id = -1;
  check_nc(nc_inq_varid(ncid_, name.c_str(), &id), "finding " + name, path_);
  std::size_t total = 1;
  for (auto n : shape(name)) total *= n;
  std::vector<double> data(total);
  if (total > 0) check_nc(nc_get_var_double(ncid_, id, data.data()), "reading " + name, path_);
  return data;
}

std::string ResultsFile::variable_attribute(const std::string& variable, const std::string& attribute) const {
  int id = NC_GLOBAL;
  if (!variable.empty()) check_nc(nc_inq_varid(ncid_, variable.c_str(), &id), "finding " + variable, path_);
  std::size_t len = 0;
  check_nc(nc_inq_attlen(ncid_, id, attribute.c_str(), &len), "finding attribute " + attribute, path_);
  std::string text(len, '\0');
  check_nc(nc_get_att_text(ncid_, id, attribute.c_str(), text.data()), "reading attribute " + attribute,
           path_);
  return text;
}

std::string ResultsFile::global_attribute(const std::string& attribute) const {
  return variable_attribute("", attribute);
}

std::vector<std::string> ResultsFile::labels(const std::string& name) const {
  int id = -1;
  check_nc(nc_inq_varid(ncid_, name.c_str(), &id), "finding " + name, path_);
  const auto n = shape(name);
  const std::size_t count = n.empty() ? 0 : n[0];
  std::vector<char*> pointers(count, nullptr);
  if (count > 0) check_nc(nc_get_var_string(ncid_, id, pointers.data()), "reading labels " + name, path_);
  std::vector<std::string> result;
  result.reserve(count);
  for (char* p : pointers) result.emplace_back(p == nullptr ? "" : p);
  if (count > 0) nc_free_string(count, pointers.data());
  return result;
}

std::size_t ResultsFile::dimension(const std::string& name) const {
  int id = -1;
  check_nc(nc_inq_dimid(ncid_, name.c_str(), &id), "finding dimension " + name, path_);
  std::size_t len = 0;
  check_nc(nc_inq_dimlen(ncid_, id, &len), "dimension length " + name, path_);
  return len;
}

}  // namespace hydroflex::io
