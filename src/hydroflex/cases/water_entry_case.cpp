#include "hydroflex/cases/water_entry_case.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <utility>
#include <vector>

#include "hydroflex/core/error.hpp"
#include "hydroflex/core/input_file.hpp"
#include "hydroflex/core/log.hpp"
#include "hydroflex/io/results_writer.hpp"
#include "hydroflex/slamming/slamming_section.hpp"
#include "hydroflex/slamming/water_entry_motion.hpp"

namespace hydroflex::cases {

namespace {

using slamming::ContactCondition;
using slamming::MotionType;

/// Two numeric columns of a CSV/whitespace file; `#` comments and a non-numeric header allowed.
/// With `increasing_first_column` the first column must increase strictly (time). Problems name
/// the file and line.
bool read_two_columns(const std::filesystem::path& path, std::vector<double>& a, std::vector<double>& b,
                      std::string& problem, bool increasing_first_column = true) {
  std::istringstream in;
  try {
    in.str(core::read_input_file(path, "table file"));  // regular files only, size-limited
  } catch (const core::InputError& e) {
    problem = e.problems().front().to_string();
    return false;
  }
  std::string line;
  int number = 0;
  bool header_allowed = true;
  while (std::getline(in, line)) {
    ++number;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    for (char& ch : line) {
      if (ch == ',' || ch == ';' || ch == '\t') ch = ' ';
    }
    std::istringstream fields(line);
    std::string first;
    if (!(fields >> first)) continue;
    std::istringstream all(line);
    double x = 0.0;
    double y = 0.0;
    if (!(all >> x >> y)) {
      if (header_allowed) {
        header_allowed = false;
        continue;
      }
      problem = fmt::format("{}:{}: expected two numbers, found '{}'", path.string(), number, line);
      return false;
    }
    header_allowed = false;
    if (increasing_first_column && !a.empty() && !(x > a.back())) {
      problem = fmt::format(
          "{}:{}: first column {} is not greater than the previous line's {} (it must increase "
          "strictly)",
          path.string(), number, x, a.back());
      return false;
    }
    a.push_back(x);
    b.push_back(y);
  }
  if (a.size() < 2) {
    problem = fmt::format("{}: need at least 2 data lines, found {}", path.string(), a.size());
    return false;
  }
  return true;
}

struct WaterEntryInput {
  double density = core::kSeawaterDensity;
  double gravity = core::kGravity;
  std::optional<slamming::SectionContour> contour;
  std::string section_description;
  std::vector<std::string> substitutions;
  slamming::ContactPointTableOptions table_options;
  slamming::WaterEntryMotion motion;
  std::string motion_description;
  std::vector<slamming::PressureSensor> pressure_sensors;
  std::vector<slamming::ForceSensor> force_sensors;
  std::string case_text;
  std::string case_file;
};

class WaterEntryRun final : public PreparedRun {
 public:
  explicit WaterEntryRun(WaterEntryInput input) : input_(std::move(input)) {}

  [[nodiscard]] bool can_resume() const override { return true; }

  /// The GWM table and the time loop.
  [[nodiscard]] std::optional<core::RunEstimate> estimate() const override {
    core::RunEstimate e;
    slamming::add_table_estimate(e, 1, static_cast<std::size_t>(input_.table_options.num_contact_points));
    slamming::add_water_entry_estimate(e, std::ceil(input_.motion.duration / input_.motion.time_step));
    return e;
  }

  core::RunSummary run(const RunContext& context) override {
    const auto start = std::chrono::steady_clock::now();
    auto table = std::make_shared<const slamming::ContactPointTable>(*input_.contour, input_.table_options);
    const double table_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    slamming::SlammingSection section(table, input_.density, input_.gravity, input_.pressure_sensors,
                                      input_.force_sensors);
    io::ResultsWriter writer(
        context.output_directory,
        {"water_entry", input_.case_file, input_.case_text, "2-D GWM water entry", input_files()},
        {.resume = context.resume});
    const std::size_t num_p = input_.pressure_sensors.size();
    const std::size_t num_f = input_.force_sensors.size();
    // Table of the preprocessed solution (contact point discretisation).
    writer.add_dimension("contact_point", table->num_entries());
    std::vector<double> c_k, h_k, w_k;
    for (std::size_t k = 0; k < table->num_entries(); ++k) {
      c_k.push_back(table->contact_half_width(k));
      h_k.push_back(table->penetration(k));
      w_k.push_back(table->contour().height_at(c_k.back()) - h_k.back());
    }
    writer.add_variable(
        {"table_contact_half_width", {"contact_point"}, "m", "tabulated contact half-width c_k"}, c_k);
    writer.add_variable(
        {"table_penetration", {"contact_point"}, "m", "penetration h(c_k) of the contact condition"}, h_k);
    writer.add_variable({"table_rise_up", {"contact_point"}, "m", "rise-up W = f(c_k) - h(c_k)"}, w_k);
    if (num_p > 0) {
      writer.add_dimension("sensor", num_p);
      std::vector<std::string> names;
      std::vector<double> girth;
      for (const auto& s : input_.pressure_sensors) {
        names.push_back(s.name);
        girth.push_back(s.girth);
      }
      writer.add_labels("sensor", names);
      writer.add_variable({"sensor_girth", {"sensor"}, "m", "pressure sensor girth from the keel"}, girth);
    }
    if (num_f > 0) {
      writer.add_dimension("force_sensor", num_f);
      std::vector<std::string> names;
      std::vector<double> s0, s1;
      for (const auto& s : input_.force_sensors) {
        names.push_back(s.name);
        s0.push_back(s.girth_start);
        s1.push_back(s.girth_end);
      }
      writer.add_labels("force_sensor", names);
      writer.add_variable({"force_sensor_girth_start", {"force_sensor"}, "m", "force sensor start girth"},
                          s0);
      writer.add_variable({"force_sensor_girth_end", {"force_sensor"}, "m", "force sensor end girth"}, s1);
    }
    auto series = [&](const std::string& name, const std::string& units, const std::string& long_name) {
      return writer.add_time_series({name, {"time"}, units, long_name});
    };
    const auto id_h = series("penetration", "m", "penetration of the keel below the undisturbed surface");
    const auto id_v = series("entry_velocity", "m s-1", "entry velocity dh/dt");
    const auto id_a = series("entry_acceleration", "m s-2", "entry acceleration d2h/dt2");
    const auto id_c = series("wetted_half_width", "m", "wetted half-width (GWM contact point c)");
    const auto id_f = series("vertical_force", "N m-1", "vertical force per unit length, total");
    const auto id_fi =
        series("vertical_force_impact", "N m-1", "vertical force, impact part (rho hdot^2 Pv)");
    const auto id_fa =
        series("vertical_force_added_mass", "N m-1", "vertical force, added-mass part (rho hddot Pw)");
    const auto id_fh = series("vertical_force_hydrostatic", "N m-1", "vertical force, hydrostatic part");
    const auto id_ma = series("added_mass", "kg m-1", "GWM added mass rho int Pw over p > 0");
    const auto id_pmax = series("max_pressure", "Pa", "peak pressure over the section");
    const auto id_pmax_s = series("max_pressure_girth", "m", "girth of the peak pressure");
    std::array<io::ResultsWriter::VariableId, 4> id_sp{};
    std::array<io::ResultsWriter::VariableId, 4> id_sf{};
    const std::array<std::string, 4> suffix{"", "_impact", "_added_mass", "_hydrostatic"};
    const std::array<std::string, 4> part{"total", "impact part", "added-mass part", "hydrostatic part"};
    if (num_p > 0) {
      for (std::size_t i = 0; i < 4; ++i) {
        id_sp[i] = writer.add_time_series(
            {"sensor_pressure" + suffix[i], {"time", "sensor"}, "Pa", "sensor pressure, " + part[i]});
      }
    }
    if (num_f > 0) {
      for (std::size_t i = 0; i < 4; ++i) {
        id_sf[i] = writer.add_time_series({"sensor_force" + suffix[i],
                                           {"time", "force_sensor"},
                                           "N m-1",
                                           "sensor normal force per unit length, " + part[i]});
      }
    }
    const auto& motion = input_.motion;
    const auto total_steps = static_cast<std::size_t>(std::ceil(motion.duration / motion.time_step));
    double peak_force = 0.0, peak_force_time = 0.0, peak_impact = 0.0, peak_added = 0.0, peak_pressure = 0.0;
    double peak_pressure_time = 0.0, max_c = 0.0, min_added = 0.0;
    bool last_entering = false;  // the previous step's phase was "entering"
    constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
    double separation_time = kNone, separation_penetration = kNone;
    // Checkpoint after each step: motion state, the section's event state and the summary so far,
    // stored with the records (ResultsWriter::set_checkpoint), so a resumed run is bitwise the same.
    const auto checkpoint = [&](const slamming::SectionState& state) {
      const auto event = section.event_state();
      return std::vector<double>{state.penetration,
                                 state.velocity,
                                 state.acceleration,
                                 event.active ? 1.0 : 0.0,
                                 event.separated ? 1.0 : 0.0,
                                 event.start_penetration,
                                 event.previous_penetration,
                                 peak_force,
                                 peak_force_time,
                                 peak_impact,
                                 peak_added,
                                 min_added,
                                 peak_pressure,
                                 peak_pressure_time,
                                 max_c,
                                 last_entering ? 1.0 : 0.0,
                                 separation_time,
                                 separation_penetration};
    };
    constexpr std::size_t kCheckpointSize = 18;
    std::optional<slamming::WaterEntryCheckpoint> resume_from;
    if (context.resume && writer.resume_from_existing() > 0) {
      const auto& c = writer.resumed_checkpoint();
      if (c.size() != kCheckpointSize) {
        throw core::InputError(writer.path().string(), 0, "checkpoint",
                               fmt::format("expected a water_entry checkpoint of {} numbers, found {}: run "
                                           "without --resume to start over",
                                           kCheckpointSize, c.size()));
      }
      resume_from = slamming::WaterEntryCheckpoint{
          writer.steps() - 1, {c[0], c[1], c[2]}, {c[3] != 0.0, c[4] != 0.0, c[5], c[6]}};
      peak_force = c[7];
      peak_force_time = c[8];
      peak_impact = c[9];
      peak_added = c[10];
      min_added = c[11];
      peak_pressure = c[12];
      peak_pressure_time = c[13];
      max_c = c[14];
      last_entering = c[15] != 0.0;
      separation_time = c[16];
      separation_penetration = c[17];
    }
    core::ProgressReporter progress(total_steps, "water entry");
    const auto steps = slamming::run_water_entry(
        section, motion,
        [&](const slamming::WaterEntrySample& s) {
          const auto& l = *s.loads;
          writer.begin_step(s.time);
          writer.set(id_h, s.state.penetration);
          writer.set(id_v, s.state.velocity);
          writer.set(id_a, s.state.acceleration);
          const double c = l.phase == slamming::SlammingPhase::entering
                               ? l.contact_half_width
                               : table->contour().half_width_at_height(std::max(s.state.penetration, 0.0));
          writer.set(id_c, c);
          writer.set(id_f, l.vertical_force);
          writer.set(id_fi, l.vertical_force_impact);
          writer.set(id_fa, l.vertical_force_added_mass);
          writer.set(id_fh, l.vertical_force_hydrostatic);
          writer.set(id_ma, l.added_mass);
          writer.set(id_pmax, l.max_pressure);
          writer.set(id_pmax_s, l.max_pressure_girth);
          if (num_p > 0) {
            writer.set(id_sp[0], l.sensor_pressure);
            writer.set(id_sp[1], l.sensor_pressure_impact);
            writer.set(id_sp[2], l.sensor_pressure_added_mass);
            writer.set(id_sp[3], l.sensor_pressure_hydrostatic);
          }
          if (num_f > 0) {
            writer.set(id_sf[0], l.sensor_force);
            writer.set(id_sf[1], l.sensor_force_impact);
            writer.set(id_sf[2], l.sensor_force_added_mass);
            writer.set(id_sf[3], l.sensor_force_hydrostatic);
          }
          if (l.vertical_force > peak_force) {
            peak_force = l.vertical_force;
            peak_force_time = s.time;
          }
          peak_impact = std::max(peak_impact, l.vertical_force_impact);
          peak_added = std::max(peak_added, l.vertical_force_added_mass);
          min_added = std::min(min_added, l.vertical_force_added_mass);
          if (l.max_pressure > peak_pressure) {
            peak_pressure = l.max_pressure;
            peak_pressure_time = s.time;
          }
          max_c = std::max(max_c, l.contact_half_width);
          if (l.phase == slamming::SlammingPhase::separated && last_entering) {
            separation_time = s.time;
            separation_penetration = s.state.penetration;
          }
          last_entering = l.phase == slamming::SlammingPhase::entering;
          writer.set_checkpoint(checkpoint(s.state));
          writer.end_step();
          progress.update(s.step);
        },
        resume_from);
    progress.finish();
    core::RunSummary summary;
    summary.case_kind = "water_entry";
    summary.steps = steps;
    summary.notes.push_back(
        fmt::format("section: {}; motion: {}", input_.section_description, input_.motion_description));
    summary.notes.push_back(
        fmt::format("GWM table: {} contact points x {} body nodes, contact condition {}, built in "
                    "{:.3g} s",
                    table->num_entries(), table->num_body_nodes(),
                    slamming::to_string(input_.table_options.contact_condition), table_seconds));
    summary.notes.push_back(
        fmt::format("peak vertical force {:.6g} N/m at t = {:.6g} s (impact part peak {:.6g} N/m, "
                    "added-mass part between {:.6g} and {:.6g} N/m)",
                    peak_force, peak_force_time, peak_impact, min_added, peak_added));
    summary.notes.push_back(
        fmt::format("peak pressure {:.6g} Pa at t = {:.6g} s; largest wetted half-width {:.6g} m",
                    peak_pressure, peak_pressure_time, max_c));
    if (std::isfinite(separation_time)) {
      summary.notes.push_back(
          fmt::format("slamming event ended at t = {:.6g} s, h = {:.6g} m: flow separation at the {}",
                      separation_time, separation_penetration, table->contour().separation_reason()));
    }
    if (resume_from) summary.notes.push_back(fmt::format("resumed after step {}", resume_from->step));
    for (const auto& s : input_.substitutions) summary.notes.push_back("contour: " + s);
    return finish_run(writer, std::move(summary), start, false);
  }

 private:
  WaterEntryInput input_;
};

void read_section(io::CaseDocument& doc, io::CaseNode section, WaterEntryInput& input) {
  const std::string shape = section.required_choice("shape", {"wedge", "circle", "offsets"});
  slamming::SectionContourOptions contour_options;
  if (shape == "wedge") {
    const double beta = section.required_angle_deg("deadrise_deg", io::NumberRange::open(0.0, 90.0));
    const double half_breadth = section.required_number("half_breadth", io::NumberRange::positive(), "m");
    if (std::isfinite(beta) && std::isfinite(half_breadth) && beta > 0.0 && half_breadth > 0.0) {
      input.contour = slamming::SectionContour::wedge(beta, half_breadth);
      input.section_description = fmt::format("wedge, deadrise {:.4g} deg, half-breadth {:.4g} m",
                                              core::rad_to_deg(beta), half_breadth);
    }
  } else if (shape == "circle") {
    const double radius = section.required_number("radius", io::NumberRange::positive(), "m");
    const auto segments = section.integer("segments", 128, 4, 4096);
    if (std::isfinite(radius) && radius > 0.0) {
      input.contour = slamming::SectionContour::circle(radius, static_cast<int>(segments));
      input.section_description = fmt::format("circle, radius {:.4g} m ({} chords)", radius, segments);
    }
  } else if (shape == "offsets") {
    contour_options.min_deadrise =
        section.angle_deg("min_deadrise_deg", 3.0, io::NumberRange::open(0.0, 45.0));
    contour_options.knuckle_angle =
        section.angle_deg("knuckle_angle_deg", 30.0, io::NumberRange::open(0.0, 180.0));
    std::vector<core::Vec2> points;
    const auto file = section.optional_file("offsets_file");
    if (file) {
      std::vector<double> y;
      std::vector<double> z;
      std::string problem;
      if (read_two_columns(*file, y, z, problem, /*increasing_first_column=*/false)) {
        for (std::size_t i = 0; i < y.size(); ++i) points.emplace_back(y[i], z[i]);
      } else {
        section.problem("offsets_file", problem);
      }
    } else {
      const YAML::Node raw = section.raw("offsets");
      if (!raw || !raw.IsSequence()) {
        section.problem("offsets",
                        "expected a list of [y, z] pairs (m) from keel to deck edge, or offsets_file");
      } else {
        for (std::size_t i = 0; i < raw.size(); ++i) {
          const YAML::Node p = raw[i];
          if (!p.IsSequence() || p.size() != 2) {
            section.problem("offsets", fmt::format("offsets[{}]: expected a pair [y, z]", i));
            continue;
          }
          try {
            points.emplace_back(p[0].as<double>(), p[1].as<double>());
          } catch (const YAML::Exception&) {
            section.problem("offsets", fmt::format("offsets[{}]: expected two numbers", i));
          }
        }
      }
    }
    if (!points.empty()) {
      try {
        input.contour = slamming::SectionContour::from_offsets(points, contour_options, &input.substitutions);
        input.section_description = fmt::format("offsets, {} points", points.size());
      } catch (const core::InputError& e) {
        for (const auto& p : e.problems()) {
          section.problem(
              file ? "offsets_file" : "offsets",
              fmt::format("{}{}: {}", file ? file->string() + ": point " : "", p.key_path, p.message));
        }
      }
    }
  }
  (void)doc;
  section.finish();
}

void read_motion(io::CaseNode motion, WaterEntryInput& input) {
  auto& m = input.motion;
  const std::string type = motion.required_choice("type", {"constant_velocity", "prescribed", "free_fall"});
  if (type == "constant_velocity") {
    m.type = MotionType::constant_velocity;
    m.velocity = motion.required_number("velocity", io::NumberRange::positive(), "m/s");
    m.duration = motion.required_number("duration", io::NumberRange::positive(), "s");
    input.motion_description = fmt::format("constant velocity {:.4g} m/s", m.velocity);
  } else if (type == "prescribed") {
    const std::string quantity = motion.choice("quantity", {"penetration", "velocity"}, "penetration");
    m.type = quantity == "penetration" ? MotionType::prescribed_penetration : MotionType::prescribed_velocity;
    m.initial_penetration = motion.number("initial_penetration", 0.0, io::NumberRange::any(), "m");
    const auto file = motion.required_file("file");
    if (!file.empty()) {
      std::string problem;
      if (!read_two_columns(file, m.samples_time, m.samples_value, problem)) {
        motion.problem("file", problem);
      } else {
        const double span = m.samples_time.back() - m.samples_time.front();
        m.duration = motion.number("duration", span, io::NumberRange::positive(), "s");
        if (m.duration > span * (1.0 + 1e-12))
          motion.problem("duration", fmt::format("longer than the file's {} s", span));
      }
    }
    input.motion_description =
        fmt::format("prescribed {} (cubic spline of {} samples)", quantity, m.samples_time.size());
  } else {
    m.type = MotionType::free_fall;
    const auto drop = motion.optional_number("drop_height", io::NumberRange::non_negative(), "m");
    const auto entry = motion.optional_number("entry_velocity", io::NumberRange::positive(), "m/s");
    if (drop && entry) motion.problem("entry_velocity", "give drop_height or entry_velocity, not both");
    if (!motion.has("drop_height") && !motion.has("entry_velocity")) {
      motion.problem("drop_height", "free fall needs drop_height (m) or entry_velocity (m/s)");
    }
    const auto per_length = motion.optional_number("mass_per_length", io::NumberRange::positive(), "kg/m");
    const auto mass = motion.optional_number("mass", io::NumberRange::positive(), "kg");
    const auto length = motion.optional_number("length", io::NumberRange::positive(), "m");
    if (per_length) {
      m.mass_per_length = *per_length;
      if (mass || length) motion.problem("mass", "give mass_per_length or mass + length, not both");
    } else if (mass && length) {
      m.mass_per_length = *mass / *length;
    } else if (!motion.has("mass_per_length") && !(motion.has("mass") && motion.has("length"))) {
      motion.problem("mass_per_length", "free fall needs mass_per_length (kg/m) or mass (kg) and length (m)");
    }
    const bool gravity = motion.boolean("gravity", true);
    m.gravity = gravity ? input.gravity : 0.0;
    if (drop) m.velocity = std::sqrt(2.0 * input.gravity * *drop);
    if (entry) m.velocity = *entry;
    m.duration = motion.required_number("duration", io::NumberRange::positive(), "s");
    input.motion_description = fmt::format("free fall, entry velocity {:.4g} m/s, mass {:.4g} kg/m{}",
                                           m.velocity, m.mass_per_length, gravity ? "" : ", body weight off");
    if (drop && !(m.velocity > 0.0))
      motion.problem("drop_height", "a zero drop height gives no entry velocity");
  }
  const double default_step = std::isfinite(m.duration) && m.duration > 0.0 ? m.duration / 2000.0 : 1e-4;
  m.time_step = motion.number("time_step", default_step, io::NumberRange::positive(), "s");
  check_time_steps(motion, m.duration, m.time_step);
  motion.finish();
}

}  // namespace

std::unique_ptr<PreparedRun> prepare_water_entry(io::CaseDocument& doc, io::CaseNode root) {
  WaterEntryInput input;
  auto water = root.section("water");
  input.density = water.number("density", core::kSeawaterDensity, io::NumberRange::positive(), "kg/m3");
  input.gravity = water.number("gravity", core::kGravity, io::NumberRange::non_negative(), "m/s2");
  water.finish();
  read_section(doc, root.required_section("section"), input);
  auto gwm = root.section("gwm");
  const std::string condition = gwm.choice("contact_condition", {"generalized", "wagner"}, "generalized");
  input.table_options.contact_condition = *slamming::contact_condition_from_string(condition);
  input.table_options.num_contact_points = static_cast<int>(gwm.integer("contact_points", 100, 2, 2000));
  input.table_options.num_body_nodes = static_cast<int>(gwm.integer("body_nodes", 128, 8, 4096));
  gwm.finish();
  read_motion(root.required_section("motion"), input);
  const double girth = input.contour ? input.contour->total_girth() : std::numeric_limits<double>::infinity();
  auto sensors = root.section_list("sensors");
  for (std::size_t i = 0; i < sensors.size(); ++i) {
    auto& s = sensors[i];
    slamming::PressureSensor sensor;
    sensor.name = s.text("name", fmt::format("P{}", i + 1));
    sensor.girth = s.required_number("girth", io::NumberRange::non_negative(), "m");
    if (sensor.girth > girth) {
      s.problem("girth", fmt::format("sensor '{}' at girth {} m is outside the section (girth 0 … {:.6g} m)",
                                     sensor.name, sensor.girth, girth));
    }
    s.finish();
    input.pressure_sensors.push_back(sensor);
  }
  auto force_sensors = root.section_list("force_sensors");
  for (std::size_t i = 0; i < force_sensors.size(); ++i) {
    auto& s = force_sensors[i];
    slamming::ForceSensor sensor;
    sensor.name = s.text("name", fmt::format("F{}", i + 1));
    sensor.girth_start = s.required_number("girth_start", io::NumberRange::non_negative(), "m");
    sensor.girth_end = s.required_number("girth_end", io::NumberRange::non_negative(), "m");
    if (sensor.girth_end > girth || !(sensor.girth_end > sensor.girth_start)) {
      s.problem("girth_end",
                fmt::format("force sensor '{}' over [{}, {}] m is empty or outside the section (girth 0 … "
                            "{:.6g} m)",
                            sensor.name, sensor.girth_start, sensor.girth_end, girth));
    }
    s.finish();
    input.force_sensors.push_back(sensor);
  }
  if (!doc.ok() || !input.contour) return nullptr;
  input.case_text = doc.resolved_text();
  input.case_file = doc.display_name();
  return std::make_unique<WaterEntryRun>(std::move(input));
}

}  // namespace hydroflex::cases
