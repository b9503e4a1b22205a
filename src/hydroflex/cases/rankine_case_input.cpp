/// @file
/// Shared reader of the Rankine wave case kinds.
#include "hydroflex/cases/rankine_case_input.hpp"

#include <fmt/format.h>

#include <cmath>

#include "hydroflex/cases/case_kind.hpp"

namespace hydroflex::cases {

RankineCaseInput read_rankine_case_input(io::CaseNode& root, const char* kind) {
  RankineCaseInput in;
  const rankine::HemisphereRadiationSettings defaults;
  auto& s = in.settings;
  if (root.has("hull")) {
    root.problem("hull",
                 fmt::format("{} supports only the built-in body `body: {{shape: hemisphere, radius: ...}}` "
                             "so far",
                             kind));
  }
  auto body = root.required_section("body");
  (void)body.required_choice("shape", {"hemisphere"});
  s.radius = body.required_number("radius", io::NumberRange::positive(), "m");
  body.finish();
  auto water = root.section("water");
  in.density = water.number("density", core::kSeawaterDensity, io::NumberRange::positive(), "kg/m3");
  in.gravity = water.number("gravity", core::kGravity, io::NumberRange::positive(), "m/s2");
  if (water.has("depth")) water.problem("depth", fmt::format("{} is deep water only (omit `depth`)", kind));
  water.finish();
  auto panels = root.section("panels");
  s.num_azimuth = static_cast<int>(panels.integer("azimuth", defaults.num_azimuth, 8, 1024));
  if (s.num_azimuth % 4 != 0)
    panels.problem("azimuth", fmt::format("expected a multiple of 4, found {}", s.num_azimuth));
  s.num_polar = static_cast<int>(panels.integer("polar", defaults.num_polar, 2, 256));
  s.basis = panels.choice("basis", {"bspline", "constant"}, "bspline") == "constant"
                ? rankine::BasisKind::constant
                : rankine::BasisKind::bspline;
  panels.finish();
  auto fs = root.section("free_surface");
  const bool radius_ok = std::isfinite(s.radius) && s.radius > 0.0;
  const double outer = fs.number("outer_radius", defaults.free_surface_radius * (radius_ok ? s.radius : 1.0),
                                 io::NumberRange::positive(), "m");
  if (radius_ok) {
    s.free_surface_radius = outer / s.radius;
    if (!(outer > 2.0 * s.radius)) {
      fs.problem("outer_radius",
                 fmt::format("expected more than 2 body radii ({} m), found {} m", 2.0 * s.radius, outer));
    }
  }
  s.radial_size_ratio =
      fs.number("radial_size_ratio", defaults.radial_size_ratio, io::NumberRange::open(0.0, 4.0));
  s.beach_start = fs.number("beach_start", defaults.beach_start, io::NumberRange::open(0.0, 1.0));
  in.beach_strength = fs.optional_number("beach_strength", io::NumberRange::non_negative(), "1/s");
  s.filter_interval = static_cast<int>(fs.integer("filter_interval", defaults.filter_interval, 0, 100000));
  fs.finish();
  auto time = root.section("time");
  in.time_step = time.optional_number("time_step", io::NumberRange::positive(), "s");
  in.duration = time.optional_number("duration", io::NumberRange::positive(), "s");
  in.allow_unstable_time_step = time.boolean("allow_unstable_time_step", false);
  check_time_steps(time, in.duration.value_or(std::nan("")), in.time_step.value_or(std::nan("")));
  time.finish();
  return in;
}

std::vector<rankine::RigidDof> read_rankine_dofs(io::CaseNode& root,
                                                 const std::vector<rankine::RigidDof>& defaults) {
  if (!root.has("dofs")) return defaults;
  std::vector<rankine::RigidDof> dofs;
  for (const auto& name : root.text_list("dofs")) {
    try {
      dofs.push_back(rankine::dof_from_name(name));
    } catch (const core::InputError& e) {
      root.problem("dofs", e.problems().front().message);
    }
  }
  if (dofs.empty()) root.problem("dofs", "expected at least one of surge, sway, heave, roll, pitch, yaw");
  return dofs;
}

WavesInput read_waves(io::CaseNode& waves, double radius, double gravity,
                      const std::vector<double>& default_ka, double default_ramp_periods,
                      double default_fit_periods) {
  WavesInput w;
  w.amplitude = waves.number("amplitude", 0.01, io::NumberRange::positive(), "m");
  w.heading = waves.angle_deg("heading_deg", 0.0, io::NumberRange::closed(-360.0, 360.0));
  const bool has_frequencies = waves.has("frequencies");
  const bool has_ka = waves.has("ka");
  if (has_frequencies && has_ka)
    waves.problem("ka", "expected either `frequencies` (rad/s) or `ka`, found both");
  const bool radius_ok = std::isfinite(radius) && radius > 0.0;
  if (has_frequencies) {
    w.frequencies = waves.number_list("frequencies", io::NumberRange::positive(), 1);
  } else {
    const auto ka = has_ka ? waves.number_list("ka", io::NumberRange::positive(), 1) : default_ka;
    for (const double k : ka) w.frequencies.push_back(std::sqrt(k * gravity / (radius_ok ? radius : 1.0)));
  }
  w.ramp_periods = waves.number("ramp_periods", default_ramp_periods, io::NumberRange::closed(0.0, 1000.0));
  w.fit_periods = waves.number("fit_periods", default_fit_periods, io::NumberRange::closed(1.0, 1000.0));
  return w;
}

RankineCaseSetup make_rankine_setup(const RankineCaseInput& input) {
  RankineCaseSetup s;
  s.hemisphere = rankine::hemisphere_radiation_setup(input.settings, input.gravity);
  auto& r = s.hemisphere.options;
  r.density = input.density;
  r.allow_unstable_time_step = input.allow_unstable_time_step;
  if (input.time_step) r.time_step = *input.time_step;
  if (input.beach_strength) r.beach.strength = *input.beach_strength;
  s.wave = rankine::wave_run_options_from(r);
  return s;
}

std::vector<double> ka_of(const std::vector<double>& omega, double radius, double gravity) {
  std::vector<double> ka;
  for (const double w : omega) ka.push_back(w * w * radius / gravity);
  return ka;
}

}  // namespace hydroflex::cases
