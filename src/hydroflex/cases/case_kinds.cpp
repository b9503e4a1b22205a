#include <fmt/format.h>

#include <cmath>
#include <string>
#include <vector>

#include "hydroflex/cases/case_kind.hpp"

// One include and one table row per case kind.
// (case kind headers)
#include "hydroflex/cases/beam_modes_case.hpp"
#include "hydroflex/cases/diffraction_case.hpp"
#include "hydroflex/cases/hydroelastic_case.hpp"
#include "hydroflex/cases/hydrostatics_case.hpp"
#include "hydroflex/cases/motions_case.hpp"
#include "hydroflex/cases/radiation_case.hpp"
#include "hydroflex/cases/water_entry_case.hpp"

namespace hydroflex::cases {

const std::vector<CaseKind>& case_kinds() {
  static const std::vector<CaseKind> kinds = {
      // {name, one-line summary, prepare function}
      // (case kind rows)
      {"hydrostatics", "hydrostatics and free-floating equilibrium of a hull", prepare_hydrostatics},
      {"radiation", "added mass and damping by the time-domain Rankine panel method", prepare_radiation},
      {"diffraction", "exciting forces in regular waves by the time-domain Rankine panel method",
       prepare_diffraction},
      {"motions", "free-body motions (RAOs, free decay) by the time-domain Rankine panel method",
       prepare_motions},
      {"beam_modes", "dry modes of a hull-girder beam (Timoshenko-Vlasov FE)", prepare_beam_modes},
      {"water_entry", "2-D section water entry (GWM slamming): wedge drops, prescribed motion",
       prepare_water_entry},
      {"hydroelastic", "flexible ship in waves: Rankine flow and hull-girder modes coupled in time",
       prepare_hydroelastic},
  };
  return kinds;
}

void check_time_steps(io::CaseNode& block, double duration, double time_step) {
  const bool allow_many = block.boolean("allow_many_steps", false);
  if (!(duration > 0.0) || !(time_step > 0.0)) return;
  if (time_step > duration) {
    block.problem("time_step",
                  fmt::format("expected a time step no larger than the duration ({} s), found {} s", duration,
                              time_step));
    return;
  }
  const double steps = std::ceil(duration / time_step);
  if (steps > kMaxTimeSteps && !allow_many) {
    block.problem("time_step",
                  fmt::format("expected at most {:.0e} steps (duration / time_step), found {:.3g}; set "
                              "`allow_many_steps: true` in this block if that is really meant",
                              kMaxTimeSteps, steps));
  }
}

core::RunSummary finish_run(io::ResultsWriter& writer, core::RunSummary summary,
                            std::chrono::steady_clock::time_point start, bool note_path) {
  summary.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  summary.warnings = core::warning_count();
  writer.finish(summary);
  if (note_path) summary.notes.push_back("results: " + writer.path().string());
  return summary;
}

std::unique_ptr<PreparedRun> prepare_case(io::CaseDocument& doc) {
  auto root = doc.root();
  std::vector<std::string> names;
  for (const auto& kind : case_kinds()) names.emplace_back(kind.name);
  const std::string name = root.required_choice("case", names);
  std::unique_ptr<PreparedRun> prepared;
  for (const auto& kind : case_kinds()) {
    if (kind.name == name) prepared = kind.prepare(doc, root);
  }
  // Unknown top-level keys are reported only once the kind is known (else every key would be).
  if (prepared != nullptr || !name.empty()) root.finish();
  doc.throw_if_problems();
  HYDROFLEX_VERIFY(prepared != nullptr,
                   "case kind '" << name << "' returned no run without reporting a problem");
  prepared->set_input_files(doc.referenced_files());
  return prepared;
}

}  // namespace hydroflex::cases
