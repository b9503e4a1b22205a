/// @file
/// `case: radiation`: reading the case (every key through CaseNode), running the radiation solver
/// and writing results.nc.
#include "hydroflex/cases/radiation_case.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "hydroflex/cases/rankine_case_input.hpp"
#include "hydroflex/core/error.hpp"
#include "hydroflex/core/log.hpp"
#include "hydroflex/io/results_writer.hpp"
#include "hydroflex/io/vtk_series_writer.hpp"
#include "hydroflex/rankine/hemisphere_mesh.hpp"
#include "hydroflex/rankine/hemisphere_radiation.hpp"

namespace hydroflex::cases {

double kring_stability_coefficient(double aspect_ratio) {
  // Kring (1994) eqs. 3.31–3.36 at F_h ≤ 1 (method.md §3.3 table): Δt_max √(g/h_x) by α = h_x/h_y.
  constexpr std::array<std::array<double, 2>, 3> kTable{{{0.5, 1.084}, {1.0, 0.965}, {2.0, 0.766}}};
  if (aspect_ratio <= kTable[0][0]) return kTable[0][1];
  // The table obeys c(1/α) = c(α)√α (x ↔ y: c(0.5) = c(2)·√2 to 4 digits); beyond α = 2 the
  // limit is then set by h_y as below α = 0.5 by h_x.
  if (aspect_ratio > kTable[2][0]) return kTable[0][1] / std::sqrt(aspect_ratio);
  const std::size_t k = aspect_ratio < kTable[1][0] ? 0 : 1;
  const double s = (aspect_ratio - kTable[k][0]) / (kTable[k + 1][0] - kTable[k][0]);
  return kTable[k][1] + s * (kTable[k + 1][1] - kTable[k][1]);
}

StabilityEstimate estimate_free_surface_stability(const rankine::HemisphereRadiationSettings& settings,
                                                  double gravity) {
  const rankine::PolarFreeSurfaceOptions grid{settings.radius, settings.free_surface_radius * settings.radius,
                                              settings.num_azimuth, settings.radial_size_ratio,
                                              rankine::MeshPart::quarter};
  const std::vector<double> radii = rankine::polar_ring_radii(grid);
  const double dphi = 2.0 * core::kPi / settings.num_azimuth;
  StabilityEstimate best;
  best.time_step = 1e300;
  for (std::size_t i = 0; i + 1 < radii.size(); ++i) {
    const double radial = radii[i + 1] - radii[i];
    const double azimuthal = 0.5 * (radii[i] + radii[i + 1]) * dphi;  // arc at the ring's mid radius
    const double alpha = radial / azimuthal;
    const double c = kring_stability_coefficient(alpha);
    const double dt = c * std::sqrt(radial / gravity);
    if (dt < best.time_step) best = {dt, radial, alpha, c};
  }
  return best;
}

void write_radiation_results(io::ResultsWriter& writer, const rankine::RadiationResult& result,
                             const DimensionlessFrequency& frequency_name, double length, double gravity) {
  const auto nw = static_cast<std::size_t>(result.frequencies.size());
  const auto nd = result.dofs.size();
  writer.add_dimension("omega", nw);
  writer.add_dimension("dof_i", nd);
  writer.add_dimension("dof_j", nd);
  std::vector<std::string> names;
  for (const auto dof : result.dofs) names.emplace_back(rankine::dof_name(dof));
  writer.add_labels("dof_i", names);
  writer.add_labels("dof_j", names);
  std::vector<double> omega(result.frequencies.data(), result.frequencies.data() + nw);
  std::vector<double> scaled;
  for (const double w : omega) scaled.push_back(w * w * length / gravity);
  writer.add_variable({"omega", {"omega"}, "rad s-1", "radian frequency"}, omega);
  writer.add_variable({frequency_name.name, {"omega"}, "1", frequency_name.long_name}, scaled);
  auto table = [&](const std::vector<core::MatrixX>& per_frequency) {
    std::vector<double> values;
    for (const auto& m : per_frequency) {
      for (Eigen::Index i = 0; i < m.rows(); ++i) {
        for (Eigen::Index j = 0; j < m.cols(); ++j) values.push_back(m(i, j));
      }
    }
    return values;
  };
  // Units: kg for translation–translation pairs; rotational pairs are in kg m and kg m² (SI), as
  // the long_name says.
  writer.add_variable(
      {"added_mass", {"omega", "dof_i", "dof_j"}, "kg", "added mass A_ij(omega) (SI: kg, kg m, kg m2)"},
      table(result.added_mass));
  writer.add_variable({"radiation_damping",
                       {"omega", "dof_i", "dof_j"},
                       "kg s-1",
                       "radiation damping B_ij(omega) (SI: kg/s, kg m/s, kg m2/s)"},
                      table(result.damping));
  writer.add_variable(
      {"added_mass_inf", {"dof_i", "dof_j"}, "kg", "infinite-frequency added mass (local problem)"},
      table({result.added_mass_infinite}));
  const auto id_k = writer.add_time_series(
      {"impulse_response", {"time", "dof_i", "dof_j"}, "kg s-2", "retardation function K_ij(t) (SI)"});
  for (Eigen::Index n = 0; n < result.times.size(); ++n) {
    writer.begin_step(result.times[n]);
    const auto& k = result.impulse_response[static_cast<std::size_t>(n)];
    std::vector<double> values;
    for (Eigen::Index i = 0; i < k.rows(); ++i) {
      for (Eigen::Index j = 0; j < k.cols(); ++j) values.push_back(k(i, j));
    }
    writer.set(id_k, values);
    writer.end_step();
  }
}

void throw_on_case_keys(const core::InputError& error, const std::string& case_file) {
  std::vector<core::InputProblem> problems = error.problems();
  for (auto& p : problems) {
    if (p.file.empty()) p.file = case_file;
    if (p.key_path == "time_step" || p.key_path == "duration") p.key_path = "time." + p.key_path;
  }
  throw core::InputError(std::move(problems));
}

namespace {

struct RadiationInput {
  rankine::HemisphereRadiationSettings settings;
  std::vector<rankine::RigidDof> dofs;
  std::vector<double> frequencies;  // empty: defaults
  double density = core::kSeawaterDensity;
  double gravity = core::kGravity;
  std::optional<double> time_step;  // s; default from the settings
  std::optional<double> duration;   // s
  std::optional<double> beach_strength;
  bool allow_unstable_time_step = false;
  double snapshot_interval = 0.0;  // s; 0: no free-surface snapshots
  std::string case_file;
  std::string case_text;
};

class RadiationRun final : public PreparedRun {
 public:
  explicit RadiationRun(RadiationInput input) : input_(std::move(input)) {}

  core::RunSummary run(const RunContext& context) override {
    const auto start = std::chrono::steady_clock::now();
    const std::size_t warnings_before = core::warning_count();
    auto setup = rankine::hemisphere_radiation_setup(input_.settings, input_.gravity);
    auto& options = setup.options;
    options.dofs = input_.dofs;
    options.density = input_.density;
    options.allow_unstable_time_step = input_.allow_unstable_time_step;
    if (input_.time_step) options.time_step = *input_.time_step;
    if (input_.duration) options.duration = *input_.duration;
    if (input_.beach_strength) options.beach.strength = *input_.beach_strength;
    options.frequencies = input_.frequencies.empty() ? rankine::default_hemisphere_frequencies(
                                                           input_.settings.radius, input_.gravity)
                                                     : input_.frequencies;
    check_free_surface_extent(setup);
    std::unique_ptr<FreeSurfaceSnapshots> snapshots;
    if (input_.snapshot_interval > 0.0) {
      snapshots = std::make_unique<FreeSurfaceSnapshots>(
          context.output_directory / "free_surface" / "free_surface.pvd", setup.free_surface,
          options.dofs.front());
      options.snapshot_every_steps =
          std::max(1, static_cast<int>(std::lround(input_.snapshot_interval / options.time_step)));
      options.on_free_surface_state = [&snapshots](rankine::RigidDof dof, double t,
                                                   const core::VectorX& zeta) {
        snapshots->record(dof, t, zeta);
      };
    }
    spdlog::info(
        "radiation: hemisphere a = {} m, {} body + {} free-surface panels per quarter, dt = {} s, {} s",
        input_.settings.radius, setup.body.size(), setup.free_surface.size(), options.time_step,
        options.duration);
    const rankine::RadiationResult result = compute(setup, options);

    io::ResultsWriter writer(context.output_directory, {"radiation", input_.case_file, input_.case_text,
                                                        "radiation: added mass and damping"});
    write_radiation_results(writer, result, {"ka", "deep-water wavenumber times body radius"},
                            input_.settings.radius, input_.gravity);
    const auto nd = result.dofs.size();
    std::vector<std::string> names;
    for (const auto dof : result.dofs) names.emplace_back(rankine::dof_name(dof));
    core::RunSummary summary;
    summary.case_kind = "radiation";
    summary.steps = static_cast<std::size_t>(result.steps);
    summary.notes.push_back(fmt::format(
        "{} memory unknowns per parity group; assembly {:.2f} s, LU {:.2f} s, marching {:.2f} s",
        result.unknowns, result.assembly_seconds, result.factorisation_seconds, result.marching_seconds));
    summary.notes.push_back(fmt::format("time step {:.4g} s (stability limit {:.4g} s)", options.time_step,
                                        result.stable_time_step));
    const double rho_v = input_.density * 2.0 / 3.0 * core::kPi * std::pow(input_.settings.radius, 3);
    for (std::size_t d = 0; d < nd; ++d) {
      const auto i = static_cast<Eigen::Index>(d);
      summary.notes.push_back(
          fmt::format("A_inf {} / (rho V) = {:.4f}", names[d], result.added_mass_infinite(i, i) / rho_v));
    }
    writer.finish(summary);
    summary.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    summary.warnings = core::warning_count() - warnings_before;
    summary.notes.push_back("results: " + writer.path().string());
    if (snapshots) {
      summary.notes.push_back(fmt::format("free-surface snapshots: {} ({} times, every {:.4g} s)",
                                          snapshots->path().string(), snapshots->size(),
                                          options.snapshot_every_steps * options.time_step));
    }
    return summary;
  }

  std::vector<std::string> check_report() const override {
    const StabilityEstimate estimate = estimate_free_surface_stability(input_.settings, input_.gravity);
    const double dt = input_.time_step
                          ? *input_.time_step
                          : input_.settings.time_step * std::sqrt(input_.settings.radius / input_.gravity);
    std::vector<std::string> lines;
    lines.push_back(fmt::format(
        "radiation: free-surface stability estimate dt_max ~ c(alpha) sqrt(h/g) = {:.4g} x sqrt({:.4g} m / "
        "{:.4g} "
        "m/s2) = {:.4g} s (method.md 3.3, Kring's table for the undamped scheme at zero speed; h = smallest "
        "radial free-surface panel size, alpha = radial/azimuthal size = {:.3g}); `run` computes the exact "
        "limit 2/sqrt(g lambda_max) before marching",
        estimate.coefficient, estimate.panel_size, input_.gravity, estimate.time_step,
        estimate.aspect_ratio));
    lines.push_back(fmt::format("radiation: time.time_step = {:.4g} s = {:.2f} x the estimated limit", dt,
                                dt / estimate.time_step));
    if (dt > estimate.time_step) {
      lines.push_back(
          fmt::format("warning: time.time_step = {:.4g} s is beyond the estimated stability limit {:.4g} s "
                      "of the free-surface "
                      "scheme; {}",
                      dt, estimate.time_step,
                      input_.allow_unstable_time_step
                          ? "time.allow_unstable_time_step is true: the run goes on with a warning (expect "
                            "saw-tooth growth)"
                          : "`run` stops with the exact limit unless time.allow_unstable_time_step: true"));
    }
    return lines;
  }

 private:
  /// compute_radiation with its input errors placed on the case file's keys.
  rankine::RadiationResult compute(const rankine::HemisphereRadiationSetup& setup,
                                   const rankine::RadiationOptions& options) const {
    try {
      return rankine::compute_radiation(setup.body, setup.free_surface, options);
    } catch (const core::InputError& e) {
      throw_on_case_keys(e, input_.case_file);
    }
  }

  /// ζ of the first dof's impulse response on the whole free surface: the stored quarter mirrored
  /// about x = 0 and y = 0 with the dof's parity, one .vtu per snapshot in a .pvd series.
  class FreeSurfaceSnapshots {
   public:
    FreeSurfaceSnapshots(const std::filesystem::path& pvd, const std::vector<rankine::Panel>& quarter,
                         rankine::RigidDof dof)
        : dof_(dof), num_quarter_(quarter.size()) {
      const auto parity = rankine::dof_parity(dof);
      // Mirror copies (sx, sy) and the parity factor of each: the quarter itself, y → −y, x → −x, both.
      const std::array<std::array<double, 2>, 4> mirrors{{{1, 1}, {1, -1}, {-1, 1}, {-1, -1}}};
      io::VtkPoints points;
      io::VtkCells polygons;
      std::map<std::pair<long long, long long>, int> index;
      double scale = 0.0;
      for (const auto& p : quarter) scale = std::max(scale, p.centroid.norm());
      const double quantum = 1e-9 * std::max(scale, 1.0);
      for (const auto& m : mirrors) {
        factor_.push_back((m[0] < 0 ? static_cast<double>(parity.x_plane) : 1.0) *
                          (m[1] < 0 ? static_cast<double>(parity.y_plane) : 1.0));
        for (const auto& p : quarter) {
          std::vector<int> polygon;
          for (int k = 0; k < p.num_vertices; ++k) {
            const auto& v = p.vertices[static_cast<std::size_t>(k)];
            const double x = m[0] * v.x(), y = m[1] * v.y();
            const auto key = std::make_pair(std::llround(x / quantum), std::llround(y / quantum));
            auto [it, inserted] = index.try_emplace(key, static_cast<int>(points.size()));
            if (inserted) points.push_back({x, y, v.z()});
            polygon.push_back(it->second);
          }
          // One reflection reverses the orientation: keep the normals at +z.
          if (m[0] * m[1] < 0) std::reverse(polygon.begin(), polygon.end());
          polygons.push_back(std::move(polygon));
        }
      }
      series_ = std::make_unique<io::VtkSeriesWriter>(pvd, std::move(points), std::move(polygons));
    }
    void record(rankine::RigidDof dof, double time, const core::VectorX& zeta) {
      if (dof != dof_) return;
      io::VtkArray elevation{"elevation", {}, 1};
      elevation.values.reserve(4 * num_quarter_);
      for (const double f : factor_) {
        for (Eigen::Index i = 0; i < zeta.size(); ++i) elevation.values.push_back(f * zeta[i]);
      }
      series_->write(time, {elevation});
    }
    [[nodiscard]] const std::filesystem::path& path() const { return series_->path(); }
    [[nodiscard]] std::size_t size() const { return series_->size(); }

   private:
    rankine::RigidDof dof_;
    std::size_t num_quarter_;
    std::vector<double> factor_;
    std::unique_ptr<io::VtkSeriesWriter> series_;
  };

  /// A free surface too small for the longest wave: the beach absorbs only wavelengths below about
  /// 1.5× its width (method.md §3.3).
  void check_free_surface_extent(const rankine::HemisphereRadiationSetup& setup) const {
    const double omega_min =
        *std::min_element(setup.options.frequencies.begin(), setup.options.frequencies.end());
    const double longest = 2.0 * core::kPi * input_.gravity / (omega_min * omega_min);
    const double width = setup.options.beach.end_radius - setup.options.beach.start_radius;
    if (longest > 1.5 * width) {
      core::warn(
          "radiation: the longest wave (omega = {:.4g} rad/s, wavelength {:.4g} m) exceeds 1.5 x the beach "
          "width "
          "{:.4g} m: expect reflections at the lowest frequencies (enlarge free_surface.outer_radius)",
          omega_min, longest, width);
    }
  }
  RadiationInput input_;
};

}  // namespace

std::unique_ptr<PreparedRun> prepare_radiation(io::CaseDocument& doc, io::CaseNode root) {
  if (root.has("hull")) return prepare_hull_radiation(doc, root);
  RadiationInput in;
  in.case_file = doc.display_name();
  in.case_text = doc.resolved_text();
  // body, water, panels, free_surface, time: the keys shared with diffraction and motions.
  const RankineCaseInput common = read_rankine_case_input(root, "radiation");
  in.settings = common.settings;
  in.density = common.density;
  in.gravity = common.gravity;
  in.time_step = common.time_step;
  in.duration = common.duration;
  in.beach_strength = common.beach_strength;
  in.allow_unstable_time_step = common.allow_unstable_time_step;
  in.dofs = read_rankine_dofs(root, {rankine::RigidDof::surge, rankine::RigidDof::heave});
  in.frequencies = root.number_list("frequencies", io::NumberRange::positive(), 1);
  auto output = root.section("output");
  in.snapshot_interval = output.number("snapshot_interval", 0.0, io::NumberRange::non_negative(), "s");
  output.finish();
  if (!doc.ok()) return nullptr;
  return std::make_unique<RadiationRun>(std::move(in));
}

}  // namespace hydroflex::cases
