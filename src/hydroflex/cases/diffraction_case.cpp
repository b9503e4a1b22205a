/// @file
/// `case: diffraction`: reading the case (every key through CaseNode), running the diffraction
/// solver and writing results.nc.
#include "hydroflex/cases/diffraction_case.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <complex>
#include <string>
#include <utility>
#include <vector>

#include "hydroflex/cases/rankine_case_input.hpp"
#include "hydroflex/core/log.hpp"
#include "hydroflex/io/results_writer.hpp"

namespace hydroflex::cases {

namespace {

/// Default ka of the diffraction kind: 7 values over the range of the Hulme tables (a run of
/// about 30 s on 2 cores with the default mesh).
const std::vector<double> kDefaultKa{0.25, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0};

struct DiffractionInput {
  RankineCaseInput rankine;
  std::vector<rankine::RigidDof> dofs;
  WavesInput waves;
  std::string case_file;
  std::string case_text;
  std::optional<std::string> reference;  // `reference:` table for hydroflex plot
};

class DiffractionRun final : public PreparedRun {
 public:
  explicit DiffractionRun(DiffractionInput input) : input_(std::move(input)) {}

  core::RunSummary run(const RunContext& context) override {
    const auto start = std::chrono::steady_clock::now();
    const std::size_t warnings_before = core::warning_count();
    auto setup = make_rankine_setup(input_.rankine);
    rankine::DiffractionOptions options;
    static_cast<rankine::WaveRunOptions&>(options) = setup.wave;
    options.dofs = input_.dofs;
    options.amplitude = input_.waves.amplitude;
    options.heading = input_.waves.heading;
    options.frequencies = input_.waves.frequencies;
    options.ramp_periods = input_.waves.ramp_periods;
    options.fit_periods = input_.waves.fit_periods;
    const double radius = input_.rankine.settings.radius;
    spdlog::info("diffraction: hemisphere a = {} m, {} body + {} free-surface panels per quarter, dt = {} s",
                 radius, setup.hemisphere.body.size(), setup.hemisphere.free_surface.size(),
                 options.time_step);
    const auto result =
        rankine::compute_diffraction(setup.hemisphere.body, setup.hemisphere.free_surface, options);

    io::ResultsWriter writer(context.output_directory, {"diffraction", input_.case_file, input_.case_text,
                                                        "diffraction: exciting forces in regular waves"});
    if (input_.reference) writer.add_attribute("reference_file", *input_.reference);
    write_diffraction_results(
        writer, result,
        {{"ka", "deep-water wavenumber times body radius",
          ka_of(std::vector<double>(result.frequencies.data(),
                                    result.frequencies.data() + result.frequencies.size()),
                radius, input_.rankine.gravity)}});
    const auto nd = result.dofs.size();
    const std::vector<double> omega(result.frequencies.data(),
                                    result.frequencies.data() + result.frequencies.size());
    core::RunSummary summary;
    summary.case_kind = "diffraction";
    summary.steps = static_cast<std::size_t>(result.steps);
    summary.notes.push_back(
        fmt::format("{} memory unknowns per parity group; setup {:.2f} s, marching {:.2f} s", result.unknowns,
                    result.setup_seconds, result.marching_seconds));
    summary.notes.push_back(fmt::format("time step {:.4g} s (stability limit {:.4g} s)", options.time_step,
                                        result.stable_time_step));
    const double static_heave = input_.rankine.density * input_.rankine.gravity * core::kPi * radius * radius;
    for (std::size_t d = 0; d < nd; ++d) {
      if (result.dofs[d] != rankine::RigidDof::heave) continue;
      summary.notes.push_back(fmt::format("|X3|/(rho g pi a^2) at ka = {:.3g}: {:.4f}",
                                          omega.front() * omega.front() * radius / input_.rankine.gravity,
                                          std::abs(result.exciting_force.front()[d]) / static_heave));
    }
    writer.finish(summary);
    summary.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    summary.warnings = core::warning_count() - warnings_before;
    summary.notes.push_back("results: " + writer.path().string());
    return summary;
  }

 private:
  DiffractionInput input_;
};

}  // namespace

void write_diffraction_results(io::ResultsWriter& writer, const rankine::DiffractionResult& result,
                               const std::vector<FrequencyAxis>& axes) {
  const auto nw = static_cast<std::size_t>(result.frequencies.size());
  const auto nd = result.dofs.size();
  writer.add_dimension("omega", nw);
  writer.add_dimension("dof", nd);
  std::vector<std::string> names;
  for (const auto dof : result.dofs) names.emplace_back(rankine::dof_name(dof));
  writer.add_labels("dof", names);
  const std::vector<double> omega(result.frequencies.data(), result.frequencies.data() + nw);
  writer.add_variable({"omega", {"omega"}, "rad s-1", "radian frequency of the incident wave"}, omega);
  for (const auto& axis : axes) writer.add_variable({axis.name, {"omega"}, "1", axis.long_name}, axis.values);
  const auto table = [&](const std::vector<std::vector<std::complex<double>>>& x, auto part) {
    std::vector<double> values;
    for (const auto& row : x) {
      for (const auto& v : row) values.push_back(part(v));
    }
    return values;
  };
  const char* per_amplitude = "N m-1";
  writer.add_variable({"exciting_force_magnitude",
                       {"omega", "dof"},
                       per_amplitude,
                       "|X_j| per m of wave amplitude (N/m; N m/m for rotations)"},
                      table(result.exciting_force, [](std::complex<double> v) { return std::abs(v); }));
  writer.add_variable(
      {"exciting_force_phase",
       {"omega", "dof"},
       "rad",
       "arg X_j: F_j(t) = Re[A X_j exp(i omega t)] with the incident crest at the origin at t = 0 "
       "(zeta_I(0,0,t) = A cos omega t); positive: the force leads the crest"},
      table(result.exciting_force, [](std::complex<double> v) { return std::arg(v); }));
  writer.add_variable(
      {"exciting_force_re", {"omega", "dof"}, per_amplitude, "Re X_j per m of wave amplitude"},
      table(result.exciting_force, [](std::complex<double> v) { return v.real(); }));
  writer.add_variable(
      {"exciting_force_im", {"omega", "dof"}, per_amplitude, "Im X_j per m of wave amplitude"},
      table(result.exciting_force, [](std::complex<double> v) { return v.imag(); }));
  writer.add_variable({"froude_krylov_magnitude",
                       {"omega", "dof"},
                       per_amplitude,
                       "|Froude-Krylov part of X_j| per m of wave amplitude"},
                      table(result.froude_krylov_force, [](std::complex<double> v) { return std::abs(v); }));
  std::vector<io::ResultsWriter::VariableId> ids;
  for (const auto& name : names) {
    ids.push_back(writer.add_time_series(
        {fmt::format("force_{}", name),
         {"time"},
         "N",
         fmt::format("exciting force on {} at the last frequency, wave amplitude A (N; N m for rotations)",
                     name)}));
  }
  for (Eigen::Index n = 0; n < result.times.size(); ++n) {
    writer.begin_step(result.times[n]);
    for (std::size_t d = 0; d < nd; ++d) writer.set(ids[d], result.force_series[d][n]);
    writer.end_step();
  }
}

std::unique_ptr<PreparedRun> prepare_diffraction(io::CaseDocument& doc, io::CaseNode root) {
  if (root.has("hull")) return prepare_hull_diffraction(doc, root);
  DiffractionInput in;
  in.case_file = doc.display_name();
  in.reference = read_reference_table(root);
  in.case_text = doc.resolved_text();
  in.rankine = read_rankine_case_input(root, "diffraction");
  if (in.rankine.duration) {
    root.problem("time",
                 "diffraction takes no `time.duration`: each frequency runs waves.ramp_periods + "
                 "waves.fit_periods wave periods");
  }
  in.dofs = read_rankine_dofs(root, {rankine::RigidDof::surge, rankine::RigidDof::heave});
  auto waves = root.section("waves");
  in.waves = read_waves(waves, in.rankine.settings.radius, in.rankine.gravity, kDefaultKa, 3.0, 4.0);
  waves.finish();
  if (!doc.ok()) return nullptr;
  return std::make_unique<DiffractionRun>(std::move(in));
}

}  // namespace hydroflex::cases
