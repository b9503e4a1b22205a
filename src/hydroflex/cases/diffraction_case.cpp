/// @file
/// `case: diffraction`: reading the case (every key through CaseNode), running the diffraction
/// solver and writing results.nc.
#include "hydroflex/cases/diffraction_case.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <complex>
#include <memory>
#include <optional>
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

  [[nodiscard]] bool can_resume() const override { return true; }

  core::RunSummary run(const RunContext& context) override {
    const auto start = std::chrono::steady_clock::now();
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
    io::ResultsWriter writer(context.output_directory,
                             {"diffraction", input_.case_file, input_.case_text,
                              "diffraction: exciting forces in regular waves", input_files()},
                             {.resume = context.resume});
    if (input_.reference) writer.add_attribute("reference_file", *input_.reference);
    const auto nd = options.dofs.size();
    writer.add_dimension("dof", nd);
    std::vector<std::string> names;
    for (const auto dof : options.dofs) names.emplace_back(rankine::dof_name(dof));
    writer.add_labels("dof", names);
    // One record per frequency, appended as soon as every dof is done at it.
    writer.add_record_dimension({"omega", {"omega"}, "rad s-1", "radian frequency of the incident wave"});
    const auto id_ka =
        writer.add_time_series({"ka", {"omega"}, "1", "deep-water wavenumber times body radius"});
    const char* per_amplitude = "N m-1";
    using Part = double (*)(std::complex<double>);
    struct ForceVariable {
      io::ResultsWriter::VariableId id;
      bool froude_krylov;
      Part part;
    };
    const auto add = [&](const char* name, const char* units, const char* long_name, bool fk, Part part) {
      return ForceVariable{writer.add_time_series({name, {"omega", "dof"}, units, long_name}), fk, part};
    };
    const std::vector<ForceVariable> force_variables{
        add("exciting_force_magnitude", per_amplitude,
            "|X_j| per m of wave amplitude (N/m; N m/m for rotations)", false,
            [](std::complex<double> v) { return std::abs(v); }),
        add("exciting_force_phase", "rad",
            "arg X_j: F_j(t) = Re[A X_j exp(i omega t)] with the incident crest at the origin at t = 0 "
            "(zeta_I(0,0,t) = A cos omega t); positive: the force leads the crest",
            false, [](std::complex<double> v) { return std::arg(v); }),
        add("exciting_force_re", per_amplitude, "Re X_j per m of wave amplitude", false,
            [](std::complex<double> v) { return v.real(); }),
        add("exciting_force_im", per_amplitude, "Im X_j per m of wave amplitude", false,
            [](std::complex<double> v) { return v.imag(); }),
        add("froude_krylov_magnitude", per_amplitude, "|Froude-Krylov part of X_j| per m of wave amplitude",
            true, [](std::complex<double> v) { return std::abs(v); })};
    std::vector<io::ResultsWriter::VariableId> ids;
    ids.reserve(names.size());
    for (const auto& name : names) {
      ids.push_back(writer.add_time_series(
          {fmt::format("force_{}", name),
           {"time"},
           "N",
           fmt::format("exciting force on {} at the last frequency, wave amplitude A (N; N m for rotations)",
                       name)}));
    }
    // --resume: the frequencies already in results.nc are skipped (each frequency's run starts from
    // calm water, independent of the others); with all of them there, the last one runs again for
    // the time series.
    const std::vector<double> all_frequencies = options.frequencies;
    std::size_t done = 0;
    if (context.resume) {
      (void)writer.resume_from_existing();
      done = writer.records("omega");
      HYDROFLEX_VERIFY(done <= all_frequencies.size(), "more frequencies in results.nc than in the case");
    }
    std::size_t heave = nd;  // index of heave among the dofs (nd: none)
    for (std::size_t d = 0; d < nd; ++d) {
      if (options.dofs[d] == rankine::RigidDof::heave) heave = d;
    }
    // |X3| at the first frequency, for the summary.
    double first_heave =
        heave < nd && done > 0 ? writer.recorded_value(force_variables[0].id, 0, heave) : 0.0;
    const bool append = done < all_frequencies.size();
    options.frequencies.assign(
        all_frequencies.begin() + static_cast<std::ptrdiff_t>(append ? done : done - 1),
        all_frequencies.end());
    options.on_frequency_done = [&](Eigen::Index w, const rankine::DiffractionResult& so_far) {
      if (!append) return;
      if (done == 0 && w == 0 && heave < nd) first_heave = std::abs(so_far.exciting_force[0][heave]);
      const double omega = so_far.frequencies[w];
      writer.begin_record("omega", omega);
      writer.set(id_ka, omega * omega * radius / input_.rankine.gravity);
      std::vector<double> values(nd);
      for (const auto& v : force_variables) {
        const auto& row = (v.froude_krylov ? so_far.froude_krylov_force
                                           : so_far.exciting_force)[static_cast<std::size_t>(w)];
        for (std::size_t d = 0; d < nd; ++d) values[d] = v.part(row[d]);
        writer.set(v.id, values);
      }
      writer.end_record();
      writer.flush();  // a frequency costs seconds: keep every finished one
    };
    std::unique_ptr<core::ProgressReporter> progress;
    options.on_step = progress_callback(progress, "diffraction");
    const auto result =
        rankine::compute_diffraction(setup.hemisphere.body, setup.hemisphere.free_surface, options);
    if (progress) progress->finish();
    for (Eigen::Index n = 0; n < result.times.size(); ++n) {
      writer.begin_step(result.times[n]);
      for (std::size_t d = 0; d < nd; ++d) writer.set(ids[d], result.force_series[d][n]);
      writer.end_step();
    }
    core::RunSummary summary;
    summary.case_kind = "diffraction";
    summary.steps = static_cast<std::size_t>(result.steps);
    summary.notes.push_back(
        fmt::format("{} memory unknowns per parity group; setup {:.2f} s, marching {:.2f} s", result.unknowns,
                    result.setup_seconds, result.marching_seconds));
    summary.notes.push_back(fmt::format("time step {:.4g} s (stability limit {:.4g} s)", options.time_step,
                                        result.stable_time_step));
    const double static_heave = input_.rankine.density * input_.rankine.gravity * core::kPi * radius * radius;
    if (heave < nd) {
      const double w0 = all_frequencies.front();
      summary.notes.push_back(fmt::format("|X3|/(rho g pi a^2) at ka = {:.3g}: {:.4f}",
                                          w0 * w0 * radius / input_.rankine.gravity,
                                          first_heave / static_heave));
    }
    if (done > 0) summary.notes.push_back(fmt::format("resumed: {} frequencies were in results.nc", done));
    summary.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    summary.warnings = core::warning_count();
    writer.finish(summary);
    summary.notes.push_back("results: " + writer.path().string());
    return summary;
  }

 private:
  DiffractionInput input_;
};

}  // namespace

std::unique_ptr<PreparedRun> prepare_diffraction(io::CaseDocument& doc, io::CaseNode root) {
  if (root.has("hull")) return prepare_hull_diffraction(doc, root);
  DiffractionInput in;
  in.case_file = doc.display_name();
  in.reference = read_reference_table(root);
  in.rankine = read_rankine_case_input(root, "diffraction", false);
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
  in.case_text = doc.resolved_text();  // after every key is read: the resolved case, defaults included
  return std::make_unique<DiffractionRun>(std::move(in));
}

}  // namespace hydroflex::cases
