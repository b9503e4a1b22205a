#include "hydroflex/io/case_reader.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "hydroflex/core/input_file.hpp"

namespace hydroflex::io {

namespace {

std::string describe_found(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null:
      return "nothing (null)";
    case YAML::NodeType::Scalar:
      return fmt::format("'{}'", node.Scalar());
    case YAML::NodeType::Sequence:
      return fmt::format("a list of {} item(s)", node.size());
    case YAML::NodeType::Map:
      return "a mapping";
    case YAML::NodeType::Undefined:
      return "nothing";
  }
  return "something else";
}

std::string format_number(double value) { return fmt::format("{}", value); }

/// Deepest nesting of mappings and lists accepted in a case file.
constexpr int kMaxCaseDepth = 64;
/// Most nodes a case file may hold (aliases count each time they are used).
constexpr std::size_t kMaxCaseNodes = 1'000'000;

/// yaml-cpp keeps only one of two equal keys when looking up: find every repeated key (and
/// nesting or alias expansion beyond the limits) so that no value is silently ignored.
void find_duplicate_keys(const YAML::Node& node, const std::string& path, int depth, std::size_t& visited,
                         std::vector<core::InputProblem>& problems, const std::string& file) {
  if (++visited > kMaxCaseNodes) {
    if (visited == kMaxCaseNodes + 1) {
      problems.push_back(
          {file, node.Mark().line + 1, node.Mark().column + 1, path,
           fmt::format("expected at most {} values (aliases expanded), found more", kMaxCaseNodes)});
    }
    return;
  }
  if (depth > kMaxCaseDepth) {
    problems.push_back(
        {file, node.Mark().line + 1, node.Mark().column + 1, path,
         fmt::format("expected mappings and lists nested at most {} deep, found deeper", kMaxCaseDepth)});
    return;
  }
  if (node.IsMap()) {
    std::map<std::string, int> first_line;
    for (auto it = node.begin(); it != node.end(); ++it) {
      const std::string key = it->first.IsScalar() ? it->first.Scalar() : std::string("?");
      const std::string child = path.empty() ? key : path + "." + key;
      const int line = it->first.Mark().line + 1;
      const auto [previous, inserted] = first_line.emplace(key, line);
      if (!inserted) {
        problems.push_back({file, line, it->first.Mark().column + 1, child,
                            fmt::format("duplicate key '{}': expected each key once in a mapping, found it "
                                        "again (first on line {})",
                                        key, previous->second)});
      }
      find_duplicate_keys(it->second, child, depth + 1, visited, problems, file);
      if (problems.size() > 100) return;
    }
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      find_duplicate_keys(node[i], fmt::format("{}[{}]", path, i), depth + 1, visited, problems, file);
      if (problems.size() > 100) return;
    }
  }
}

std::string format_bound(double value) {
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  return format_number(value);
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + cost});
      diagonal = up;
    }
  }
  return row[b.size()];
}

std::string join_options(const std::vector<std::string>& options) {
  std::string text;
  for (std::size_t i = 0; i < options.size(); ++i) {
    if (i > 0) text += i + 1 == options.size() ? " or " : ", ";
    text += "'" + options[i] + "'";
  }
  return text;
}

}  // namespace

// ---------------------------------------------------------------------------------------- range

bool NumberRange::contains(double value) const {
  if (std::isnan(value)) return false;
  const bool above = min_open ? value > min : value >= min;
  const bool below = max_open ? value < max : value <= max;
  return above && below;
}

std::string NumberRange::describe() const {
  const bool has_min = !std::isinf(min);
  const bool has_max = !std::isinf(max);
  if (!has_min && !has_max) return "a number";
  if (has_min && !has_max) return fmt::format("a number {} {}", min_open ? ">" : ">=", format_number(min));
  if (!has_min) return fmt::format("a number {} {}", max_open ? "<" : "<=", format_number(max));
  return fmt::format("a number in {}{}, {}{}", min_open ? "(" : "[", format_bound(min), format_bound(max),
                     max_open ? ")" : "]");
}

std::optional<std::string> did_you_mean(std::string_view word, const std::vector<std::string>& candidates) {
  std::optional<std::string> best;
  std::size_t best_distance = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const auto& candidate : candidates) {
    const std::size_t d = edit_distance(word, candidate);
    const bool prefix = !word.empty() && (candidate.starts_with(word) || word.starts_with(candidate));
    const std::size_t score = prefix ? std::min<std::size_t>(d, 1) : d;
    if (score < best_distance) {
      best_distance = score;
      best = candidate;
    }
  }
  return best;
}

// ------------------------------------------------------------------------------------- document

CaseDocument CaseDocument::load(const std::filesystem::path& file) {
  // Regular files only, at most 16 MiB (core/input_file.hpp).
  std::string text = core::read_input_file(file, "case file", core::case_file_limits());
  const auto base = std::filesystem::absolute(file).parent_path();
  return parse(text, file.string(), base);
}

CaseDocument CaseDocument::parse(const std::string& text, std::string display_name,
                                 std::filesystem::path base_directory) {
  CaseDocument doc;
  doc.display_name_ = std::move(display_name);
  doc.base_directory_ = std::move(base_directory);
  doc.source_text_ = text;
  try {
    doc.source_ = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw core::InputError({core::InputProblem{doc.display_name_, e.mark.line + 1, e.mark.column + 1, "",
                                               "malformed YAML: " + e.msg}});
  } catch (const YAML::Exception& e) {
    const int line = e.mark.is_null() ? 0 : e.mark.line + 1;
    throw core::InputError(doc.display_name_, line, "", "malformed YAML: " + e.msg);
  }
  if (!doc.source_.IsMap()) {
    throw core::InputError(
        doc.display_name_, 1, "",
        "expected a mapping of keys (e.g. 'case: water_entry'), found " + describe_found(doc.source_));
  }
  std::vector<core::InputProblem> problems;
  std::size_t visited = 0;
  find_duplicate_keys(doc.source_, "", 0, visited, problems, doc.display_name_);
  if (!problems.empty()) throw core::InputError(std::move(problems));
  doc.resolved_ = YAML::Node(YAML::NodeType::Map);
  return doc;
}

CaseNode CaseDocument::root() { return CaseNode(this, source_, resolved_, ""); }

void CaseDocument::add_problem(const YAML::Mark& mark, std::string key_path, std::string message) {
  const int line = mark.is_null() ? 0 : mark.line + 1;
  const int column = mark.is_null() ? 0 : mark.column + 1;
  problems_.push_back(
      core::InputProblem{display_name_, line, column, std::move(key_path), std::move(message)});
}

void CaseDocument::throw_if_problems() const {
  if (!problems_.empty()) throw core::InputError(problems_);
}

std::string with_resolved_values(const std::string& resolved_text,
                                 const std::vector<std::pair<std::string, std::string>>& values) {
  YAML::Node root = YAML::Load(resolved_text);
  for (const auto& [path, value] : values) {
    std::vector<std::string> keys;
    std::size_t start = 0;
    for (std::size_t dot = path.find('.'); dot != std::string::npos; dot = path.find('.', start)) {
      keys.push_back(path.substr(start, dot - start));
      start = dot + 1;
    }
    keys.push_back(path.substr(start));
    std::vector<YAML::Node> chain{root};  // YAML::Node assignment rebinds: walk with fresh nodes
    for (std::size_t k = 0; k + 1 < keys.size(); ++k) chain.push_back(chain.back()[keys[k]]);
    chain.back()[keys.back()] = YAML::Load(value);
  }
  YAML::Emitter out;
  out << root;
  return std::string(out.c_str()) + "\n";
}

std::string CaseDocument::resolved_text() const {
  YAML::Emitter out;
  out << resolved_;
  return std::string(out.c_str()) + "\n";
}

// ----------------------------------------------------------------------------------------- node

CaseNode::CaseNode(CaseDocument* doc, const YAML::Node& source, const YAML::Node& resolved, std::string path)
    : doc_(doc),
      source_(source),
      resolved_(resolved),
      path_(std::move(path)),
      known_keys_(std::make_shared<std::vector<std::string>>()) {}

std::string CaseNode::child_path(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

YAML::Node CaseNode::lookup(std::string_view key) {
  if (!source_.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  const std::string k(key);
  const YAML::Node& const_source = source_;
  return const_source[k];
}

bool CaseNode::has(std::string_view key) const {
  if (!source_.IsMap()) return false;
  const YAML::Node& const_source = source_;
  const auto node = const_source[std::string(key)];
  return node.IsDefined() && !node.IsNull();
}

void CaseNode::mark(std::string_view key) {
  const std::string k(key);
  if (std::find(known_keys_->begin(), known_keys_->end(), k) == known_keys_->end()) known_keys_->push_back(k);
}

void CaseNode::accept(std::string_view key) {
  mark(key);
  if (has(key)) resolved_[std::string(key)] = YAML::Clone(lookup(key));
}

int CaseNode::line() const { return source_.Mark().is_null() ? 0 : source_.Mark().line + 1; }
int CaseNode::column() const { return source_.Mark().is_null() ? 0 : source_.Mark().column + 1; }

void CaseNode::problem(std::string_view key, const std::string& message) {
  auto node = lookup(key);
  const YAML::Mark mark = node.IsDefined() ? node.Mark() : source_.Mark();
  doc_->add_problem(mark, child_path(key), message);
}

void CaseNode::problem_here(const std::string& message) { doc_->add_problem(source_.Mark(), path_, message); }

void CaseNode::resolve(std::string_view key, const std::string& value) {
  resolved_[std::string(key)] = value;
}

std::optional<double> CaseNode::read_number(std::string_view key, NumberRange range, std::string_view units,
                                            bool required) {
  mark(key);
  const std::string unit_text = units.empty() ? "" : fmt::format(" ({})", units);
  auto node = lookup(key);
  if (!node.IsDefined() || node.IsNull()) {
    if (required) {
      problem(key, fmt::format("missing required key '{}': expected {}{}", key, range.describe(), unit_text));
    }
    return std::nullopt;
  }
  if (!node.IsScalar()) {
    problem(key, fmt::format("wrong type: expected {}{}, found {}", range.describe(), unit_text,
                             describe_found(node)));
    return std::nullopt;
  }
  double value = 0.0;
  try {
    value = node.as<double>();
  } catch (const YAML::Exception&) {
    problem(key, fmt::format("wrong type: expected {}{}, found {}", range.describe(), unit_text,
                             describe_found(node)));
    return std::nullopt;
  }
  if (!std::isfinite(value) || !range.contains(value)) {
    problem(key, fmt::format("value out of range: expected {}{}, found {}", range.describe(), unit_text,
                             node.Scalar()));
    return std::nullopt;
  }
  resolve(key, format_number(value));
  return value;
}

double CaseNode::required_number(std::string_view key, NumberRange range, std::string_view units) {
  return read_number(key, range, units, true).value_or(std::nan(""));
}

double CaseNode::number(std::string_view key, double default_value, NumberRange range,
                        std::string_view units) {
  const bool present = has(key);
  auto value = read_number(key, range, units, false);
  if (!present) {
    resolve(key, format_number(default_value));
    return default_value;
  }
  return value.value_or(default_value);
}

std::optional<double> CaseNode::optional_number(std::string_view key, NumberRange range,
                                                std::string_view units) {
  return read_number(key, range, units, false);
}

double CaseNode::required_angle_deg(std::string_view key, NumberRange range_deg) {
  return core::deg_to_rad(required_number(key, range_deg, "degrees"));
}

double CaseNode::angle_deg(std::string_view key, double default_deg, NumberRange range_deg) {
  return core::deg_to_rad(number(key, default_deg, range_deg, "degrees"));
}

long long CaseNode::required_integer(std::string_view key, long long min, long long max) {
  mark(key);
  const auto expectation = [&] {
    std::string text = "an integer";
    if (min != std::numeric_limits<long long>::min() && max != std::numeric_limits<long long>::max()) {
      text += fmt::format(" in [{}, {}]", min, max);
    } else if (min != std::numeric_limits<long long>::min()) {
      text += fmt::format(" >= {}", min);
    } else if (max != std::numeric_limits<long long>::max()) {
      text += fmt::format(" <= {}", max);
    }
    return text;
  }();
  auto node = lookup(key);
  if (!node.IsDefined() || node.IsNull()) {
    problem(key, fmt::format("missing required key '{}': expected {}", key, expectation));
    return min > 0 ? min : 0;
  }
  long long value = 0;
  try {
    if (!node.IsScalar()) throw YAML::Exception(node.Mark(), "not a scalar");
    value = node.as<long long>();
  } catch (const YAML::Exception&) {
    problem(key, fmt::format("wrong type: expected {}, found {}", expectation, describe_found(node)));
    return min > 0 ? min : 0;
  }
  if (value < min || value > max) {
    problem(key, fmt::format("value out of range: expected {}, found {}", expectation, value));
    return min > 0 ? min : 0;
  }
  resolve(key, std::to_string(value));
  return value;
}

long long CaseNode::integer(std::string_view key, long long default_value, long long min, long long max) {
  if (!has(key)) {
    mark(key);
    resolve(key, std::to_string(default_value));
    return default_value;
  }
  return required_integer(key, min, max);
}

bool CaseNode::boolean(std::string_view key, bool default_value) {
  mark(key);
  auto node = lookup(key);
  if (!node.IsDefined() || node.IsNull()) {
    resolve(key, default_value ? "true" : "false");
    return default_value;
  }
  try {
    if (!node.IsScalar()) throw YAML::Exception(node.Mark(), "not a scalar");
    const bool value = node.as<bool>();
    resolve(key, value ? "true" : "false");
    return value;
  } catch (const YAML::Exception&) {
    problem(key, fmt::format("wrong type: expected true or false, found {}", describe_found(node)));
    return default_value;
  }
}

std::vector<double> CaseNode::number_list_with_default(std::string_view key,
                                                       const std::vector<double>& default_values,
                                                       NumberRange range) {
  if (has(key)) return number_list(key, range, 1);
  mark(key);
  YAML::Node resolved_list(YAML::NodeType::Sequence);
  for (const double value : default_values) resolved_list.push_back(format_number(value));
  resolved_[std::string(key)] = resolved_list;
  return default_values;
}

std::vector<double> CaseNode::number_list(std::string_view key, NumberRange range, std::size_t min_size,
                                          bool required) {
  mark(key);
  std::vector<double> values;
  auto node = lookup(key);
  if (!node.IsDefined() || node.IsNull()) {
    if (required) {
      problem(key, fmt::format("missing required key '{}': expected a list of {} item(s) or more, each {}",
                               key, min_size, range.describe()));
    }
    return values;
  }
  if (!node.IsSequence()) {
    problem(key, fmt::format("wrong type: expected a list of numbers, found {}", describe_found(node)));
    return values;
  }
  YAML::Node resolved_list(YAML::NodeType::Sequence);
  bool all_ok = true;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const auto item = node[i];
    const std::string item_path = fmt::format("{}[{}]", child_path(key), i);
    double value = 0.0;
    try {
      if (!item.IsScalar()) throw YAML::Exception(item.Mark(), "not a scalar");
      value = item.as<double>();
    } catch (const YAML::Exception&) {
      doc_->add_problem(
          item.Mark(), item_path,
          fmt::format("wrong type: expected {}, found {}", range.describe(), describe_found(item)));
      all_ok = false;
      continue;
    }
    if (!range.contains(value)) {
      doc_->add_problem(
          item.Mark(), item_path,
          fmt::format("value out of range: expected {}, found {}", range.describe(), item.Scalar()));
      all_ok = false;
      continue;
    }
    values.push_back(value);
    resolved_list.push_back(format_number(value));
  }
  if (all_ok && values.size() < min_size) {
    problem(key, fmt::format("expected a list of at least {} number(s), found {}", min_size, values.size()));
  }
  resolved_[std::string(key)] = resolved_list;
  return values;
}

std::string CaseNode::required_text(std::string_view key) {
  mark(key);
  auto node = lookup(key);
  if (!node.IsDefined() || node.IsNull()) {
    problem(key, fmt::format("missing required key '{}': expected a text value", key));
    return {};
  }
  if (!node.IsScalar()) {
    problem(key, fmt::format("wrong type: expected a text value, found {}", describe_found(node)));
    return {};
  }
  resolve(key, node.Scalar());
  return node.Scalar();
}

std::string CaseNode::text(std::string_view key, std::string_view default_value) {
  if (!has(key)) {
    mark(key);
    resolve(key, std::string(default_value));
    return std::string(default_value);
  }
  return required_text(key);
}

std::string CaseNode::read_choice(std::string_view key, const std::vector<std::string>& options,
                                  const std::string* default_value) {
  mark(key);
  auto node = lookup(key);
  if (!node.IsDefined() || node.IsNull()) {
    if (default_value != nullptr) {
      resolve(key, *default_value);
      return *default_value;
    }
    problem(key, fmt::format("missing required key '{}': expected one of {}", key, join_options(options)));
    return {};
  }
  if (!node.IsScalar()) {
    problem(key, fmt::format("wrong type: expected one of {}, found {}", join_options(options),
                             describe_found(node)));
    return {};
  }
  std::string value = node.Scalar();
  if (std::find(options.begin(), options.end(), value) == options.end()) {
    std::string message =
        fmt::format("unknown value: expected one of {}, found '{}'", join_options(options), value);
    if (auto suggestion = did_you_mean(value, options))
      message += fmt::format("; did you mean '{}'?", *suggestion);
    problem(key, message);
    return {};
  }
  resolve(key, value);
  return value;
}

std::string CaseNode::required_choice(std::string_view key, std::initializer_list<std::string_view> options) {
  const std::vector<std::string> list(options.begin(), options.end());
  return read_choice(key, list, nullptr);
}

std::string CaseNode::required_choice(std::string_view key, const std::vector<std::string>& options) {
  return read_choice(key, options, nullptr);
}

std::string CaseNode::choice(std::string_view key, std::initializer_list<std::string_view> options,
                             std::string_view default_value) {
  const std::vector<std::string> list(options.begin(), options.end());
  const std::string fallback(default_value);
  return read_choice(key, list, &fallback);
}

std::vector<std::string> CaseNode::text_list(std::string_view key, bool required) {
  mark(key);
  std::vector<std::string> values;
  auto node = lookup(key);
  if (!node.IsDefined() || node.IsNull()) {
    if (required) problem(key, fmt::format("missing required key '{}': expected a list of text values", key));
    return values;
  }
  if (!node.IsSequence()) {
    problem(key, fmt::format("wrong type: expected a list of text values, found {}", describe_found(node)));
    return values;
  }
  YAML::Node resolved_list(YAML::NodeType::Sequence);
  for (std::size_t i = 0; i < node.size(); ++i) {
    const auto item = node[i];
    if (!item.IsScalar()) {
      doc_->add_problem(item.Mark(), fmt::format("{}[{}]", child_path(key), i),
                        fmt::format("wrong type: expected a text value, found {}", describe_found(item)));
      continue;
    }
    values.push_back(item.Scalar());
    resolved_list.push_back(item.Scalar());
  }
  resolved_[std::string(key)] = resolved_list;
  return values;
}

std::filesystem::path CaseNode::required_file(std::string_view key) {
  const std::string given = required_text(key);
  if (given.empty()) return {};
  std::filesystem::path path(given);
  if (path.is_relative()) path = doc_->base_directory() / path;
  path = path.lexically_normal();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    problem(key,
            fmt::format("file not found: expected a readable file (relative to the case file), found '{}' "
                        "(resolved to {})",
                        given, path.string()));
    return {};
  }
  const auto status = std::filesystem::status(path, ec);
  if (ec || status.type() != std::filesystem::file_type::regular) {
    problem(key,
            fmt::format("not a regular file: expected a readable file, found '{}' (resolved to {}, {})",
                        given, path.string(),
                        status.type() == std::filesystem::file_type::directory ? "a directory"
                                                                               : "a device, FIFO or socket"));
    return {};
  }
  if (::access(path.c_str(), R_OK) != 0) {
    problem(key, fmt::format("unreadable file: expected a readable file, found '{}' (resolved to {})", given,
                             path.string()));
    return {};
  }
  doc_->add_referenced_file(path);
  return path;
}

void CaseDocument::add_referenced_file(const std::filesystem::path& path) {
  if (std::find(referenced_files_.begin(), referenced_files_.end(), path) == referenced_files_.end())
    referenced_files_.push_back(path);
}

std::optional<std::filesystem::path> CaseNode::optional_file(std::string_view key) {
  if (!has(key)) {
    mark(key);
    return std::nullopt;
  }
  auto path = required_file(key);
  if (path.empty()) return std::nullopt;
  return path;
}

std::filesystem::path CaseNode::path_value(std::string_view key, std::string_view default_value) {
  const std::string given = text(key, default_value);
  std::filesystem::path path(given);
  if (path.is_relative()) path = doc_->base_directory() / path;
  return path.lexically_normal();
}

CaseNode CaseNode::required_section(std::string_view key) {
  mark(key);
  auto node = lookup(key);
  YAML::Node resolved_child(YAML::NodeType::Map);
  resolved_[std::string(key)] = resolved_child;
  if (!node.IsDefined() || node.IsNull()) {
    problem(key, fmt::format("missing required key '{}': expected a mapping of keys", key));
    return CaseNode(doc_, YAML::Node(YAML::NodeType::Map), resolved_child, child_path(key));
  }
  if (!node.IsMap()) {
    problem(key, fmt::format("wrong type: expected a mapping of keys, found {}", describe_found(node)));
    return CaseNode(doc_, YAML::Node(YAML::NodeType::Map), resolved_child, child_path(key));
  }
  return CaseNode(doc_, node, resolved_child, child_path(key));
}

std::optional<CaseNode> CaseNode::optional_section(std::string_view key) {
  if (!has(key)) {
    mark(key);
    return std::nullopt;
  }
  return required_section(key);
}

CaseNode CaseNode::section(std::string_view key) {
  if (!has(key)) {
    mark(key);
    YAML::Node resolved_child(YAML::NodeType::Map);
    resolved_[std::string(key)] = resolved_child;
    return CaseNode(doc_, YAML::Node(YAML::NodeType::Map), resolved_child, child_path(key));
  }
  return required_section(key);
}

std::vector<CaseNode> CaseNode::section_list(std::string_view key, bool required) {
  mark(key);
  std::vector<CaseNode> sections;
  auto node = lookup(key);
  if (!node.IsDefined() || node.IsNull()) {
    if (required) problem(key, fmt::format("missing required key '{}': expected a list of mappings", key));
    return sections;
  }
  if (!node.IsSequence()) {
    problem(key, fmt::format("wrong type: expected a list of mappings, found {}", describe_found(node)));
    return sections;
  }
  YAML::Node resolved_list(YAML::NodeType::Sequence);
  resolved_[std::string(key)] = resolved_list;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const auto item = node[i];
    const std::string item_path = fmt::format("{}[{}]", child_path(key), i);
    YAML::Node resolved_item(YAML::NodeType::Map);
    resolved_list.push_back(resolved_item);
    YAML::Node resolved_ref = resolved_list[resolved_list.size() - 1];
    if (!item.IsMap()) {
      doc_->add_problem(
          item.Mark(), item_path,
          fmt::format("wrong type: expected a mapping of keys, found {}", describe_found(item)));
      continue;
    }
    sections.push_back(CaseNode(doc_, item, resolved_ref, item_path));
  }
  return sections;
}

YAML::Node CaseNode::raw(std::string_view key) {
  mark(key);
  auto node = lookup(key);
  if (node.IsDefined()) resolved_[std::string(key)] = YAML::Clone(node);
  return node;
}

void CaseNode::finish() {
  if (!source_.IsMap()) return;
  for (auto it = source_.begin(); it != source_.end(); ++it) {
    const std::string key = it->first.Scalar();
    if (std::find(known_keys_->begin(), known_keys_->end(), key) != known_keys_->end()) continue;
    std::string message = fmt::format("unknown key '{}'", key);
    if (auto suggestion = did_you_mean(key, *known_keys_)) {
      message += fmt::format("; did you mean '{}'?", *suggestion);
    } else if (!known_keys_->empty()) {
      std::vector<std::string> sorted = *known_keys_;
      std::sort(sorted.begin(), sorted.end());
      message += fmt::format(" (known keys here: {})", join_options(sorted));
    }
    doc_->add_problem(it->first.Mark(), child_path(key), message);
  }
}

}  // namespace hydroflex::io
