/// @file
/// A sweep file (`hydroflex sweep SWEEP.yaml`, docs/user/sweep.md): a base case expanded over lists
/// of parameter values into one case text per combination.
///
/// @code
///   base: ship.yaml                 # relative to the sweep file
///   mode: product                   # or zip (the i-th value of every list together)
///   parameters:
///     waves.height: [2.0, 4.0]      # dotted key paths of the base case
///     speed: [0.0, 5.0]
///   summary:
///     - {variable: vertical_bending_moment, reduction: max_abs}
/// @endcode
///
/// Every problem of the sweep file (unknown keys, a parameter that is not a key of the base case,
/// lists of unequal length in zip mode, an invalid base case) is an InputError before any case
/// runs. A parameter key must be a key of the base case once its defaults are resolved (the tree
/// `hydroflex check` prints): a key the base leaves at its default may be swept, a key the kind does
/// not know may not.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace hydroflex::sweep {

enum class Mode { product, zip };

/// How a results variable becomes one number of the summary table: over every value of the
/// variable (all records and labels), NaN values left out.
enum class Reduction { max, min, max_abs, last, mean };

[[nodiscard]] std::string_view reduction_name(Reduction reduction);
/// The reduction of `values` (NaN when no value is a number).
[[nodiscard]] double reduce(Reduction reduction, const std::vector<double>& values);

/// A column of the summary table: `<variable>_<reduction>`.
struct SummaryColumn {
  std::string variable;
  Reduction reduction = Reduction::max;
  [[nodiscard]] std::string name() const;
};

/// One swept key and its values (each as YAML text: `2.5`, `wedge`, `[1, 2]`).
struct Parameter {
  std::string key;
  std::vector<std::string> values;
};

/// One case of the sweep.
struct ExpandedCase {
  std::string id;                   ///< folder name under DIR/cases/: case_000, case_001, …
  std::vector<std::string> values;  ///< this case's value of each parameter (YAML text)
  std::string text;                 ///< the case file: the base with the values set
};

struct SweepPlan {
  std::filesystem::path sweep_file;
  std::string sweep_text;
  std::filesystem::path base_file;  ///< absolute
  Mode mode = Mode::product;
  std::vector<Parameter> parameters;
  std::vector<SummaryColumn> summary;
  std::vector<ExpandedCase> cases;
};

struct ExpandOptions {
  /// The slamming-table cache every case shares: set as `slamming.cache_directory` in each case
  /// with a `slamming:` block that names none (empty: left as the base has it).
  std::filesystem::path cache_directory;
  /// The flow-operator cache (the LU and Dirichlet-to-Neumann matrix of each mesh,
  /// rankine/flow_operator_cache.hpp): set as the top-level `cache_directory` in each case with a
  /// `hull:` that names none (empty: left as the base has it).
  std::filesystem::path flow_cache_directory;
};

/// Most cases one sweep may expand to (a product of long lists is more likely a mistake).
inline constexpr std::size_t kMaxSweepCases = 10000;

/// Reads the sweep file and its base case, checks every parameter key against the base's resolved
/// tree and expands the cases. Relative file paths of the base (hull files, tables) become absolute
/// in the case texts, so each case file runs from any folder; a string parameter value that names
/// an existing file relative to the base case's folder does too. Throws core::InputError with every
/// problem found.
[[nodiscard]] SweepPlan load_sweep(const std::filesystem::path& sweep_file,
                                   const ExpandOptions& options = {});

/// As load_sweep, from text (`display_name` in messages; `base` relative to `directory`).
[[nodiscard]] SweepPlan parse_sweep(const std::string& text, const std::string& display_name,
                                    const std::filesystem::path& directory,
                                    const ExpandOptions& options = {});

}  // namespace hydroflex::sweep
