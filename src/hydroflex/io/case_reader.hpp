/// @file
/// Reading case files (YAML) with validation that collects **every** problem before failing.
///
/// A case kind reads its keys through CaseNode accessors. Each accessor
///  - checks type and range and records a problem (file, line, column, key path, expected, found)
///    instead of throwing, returning a harmless placeholder so reading can go on;
///  - writes the value it resolved (default included) into the resolved tree, which
///    `hydroflex check` prints and results.nc stores.
/// `CaseNode::finish()` reports the keys nobody read as unknown, with a did-you-mean suggestion.
/// Paths in a case file are relative to the file. Degrees appear only in keys ending `_deg`;
/// `angle_deg()` returns radians.
///
/// Typical use (in a case kind's parse function):
/// @code
///   auto section = doc.root().required_section("section");
///   const double beta = section.required_angle_deg("deadrise_deg", NumberRange::open(0.0, 90.0));
///   section.finish();
///   doc.throw_if_problems();   // or let the framework do it
/// @endcode
#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <initializer_list>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "hydroflex/core/constants.hpp"
#include "hydroflex/core/error.hpp"

namespace hydroflex::io {

/// Allowed interval of a number, with open or closed ends; describes itself for messages.
struct NumberRange {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;
  bool max_open = false;

  static NumberRange any() { return {}; }
  static NumberRange positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
  static NumberRange non_negative() { return {0.0, std::numeric_limits<double>::infinity(), false, false}; }
  static NumberRange open(double lo, double hi) { return {lo, hi, true, true}; }
  static NumberRange closed(double lo, double hi) { return {lo, hi, false, false}; }
  static NumberRange at_least(double lo) {
    return {lo, std::numeric_limits<double>::infinity(), false, false};
  }
  static NumberRange greater_than(double lo) {
    return {lo, std::numeric_limits<double>::infinity(), true, false};
  }

  [[nodiscard]] bool contains(double value) const;
  /// "a number > 0", "a number in (0, 90)", "a number in [0, 1]", "a number".
  [[nodiscard]] std::string describe() const;
};

class CaseDocument;

/// A mapping in the case file at a key path (e.g. "motion"), with validating accessors.
/// Cheap to copy; refers to its CaseDocument, which must outlive it.
class CaseNode {
 public:
  /// Key path of this mapping ("" for the top level).
  [[nodiscard]] const std::string& path() const { return path_; }
  /// Key path of a child: "motion.velocity".
  [[nodiscard]] std::string child_path(std::string_view key) const;
  [[nodiscard]] bool has(std::string_view key) const;
  /// Mark a key as known without reading it (e.g. read by another part of the program).
  void accept(std::string_view key);
  /// 1-based line and column of this mapping in the file (0 when built in memory).
  [[nodiscard]] int line() const;
  [[nodiscard]] int column() const;

  // Numbers. A missing required key, a wrong type or a value out of range is recorded as a
  // problem and NaN (or the default) is returned.
  double required_number(std::string_view key, NumberRange range = {}, std::string_view units = "");
  double number(std::string_view key, double default_value, NumberRange range = {},
                std::string_view units = "");
  std::optional<double> optional_number(std::string_view key, NumberRange range = {},
                                        std::string_view units = "");
  /// Keys ending `_deg`: the file holds degrees, the range is in degrees, the result is radians.
  double required_angle_deg(std::string_view key, NumberRange range_deg = {});
  double angle_deg(std::string_view key, double default_deg, NumberRange range_deg = {});
  long long required_integer(std::string_view key, long long min = std::numeric_limits<long long>::min(),
                             long long max = std::numeric_limits<long long>::max());
  long long integer(std::string_view key, long long default_value,
                    long long min = std::numeric_limits<long long>::min(),
                    long long max = std::numeric_limits<long long>::max());
  bool boolean(std::string_view key, bool default_value);
  /// A list of numbers, each checked against the range; `min_size` items at least.
  std::vector<double> number_list(std::string_view key, NumberRange range = {}, std::size_t min_size = 0,
                                  bool required = false);
  /// As number_list with at least one item; an absent key gives `default_values`, which are
  /// written into the resolved tree (so `check` and case.resolved.yaml show them).
  std::vector<double> number_list_with_default(std::string_view key,
                                               const std::vector<double>& default_values,
                                               NumberRange range = {});

  // Text.
  std::string required_text(std::string_view key);
  std::string text(std::string_view key, std::string_view default_value);
  /// One of `options`; anything else is a problem naming the options (with a did-you-mean).
  std::string required_choice(std::string_view key, std::initializer_list<std::string_view> options);
  std::string choice(std::string_view key, std::initializer_list<std::string_view> options,
                     std::string_view default_value);
  /// As required_choice, with the options known only at run time.
  std::string required_choice(std::string_view key, const std::vector<std::string>& options);
  std::vector<std::string> text_list(std::string_view key, bool required = false);

  /// A path relative to the case file, which must exist and be readable; returns the absolute path
  /// (empty when missing or unreadable, with a problem recorded).
  std::filesystem::path required_file(std::string_view key);
  std::optional<std::filesystem::path> optional_file(std::string_view key);
  /// An output path relative to the case file (not checked).
  std::filesystem::path path_value(std::string_view key, std::string_view default_value);

  // Nested mappings.
  CaseNode required_section(std::string_view key);
  std::optional<CaseNode> optional_section(std::string_view key);
  /// A mapping that may be absent: an empty one is created, so defaults land in the resolved tree.
  CaseNode section(std::string_view key);
  /// A list of mappings (e.g. `sensors: [{name: P1, girth: 0.1}, …]`).
  std::vector<CaseNode> section_list(std::string_view key, bool required = false);

  /// The raw YAML of a key (for kinds that read tables themselves); marks the key as known.
  [[nodiscard]] YAML::Node raw(std::string_view key);

  /// Record a problem at a key of this mapping (line of the key, or of the mapping when absent).
  void problem(std::string_view key, const std::string& message);
  /// Record a problem about this whole mapping.
  void problem_here(const std::string& message);

  /// Report every key present in the file that was not read as unknown (did-you-mean included).
  void finish();

 private:
  friend class CaseDocument;
  CaseNode(CaseDocument* doc, const YAML::Node& source, const YAML::Node& resolved, std::string path);
  YAML::Node lookup(std::string_view key);
  void mark(std::string_view key);
  std::optional<double> read_number(std::string_view key, NumberRange range, std::string_view units,
                                    bool required);
  std::string read_choice(std::string_view key, const std::vector<std::string>& options,
                          const std::string* default_value);
  void resolve(std::string_view key, const std::string& value);

  CaseDocument* doc_;
  YAML::Node source_;
  YAML::Node resolved_;
  std::string path_;
  std::shared_ptr<std::vector<std::string>> known_keys_;
};

/// A parsed case file, the problems found so far and the resolved tree.
class CaseDocument {
 public:
  /// Read and parse a file. Unreadable file or YAML syntax error → core::InputError (with line).
  static CaseDocument load(const std::filesystem::path& file);
  /// Parse text (tests, built-in cases). `display_name` appears in messages.
  static CaseDocument parse(const std::string& text, std::string display_name,
                            std::filesystem::path base_directory);

  CaseDocument(const CaseDocument&) = delete;
  CaseDocument& operator=(const CaseDocument&) = delete;
  CaseDocument(CaseDocument&&) noexcept = default;
  CaseDocument& operator=(CaseDocument&&) noexcept = default;
  ~CaseDocument() = default;

  /// The top-level mapping.
  CaseNode root();
  [[nodiscard]] const std::string& display_name() const { return display_name_; }
  [[nodiscard]] const std::filesystem::path& base_directory() const { return base_directory_; }
  /// The original text of the file.
  [[nodiscard]] const std::string& source_text() const { return source_text_; }

  void add_problem(const YAML::Mark& mark, std::string key_path, std::string message);
  [[nodiscard]] const std::vector<core::InputProblem>& problems() const { return problems_; }
  [[nodiscard]] bool ok() const { return problems_.empty(); }
  /// Throw core::InputError holding every problem recorded, if any.
  void throw_if_problems() const;
  /// The resolved case (every default filled in) as YAML text.
  [[nodiscard]] std::string resolved_text() const;
  /// Every file a key referred to (CaseNode::required_file / optional_file), in reading order:
  /// the inputs whose digests results.nc stores.
  [[nodiscard]] const std::vector<std::filesystem::path>& referenced_files() const {
    return referenced_files_;
  }
  void add_referenced_file(const std::filesystem::path& path);

 private:
  CaseDocument() = default;
  std::string display_name_;
  std::filesystem::path base_directory_;
  std::string source_text_;
  YAML::Node source_;
  YAML::Node resolved_;
  std::vector<core::InputProblem> problems_;
  std::vector<std::filesystem::path> referenced_files_;
};

/// A resolved case text with the values at dotted key paths replaced (each value is YAML: a number,
/// or a flow list "[1, 2]"): defaults a kind computes only when it runs.
[[nodiscard]] std::string with_resolved_values(
    const std::string& resolved_text, const std::vector<std::pair<std::string, std::string>>& values);

/// The closest of `candidates` to `word` by edit distance, if close enough to suggest.
std::optional<std::string> did_you_mean(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace hydroflex::io
