#include "hydroflex/io/results_writer.hpp"

#include <fmt/format.h>
#include <netcdf.h>
#include <openssl/evp.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <iterator>
#include <limits>

#include "hydroflex/core/error.hpp"
#include "hydroflex/core/log.hpp"
#include "hydroflex/core/version.hpp"
#include "hydroflex/io/output_directory.hpp"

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

/// A NetCDF call that failed: a full disk or a refused path is the user's (exit 2), anything else a
/// bug. NetCDF returns system errors as positive codes; HDF5 failures leave the cause in errno.
void check_nc(int status, const std::string& what, const std::filesystem::path& path) {
  if (status == NC_NOERR) return;
  const int error = status > 0 ? status : errno;
  if (is_user_filesystem_error(error)) throw_filesystem_error(error, what + " (NetCDF)", path);
  throw core::InternalError(
      fmt::format("NetCDF error while {} ({}): {}", what, path.string(), nc_strerror(status)));
}

void put_attribute(int ncid, int varid, const std::string& name, const ResultsWriter::AttributeValue& value,
                   const std::filesystem::path& path) {
  int status = NC_NOERR;
  if (const auto* text = std::get_if<std::string>(&value)) {
    status = nc_put_att_text(ncid, varid, name.c_str(), text->size(), text->c_str());
  } else if (const auto* number = std::get_if<double>(&value)) {
    status = nc_put_att_double(ncid, varid, name.c_str(), NC_DOUBLE, 1, number);
  } else if (const auto* numbers = std::get_if<std::vector<double>>(&value)) {
    status = nc_put_att_double(ncid, varid, name.c_str(), NC_DOUBLE, numbers->size(), numbers->data());
  } else {
    const auto integer = static_cast<long long>(std::get<std::int64_t>(value));
    status = nc_put_att_longlong(ncid, varid, name.c_str(), NC_INT64, 1, &integer);
  }
  check_nc(status, "writing attribute " + name, path);
}

std::string csv_escape(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

/// Records per chunk of a record variable: about 64 KiB per chunk, so that a flush rewrites at
/// most one partly filled chunk per variable and the chunk index stays small.
std::size_t records_per_chunk(std::size_t values_per_record) {
  constexpr std::size_t kChunkBytes = std::size_t{64} * 1024;
  return std::clamp<std::size_t>(kChunkBytes / (sizeof(double) * std::max<std::size_t>(values_per_record, 1)),
                                 1, 8192);
}

/// NetCDF handle closed on every path out of a scope.
class NcFile {
 public:
  NcFile(int ncid, std::filesystem::path path) : ncid_(ncid), path_(std::move(path)) {}
  NcFile(const NcFile&) = delete;
  NcFile& operator=(const NcFile&) = delete;
  NcFile(NcFile&&) = delete;
  NcFile& operator=(NcFile&&) = delete;
  ~NcFile() {
    if (ncid_ >= 0) nc_close(ncid_);
  }
  void close() {
    const int id = ncid_;
    ncid_ = -1;
    check_nc(nc_close(id), "closing", path_);
  }
  [[nodiscard]] int id() const { return ncid_; }

 private:
  int ncid_;
  std::filesystem::path path_;
};

int variable_id(int ncid, const std::string& name, const std::filesystem::path& path) {
  int id = -1;
  check_nc(nc_inq_varid(ncid, name.c_str(), &id), "finding " + name, path);
  return id;
}

/// Dotted key path → scalar text (sequences and other nodes as flow YAML) of a resolved case.
void flatten(const YAML::Node& node, const std::string& prefix, std::map<std::string, std::string>& out) {
  if (node.IsMap()) {
    for (const auto& item : node) {
      const auto key = item.first.as<std::string>();
      std::string path = prefix;
      if (!path.empty()) path += '.';
      path += key;
      flatten(item.second, path, out);
    }
    return;
  }
  if (node.IsScalar()) {
    out[prefix] = node.Scalar();
    return;
  }
  YAML::Emitter emitter;
  emitter << YAML::Flow << node;
  out[prefix] = emitter.c_str();
}

}  // namespace

std::vector<std::pair<std::string, std::string>> changed_case_keys(const std::string& before,
                                                                   const std::string& now) {
  std::map<std::string, std::string> a, b;
  try {
    flatten(YAML::Load(before), "", a);
    flatten(YAML::Load(now), "", b);
  } catch (const YAML::Exception&) {
    return {{"case", "the earlier case text is not YAML"}};
  }
  std::vector<std::pair<std::string, std::string>> changed;
  for (const auto& [key, value] : a) {
    const auto other = b.find(key);
    if (other == b.end()) {
      changed.emplace_back(key, fmt::format("was {}, now absent", value));
    } else if (other->second != value) {
      changed.emplace_back(key, fmt::format("was {}, now {}", value, other->second));
    }
  }
  for (const auto& [key, value] : b) {
    if (a.find(key) == a.end()) changed.emplace_back(key, fmt::format("was absent, now {}", value));
  }
  return changed;
}

std::string sha256_of_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw core::InputError(path.string(), 0, "", "cannot open the file to compute its SHA-256");
  std::unique_ptr<EVP_MD_CTX, decltype(&EVP_MD_CTX_free)> context(EVP_MD_CTX_new(), &EVP_MD_CTX_free);
  HYDROFLEX_VERIFY(context && EVP_DigestInit_ex(context.get(), EVP_sha256(), nullptr) == 1,
                   "OpenSSL SHA-256 initialisation failed");
  std::vector<char> buffer(1 << 16);
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    const auto got = static_cast<std::size_t>(in.gcount());
    if (got > 0) HYDROFLEX_VERIFY(EVP_DigestUpdate(context.get(), buffer.data(), got) == 1, "SHA-256 update");
  }
  if (in.bad()) throw core::InputError(path.string(), 0, "", "read error while computing its SHA-256");
  std::array<unsigned char, EVP_MAX_MD_SIZE> digest{};
  unsigned int length = 0;
  HYDROFLEX_VERIFY(EVP_DigestFinal_ex(context.get(), digest.data(), &length) == 1, "SHA-256 final");
  std::string hex;
  for (unsigned int i = 0; i < length; ++i) hex += fmt::format("{:02x}", digest[i]);
  return hex;
}

ResultsWriter::ResultsWriter(const std::filesystem::path& directory, RunMetadata metadata)
    : ResultsWriter(directory, std::move(metadata), Options{}) {}

ResultsWriter::ResultsWriter(const std::filesystem::path& directory, RunMetadata metadata, Options options)
    : directory_(directory),
      nc_path_(directory / "results.nc"),
      shadow_path_(directory / ".results.nc.shadow"),
      lock_(lock_output_directory(directory)),
      metadata_(std::move(metadata)),
      options_(options),
      start_time_(utc_now()),
      started_(std::chrono::steady_clock::now()),
      last_flush_(started_) {
  // HDF5 locks files it opens; a viewer holding results.nc open must not stop the run when that
  // file becomes the shadow (the user's own setting of the variable wins).
  setenv("HDF5_USE_FILE_LOCKING", "FALSE", 0);  // NOLINT(concurrency-mt-unsafe): before any file is opened
  if (const char* interval = std::getenv("HYDROFLEX_FLUSH_INTERVAL_S")) {  // NOLINT(concurrency-mt-unsafe)
    char* end = nullptr;
    const double value = std::strtod(interval, &end);
    if (end != interval && std::isfinite(value) && value >= 0.0) options_.flush_interval_s = value;
  }
  records_.push_back(RecordDimension{{"time", {"time"}, "s", "time"}});
  // sha256sum format ("<hex>  <path>" per line), so that `sha256sum -c` checks the inputs.
  std::vector<std::filesystem::path> inputs;
  if (!metadata_.case_file.empty() && std::filesystem::is_regular_file(metadata_.case_file))
    inputs.emplace_back(metadata_.case_file);
  for (const auto& file : metadata_.input_files) inputs.push_back(file);
  for (const auto& file : inputs) input_digests_ += sha256_of_file(file) + "  " + file.string() + "\n";
  // A shadow left by a killed run is of no use.
  std::error_code ec;
  std::filesystem::remove(shadow_path_, ec);
  // A results.nc left by an earlier run must not look like this run's result: move it aside now
  // (unless it may be resumed; resume_from_existing() decides).
  if (!options_.resume) {
    move_earlier_results_aside();
    write_placeholder();
  }
}

ResultsWriter::~ResultsWriter() {
  // Finished, or a resume that never began (refused, or an error before it): the file in the
  // directory stays as it is.
  if (finished_ || (options_.resume && !materialised_)) {
    remove_shadow();
    return;
  }
  try {
    write("incomplete", {});
  } catch (...) {  // a destructor must not throw; the last flushed file stays
  }
  remove_shadow();
}

void ResultsWriter::move_earlier_results_aside() {
  std::error_code ec;
  if (!std::filesystem::exists(nc_path_, ec)) return;
  const auto previous = directory_ / "results.previous.nc";
  std::filesystem::rename(nc_path_, previous, ec);
  if (ec) throw_filesystem_error(ec.value(), "move the earlier results.nc aside", previous);
  spdlog::info("the earlier {} is now {}", nc_path_.string(), previous.string());
}

void ResultsWriter::remove_shadow() noexcept {
  std::error_code ec;
  std::filesystem::remove(shadow_path_, ec);
}

void ResultsWriter::add_dimension(const std::string& name, std::size_t size) {
  HYDROFLEX_VERIFY(!materialised_, "dimensions must be defined before the first record");
  for (const auto& [existing, existing_size] : dimensions_) {
    HYDROFLEX_VERIFY(existing != name, "dimension " << name << " defined twice");
  }
  for (const auto& r : records_)
    HYDROFLEX_VERIFY(r.coordinate.name != name, "dimension " << name << " defined twice");
  dimensions_.emplace_back(name, size);
}

void ResultsWriter::add_record_dimension(const VariableSpec& coordinate) {
  HYDROFLEX_VERIFY(!materialised_, "dimensions must be defined before the first record");
  HYDROFLEX_VERIFY(coordinate.dimensions == std::vector<std::string>{coordinate.name},
                   "the coordinate of record dimension " << coordinate.name << " must be " << coordinate.name
                                                         << "(" << coordinate.name << ")");
  for (const auto& [existing, size] : dimensions_) {
    HYDROFLEX_VERIFY(existing != coordinate.name, "dimension " << coordinate.name << " defined twice");
  }
  for (const auto& r : records_) {
    HYDROFLEX_VERIFY(r.coordinate.name != coordinate.name,
                     "dimension " << coordinate.name << " defined twice");
  }
  records_.push_back(RecordDimension{coordinate});
}

std::size_t ResultsWriter::record_index(const std::string& name) const {
  for (std::size_t r = 0; r < records_.size(); ++r) {
    if (records_[r].coordinate.name == name) return r;
  }
  throw core::InternalError("'" + name + "' is not a record dimension of the results");
}

std::size_t ResultsWriter::dimension_size(const std::string& name) const {
  for (const auto& r : records_) {
    if (r.coordinate.name == name) return r.total;
  }
  for (const auto& [existing, size] : dimensions_) {
    if (existing == name) return size;
  }
  throw core::InternalError("results variable uses undefined dimension '" + name + "'");
}

void ResultsWriter::add_labels(const std::string& dimension, const std::vector<std::string>& labels) {
  HYDROFLEX_VERIFY(!materialised_, "labels must be defined before the first record");
  HYDROFLEX_VERIFY(dimension_size(dimension) == labels.size(),
                   "dimension " << dimension << " has " << dimension_size(dimension) << " entries, "
                                << labels.size() << " labels given");
  labels_[dimension] = labels;
}

void ResultsWriter::add_string_variable(const VariableSpec& spec, const std::vector<std::string>& values) {
  HYDROFLEX_VERIFY(!materialised_, "string variables must be defined before the first record");
  HYDROFLEX_VERIFY(spec.dimensions.size() == 1,
                   "string variable " << spec.name << " needs exactly one dimension");
  HYDROFLEX_VERIFY(dimension_size(spec.dimensions.front()) == values.size(),
                   "string variable " << spec.name << " expects " << dimension_size(spec.dimensions.front())
                                      << " values, got " << values.size());
  string_variables_.push_back(StringVariable{spec, values});
}

void ResultsWriter::add_variable(const VariableSpec& spec, std::vector<double> values) {
  std::size_t expected = 1;
  for (const auto& d : spec.dimensions) {
    for (const auto& r : records_) {
      HYDROFLEX_VERIFY(d != r.coordinate.name,
                       "static variable " << spec.name << " cannot use the record dimension " << d);
    }
    expected *= dimension_size(d);
  }
  HYDROFLEX_VERIFY(values.size() == expected,
                   "variable " << spec.name << " expects " << expected << " values, got " << values.size());
  statics_.push_back(StaticVariable{spec, std::move(values)});
}

ResultsWriter::VariableId ResultsWriter::add_time_series(const VariableSpec& spec) {
  return add_time_series(spec, SeriesOptions{});
}

ResultsWriter::VariableId ResultsWriter::add_time_series(const VariableSpec& spec,
                                                         SeriesOptions series_options) {
  HYDROFLEX_VERIFY(!spec.dimensions.empty(), "record series " << spec.name << " has no dimension");
  HYDROFLEX_VERIFY(!materialised_, "record series must be defined before the first record");
  Series series;
  series.spec = spec;
  series.record = record_index(spec.dimensions.front());
  for (std::size_t i = 1; i < spec.dimensions.size(); ++i)
    series.values_per_step *= dimension_size(spec.dimensions[i]);
  series.current.assign(series.values_per_step, std::numeric_limits<double>::quiet_NaN());
  series.csv_copy = series_options.csv;
  series_.push_back(std::move(series));
  return series_.size() - 1;
}

void ResultsWriter::set_case_text(std::string case_text) {
  HYDROFLEX_VERIFY(!materialised_, "set_case_text after the first record");
  metadata_.case_text = std::move(case_text);
}

void ResultsWriter::add_attribute(const std::string& name, const std::string& value) {
  attributes_[name] = value;
}
void ResultsWriter::add_number_attribute(const std::string& name, double value) { attributes_[name] = value; }
void ResultsWriter::add_integer_attribute(const std::string& name, std::int64_t value) {
  attributes_[name] = value;
}

std::size_t ResultsWriter::steps() const { return records_.front().total; }

std::size_t ResultsWriter::records(const std::string& dimension) const {
  return records_[record_index(dimension)].total;
}

void ResultsWriter::open_csv_files() {
  csv_opened_ = true;
  if (!options_.write_csv) return;
  for (std::size_t r = 0; r < records_.size(); ++r) {
    auto& record = records_[r];
    bool any_scalar = false;
    for (const auto& s : series_)
      any_scalar = any_scalar || (s.record == r && s.spec.dimensions.size() == 1 && s.csv_copy);
    if (!any_scalar) continue;
    const auto& name = record.coordinate.name;
    record.scalar_csv = std::make_unique<std::ofstream>(directory_ / (name + "_series.csv"));
    *record.scalar_csv << csv_escape(name + " [" + record.coordinate.units + "]");
    for (const auto& s : series_) {
      if (s.record == r && s.spec.dimensions.size() == 1 && s.csv_copy)
        *record.scalar_csv << ',' << csv_escape(s.spec.name + " [" + s.spec.units + "]");
    }
    *record.scalar_csv << '\n';
  }
  for (auto& s : series_) {
    if (s.spec.dimensions.size() < 2 || !s.csv_copy) continue;
    s.csv = std::make_unique<std::ofstream>(directory_ / (s.spec.name + ".csv"));
    const auto& coordinate = records_[s.record].coordinate;
    *s.csv << csv_escape(coordinate.name + " [" + coordinate.units + "]");
    // One column per combination of the inner dimensions' entries (labels where there are any),
    // joined by ':' (e.g. "added_mass surge:heave [kg]").
    std::vector<std::string> columns{""};
    for (std::size_t d = 1; d < s.spec.dimensions.size(); ++d) {
      const auto& dim = s.spec.dimensions[d];
      const auto labels = labels_.find(dim);
      std::vector<std::string> next;
      for (const auto& prefix : columns) {
        for (std::size_t j = 0; j < dimension_size(dim); ++j) {
          const std::string entry =
              labels != labels_.end() ? labels->second[j] : dim + "_" + std::to_string(j);
          std::string column = prefix;
          if (!column.empty()) column += ':';
          column += entry;
          next.push_back(std::move(column));
        }
      }
      columns = std::move(next);
    }
    for (const auto& column : columns)
      *s.csv << ',' << csv_escape(fmt::format("{} {} [{}]", s.spec.name, column, s.spec.units));
    *s.csv << '\n';
  }
}

void ResultsWriter::begin_record(const std::string& dimension, double coordinate) {
  HYDROFLEX_VERIFY(!in_record_, "begin_record called twice without end_record");
  HYDROFLEX_VERIFY(!finished_, "record after finish()");
  if (options_.resume && !resume_checked_) {  // resume asked but never tried: start over cleanly
    resume_checked_ = true;
    move_earlier_results_aside();
  }
  if (!materialised_) materialise();
  if (!csv_opened_) open_csv_files();
  open_record_ = record_index(dimension);
  in_record_ = true;
  auto& record = records_[open_record_];
  record.buffered.push_back(coordinate);
  for (auto& s : series_) {
    if (s.record == open_record_)
      std::fill(s.current.begin(), s.current.end(), std::numeric_limits<double>::quiet_NaN());
  }
}

void ResultsWriter::set(VariableId id, double value) {
  HYDROFLEX_VERIFY(in_record_ && id < series_.size() && series_[id].values_per_step == 1 &&
                       series_[id].record == open_record_,
                   "set(scalar) outside a record of its dimension or on a non-scalar series");
  series_[id].current[0] = value;
}

void ResultsWriter::set(VariableId id, std::span<const double> values) {
  HYDROFLEX_VERIFY(in_record_ && id < series_.size() && series_[id].record == open_record_,
                   "set outside a record of the series' dimension");
  HYDROFLEX_VERIFY(values.size() == series_[id].values_per_step,
                   "series " << series_[id].spec.name << " expects " << series_[id].values_per_step
                             << " values per record, got " << values.size());
  std::copy(values.begin(), values.end(), series_[id].current.begin());
}

void ResultsWriter::end_record() {
  HYDROFLEX_VERIFY(in_record_, "end_record without begin_record");
  in_record_ = false;
  auto& record = records_[open_record_];
  for (auto& s : series_) {
    if (s.record == open_record_) s.buffered.insert(s.buffered.end(), s.current.begin(), s.current.end());
  }
  ++record.total;
  write_csv_row(open_record_, record.total - 1 - record.base);
  if (flush_due()) flush();
}

bool ResultsWriter::flush_due() const {
  const double since = std::chrono::duration<double>(std::chrono::steady_clock::now() - last_flush_).count();
  // Never spend more than ~20 % of the wall time on flushes, however slow the disk.
  return since >= std::max(options_.flush_interval_s, 5.0 * last_write_seconds_);
}

void ResultsWriter::write_csv_row(std::size_t record_id, std::size_t position) {
  auto& record = records_[record_id];
  const double coordinate = record.buffered[position];
  // Formatted into one buffer per file and written at once (the CSV text is most of a step's cost).
  fmt::memory_buffer line;
  if (record.scalar_csv) fmt::format_to(std::back_inserter(line), "{}", coordinate);
  for (auto& s : series_) {
    if (s.record != record_id) continue;
    const double* row = s.buffered.data() + position * s.values_per_step;
    if (s.spec.dimensions.size() == 1 && s.csv_copy && record.scalar_csv)
      fmt::format_to(std::back_inserter(line), ",{}", row[0]);
    if (s.csv) {
      fmt::memory_buffer series_line;
      fmt::format_to(std::back_inserter(series_line), "{}", coordinate);
      for (std::size_t j = 0; j < s.values_per_step; ++j)
        fmt::format_to(std::back_inserter(series_line), ",{}", row[j]);
      series_line.push_back('\n');
      s.csv->write(series_line.data(), static_cast<std::streamsize>(series_line.size()));
    }
  }
  if (record.scalar_csv) {
    line.push_back('\n');
    record.scalar_csv->write(line.data(), static_cast<std::streamsize>(line.size()));
  }
}

void ResultsWriter::flush_csv() {
  const auto check = [this](std::ofstream& out, const std::string& name) {
    out.flush();
    if (!out)
      throw_filesystem_error(errno != 0 ? errno : EIO, "write the CSV copy " + name, directory_ / name);
  };
  for (auto& r : records_) {
    if (r.scalar_csv) check(*r.scalar_csv, r.coordinate.name + "_series.csv");
  }
  for (auto& s : series_) {
    if (s.csv) check(*s.csv, s.spec.name + ".csv");
  }
}

double ResultsWriter::recorded_value(VariableId id, std::size_t step, std::size_t index) const {
  HYDROFLEX_VERIFY(id < series_.size() && index < series_[id].values_per_step, "recorded_value out of range");
  const auto& record = records_[series_[id].record];
  HYDROFLEX_VERIFY(step >= record.base && step < record.total,
                   "record " << step << " of " << series_[id].spec.name << " is not in memory");
  return series_[id].buffered[(step - record.base) * series_[id].values_per_step + index];
}

double ResultsWriter::recorded_time(std::size_t step) const { return recorded_coordinate("time", step); }

double ResultsWriter::recorded_coordinate(const std::string& dimension, std::size_t index) const {
  const auto& record = records_[record_index(dimension)];
  HYDROFLEX_VERIFY(index >= record.base && index < record.total,
                   "record " << index << " of " << dimension << " is not in memory");
  return record.buffered[index - record.base];
}

std::size_t ResultsWriter::resume_from_existing(const std::vector<std::string>& restart) {
  HYDROFLEX_VERIFY(!materialised_ && !resume_checked_,
                   "resume_from_existing must come before the first step, once");
  resume_checked_ = true;
  const auto start_over = [this](const std::string& why) -> std::size_t {
    if (std::filesystem::exists(nc_path_))
      core::warn("cannot resume from {}: {}; starting over", nc_path_.string(), why);
    move_earlier_results_aside();
    materialise();
    return 0;
  };
  if (!std::filesystem::exists(nc_path_)) return start_over("no earlier results");
  std::string earlier_case;
  try {
    const ResultsFile earlier(nc_path_);
    earlier_case = earlier.global_attribute("case_text");
  } catch (const core::Error& e) {
    return start_over(e.what());
  }
  if (earlier_case != metadata_.case_text) {
    std::vector<core::InputProblem> problems;
    for (const auto& [key, change] : changed_case_keys(earlier_case, metadata_.case_text)) {
      problems.push_back({metadata_.case_file, 0, 0, key,
                          fmt::format("changed since the interrupted run in {} ({}): --resume needs the "
                                      "same case (run without --resume to start over)",
                                      nc_path_.string(), change)});
    }
    if (problems.empty()) {
      problems.push_back({metadata_.case_file, 0, 0, "",
                          "the resolved case differs from the interrupted run's (run without --resume)"});
    }
    finished_ = true;  // the interrupted run's results.nc stays untouched
    throw core::InputError(std::move(problems));
  }
  std::vector<std::vector<double>> coordinates(records_.size());
  std::vector<std::vector<double>> data(series_.size());
  try {
    ResultsFile earlier(nc_path_);
    const std::string status = earlier.global_attribute("status");
    if (status != "incomplete") return start_over("its status is '" + status + "', not 'incomplete'");
    for (std::size_t r = 0; r < records_.size(); ++r) {
      const auto& name = records_[r].coordinate.name;
      if (!earlier.has_variable(name)) return start_over("it has no variable " + name);
      coordinates[r] = earlier.values(name);
    }
    for (std::size_t i = 0; i < series_.size(); ++i) {
      const auto& spec = series_[i].spec;
      if (!earlier.has_variable(spec.name)) return start_over("it has no variable " + spec.name);
      const auto shape = earlier.shape(spec.name);
      std::size_t per_step = 1;
      for (std::size_t d = 1; d < shape.size(); ++d) per_step *= shape[d];
      if (shape.size() != spec.dimensions.size() || per_step != series_[i].values_per_step ||
          shape.front() != coordinates[series_[i].record].size()) {
        return start_over("variable " + spec.name + " has another shape");
      }
      data[i] = earlier.values(spec.name);
    }
    if (earlier.has_global_attribute("checkpoint")) {
      resumed_checkpoint_ = earlier.global_numbers("checkpoint");
      const auto step = static_cast<std::int64_t>(earlier.global_number("checkpoint_step"));
      const auto loaded = static_cast<std::int64_t>(coordinates.front().size());
      if (step < 0 || step >= loaded) return start_over("its checkpoint is not one of its steps");
      // Steps recorded after the checkpoint are recomputed.
      const auto keep = static_cast<std::size_t>(step + 1);
      coordinates.front().resize(keep);
      for (std::size_t i = 0; i < series_.size(); ++i) {
        if (series_[i].record == 0) data[i].resize(keep * series_[i].values_per_step);
      }
      checkpoint_ = resumed_checkpoint_;
      checkpoint_step_ = step;
    }
  } catch (const core::Error& e) {
    return start_over(e.what());
  }
  for (const auto& name : restart) {
    const std::size_t r = record_index(name);
    if (r == 0) {
      resumed_checkpoint_.clear();
      checkpoint_.clear();
      checkpoint_step_ = -1;
    }
    coordinates[r].clear();
    for (std::size_t i = 0; i < series_.size(); ++i) {
      if (series_[i].record == r) data[i].clear();
    }
  }
  for (std::size_t r = 0; r < records_.size(); ++r) {
    records_[r].total = coordinates[r].size();
    records_[r].buffered = std::move(coordinates[r]);
  }
  for (std::size_t i = 0; i < series_.size(); ++i) series_[i].buffered = std::move(data[i]);
  open_csv_files();
  for (std::size_t r = 0; r < records_.size(); ++r) {
    for (std::size_t n = 0; n < records_[r].total; ++n) write_csv_row(r, n);
  }
  add_integer_attribute("resumed_at_step", static_cast<std::int64_t>(steps()));
  move_earlier_results_aside();  // the records are in memory; results.previous.nc keeps the old file
  materialise();
  write("incomplete", {});
  if (steps() > 0 || records_.size() == 1) {
    spdlog::info("resuming from {} after step {} (t = {} s)", nc_path_.string(), steps(),
                 steps() == 0 ? 0.0 : records_.front().buffered.back());
  }
  for (std::size_t r = 1; r < records_.size(); ++r) {
    spdlog::info("resuming from {} after {} {} record(s)", nc_path_.string(), records_[r].total,
                 records_[r].coordinate.name);
  }
  return steps();
}

void ResultsWriter::set_checkpoint(std::vector<double> state) {
  HYDROFLEX_VERIFY(in_record_ && open_record_ == 0, "set_checkpoint outside a time step");
  checkpoint_ = std::move(state);
  checkpoint_step_ = static_cast<std::int64_t>(records_.front().total);
}

void ResultsWriter::flush() { write("incomplete", {}); }

void ResultsWriter::finish(const core::RunSummary& summary) {
  HYDROFLEX_VERIFY(!in_record_, "finish inside a record");
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  write("complete", {{"termination", summary.termination},
                     {"steps", static_cast<std::int64_t>(summary.steps)},
                     {"wall_time_s", wall},
                     {"warnings", static_cast<std::int64_t>(core::warning_count())},
                     {"end_time", utc_now()},
                     {"summary", summary.brief_report()}});
  finished_ = true;
  remove_shadow();
  verify_final_file("complete");
}

void ResultsWriter::fail(const std::string& reason) {
  if (in_record_) {  // drop the half-written record
    in_record_ = false;
    records_[open_record_].buffered.pop_back();
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  write("failed", {{"termination", reason},
                   {"end_time", utc_now()},
                   {"wall_time_s", wall},
                   {"warnings", static_cast<std::int64_t>(core::warning_count())}});
  finished_ = true;
  remove_shadow();
  verify_final_file("failed");
}

void ResultsWriter::verify_final_file(const std::string& status) const {
  try {
    const ResultsFile file(nc_path_);
    HYDROFLEX_VERIFY(file.global_attribute("status") == status, "results.nc does not say " << status);
    for (const auto& r : records_) {
      HYDROFLEX_VERIFY(file.dimension(r.coordinate.name) == r.total,
                       "results.nc holds " << file.dimension(r.coordinate.name) << " records of "
                                           << r.coordinate.name << ", " << r.total << " were written");
    }
  } catch (const core::InputError& e) {
    throw core::InternalError(std::string("the final results.nc does not open: ") + e.what());
  }
}

ResultsWriter::Attributes ResultsWriter::run_attributes(const std::string& status) const {
  Attributes a;
  a["Conventions"] = std::string("CF-1.8");
  a["title"] = metadata_.title.empty() ? "hydroflex " + metadata_.case_kind + " results" : metadata_.title;
  a["source"] = fmt::format("hydroflex {}", core::version());
  a["hydroflex_version"] = std::string(core::version());
  a["git_hash"] = std::string(core::git_hash());
  a["case_kind"] = metadata_.case_kind;
  a["case_file"] = metadata_.case_file;
  a["case_text"] = metadata_.case_text;
  a["input_files_sha256"] = input_digests_;
  a["start_time"] = start_time_;
  a["last_write_time"] = utc_now();
  a["status"] = status;
  for (const auto& [name, value] : attributes_) a[name] = value;
  return a;
}

void ResultsWriter::write_placeholder() {
  // The run's metadata and no variables yet: replaces nothing but an absent file.
  {
    int ncid = -1;
    errno = 0;
    check_nc(nc_create(shadow_path_.c_str(), NC_NETCDF4 | NC_CLOBBER, &ncid), "creating", shadow_path_);
    NcFile file(ncid, shadow_path_);
    for (const auto& [name, value] : run_attributes("incomplete"))
      put_attribute(ncid, NC_GLOBAL, name, value, shadow_path_);
    file.close();
  }
  std::error_code ec;
  std::filesystem::rename(shadow_path_, nc_path_, ec);
  if (ec) throw_filesystem_error(ec.value(), "rename the new results file onto results.nc", nc_path_);
}

int ResultsWriter::define_variable(int ncid, const std::map<std::string, int>& dim_ids,
                                   const VariableSpec& spec, bool record,
                                   const std::filesystem::path& path) const {
  std::vector<int> dims;
  for (const auto& d : spec.dimensions) dims.push_back(dim_ids.at(d));
  int id = -1;
  check_nc(nc_def_var(ncid, spec.name.c_str(), NC_DOUBLE, static_cast<int>(dims.size()), dims.data(), &id),
           "defining variable " + spec.name, path);
  if (record) {
    std::size_t per_record = 1;
    for (std::size_t d = 1; d < spec.dimensions.size(); ++d) per_record *= dimension_size(spec.dimensions[d]);
    std::vector<std::size_t> chunks{records_per_chunk(per_record)};
    for (std::size_t d = 1; d < spec.dimensions.size(); ++d)
      chunks.push_back(std::max<std::size_t>(dimension_size(spec.dimensions[d]), 1));
    check_nc(nc_def_var_chunking(ncid, id, NC_CHUNKED, chunks.data()), "chunking " + spec.name, path);
  }
  put_attribute(ncid, id, "units", spec.units, path);
  put_attribute(ncid, id, "long_name", spec.long_name, path);
  const double fill = std::numeric_limits<double>::quiet_NaN();
  check_nc(nc_put_att_double(ncid, id, "_FillValue", NC_DOUBLE, 1, &fill), "fill value", path);
  return id;
}

void ResultsWriter::create_file(const std::filesystem::path& path, const std::string& status) {
  int ncid = -1;
  errno = 0;
  check_nc(nc_create(path.c_str(), NC_NETCDF4 | NC_CLOBBER, &ncid), "creating", path);
  NcFile file(ncid, path);
  std::map<std::string, int> dim_ids;
  for (const auto& r : records_) {
    int id = -1;
    check_nc(nc_def_dim(ncid, r.coordinate.name.c_str(), NC_UNLIMITED, &id), "defining " + r.coordinate.name,
             path);
    dim_ids[r.coordinate.name] = id;
  }
  for (const auto& [name, size] : dimensions_) {
    int id = -1;
    check_nc(nc_def_dim(ncid, name.c_str(), size, &id), "defining dimension " + name, path);
    dim_ids[name] = id;
  }
  const auto define = [&](const VariableSpec& spec, bool record) {
    return define_variable(ncid, dim_ids, spec, record, path);
  };
  for (const auto& r : records_) {
    const int id = define(r.coordinate, true);
    if (r.coordinate.name == "time") put_attribute(ncid, id, "standard_name", std::string("time"), path);
  }
  std::map<std::string, int> label_vars;
  for (const auto& [dim, labels] : labels_) {
    int id = -1;
    const int d = dim_ids.at(dim);
    check_nc(nc_def_var(ncid, dim.c_str(), NC_STRING, 1, &d, &id), "defining labels " + dim, path);
    label_vars[dim] = id;
  }
  std::vector<int> string_ids;
  for (const auto& v : string_variables_) {
    int id = -1;
    const int d = dim_ids.at(v.spec.dimensions.front());
    check_nc(nc_def_var(ncid, v.spec.name.c_str(), NC_STRING, 1, &d, &id), "defining " + v.spec.name, path);
    put_attribute(ncid, id, "long_name", v.spec.long_name, path);
    string_ids.push_back(id);
  }
  std::vector<int> static_ids;
  for (const auto& v : statics_) static_ids.push_back(define(v.spec, false));
  for (const auto& s : series_) define(s.spec, true);
  for (const auto& [name, value] : run_attributes(status)) put_attribute(ncid, NC_GLOBAL, name, value, path);
  put_attribute(ncid, NC_GLOBAL, "steps_written", std::int64_t{0}, path);
  check_nc(nc_enddef(ncid), "ending definitions", path);
  for (const auto& [dim, labels] : labels_) {
    std::vector<const char*> pointers;
    for (const auto& l : labels) pointers.push_back(l.c_str());
    if (!pointers.empty())
      check_nc(nc_put_var_string(ncid, label_vars.at(dim), pointers.data()), "writing labels " + dim, path);
  }
  for (std::size_t i = 0; i < string_variables_.size(); ++i) {
    std::vector<const char*> pointers;
    for (const auto& text : string_variables_[i].values) pointers.push_back(text.c_str());
    if (!pointers.empty()) {
      check_nc(nc_put_var_string(ncid, string_ids[i], pointers.data()),
               "writing " + string_variables_[i].spec.name, path);
    }
  }
  for (std::size_t i = 0; i < statics_.size(); ++i) {
    if (!statics_[i].values.empty()) {
      check_nc(nc_put_var_double(ncid, static_ids[i], statics_[i].values.data()),
               "writing " + statics_[i].spec.name, path);
    }
  }
  file.close();
}

void ResultsWriter::materialise() {
  // Both files hold the definitions and no record; results.nc becomes the first of them.
  create_file(shadow_path_, "incomplete");
  std::error_code ec;
  std::filesystem::rename(shadow_path_, nc_path_, ec);
  if (ec) throw_filesystem_error(ec.value(), "rename the new results file onto results.nc", nc_path_);
  create_file(shadow_path_, "incomplete");
  for (auto& r : records_) r.in_visible = r.in_shadow = 0;
  for (auto& v : statics_) v.in_visible = v.in_shadow = true;
  materialised_ = true;
}

void ResultsWriter::append_to_shadow(const std::string& status, const Attributes& extra) {
  int ncid = -1;
  errno = 0;
  check_nc(nc_open(shadow_path_.c_str(), NC_WRITE, &ncid), "opening", shadow_path_);
  NcFile file(ncid, shadow_path_);
  // Static variables added after the files were created.
  bool defined_late = false;
  for (auto& v : statics_) {
    if (v.in_shadow) continue;
    if (!defined_late) {
      check_nc(nc_redef(ncid), "entering define mode", shadow_path_);
      defined_late = true;
    }
    std::map<std::string, int> dim_ids;
    for (const auto& d : v.spec.dimensions) {
      int id = -1;
      check_nc(nc_inq_dimid(ncid, d.c_str(), &id), "finding dimension " + d, shadow_path_);
      dim_ids[d] = id;
    }
    define_variable(ncid, dim_ids, v.spec, false, shadow_path_);
  }
  if (defined_late) {
    check_nc(nc_enddef(ncid), "ending definitions", shadow_path_);
    for (auto& v : statics_) {
      if (v.in_shadow) continue;
      if (!v.values.empty()) {
        check_nc(nc_put_var_double(ncid, variable_id(ncid, v.spec.name, shadow_path_), v.values.data()),
                 "writing " + v.spec.name, shadow_path_);
      }
      v.in_shadow = true;
    }
  }
  for (std::size_t r = 0; r < records_.size(); ++r) {
    auto& record = records_[r];
    if (record.total == record.in_shadow) continue;
    HYDROFLEX_VERIFY(record.in_shadow >= record.base, "records of the shadow file dropped from memory");
    const std::size_t first = record.in_shadow;
    const std::size_t count = record.total - first;
    const std::size_t offset = first - record.base;
    check_nc(nc_put_vara_double(ncid, variable_id(ncid, record.coordinate.name, shadow_path_), &first, &count,
                                record.buffered.data() + offset),
             "writing " + record.coordinate.name, shadow_path_);
    for (const auto& s : series_) {
      if (s.record != r || s.values_per_step == 0) continue;
      std::vector<std::size_t> start(s.spec.dimensions.size(), 0);
      start[0] = first;
      std::vector<std::size_t> counts{count};
      for (std::size_t d = 1; d < s.spec.dimensions.size(); ++d)
        counts.push_back(dimension_size(s.spec.dimensions[d]));
      check_nc(nc_put_vara_double(ncid, variable_id(ncid, s.spec.name, shadow_path_), start.data(),
                                  counts.data(), s.buffered.data() + offset * s.values_per_step),
               "writing " + s.spec.name, shadow_path_);
    }
    record.in_shadow = record.total;
  }
  Attributes attributes = run_attributes(status);
  attributes["steps_written"] = static_cast<std::int64_t>(steps());
  // The checkpoint of the last closed time step only (a step still open is not in the file).
  if (!checkpoint_.empty() && checkpoint_step_ < static_cast<std::int64_t>(steps())) {
    attributes["checkpoint"] = checkpoint_;
    attributes["checkpoint_step"] = checkpoint_step_;
  }
  for (const auto& [name, value] : extra) attributes[name] = value;
  for (const auto& [name, value] : attributes) put_attribute(ncid, NC_GLOBAL, name, value, shadow_path_);
  file.close();
}

void ResultsWriter::swap_shadow_in() {
  // results.nc → X, shadow → Y. Afterwards results.nc → Y, shadow → X; results.nc names a closed,
  // complete file at every moment in between (link and rename are atomic).
  const auto keep = directory_ / ".results.nc.keep";
  std::error_code ec;
  std::filesystem::remove(keep, ec);
  std::filesystem::create_hard_link(nc_path_, keep, ec);
  if (ec) throw_filesystem_error(ec.value(), "link results.nc", keep);
  std::filesystem::rename(shadow_path_, nc_path_, ec);
  if (ec) throw_filesystem_error(ec.value(), "rename the shadow file onto results.nc", nc_path_);
  std::filesystem::rename(keep, shadow_path_, ec);
  if (ec)
    throw_filesystem_error(ec.value(), "rename the earlier results.nc to the shadow file", shadow_path_);
  for (auto& r : records_) std::swap(r.in_visible, r.in_shadow);
  for (auto& v : statics_) std::swap(v.in_visible, v.in_shadow);
}

void ResultsWriter::write(const std::string& status, const Attributes& extra) {
  const auto started = std::chrono::steady_clock::now();
  if (!materialised_) materialise();
  append_to_shadow(status, extra);
  swap_shadow_in();
  // Drop the records both files hold.
  for (std::size_t r = 0; r < records_.size(); ++r) {
    auto& record = records_[r];
    const std::size_t keep_from = std::min(record.in_visible, record.in_shadow);
    const std::size_t drop = keep_from - record.base;
    if (drop == 0) continue;
    record.buffered.erase(record.buffered.begin(),
                          record.buffered.begin() + static_cast<std::ptrdiff_t>(drop));
    for (auto& s : series_) {
      if (s.record == r) {
        s.buffered.erase(s.buffered.begin(),
                         s.buffered.begin() + static_cast<std::ptrdiff_t>(drop * s.values_per_step));
      }
    }
    record.base = keep_from;
  }
  flush_csv();  // after results.nc: a CSV that cannot be written does not cost the file its records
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

bool ResultsFile::has_global_attribute(const std::string& name) const {
  int id = -1;
  return nc_inq_attid(ncid_, NC_GLOBAL, name.c_str(), &id) == NC_NOERR;
}

std::vector<double> ResultsFile::global_numbers(const std::string& attribute) const {
  std::size_t len = 0;
  check_nc(nc_inq_attlen(ncid_, NC_GLOBAL, attribute.c_str(), &len), "finding attribute " + attribute, path_);
  nc_type type = NC_NAT;
  check_nc(nc_inq_atttype(ncid_, NC_GLOBAL, attribute.c_str(), &type), "type of attribute " + attribute,
           path_);
  if (type == NC_CHAR || type == NC_STRING) {
    throw core::InputError(path_, 0, attribute, "expected numbers in the global attribute, found text");
  }
  std::vector<double> values(len);
  if (len > 0) {
    check_nc(nc_get_att_double(ncid_, NC_GLOBAL, attribute.c_str(), values.data()),
             "reading attribute " + attribute, path_);
  }
  return values;
}

double ResultsFile::global_number(const std::string& attribute) const {
  std::size_t len = 0;
  check_nc(nc_inq_attlen(ncid_, NC_GLOBAL, attribute.c_str(), &len), "finding attribute " + attribute, path_);
  nc_type type = NC_NAT;
  check_nc(nc_inq_atttype(ncid_, NC_GLOBAL, attribute.c_str(), &type), "type of attribute " + attribute,
           path_);
  if (len != 1 || type == NC_CHAR || type == NC_STRING) {
    throw core::InputError(path_, 0, attribute, "expected one number in the global attribute, found text");
  }
  double value = 0.0;
  check_nc(nc_get_att_double(ncid_, NC_GLOBAL, attribute.c_str(), &value), "reading attribute " + attribute,
           path_);
  return value;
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
