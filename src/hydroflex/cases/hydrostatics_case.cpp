#include "hydroflex/cases/hydrostatics_case.hpp"

#include <fmt/format.h>

#include <fstream>
#include <utility>

#include "hydroflex/core/error.hpp"
#include "hydroflex/core/log.hpp"
#include "hydroflex/io/results_writer.hpp"

namespace hydroflex::cases {

namespace {

class HydrostaticsRun final : public PreparedRun {
 public:
  HydrostaticsRun(geometry::HullInput hull, FloatingCondition condition, geometry::HydrostaticsInput water,
                  std::string case_text)
      : hull_(std::move(hull)),
        condition_(std::move(condition)),
        water_(water),
        case_text_(std::move(case_text)) {}

  void check_inputs() const override { (void)float_hull(hull_, condition_, water_); }

  core::RunSummary run(const RunContext& context) override {
    const FloatingHull floating = float_hull(hull_, condition_, water_);
    io::ResultsWriter writer(context.output_directory, {"hydrostatics", context.case_file, case_text_,
                                                        "hydrostatics of a hull", input_files()});
    for (const auto& entry : hydrostatics_entries(floating))
      writer.add_variable({entry.key, {}, entry.units, entry.long_name}, {entry.value});
    if (floating.equilibrium) {
      const auto& e = *floating.equilibrium;
      writer.add_variable({"equilibrium_draft", {}, "m", "equilibrium draft above base_z at reference_x"},
                          {e.placement.draft});
      writer.add_variable({"equilibrium_trim", {}, "rad", "equilibrium trim (bow down positive)"},
                          {e.placement.trim});
    }
    const auto path = context.output_directory / "hydrostatics.json";
    std::ofstream out(path);
    out << hydrostatics_json(floating);
    if (!out) throw core::InputError(path.string(), 0, "", "cannot write the hydrostatics report");
    core::RunSummary summary;
    summary.case_kind = "hydrostatics";
    summary.steps = floating.equilibrium ? static_cast<std::size_t>(floating.equilibrium->iterations) : 1;
    const auto& h = floating.hydrostatics;
    summary.notes.push_back(
        fmt::format("displaced volume {:.6g} m3, displacement {:.6g} kg, wetted area {:.6g} m2",
                    h.displaced_volume, h.displacement_mass, h.wetted_area));
    if (floating.equilibrium) {
      const auto& e = *floating.equilibrium;
      summary.notes.push_back(fmt::format(
          "equilibrium: draft {:.6g} m, trim {:.4g} deg, {} Newton iterations, {}", e.placement.draft,
          core::rad_to_deg(e.placement.trim), e.iterations, e.converged ? "converged" : "NOT converged"));
      if (!e.converged) summary.termination = "equilibrium not converged";
    }
    summary.notes.push_back("report: " + path.string());
    writer.finish(summary);
    return summary;
  }

 private:
  geometry::HullInput hull_;
  FloatingCondition condition_;
  geometry::HydrostaticsInput water_;
  std::string case_text_;
};

std::string number(double value) { return fmt::format("{:.12g}", value); }

}  // namespace

std::vector<ReportEntry> hydrostatics_entries(const FloatingHull& floating) {
  const auto& h = floating.hydrostatics;
  const geometry::Vec3 cb = floating.to_file_frame(h.centre_of_buoyancy);
  const geometry::Vec3 cf = floating.to_file_frame(geometry::Vec3(h.lcf, 0.0, 0.0));
  std::vector<ReportEntry> e{{"displaced_volume", h.displaced_volume, "m3", "displaced volume"},
                             {"displacement_mass", h.displacement_mass, "kg", "displacement mass"},
                             {"wetted_area", h.wetted_area, "m2", "wetted area"},
                             {"waterplane_area", h.waterplane_area, "m2", "waterplane area"},
                             {"lcb", cb.x(), "m", "longitudinal centre of buoyancy (hull file frame)"},
                             {"vcb", cb.z(), "m", "vertical centre of buoyancy (hull file frame)"},
                             {"lcf", cf.x(), "m", "longitudinal centre of flotation (hull file frame)"},
                             {"bm_t", h.bm_t, "m", "transverse metacentric radius"},
                             {"bm_l", h.bm_l, "m", "longitudinal metacentric radius"},
                             {"c33", h.c33, "N m-1", "heave restoring coefficient"},
                             {"c35", h.c35, "N", "heave-pitch restoring coefficient"},
                             {"c55", h.c55, "N m", "pitch restoring coefficient"}};
  if (h.gm_t) {
    e.push_back({"gm_t", *h.gm_t, "m", "transverse metacentric height"});
    e.push_back({"gm_l", *h.gm_l, "m", "longitudinal metacentric height"});
    e.push_back({"c44", *h.c44, "N m", "roll restoring coefficient"});
  }
  return e;
}

std::string hydrostatics_json(const FloatingHull& floating) {
  const std::vector<ReportEntry> entries = hydrostatics_entries(floating);
  const bool has_equilibrium = floating.equilibrium.has_value();
  std::string json = "{\n";
  for (std::size_t i = 0; i < entries.size(); ++i)
    json += fmt::format("  \"{}\": {}{}\n", entries[i].key, number(entries[i].value),
                        i + 1 == entries.size() && !has_equilibrium ? "" : ",");
  if (has_equilibrium) {
    const auto& e = *floating.equilibrium;
    std::string history;
    for (double r : e.residual_history) history += (history.empty() ? "" : ", ") + number(r);
    json += fmt::format(
        "  \"equilibrium\": {{\"draft\": {}, \"trim_deg\": {}, \"iterations\": {}, \"converged\": {}, "
        "\"mass_residual\": {}, \"moment_residual\": {}, \"residual_history\": [{}]}}\n",
        number(e.placement.draft), number(core::rad_to_deg(e.placement.trim)), e.iterations,
        e.converged ? "true" : "false", number(e.mass_residual), number(e.moment_residual), history);
  }
  json += "}\n";
  return json;
}

std::unique_ptr<PreparedRun> prepare_hydrostatics(io::CaseDocument& doc, io::CaseNode root) {
  geometry::HullInput hull = read_hull_block(root.required_section("hull"));
  FloatingCondition condition = read_condition_block(root.required_section("condition"), doc.display_name());
  const geometry::HydrostaticsInput water = read_water_block(root.section("water"));
  // Blocks read (and checked) by `hydroflex mesh`, allowed here so that one file serves both.
  for (const char* key : {"mesh", "free_surface", "sections"}) root.accept(key);
  return std::make_unique<HydrostaticsRun>(std::move(hull), std::move(condition), water, doc.resolved_text());
}

}  // namespace hydroflex::cases
