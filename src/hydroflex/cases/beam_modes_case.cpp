#include "hydroflex/cases/beam_modes_case.hpp"

#include <fmt/format.h>

#include <chrono>
#include <fstream>

#include "hydroflex/cases/beam_input.hpp"
#include "hydroflex/core/error.hpp"
#include "hydroflex/io/results_writer.hpp"
#include "hydroflex/structure/dry_modes.hpp"

namespace hydroflex::cases {
namespace {

class BeamModesRun final : public PreparedRun {
 public:
  BeamModesRun(BeamInput input, std::size_t count, std::string case_file, std::string case_text)
      : input_(std::move(input)),
        count_(count),
        case_file_(std::move(case_file)),
        case_text_(std::move(case_text)) {}

  core::RunSummary run(const RunContext& context) override {
    const auto start = std::chrono::steady_clock::now();
    const structure::TimoshenkoBeam beam = build_beam(input_);
    const structure::DryModes modes = structure::compute_dry_modes(beam, count_);
    const structure::RayleighCoefficients damping = beam_damping(input_);

    io::ResultsWriter writer(context.output_directory, {"beam_modes", case_file_, case_text_,
                                                        "dry modes of a hull-girder beam", input_files()});
    const std::size_t num_modes = modes.size();
    const std::size_t num_nodes = beam.num_nodes();
    writer.add_dimension("mode", num_modes);
    writer.add_labels("mode", modes.kinds);
    writer.add_string_variable({"mode_kind",
                                {"mode"},
                                "",
                                "kind of the dry mode: rigid_<dof> or <family>_<n>node (docs/user/beam.md)"},
                               modes.kinds);
    writer.add_dimension("node", num_nodes);
    writer.add_dimension("dof", structure::kDofsPerNode);
    std::vector<std::string> dofs;
    for (int d = 0; d < structure::kDofsPerNode; ++d) {
      dofs.emplace_back(structure::dof_name(static_cast<structure::BeamDof>(d)));
    }
    writer.add_labels("dof", dofs);
    writer.add_dimension("family", structure::kNumModeFamilies);
    writer.add_labels("family", {"axial", "vertical_bending", "horizontal_bending", "torsion"});
    const core::VectorX hz = modes.frequencies_hz();
    writer.add_variable({"natural_frequency", {"mode"}, "Hz", "natural frequency of the dry mode"},
                        std::vector<double>(hz.data(), hz.data() + hz.size()));
    std::vector<double> shapes;
    shapes.reserve(num_modes * num_nodes * structure::kDofsPerNode);
    for (std::size_t j = 0; j < num_modes; ++j) {
      const core::VectorX nodal = beam.to_nodal(modes.shapes.col(static_cast<Eigen::Index>(j)));
      shapes.insert(shapes.end(), nodal.data(), nodal.data() + nodal.size());
    }
    writer.add_variable({"mode_shape",
                         {"mode", "node", "dof"},
                         "1",
                         "mass-normalised mode shape (m or rad per unit modal amplitude x sqrt(kg))"},
                        std::move(shapes));
    writer.add_variable({"node_x", {"node"}, "m", "x of the beam nodes"}, beam.node_x());
    std::vector<double> energy;
    for (std::size_t j = 0; j < num_modes; ++j) {
      for (int f = 0; f < structure::kNumModeFamilies; ++f) {
        energy.push_back(modes.energy_fractions(static_cast<Eigen::Index>(j), f));
      }
    }
    writer.add_variable(
        {"mode_energy_fraction", {"mode", "family"}, "1", "share of the strain energy per family"},
        std::move(energy));
    writer.add_number_attribute("vertical_stiffness_scale", input_.definition.vertical_stiffness_scale);
    writer.add_number_attribute("rayleigh_mass_coefficient_per_s", damping.mass);
    writer.add_number_attribute("rayleigh_stiffness_coefficient_s", damping.stiffness);
    writer.add_number_attribute("total_mass_kg", beam.total_mass());
    {
      std::ofstream csv(context.output_directory / "modes.csv");
      csv << "mode,kind,frequency_hz\n";
      for (std::size_t j = 0; j < num_modes; ++j) {
        csv << j + 1 << ',' << modes.kinds[j] << ','
            << fmt::format("{:.10g}", hz(static_cast<Eigen::Index>(j))) << '\n';
      }
    }
    core::RunSummary summary;
    summary.case_kind = "beam_modes";
    summary.steps = 1;
    summary.notes.push_back(input_.description);
    summary.notes.push_back(fmt::format("{} nodes, {} free DOFs, total mass {:.6g} kg", num_nodes,
                                        beam.num_dofs(), beam.total_mass()));
    const int two_node = modes.first_of_kind("vertical_bending");
    if (two_node >= 0) {
      summary.notes.push_back(fmt::format("lowest vertical bending ({}) {:.6g} Hz",
                                          modes.kinds[static_cast<std::size_t>(two_node)], hz(two_node)));
    }
    if (input_.target_two_node_frequency_hz) {
      summary.notes.push_back(fmt::format("vertical stiffness scaled by {:.6g} to hit {:.6g} Hz",
                                          input_.definition.vertical_stiffness_scale,
                                          *input_.target_two_node_frequency_hz));
    }
    if (input_.damping) {
      summary.notes.push_back(fmt::format("Rayleigh damping alpha = {:.6g} 1/s, beta = {:.6g} s",
                                          damping.mass, damping.stiffness));
    }
    std::string list;
    for (std::size_t j = 0; j < num_modes; ++j) {
      list +=
          fmt::format("{}{} {:.5g} Hz", j == 0 ? "" : "; ", modes.kinds[j], hz(static_cast<Eigen::Index>(j)));
    }
    summary.notes.push_back("modes: " + list);
    return finish_run(writer, std::move(summary), start, false);
  }

 private:
  BeamInput input_;
  std::size_t count_;
  std::string case_file_;
  std::string case_text_;
};

}  // namespace

std::unique_ptr<PreparedRun> prepare_beam_modes(io::CaseDocument& doc, io::CaseNode root) {
  BeamInput input = read_beam_input(doc, root.required_section("beam"));
  auto modes = root.section("modes");
  const auto count = modes.integer("count", 10, 1, 100000);
  modes.finish();
  if (doc.ok() && count > input.definition.elements) {
    modes.problem("count",
                  fmt::format("{} modes asked for, but the beam has only {} elements: use at least as "
                              "many elements as modes",
                              count, input.definition.elements));
  }
  if (!doc.ok()) return nullptr;
  return std::make_unique<BeamModesRun>(std::move(input), static_cast<std::size_t>(count), doc.display_name(),
                                        doc.resolved_text());
}

}  // namespace hydroflex::cases
