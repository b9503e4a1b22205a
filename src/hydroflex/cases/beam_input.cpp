#include "hydroflex/cases/beam_input.hpp"

#include <fmt/format.h>

#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

#include "hydroflex/core/error.hpp"
#include "hydroflex/core/input_file.hpp"

namespace hydroflex::cases {
namespace {

using io::NumberRange;
using structure::SectionProperties;

/// Stiffness and mass keys of a section row (> 0 when given).
struct PositiveKey {
  const char* key;
  const char* units;
  double SectionProperties::*member;
};
constexpr PositiveKey kPositiveKeys[] = {
    {"axial_stiffness", "N", &SectionProperties::axial_stiffness},
    {"bending_stiffness_vertical", "N m2", &SectionProperties::bending_stiffness_vertical},
    {"bending_stiffness_horizontal", "N m2", &SectionProperties::bending_stiffness_horizontal},
    {"shear_stiffness_vertical", "N", &SectionProperties::shear_stiffness_vertical},
    {"shear_stiffness_horizontal", "N", &SectionProperties::shear_stiffness_horizontal},
    {"torsion_stiffness", "N m2", &SectionProperties::torsion_stiffness},
    {"mass_per_length", "kg/m", &SectionProperties::mass_per_length},
};
struct OtherKey {
  const char* key;
  const char* units;
  double SectionProperties::*member;
  bool non_negative;
};
constexpr OtherKey kOtherKeys[] = {
    {"warping_stiffness", "N m4", &SectionProperties::warping_stiffness, true},
    {"rotary_inertia_vertical", "kg m", &SectionProperties::rotary_inertia_vertical, true},
    {"rotary_inertia_horizontal", "kg m", &SectionProperties::rotary_inertia_horizontal, true},
    {"polar_inertia", "kg m", &SectionProperties::polar_inertia, true},
    {"neutral_axis_z", "m", &SectionProperties::neutral_axis_z, false},
    {"shear_centre_z", "m", &SectionProperties::shear_centre_z, false},
    {"mass_centre_z", "m", &SectionProperties::mass_centre_z, false},
};

structure::EndCondition end_from(const std::string& name) {
  return structure::end_condition_from_name(name).value_or(structure::EndCondition::free);
}

/// Point masses from a CSV with named columns (the ISSC 2021 segment table's names).
void read_point_mass_file(io::CaseNode beam, const std::filesystem::path& path, BeamInput& input) {
  std::istringstream in;
  try {
    in.str(core::read_input_file(path, "point-mass table"));  // regular files only, size-limited
  } catch (const core::InputError& e) {
    beam.problem("point_masses_file", e.problems().front().to_string());
    return;
  }
  std::string line;
  int number = 0;
  std::vector<std::string> header;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) header.push_back(cell);
    break;
  }
  std::map<std::string, std::size_t> column;
  for (std::size_t i = 0; i < header.size(); ++i) column[header[i]] = i;
  for (const char* required : {"mass_kg", "x_cog_m", "z_cog_m"}) {
    if (!column.contains(required)) {
      beam.problem("point_masses_file", fmt::format("{}:{}: the header has no column '{}' (expected mass_kg, "
                                                    "x_cog_m, y_cog_m, z_cog_m, Ixx, Iyy, Izz, Ixz, …)",
                                                    path.string(), number, required));
      return;
    }
  }
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    auto value = [&](const char* name, double fallback) {
      const auto it = column.find(name);
      if (it == column.end() || it->second >= cells.size() || cells[it->second].empty()) return fallback;
      try {
        std::size_t used = 0;
        const double parsed = std::stod(cells[it->second], &used);
        if (used != cells[it->second].size() || !std::isfinite(parsed)) throw std::invalid_argument("");
        return parsed;
      } catch (const std::exception&) {
        beam.problem("point_masses_file", fmt::format("{}:{}: column '{}' is not a number: '{}'",
                                                      path.string(), number, name, cells[it->second]));
        return fallback;
      }
    };
    structure::PointMass p;
    p.name = column.contains("segment") && column["segment"] < cells.size() ? cells[column["segment"]]
                                                                            : fmt::format("row {}", number);
    p.mass = value("mass_kg", 0.0);
    p.x = value("x_cog_m", 0.0);
    p.y = value("y_cog_m", 0.0);
    p.z = value("z_cog_m", 0.0);
    p.ixx = value("Ixx", 0.0);
    p.iyy = value("Iyy", 0.0);
    p.izz = value("Izz", 0.0);
    p.ixy = value("Ixy", 0.0);
    p.ixz = value("Ixz", 0.0);
    p.iyz = value("Iyz", 0.0);
    if (!(p.mass > 0.0)) {
      beam.problem("point_masses_file", fmt::format("{}:{}: mass_kg: expected a number > 0, found {}",
                                                    path.string(), number, p.mass));
    }
    input.definition.point_masses.push_back(p);
    const double joint = value("x_connection_m", std::numeric_limits<double>::quiet_NaN());
    if (!std::isnan(joint)) input.definition.required_nodes.push_back(joint);
  }
}

/// Sends the library's problems ("beam.sections[i].key") to the matching rows of the case file.
void report(io::CaseNode beam, std::vector<io::CaseNode>& rows, const core::InputError& error) {
  for (const auto& p : error.problems()) {
    std::string key = p.key_path;
    if (key.rfind("beam.", 0) == 0) key = key.substr(5);
    if (key.rfind("sections[", 0) == 0) {
      const auto close = key.find(']');
      const std::size_t i = std::stoul(key.substr(9, close - 9));
      const std::string row_key = close + 2 <= key.size() ? key.substr(close + 2) : "";
      if (i < rows.size()) {
        if (row_key.empty()) {
          rows[i].problem_here(p.message);
        } else {
          rows[i].problem(row_key, p.message);
        }
        continue;
      }
    }
    beam.problem(key.substr(0, key.find_first_of(".[")), p.message);
  }
}

}  // namespace

BeamInput read_beam_input(io::CaseDocument& doc, io::CaseNode beam) {
  (void)doc;
  BeamInput input;
  structure::BeamDefinition& d = input.definition;
  d.length = beam.required_number("length", NumberRange::positive(), "m");
  d.x_aft = beam.number("x_aft", 0.0, NumberRange::any(), "m");
  d.elements = static_cast<int>(beam.required_integer("elements", 1, 100000));
  const std::initializer_list<std::string_view> ends = {"free", "simply_supported", "clamped"};
  if (beam.has("ends") && beam.raw("ends").IsSequence()) {
    const auto names = beam.text_list("ends");
    if (names.size() != 2) {
      beam.problem("ends",
                   fmt::format("expected one end condition or a list of two [aft, fore], found {} items",
                               names.size()));
    }
    for (std::size_t i = 0; i < names.size() && i < 2; ++i) {
      if (!structure::end_condition_from_name(names[i])) {
        beam.problem("ends",
                     fmt::format("'{}' is not an end condition: expected free, simply_supported or clamped",
                                 names[i]));
      }
    }
    if (names.size() == 2) {
      d.aft_end = end_from(names[0]);
      d.fore_end = end_from(names[1]);
    }
  } else {
    d.aft_end = d.fore_end = end_from(beam.choice("ends", ends, "free"));
  }
  std::vector<io::CaseNode> rows = beam.section_list("sections", true);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    io::CaseNode& row = rows[i];
    structure::SectionRow r;
    r.x_start = row.required_number("x", NumberRange::any(), "m");
    r.x_end = row.optional_number("x_end", NumberRange::any(), "m")
                  .value_or(std::numeric_limits<double>::quiet_NaN());
    for (const PositiveKey& k : kPositiveKeys) {
      if (const auto v = row.optional_number(k.key, NumberRange::positive(), k.units))
        r.properties.*k.member = *v;
    }
    for (const OtherKey& k : kOtherKeys) {
      const auto v = row.optional_number(
          k.key, k.non_negative ? NumberRange::non_negative() : NumberRange::any(), k.units);
      if (v) r.properties.*k.member = *v;
    }
    if (!row.has("mass_per_length"))
      row.problem("mass_per_length", "missing required key 'mass_per_length' (kg/m)");
    row.finish();
    d.sections.push_back(r);
  }
  for (io::CaseNode& p : beam.section_list("point_masses")) {
    structure::PointMass m;
    m.name = p.text("name", "");
    m.x = p.required_number("x", NumberRange::any(), "m");
    m.y = p.number("y", 0.0, NumberRange::any(), "m");
    m.z = p.number("z", 0.0, NumberRange::any(), "m");
    m.mass = p.required_number("mass", NumberRange::positive(), "kg");
    m.ixx = p.number("ixx", 0.0, NumberRange::non_negative(), "kg m2");
    m.iyy = p.number("iyy", 0.0, NumberRange::non_negative(), "kg m2");
    m.izz = p.number("izz", 0.0, NumberRange::non_negative(), "kg m2");
    m.ixy = p.number("ixy", 0.0, NumberRange::any(), "kg m2");
    m.ixz = p.number("ixz", 0.0, NumberRange::any(), "kg m2");
    m.iyz = p.number("iyz", 0.0, NumberRange::any(), "kg m2");
    p.finish();
    d.point_masses.push_back(m);
  }
  if (const auto file = beam.optional_file("point_masses_file")) {
    if (!file->empty()) read_point_mass_file(beam, *file, input);
  }
  std::vector<std::string> dof_names;
  for (int i = 0; i < structure::kDofsPerNode; ++i) {
    dof_names.emplace_back(structure::dof_name(static_cast<structure::BeamDof>(i)));
  }
  for (io::CaseNode& s : beam.section_list("springs")) {
    structure::Spring spring;
    spring.x = s.required_number("x", NumberRange::any(), "m");
    const std::string dof =
        s.required_choice("dof", {"u", "v", "w", "theta_x", "theta_y", "theta_z", "warping"});
    spring.dof = structure::dof_from_name(dof).value_or(structure::BeamDof::w);
    spring.stiffness = s.required_number("stiffness", NumberRange::positive(), "N/m or N m/rad");
    s.finish();
    d.springs.push_back(spring);
  }
  const auto extra = beam.number_list("extra_nodes", NumberRange::any());
  d.required_nodes.insert(d.required_nodes.end(), extra.begin(), extra.end());
  input.target_two_node_frequency_hz =
      beam.optional_number("target_two_node_frequency", NumberRange::positive(), "Hz");
  if (auto damping = beam.optional_section("damping")) {
    BeamDampingInput b;
    b.ratio = damping->required_number("ratio", NumberRange::closed(0.0, 1.0));
    const auto f = damping->number_list("frequencies", NumberRange::positive(), 2, true);
    if (f.size() != 2) {
      damping->problem("frequencies",
                       fmt::format("expected two frequencies [f1, f2] in Hz, found {}", f.size()));
    } else {
      b.frequency_1_hz = f[0];
      b.frequency_2_hz = f[1];
    }
    damping->finish();
    input.damping = b;
  }
  beam.finish();
  input.description = fmt::format(
      "beam {} m, {} elements, ends {}/{}, {} section rows, {} point masses, {} springs", d.length,
      d.elements, structure::end_condition_name(d.aft_end), structure::end_condition_name(d.fore_end),
      d.sections.size(), d.point_masses.size(), d.springs.size());
  // The library's own checks (row order, overlaps, family consistency …), at the right rows.
  if (doc.ok()) {
    try {
      const structure::TimoshenkoBeam check(d);
    } catch (const core::InputError& error) {
      report(beam, rows, error);
    }
  }
  return input;
}

structure::TimoshenkoBeam build_beam(BeamInput& input) {
  if (input.target_two_node_frequency_hz) {
    structure::scale_vertical_stiffness_to_frequency(input.definition, *input.target_two_node_frequency_hz);
  }
  return structure::TimoshenkoBeam(input.definition);
}

structure::RayleighCoefficients beam_damping(const BeamInput& input) {
  if (!input.damping) return {};
  return structure::rayleigh_damping(input.damping->ratio, 2.0 * core::kPi * input.damping->frequency_1_hz,
                                     2.0 * core::kPi * input.damping->frequency_2_hz);
}

}  // namespace hydroflex::cases
