#include "hydroflex/sweep/sweep_plan.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <optional>
#include <set>
#include <utility>
#include <variant>

#include "hydroflex/cases/case_kind.hpp"
#include "hydroflex/core/error.hpp"
#include "hydroflex/core/input_file.hpp"
#include "hydroflex/io/case_reader.hpp"

namespace hydroflex::sweep {

namespace fs = std::filesystem;

namespace {

Reduction reduction_from_name(const std::string& name) {
  if (name == "min") return Reduction::min;
  if (name == "max_abs") return Reduction::max_abs;
  if (name == "last") return Reduction::last;
  if (name == "mean") return Reduction::mean;
  return Reduction::max;
}

/// One step of a key path: a mapping key or a list index (`sections[2].x` → sections, 2, x).
using KeyStep = std::variant<std::string, std::size_t>;

/// Splits a key path in the notation of the problems' key paths (`a.b[2].c`); nullopt when malformed.
std::optional<std::vector<KeyStep>> parse_key_path(const std::string& path) {
  std::vector<KeyStep> steps;
  std::size_t i = 0;
  while (i < path.size()) {
    const std::size_t end = path.find_first_of(".[", i);
    const std::string name = path.substr(i, end == std::string::npos ? std::string::npos : end - i);
    if (name.empty()) return std::nullopt;
    steps.emplace_back(name);
    i = end == std::string::npos ? path.size() : end;
    while (i < path.size() && path[i] == '[') {
      const std::size_t close = path.find(']', i);
      if (close == std::string::npos) return std::nullopt;
      std::size_t index = 0;
      const char* first = path.data() + i + 1;
      const char* last = path.data() + close;
      const auto [ptr, ec] = std::from_chars(first, last, index);
      if (ec != std::errc() || ptr != last || first == last) return std::nullopt;
      steps.emplace_back(index);
      i = close + 1;
    }
    if (i < path.size()) {
      if (path[i] != '.') return std::nullopt;
      ++i;
      if (i == path.size()) return std::nullopt;
    }
  }
  if (steps.empty()) return std::nullopt;
  return steps;
}

/// The node at `steps` of `root`, or an undefined node.
YAML::Node find_node(const YAML::Node& root, const std::vector<KeyStep>& steps) {
  YAML::Node node = YAML::Clone(root);
  for (const auto& step : steps) {
    YAML::Node child;
    if (const auto* key = std::get_if<std::string>(&step)) {
      if (!node.IsMap() || !node[*key]) return YAML::Node(YAML::NodeType::Undefined);
      child = node[*key];
    } else {
      const std::size_t index = std::get<std::size_t>(step);
      if (!node.IsSequence() || index >= node.size()) return YAML::Node(YAML::NodeType::Undefined);
      child = node[index];
    }
    node.reset(child);
  }
  return node;
}

/// Sets `value` at `steps` of `root`, creating the mappings on the way that the source leaves to
/// their defaults (the key exists in the resolved tree, so the path is one the kind reads).
void set_node(const YAML::Node& root, const std::vector<KeyStep>& steps, const YAML::Node& value) {
  YAML::Node node = root;  // a handle: edits reach the tree
  for (std::size_t s = 0; s + 1 < steps.size(); ++s) {
    YAML::Node child;
    if (const auto* key = std::get_if<std::string>(&steps[s])) {
      if (!node[*key] || !(node[*key].IsMap() || node[*key].IsSequence()))
        node[*key] = YAML::Node(YAML::NodeType::Map);
      child = node[*key];
    } else {
      child = node[std::get<std::size_t>(steps[s])];
    }
    node.reset(child);
  }
  if (const auto* key = std::get_if<std::string>(&steps.back())) {
    node[*key] = YAML::Clone(value);
  } else {
    node[std::get<std::size_t>(steps.back())] = YAML::Clone(value);
  }
}

/// Every key path of a tree (mappings and leaves), for the did-you-mean of an unknown parameter.
void collect_key_paths(const YAML::Node& node, const std::string& prefix, std::vector<std::string>& out) {
  if (node.IsMap()) {
    for (auto it = node.begin(); it != node.end(); ++it) {
      const std::string path = prefix.empty() ? it->first.Scalar() : prefix + "." + it->first.Scalar();
      out.push_back(path);
      collect_key_paths(it->second, path, out);
    }
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      const std::string path = fmt::format("{}[{}]", prefix, i);
      out.push_back(path);
      collect_key_paths(node[i], path, out);
    }
  }
}

/// One line of YAML text for a value (a scalar as written, a list or mapping in flow style).
std::string yaml_text(const YAML::Node& value) {
  if (value.IsScalar()) return value.Scalar();
  YAML::Emitter out;
  out << YAML::Flow << value;
  return out.c_str();
}

/// Replaces every relative path in the tree that names one of `files` (relative to `base`) by the
/// absolute path, so the case file reads the same files from its own folder.
void absolutise_paths(YAML::Node node, const fs::path& base, const std::set<fs::path>& files) {
  if (node.IsMap()) {
    for (auto it = node.begin(); it != node.end(); ++it) absolutise_paths(it->second, base, files);
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) absolutise_paths(node[i], base, files);
  } else if (node.IsScalar() && !node.Scalar().empty()) {
    const fs::path given(node.Scalar());
    if (given.is_relative() && files.contains((base / given).lexically_normal()))
      node = (base / given).lexically_normal().string();
  }
}

/// A scalar parameter value naming an existing file relative to the base case's folder: that file.
std::optional<fs::path> value_as_file(const YAML::Node& value, const fs::path& base) {
  if (!value.IsScalar() || value.Scalar().empty()) return std::nullopt;
  const fs::path given(value.Scalar());
  if (!given.is_relative()) return std::nullopt;
  std::error_code ec;
  const fs::path candidate = (base / given).lexically_normal();
  if (!fs::is_regular_file(candidate, ec)) return std::nullopt;
  return candidate;
}

struct ParameterSource {
  Parameter parameter;
  std::vector<KeyStep> steps;
  std::vector<YAML::Node> nodes;
};

/// The combinations of value indices: product (the first parameter varies slowest) or zip.
std::vector<std::vector<std::size_t>> combinations(Mode mode,
                                                   const std::vector<ParameterSource>& parameters) {
  std::vector<std::vector<std::size_t>> out;
  if (parameters.empty()) return out;
  if (mode == Mode::zip) {
    for (std::size_t i = 0; i < parameters.front().nodes.size(); ++i) out.emplace_back(parameters.size(), i);
    return out;
  }
  std::vector<std::size_t> index(parameters.size(), 0);
  while (true) {
    out.push_back(index);
    std::size_t p = parameters.size();
    while (p > 0) {
      --p;
      if (++index[p] < parameters[p].nodes.size()) break;
      index[p] = 0;
      if (p == 0) return out;
    }
  }
}

}  // namespace

std::string_view reduction_name(Reduction reduction) {
  switch (reduction) {
    case Reduction::max:
      return "max";
    case Reduction::min:
      return "min";
    case Reduction::max_abs:
      return "max_abs";
    case Reduction::last:
      return "last";
    case Reduction::mean:
      return "mean";
  }
  return "max";
}

double reduce(Reduction reduction, const std::vector<double>& values) {
  double result = std::numeric_limits<double>::quiet_NaN();
  double sum = 0.0;
  std::size_t count = 0;
  for (const double v : values) {
    if (std::isnan(v)) continue;
    switch (reduction) {
      case Reduction::max:
        result = count == 0 ? v : std::max(result, v);
        break;
      case Reduction::min:
        result = count == 0 ? v : std::min(result, v);
        break;
      case Reduction::max_abs:
        result = count == 0 ? std::abs(v) : std::max(result, std::abs(v));
        break;
      case Reduction::last:
        result = v;
        break;
      case Reduction::mean:
        sum += v;
        break;
    }
    ++count;
  }
  if (reduction == Reduction::mean && count > 0) result = sum / static_cast<double>(count);
  return result;
}

std::string SummaryColumn::name() const { return variable + "_" + std::string(reduction_name(reduction)); }

SweepPlan load_sweep(const fs::path& sweep_file, const ExpandOptions& options) {
  const std::string text = core::read_input_file(sweep_file, "sweep file", core::case_file_limits());
  return parse_sweep(text, sweep_file.string(), fs::absolute(sweep_file).parent_path(), options);
}

SweepPlan parse_sweep(const std::string& text, const std::string& display_name, const fs::path& directory,
                      const ExpandOptions& options) {
  SweepPlan plan;
  plan.sweep_file = display_name;
  plan.sweep_text = text;
  auto doc = io::CaseDocument::parse(text, display_name, directory);
  auto root = doc.root();
  plan.base_file = root.required_file("base");
  plan.mode = root.choice("mode", {"product", "zip"}, "product") == "zip" ? Mode::zip : Mode::product;
  for (auto& column : root.section_list("summary")) {
    SummaryColumn c;
    c.variable = column.required_text("variable");
    c.reduction =
        reduction_from_name(column.required_choice("reduction", {"max", "min", "max_abs", "last", "mean"}));
    column.finish();
    plan.summary.push_back(std::move(c));
  }
  std::vector<ParameterSource> parameters;
  const YAML::Node raw = root.raw("parameters");
  if (!raw.IsDefined() || raw.IsNull()) {
    root.problem("parameters",
                 "missing required key 'parameters': expected a mapping of base-case keys "
                 "(dotted paths, e.g. waves.height) to lists of values");
  } else if (!raw.IsMap() || raw.size() == 0) {
    root.problem("parameters",
                 "expected a mapping of base-case keys (dotted paths, e.g. waves.height) to "
                 "lists of values, found " +
                     std::string(raw.IsMap() ? "an empty mapping" : "another type"));
  } else {
    for (auto it = raw.begin(); it != raw.end(); ++it) {
      ParameterSource p;
      p.parameter.key = it->first.Scalar();
      const std::string path = "parameters." + p.parameter.key;
      const auto steps = parse_key_path(p.parameter.key);
      if (!steps) {
        doc.add_problem(
            it->first.Mark(), path,
            "expected a key path of the base case such as waves.height or sections[0].x, found '" +
                p.parameter.key + "'");
        continue;
      }
      p.steps = *steps;
      if (!it->second.IsSequence() || it->second.size() == 0) {
        doc.add_problem(it->second.Mark(), path,
                        "expected a non-empty list of values (e.g. [1.0, 2.0]), found " +
                            std::string(it->second.IsSequence() ? "an empty list" : "a single value"));
        continue;
      }
      for (std::size_t i = 0; i < it->second.size(); ++i) {
        p.nodes.push_back(it->second[i]);
        p.parameter.values.push_back(yaml_text(it->second[i]));
      }
      parameters.push_back(std::move(p));
    }
  }
  if (plan.mode == Mode::zip && parameters.size() > 1) {
    std::vector<std::string> lengths;
    lengths.reserve(parameters.size());
    for (const auto& p : parameters)
      lengths.push_back(fmt::format("{}: {}", p.parameter.key, p.nodes.size()));
    const bool equal = std::all_of(parameters.begin(), parameters.end(), [&](const ParameterSource& p) {
      return p.nodes.size() == parameters.front().nodes.size();
    });
    if (!equal) {
      root.problem("mode", fmt::format("mode zip: expected lists of equal length, found {}",
                                       fmt::join(lengths, ", ")));
    }
  }
  double count = parameters.empty() ? 0.0 : 1.0;
  for (const auto& p : parameters) {
    count = plan.mode == Mode::zip ? static_cast<double>(p.nodes.size())
                                   : count * static_cast<double>(p.nodes.size());
  }
  if (count > static_cast<double>(kMaxSweepCases)) {
    root.problem("parameters", fmt::format("expected at most {} cases, found {:.0f}", kMaxSweepCases, count));
  }
  root.finish();
  doc.throw_if_problems();

  // The base case, validated as `hydroflex check` validates it: its problems are the sweep's.
  auto base = io::CaseDocument::load(plan.base_file);
  (void)cases::prepare_case(base);
  const YAML::Node resolved = YAML::Load(base.resolved_text());
  std::vector<std::string> known;
  collect_key_paths(resolved, "", known);
  for (auto it = raw.begin(); it != raw.end(); ++it) {
    const std::string key = it->first.Scalar();
    const auto steps = parse_key_path(key);
    if (steps && !find_node(resolved, *steps).IsDefined()) {
      std::string message =
          fmt::format("sweep parameter '{}' is not a key of the base case {}", key, plan.base_file.string());
      // Suggest a key of the same mapping first (`section.deadrise` → `section.deadrise_deg`).
      const std::size_t dot = key.rfind('.');
      const std::string parent = dot == std::string::npos ? "" : key.substr(0, dot + 1);
      std::vector<std::string> siblings;
      for (const auto& path : known) {
        if (path.starts_with(parent) && path.find('.', parent.size()) == std::string::npos)
          siblings.push_back(path);
      }
      auto suggestion = io::did_you_mean(key, siblings);
      if (!suggestion) suggestion = io::did_you_mean(key, known);
      if (suggestion) message += fmt::format("; did you mean '{}'?", *suggestion);
      doc.add_problem(it->first.Mark(), "parameters." + key, message);
    }
  }
  doc.throw_if_problems();

  for (const auto& p : parameters) plan.parameters.push_back(p.parameter);
  const fs::path base_dir = plan.base_file.parent_path();
  const auto& referenced = base.referenced_files();
  const std::set<fs::path> base_files(referenced.begin(), referenced.end());
  const auto combos = combinations(plan.mode, parameters);
  const int width = std::max(3, static_cast<int>(fmt::format("{}", combos.size() - 1).size()));
  for (std::size_t c = 0; c < combos.size(); ++c) {
    ExpandedCase expanded;
    expanded.id = fmt::format("case_{:0{}}", c, width);
    YAML::Node tree = YAML::Load(base.source_text());
    absolutise_paths(tree, base_dir, base_files);
    std::vector<std::string> assignments;
    for (std::size_t p = 0; p < parameters.size(); ++p) {
      YAML::Node value = YAML::Clone(parameters[p].nodes[combos[c][p]]);
      if (const auto file = value_as_file(value, base_dir)) value = file->string();
      set_node(tree, parameters[p].steps, value);
      expanded.values.push_back(parameters[p].parameter.values[combos[c][p]]);
      assignments.push_back(parameters[p].parameter.key + " = " + expanded.values.back());
    }
    // The base's own cache folders, relative to the base: absolute in the case texts.
    for (YAML::Node owner : {tree, tree["slamming"]}) {
      if (!owner.IsMap() || !owner["cache_directory"] || !owner["cache_directory"].IsScalar()) continue;
      const fs::path given(owner["cache_directory"].Scalar());
      if (!given.empty() && given.is_relative())
        owner["cache_directory"] = (base_dir / given).lexically_normal().string();
    }
    // Hull cases of the Rankine flow (the kinds that read `cache_directory`).
    const std::string kind = tree["case"] && tree["case"].IsScalar() ? tree["case"].Scalar() : "";
    const bool flow_case = tree["hull"] && (kind == "radiation" || kind == "diffraction" ||
                                            kind == "motions" || kind == "hydroelastic");
    if (!options.flow_cache_directory.empty() && flow_case && !tree["cache_directory"]) {
      tree["cache_directory"] = fs::absolute(options.flow_cache_directory).lexically_normal().string();
    }
    if (!options.cache_directory.empty() && tree["slamming"] && tree["slamming"].IsMap() &&
        !tree["slamming"]["cache_directory"]) {
      tree["slamming"]["cache_directory"] = fs::absolute(options.cache_directory).lexically_normal().string();
    }
    YAML::Emitter out;
    out << tree;
    expanded.text = fmt::format("# {} of the sweep {} (base {}): {}\n{}\n", expanded.id, display_name,
                                plan.base_file.string(), fmt::join(assignments, ", "), out.c_str());
    plan.cases.push_back(std::move(expanded));
  }
  return plan;
}

}  // namespace hydroflex::sweep
