#include "hydroflex/slamming/ship_slamming_sections.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <functional>
#include <limits>
#include <map>
#include <utility>

#include "hydroflex/core/error.hpp"
#include "hydroflex/core/log.hpp"
#include "hydroflex/slamming/contact_point_table_cache.hpp"

namespace hydroflex::slamming {

std::string_view to_string(RelativeVelocity definition) {
  switch (definition) {
    case RelativeVelocity::ship_fixed:
      return "ship_fixed";
    case RelativeVelocity::earth_fixed_strip:
      return "earth_fixed_strip";
  }
  return "?";
}

std::optional<RelativeVelocity> relative_velocity_from_string(std::string_view name) {
  if (name == "ship_fixed") return RelativeVelocity::ship_fixed;
  if (name == "earth_fixed_strip") return RelativeVelocity::earth_fixed_strip;
  return std::nullopt;
}

std::string_view to_string(AppliedSlammingForce parts) {
  switch (parts) {
    case AppliedSlammingForce::impact:
      return "impact";
    case AppliedSlammingForce::dynamic:
      return "dynamic";
    case AppliedSlammingForce::total:
      return "total";
  }
  return "?";
}

std::optional<AppliedSlammingForce> applied_slamming_force_from_string(std::string_view name) {
  if (name == "impact") return AppliedSlammingForce::impact;
  if (name == "dynamic") return AppliedSlammingForce::dynamic;
  if (name == "total") return AppliedSlammingForce::total;
  return std::nullopt;
}

namespace {

/// Douglas–Peucker simplification of an open polyline (iterative): the kept vertices are within
/// `tolerance` of every dropped one; the ends are always kept.
std::vector<core::Vec2> simplified(const std::vector<core::Vec2>& points, double tolerance) {
  const std::size_t n = points.size();
  if (n <= 2 || !(tolerance > 0.0)) return points;
  std::vector<bool> keep(n, false);
  keep.front() = true;
  keep.back() = true;
  std::vector<std::pair<std::size_t, std::size_t>> spans{{0, n - 1}};
  while (!spans.empty()) {
    const auto [a, b] = spans.back();
    spans.pop_back();
    const core::Vec2 d = points[b] - points[a];
    const double length = d.norm();
    double worst = 0.0;
    std::size_t worst_index = a;
    for (std::size_t i = a + 1; i < b; ++i) {
      const core::Vec2 r = points[i] - points[a];
      const double distance = length > 0.0 ? std::abs(d.x() * r.y() - d.y() * r.x()) / length : r.norm();
      if (distance > worst) {
        worst = distance;
        worst_index = i;
      }
    }
    if (worst > tolerance) {
      keep[worst_index] = true;
      spans.emplace_back(a, worst_index);
      spans.emplace_back(worst_index, b);
    }
  }
  std::vector<core::Vec2> out;
  for (std::size_t i = 0; i < n; ++i)
    if (keep[i]) out.push_back(points[i]);
  return out;
}

/// Index of the narrowest point of the last waist (half-breadth falling below an earlier maximum
/// and later exceeding it again) whose height is below `level`; 0 when there is none.
std::size_t waist_below(const std::vector<core::Vec2>& points, double level) {
  std::size_t waist = 0;
  double bulge = 0.0;  // largest half-breadth so far
  std::size_t narrowest = 0;
  bool in_waist = false;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double y = points[i].x();
    if (y < bulge) {
      if (!in_waist || y < points[narrowest].x()) narrowest = i;
      in_waist = true;
    } else {
      if (in_waist && points[narrowest].y() < level) waist = narrowest;
      in_waist = false;
      bulge = y;
    }
  }
  return waist;
}

/// Throws core::NumericalError when a built table holds a non-finite coefficient (seen on a DTC
/// section, in Pc: docs/validation.md), so that the caller can retry on a coarser contour.
void check_finite(const ContactPointTable& table) {
  for (std::size_t k = 0; k < table.num_entries(); ++k) {
    const NodeField& e = table.entry(k);
    for (const auto* values : {&e.pw, &e.pv0, &e.pc, &e.weight_y, &e.weight_girth}) {
      for (double v : *values) {
        if (!std::isfinite(v)) {
          throw core::NumericalError(fmt::format(
              "contact point table: non-finite pressure coefficient at c = {:.6g} m", e.contact_half_width));
        }
      }
    }
  }
}

/// Distance of p from an open polyline and the arc length of its nearest point.
struct NearestPoint {
  double distance = std::numeric_limits<double>::infinity();
  double arc = 0.0;
};
NearestPoint nearest_on_polyline(const std::vector<core::Vec2>& v, const core::Vec2& p) {
  NearestPoint best;
  double s0 = 0.0;
  if (v.size() == 1) best = {(p - v[0]).norm(), 0.0};
  for (std::size_t i = 0; i + 1 < v.size(); ++i) {
    const core::Vec2 d = v[i + 1] - v[i];
    const double length = d.norm();
    const double t = length > 0.0 ? std::clamp((p - v[i]).dot(d) / (length * length), 0.0, 1.0) : 0.0;
    const double distance = (v[i] + t * d - p).norm();
    if (distance < best.distance) best = {distance, s0 + t * length};
    s0 += length;
  }
  return best;
}

}  // namespace

double mean_of_largest_peaks(const std::vector<double>& series, std::size_t count, double level_fraction) {
  double largest = 0.0;
  for (const double v : series)
    if (v > largest) largest = v;  // NaN compares false
  if (!(largest > 0.0) || count == 0) return 0.0;
  const double level = level_fraction * largest;
  std::vector<double> peaks;
  double peak = -1.0;  // < 0: not in an excursion
  for (const double v : series) {
    if (v > level) {
      peak = std::max(peak, v);
    } else if (!std::isnan(v) && peak >= 0.0) {
      peaks.push_back(peak);
      peak = -1.0;
    }
  }
  if (peak >= 0.0) peaks.push_back(peak);
  const std::size_t n = std::min(count, peaks.size());
  std::partial_sort(peaks.begin(), peaks.begin() + static_cast<std::ptrdiff_t>(n), peaks.end(),
                    std::greater<>());
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) sum += peaks[i];
  return sum / static_cast<double>(n);
}

ShipSection ship_section_from_cut(const geometry::SectionContour& cut, const ShipSectionOptions& options,
                                  const std::string& key) {
  const double x_user = cut.x - options.message_x_offset;  // in messages
  if (cut.points.size() < 2) {
    throw core::InputError(
        "", 0, key, fmt::format("the hull has no section at x = {} m (the station misses the hull)", x_user));
  }
  std::vector<std::string> substitutions;
  auto substitute = [&](const std::string& what) {
    core::warn("section contour: section at x = {:.4g} m: {}", x_user, what);
    substitutions.push_back(fmt::format("section at x = {:.4g} m: {}", x_user, what));
  };
  std::vector<core::Vec2> raw;
  raw.reserve(cut.points.size());
  for (const auto& p : cut.points) raw.emplace_back(p.y, p.z);
  std::vector<core::Vec2> points = simplified(raw, options.simplify_tolerance * cut.points.back().girth);
  // Heights falling along the contour (an overhang facing down) are raised to the running maximum.
  double highest = -std::numeric_limits<double>::infinity();
  std::size_t lowered = 0;
  double lowered_from = 0.0;
  for (auto& p : points) {
    if (p.y() < highest) {
      if (lowered++ == 0) lowered_from = highest;
      p.y() = highest;
    }
    highest = std::max(highest, p.y());
  }
  if (lowered > 0) {
    substitute(
        fmt::format("the contour turns down (an overhang) above z = {:.4g} m; {} point(s) raised to the "
                    "running maximum height",
                    lowered_from, lowered));
  }
  if (options.start_above_bulb) {
    const std::size_t waist = waist_below(points, options.bulb_level);
    if (waist > 0) {
      substitute(
          fmt::format("the bulb below the waist at z = {:.4g} m (half-breadth {:.4g} m, below z = {:.4g} m) "
                      "is left out: the GWM section starts at the waist, closed below by a V",
                      points[waist].y(), points[waist].x(), options.bulb_level));
      points.erase(points.begin(), points.begin() + static_cast<std::ptrdiff_t>(waist));
      // Close the section below the waist with a V whose sides turn by 0.8 × knuckle_angle into
      // the stem above: the waist is then no knuckle (no false separation there).
      const core::Vec2 d = points[1] - points[0];
      const double stem = std::atan2(d.y(), std::max(d.x(), 0.0));
      const double deadrise =
          std::max(options.contour.min_deadrise, stem - 0.8 * options.contour.knuckle_angle);
      if (points[0].x() > 0.0 && deadrise < 0.5 * core::kPi) {
        points.insert(points.begin(), core::Vec2(0.0, points[0].y() - points[0].x() * std::tan(deadrise)));
      }
    }
  }
  try {
    SectionContour contour = SectionContour::from_offsets(points, options.contour, &substitutions);
    // The deck edge keeps its height in from_offsets; the keel may be lowered by the
    // minimum-deadrise tilt, so the GWM keel is found from the top.
    const double keel_height = points.back().y() - contour.vertices().back().y();
    return {cut.x, keel_height, std::move(contour), std::move(substitutions)};
  } catch (const core::InputError& error) {
    throw core::InputError("", 0, key, fmt::format("section at x = {} m: {}", x_user, error.what()));
  }
}

WaveAtSection wave_at_section(const waves::IncidentWave& wave, double x, double t, double speed,
                              RelativeVelocity definition, double time_step) {
  // (b) follows the earth-fixed point that is at ship-frame x at time t: x − U (t' − t).
  const double drift = definition == RelativeVelocity::earth_fixed_strip ? speed * time_step : 0.0;
  const double before = wave.elevation(x + drift, 0.0, t - time_step);
  const double now = wave.elevation(x, 0.0, t);
  const double after = wave.elevation(x - drift, 0.0, t + time_step);
  return {now, (after - before) / (2.0 * time_step), (after - 2.0 * now + before) / (time_step * time_step)};
}

SectionState relative_motion(double x, double keel_height, double reference_x, const HeavePitchMotion& rigid,
                             const ElasticDeflection& elastic, const WaveAtSection& wave, double speed,
                             RelativeVelocity definition) {
  const double arm = x - reference_x;
  const double keel = keel_height + rigid.heave - arm * rigid.pitch + elastic.deflection;
  double keel_velocity = rigid.heave_velocity - arm * rigid.pitch_velocity + elastic.velocity;
  double keel_acceleration = rigid.heave_acceleration - arm * rigid.pitch_acceleration + elastic.acceleration;
  if (definition == RelativeVelocity::earth_fixed_strip) {
    keel_velocity += speed * rigid.pitch - speed * elastic.slope;
    keel_acceleration += 2.0 * speed * rigid.pitch_velocity - 2.0 * speed * elastic.slope_velocity +
                         speed * speed * elastic.curvature;
  }
  return {wave.elevation - keel, wave.rate - keel_velocity, wave.acceleration - keel_acceleration};
}

std::vector<SlammingRegion> ShipSlammingSectionsOptions::resolved_regions() const {
  if (!regions.empty()) return regions;
  return {SlammingRegion{x_range, num_sections}};
}

void ShipSlammingSectionsOptions::validate() const {
  std::vector<core::InputProblem> problems;
  auto problem = [&](std::string key, std::string message) {
    problems.push_back({"", 0, 0, std::move(key), std::move(message)});
  };
  auto check_region = [&](const SlammingRegion& r, const std::string& prefix,
                          const std::string& sections_key) {
    if (r.num_sections < 1)
      problem(sections_key, fmt::format("expected at least 1 section, found {}", r.num_sections));
    if (!(std::isfinite(r.x_range[0]) && std::isfinite(r.x_range[1]) && r.x_range[0] < r.x_range[1])) {
      problem(prefix + "x_range", fmt::format("expected [x_aft, x_fore] with x_aft < x_fore, found [{}, {}]",
                                              r.x_range[0], r.x_range[1]));
    }
  };
  if (regions.empty()) {
    check_region({x_range, num_sections}, "slamming.", "slamming.sections");
  } else {
    for (std::size_t i = 0; i < regions.size(); ++i) {
      const std::string prefix = fmt::format("slamming.regions[{}].", i);
      check_region(regions[i], prefix, prefix + "sections");
      if (i > 0 && regions[i].x_range[0] < regions[i - 1].x_range[1]) {
        problem(prefix + "x_range",
                fmt::format("regions must be sorted by x and not overlap: x_aft = {} is below the previous "
                            "region's x_fore = {}",
                            regions[i].x_range[0], regions[i - 1].x_range[1]));
      }
    }
  }
  if (table.num_contact_points < kMinContactPoints) {
    problem("slamming.contact_points",
            fmt::format("expected at least {} contact points (fewer resolve neither the rise-up W(h) nor the "
                        "offset rule), found {}",
                        kMinContactPoints, table.num_contact_points));
  }
  if (table.num_body_nodes < 8) {
    problem("slamming.body_nodes",
            fmt::format("expected at least 8 body nodes, found {}", table.num_body_nodes));
  }
  if (!(density > 0.0)) problem("slamming.density", fmt::format("expected ρ > 0 kg/m³, found {}", density));
  if (!(gravity > 0.0)) problem("gravity", fmt::format("expected g > 0 m/s², found {}", gravity));
  if (!std::isfinite(forward_speed)) problem("speed", "expected a finite forward speed");
  if (!problems.empty()) throw core::InputError(std::move(problems));
}

std::vector<std::shared_ptr<const ContactPointTable>> preprocess_tables(
    const std::vector<SectionContour>& contours, const ContactPointTableOptions& options,
    const std::filesystem::path& cache_directory, TablePreprocessing* report,
    std::vector<std::string>* failures) {
  const auto start = std::chrono::steady_clock::now();
  const std::size_t n = contours.size();
  // Identical contours (a prismatic stretch) share one table.
  std::vector<std::size_t> owner(n);
  std::vector<std::size_t> distinct;
  std::map<std::uint64_t, std::vector<std::size_t>> by_key;
  for (std::size_t i = 0; i < n; ++i) {
    auto& candidates = by_key[table_cache_key(contours[i], options)];
    owner[i] = i;
    for (std::size_t j : candidates) {
      if (contours[j].vertices() == contours[i].vertices() &&
          contours[j].separation_vertex() == contours[i].separation_vertex()) {
        owner[i] = j;
        break;
      }
    }
    if (owner[i] == i) {
      candidates.push_back(i);
      distinct.push_back(i);
    }
  }
  std::vector<std::shared_ptr<const ContactPointTable>> tables(n);
  std::vector<std::exception_ptr> errors(n);
  std::vector<int> outcome(n, 0);  // 1 computed, 2 loaded, 3 recovered
  const auto count = static_cast<long long>(distinct.size());
#pragma omp parallel for schedule(dynamic)
  for (long long k = 0; k < count; ++k) {
    const std::size_t i = distinct[static_cast<std::size_t>(k)];
    try {
      if (!cache_directory.empty()) {
        TableCacheLoad cached = load_cached_table(cache_directory, contours[i], options);
        if (cached.table) {
          tables[i] = std::move(cached.table);
          outcome[i] = 2;
          continue;
        }
        if (cached.bad_file) {
          core::warn("slamming table cache: {}; the table is recomputed", cached.reason);
          outcome[i] = 3;
        }
      }
      tables[i] = std::make_shared<const ContactPointTable>(contours[i], options);
      check_finite(*tables[i]);
      if (outcome[i] == 0) outcome[i] = 1;
      if (!cache_directory.empty()) (void)store_cached_table(cache_directory, *tables[i], std::to_string(i));
    } catch (...) {
      tables[i].reset();
      errors[i] = std::current_exception();
    }
  }
  if (failures != nullptr) failures->assign(n, "");
  for (std::size_t i = 0; i < n; ++i) {
    if (!errors[i]) continue;
    if (failures == nullptr) std::rethrow_exception(errors[i]);
    try {
      std::rethrow_exception(errors[i]);
    } catch (const std::exception& e) {
      (*failures)[i] = e.what();
    }
  }
  TablePreprocessing r;
  for (std::size_t i = 0; i < n; ++i) {
    if (owner[i] != i) {
      tables[i] = tables[owner[i]];
      if (failures != nullptr) (*failures)[i] = (*failures)[owner[i]];
      ++r.shared;
    }
    r.computed += outcome[i] == 1 || outcome[i] == 3 ? 1 : 0;
    r.loaded += outcome[i] == 2 ? 1 : 0;
    r.recovered += outcome[i] == 3 ? 1 : 0;
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (report != nullptr) *report = r;
  return tables;
}

void ShipSlammingSections::check(const geometry::HullMesh& hull, const ShipSlammingSectionsOptions& options) {
  const ShipSlammingSections geometry_only(hull, options, GeometryOnly{});
}

ShipSlammingSections::ShipSlammingSections(const geometry::HullMesh& hull,
                                           const ShipSlammingSectionsOptions& options)
    : ShipSlammingSections(hull, options, GeometryOnly{}) {
  build_tables(hull);
}

ShipSlammingSections::ShipSlammingSections(const geometry::HullMesh& hull,
                                           const ShipSlammingSectionsOptions& options, GeometryOnly /*tag*/)
    : options_(options) {
  options_.validate();
  const auto regions = options_.resolved_regions();
  std::vector<double> stations;
  std::vector<std::string> keys;
  for (std::size_t r = 0; r < regions.size(); ++r) {
    const auto& region = regions[r];
    const double width = (region.x_range[1] - region.x_range[0]) / static_cast<double>(region.num_sections);
    for (int i = 0; i < region.num_sections; ++i) {
      const double a = region.x_range[0] + width * static_cast<double>(i);
      const double b = i + 1 == region.num_sections ? region.x_range[1] : a + width;
      strips_.push_back({a, b});
      stations.push_back(0.5 * (a + b));
      keys.push_back(options_.regions.empty() ? std::string("slamming.x_range")
                                              : fmt::format("slamming.regions[{}].x_range", r));
    }
  }
  // Cut and convert in parallel (cut_section is pure); every bad station is reported.
  ShipSectionOptions section_options = options_.section;
  section_options.message_x_offset = options_.message_offset.x();
  const std::size_t n = stations.size();
  std::vector<geometry::SectionContour> cuts(n);
  std::vector<std::optional<ShipSection>> converted(n);
  std::vector<std::optional<core::InputError>> problems(n);
  std::vector<std::exception_ptr> errors(n);
  const auto count = static_cast<long long>(n);
#pragma omp parallel for schedule(dynamic)
  for (long long k = 0; k < count; ++k) {
    const auto i = static_cast<std::size_t>(k);
    try {
      cuts[i] = geometry::cut_section(hull, stations[i], options_.cut);
      converted[i] = ship_section_from_cut(cuts[i], section_options, keys[i]);
    } catch (const core::InputError& e) {
      problems[i] = e;
    } catch (...) {
      errors[i] = std::current_exception();
    }
  }
  for (const auto& e : errors) {
    if (e) std::rethrow_exception(e);
  }
  std::vector<core::InputProblem> all;
  for (const auto& p : problems) {
    if (p) all.insert(all.end(), p->problems().begin(), p->problems().end());
  }
  if (!all.empty()) throw core::InputError(std::move(all));

  sections_.reserve(n);
  for (auto& s : converted) sections_.push_back(std::move(*s));
  cuts_ = std::move(cuts);
  keys_ = std::move(keys);
  stations_ = std::move(stations);
  // Bad sensors are reported before the tables are built (the costly part).
  place_sensors(hull, pressure_sensors_, force_sensors_);
}

void ShipSlammingSections::build_tables(const geometry::HullMesh& hull) {
  const std::size_t n = sections_.size();
  const auto& cuts = cuts_;
  const auto& keys = keys_;
  const auto& stations = stations_;
  auto& pressure_sensors = pressure_sensors_;
  auto& force_sensors = force_sensors_;
  std::vector<SectionContour> contours;
  contours.reserve(n);
  for (const auto& s : sections_) contours.push_back(s.contour);
  std::vector<std::string> failures;
  auto tables =
      preprocess_tables(contours, options_.table, options_.cache_directory, &preprocessing_, &failures);
  // Retry failed tables on coarser contours (fewer, longer sides for the parameter problem).
  ShipSectionOptions coarser = options_.section;
  coarser.message_x_offset = options_.message_offset.x();
  for (int attempt = 0;; ++attempt) {
    std::vector<std::size_t> failed;
    for (std::size_t i = 0; i < n; ++i)
      if (!tables[i]) failed.push_back(i);
    if (failed.empty()) break;
    if (attempt == kTableRetries) {
      const std::size_t i = failed.front();
      throw core::NumericalError(fmt::format(
          "slamming section at x = {} m: its GWM table cannot be built ({}), also with the "
          "contour simplified to "
          "{:.3g} of its girth ({} section(s) failed)",
          stations[i] - options_.message_offset.x(), failures[i], coarser.simplify_tolerance, failed.size()));
    }
    coarser.simplify_tolerance = coarser.simplify_tolerance > 0.0 ? 2.0 * coarser.simplify_tolerance : 1e-3;
    std::vector<SectionContour> retry;
    for (std::size_t i : failed) {
      const std::string what = fmt::format(
          "section at x = {:.4g} m: the GWM table failed ({}); retried with the contour simplified to {:.3g} "
          "of "
          "its girth",
          stations[i] - options_.message_offset.x(), failures[i], coarser.simplify_tolerance);
      core::warn("slamming: {}", what);
      ShipSection s = ship_section_from_cut(cuts[i], coarser, keys[i]);
      s.substitutions.insert(s.substitutions.begin(), what);
      sections_[i] = std::move(s);
      retry.push_back(sections_[i].contour);
    }
    TablePreprocessing more;
    std::vector<std::string> retry_failures;
    const auto retried =
        preprocess_tables(retry, options_.table, options_.cache_directory, &more, &retry_failures);
    for (std::size_t k = 0; k < failed.size(); ++k) {
      tables[failed[k]] = retried[k];
      failures[failed[k]] = retry_failures[k];
    }
    preprocessing_.computed += more.computed;
    preprocessing_.loaded += more.loaded;
    preprocessing_.recovered += more.recovered;
    preprocessing_.shared += more.shared;
    preprocessing_.seconds += more.seconds;
    preprocessing_.retried += static_cast<int>(failed.size());
  }
  // Start from the calm-water position: the first entry of an immersed section starts at its
  // draught (offset rule with A = −z_k0), not at A = 0.
  // A retried section has a coarser contour: its sensors' girths are found on it again.
  if (preprocessing_.retried > 0) place_sensors(hull, pressure_sensors, force_sensors);
  slamming_.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    slamming_.emplace_back(tables[i], options_.density, options_.gravity, std::move(pressure_sensors[i]),
                           std::move(force_sensors[i]));
    slamming_.back().restore({false, false, 0.0, -sections_[i].keel_height});
  }
  cuts_.clear();
  pressure_sensors_.clear();
  force_sensors_.clear();
}

void ShipSlammingSections::place_sensors(const geometry::HullMesh& hull,
                                         std::vector<std::vector<PressureSensor>>& pressure,
                                         std::vector<std::vector<ForceSensor>>& force) {
  const auto& sensors = options_.sensors;
  const std::size_t ns = sections_.size();
  pressure.assign(ns, {});
  force.assign(ns, {});
  placements_.assign(sensors.size(), {});
  pressure_index_.assign(sensors.size(), 0);
  force_index_.assign(sensors.size(), std::string::npos);
  std::vector<core::InputProblem> problems;
  auto problem = [&](std::size_t k, const char* what, std::string message) {
    problems.push_back({"", 0, 0, fmt::format("sensors[{}].{}", k, what), std::move(message)});
  };
  const double dx = options_.message_offset.x();
  const double dz = options_.message_offset.z();
  std::string ranges;
  for (const auto& r : options_.resolved_regions()) {
    ranges +=
        fmt::format("{}[{:.6g}, {:.6g}]", ranges.empty() ? "" : ", ", r.x_range[0] - dx, r.x_range[1] - dx);
  }
  std::map<std::string, std::size_t> names;
  for (std::size_t k = 0; k < sensors.size(); ++k) {
    const ShipSensor& sensor = sensors[k];
    if (sensor.name.empty()) {
      problem(k, "name", "expected a sensor name, found none");
    } else if (const auto [it, inserted] = names.emplace(sensor.name, k); !inserted) {
      problem(k, "name",
              fmt::format("expected a unique name, found '{}' again (sensors[{}])", sensor.name, it->second));
    }
    if (!(sensor.length >= 0.0 && sensor.girth >= 0.0) || (sensor.length > 0.0) != (sensor.girth > 0.0)) {
      problem(k, "size",
              fmt::format("expected a force panel [length, girth] with both > 0 m, found [{}, {}]",
                          sensor.length, sensor.girth));
    }
    const core::Vec3& p = sensor.position;
    const double x_in = p.x() - dx;
    const double z_in = p.z() - dz;
    std::size_t section = ns;
    for (std::size_t i = 0; i < ns; ++i) {
      if (p.x() >= strips_[i][0] && p.x() <= strips_[i][1]) {
        section = i;
        break;
      }
    }
    if (section == ns) {
      problem(k, "position",
              fmt::format("sensor '{}': expected x within the slamming range {} m, found x = {:.6g} m",
                          sensor.name, ranges, x_in));
      continue;
    }
    const geometry::SectionContour cut = geometry::cut_section(hull, p.x(), options_.cut);
    if (cut.points.size() < 2) {
      problem(k, "position",
              fmt::format("sensor '{}': the hull has no section at x = {:.6g} m", sensor.name, x_in));
      continue;
    }
    std::vector<core::Vec2> cut_line;
    cut_line.reserve(cut.points.size());
    for (const auto& c : cut.points) cut_line.emplace_back(c.y, c.z);
    const double tolerance = ShipSlammingSectionsOptions::kSensorHullTolerance * cut.points.back().girth;
    const core::Vec2 point(std::abs(p.y()), p.z());
    const NearestPoint on_hull = nearest_on_polyline(cut_line, point);
    const double deck = cut.points[cut.deck_edge].z;
    if (p.z() > deck + tolerance) {
      problem(k, "position",
              fmt::format("sensor '{}' at z = {:.6g} m is above the deck edge of the hull at x = {:.6g} m "
                          "(z = {:.6g} m)",
                          sensor.name, z_in, x_in, deck - dz));
      continue;
    }
    if (on_hull.distance > tolerance) {
      problem(k, "position",
              fmt::format("sensor '{}' at (x, y, z) = ({:.6g}, {:.6g}, {:.6g}) m is off the hull surface: "
                          "expected it within {:.3g} m ({} % of the girth) of the hull cut at its x, found "
                          "{:.3g} m",
                          sensor.name, x_in, p.y(), z_in, tolerance,
                          100.0 * ShipSlammingSectionsOptions::kSensorHullTolerance, on_hull.distance));
      continue;
    }
    // On the section's GWM contour (heights above its keel).
    const ShipSection& s = sections_[section];
    const NearestPoint on_section =
        nearest_on_polyline(s.contour.vertices(), core::Vec2(point.x(), point.y() - s.keel_height));
    SensorPlacement& placed = placements_[k];
    placed.section = section;
    placed.girth = on_section.arc;
    placed.hull_distance = on_hull.distance;
    placed.section_distance = on_section.distance;
    if (on_section.distance > tolerance) {
      core::warn(
          "sensor '{}': {:.3g} m from the GWM contour of the section at x = {:.6g} m that it reads (the hull "
          "changes over the half strip, or the contour was simplified there); read at girth {:.4g} m",
          sensor.name, on_section.distance, s.x - dx, placed.girth);
    }
    pressure_index_[k] = pressure[section].size();
    pressure[section].push_back({sensor.name, placed.girth});
    if (sensor.is_force_sensor()) {
      const double total = s.contour.total_girth();
      placed.girth_start = placed.girth - 0.5 * sensor.girth;
      placed.girth_end = placed.girth + 0.5 * sensor.girth;
      if (placed.girth_end > total) {
        problem(
            k, "size",
            fmt::format("sensor '{}': the panel reaches girth {:.4g} m, above the deck edge of the section "
                        "at x = {:.6g} m (girth {:.4g} m)",
                        sensor.name, placed.girth_end, s.x - dx, total));
        continue;
      }
      if (placed.girth_start < 0.0) {
        core::warn(
            "sensor '{}': the panel crosses the keel; it is clipped to girth [0, {:.4g}] m of one side",
            sensor.name, placed.girth_end);
        placed.girth_start = 0.0;
      }
      force_index_[k] = force[section].size();
      force[section].push_back({sensor.name, placed.girth_start, placed.girth_end});
    }
  }
  if (!problems.empty()) throw core::InputError(std::move(problems));
}

void ShipSlammingSections::gather_sensors(ShipSlammingLoads& loads) const {
  const std::size_t n = options_.sensors.size();
  ShipSensorLoads& out = loads.sensors;
  for (auto* v : {&out.pressure, &out.pressure_impact, &out.pressure_added_mass, &out.pressure_hydrostatic,
                  &out.force, &out.force_impact, &out.force_added_mass, &out.force_hydrostatic}) {
    v->assign(n, std::numeric_limits<double>::quiet_NaN());
  }
  for (std::size_t k = 0; k < n; ++k) {
    const SectionLoads& l = loads.sections[placements_[k].section];
    const std::size_t p = pressure_index_[k];
    out.pressure[k] = l.sensor_pressure[p];
    out.pressure_impact[k] = l.sensor_pressure_impact[p];
    out.pressure_added_mass[k] = l.sensor_pressure_added_mass[p];
    out.pressure_hydrostatic[k] = l.sensor_pressure_hydrostatic[p];
    const std::size_t f = force_index_[k];
    if (f == std::string::npos) continue;
    const double length = options_.sensors[k].length;
    out.force[k] = length * l.sensor_force[f];
    out.force_impact[k] = length * l.sensor_force_impact[f];
    out.force_added_mass[k] = length * l.sensor_force_added_mass[f];
    out.force_hydrostatic[k] = length * l.sensor_force_hydrostatic[f];
  }
}

void ShipSlammingSections::check_size(std::size_t n, const char* what) const {
  HYDROFLEX_VERIFY(n == sections_.size(),
                   what << ": " << n << " values for " << sections_.size() << " sections");
}

std::vector<SectionState> ShipSlammingSections::relative_motions(
    const HeavePitchMotion& rigid, const std::vector<ElasticDeflection>& elastic,
    const waves::IncidentWave& wave, double t) const {
  if (!elastic.empty()) check_size(elastic.size(), "elastic deflections");
  std::vector<SectionState> states(sections_.size());
  const ElasticDeflection rigid_hull;
  for (std::size_t i = 0; i < sections_.size(); ++i) {
    const auto& s = sections_[i];
    const WaveAtSection w = wave_at_section(wave, s.x, t, options_.forward_speed, options_.relative_velocity);
    states[i] = relative_motion(s.x, s.keel_height, options_.pitch_reference_x, rigid,
                                elastic.empty() ? rigid_hull : elastic[i], w, options_.forward_speed,
                                options_.relative_velocity);
  }
  return states;
}

void ShipSlammingSections::compute(const std::vector<SectionState>& states, ShipSlammingLoads& loads) const {
  check_size(states.size(), "section states");
  loads.sections.resize(states.size());
  loads.applied_force.resize(states.size());
  for (std::size_t i = 0; i < states.size(); ++i) {
    SectionLoads& l = loads.sections[i];
    slamming_[i].compute(states[i], l);
    switch (options_.applied_force) {
      case AppliedSlammingForce::impact:
        loads.applied_force[i] = l.vertical_force_impact;
        break;
      case AppliedSlammingForce::dynamic:
        loads.applied_force[i] = l.vertical_force_impact + l.vertical_force_added_mass;
        break;
      case AppliedSlammingForce::total:
        loads.applied_force[i] = l.vertical_force;
        break;
    }
  }
  gather_sensors(loads);
}

void ShipSlammingSections::commit(const std::vector<SectionState>& states) {
  check_size(states.size(), "section states");
  for (std::size_t i = 0; i < states.size(); ++i) slamming_[i].commit(states[i]);
}

std::vector<SlammingSection::EventState> ShipSlammingSections::event_states() const {
  std::vector<SlammingSection::EventState> events;
  events.reserve(slamming_.size());
  for (const auto& s : slamming_) events.push_back(s.event_state());
  return events;
}

void ShipSlammingSections::restore(const std::vector<SlammingSection::EventState>& events) {
  check_size(events.size(), "section event states");
  for (std::size_t i = 0; i < events.size(); ++i) slamming_[i].restore(events[i]);
}

std::vector<double> project_on_nodes(const std::vector<std::array<double, 2>>& strips,
                                     const std::vector<double>& sectional_force,
                                     const std::vector<double>& node_x) {
  HYDROFLEX_VERIFY(
      strips.size() == sectional_force.size(),
      "project_on_nodes: " << sectional_force.size() << " forces for " << strips.size() << " strips");
  if (node_x.size() < 2) {
    throw core::InputError("", 0, "structure.nodes",
                           fmt::format("expected at least 2 beam nodes, found {}", node_x.size()));
  }
  for (std::size_t j = 1; j < node_x.size(); ++j) {
    if (!(node_x[j] > node_x[j - 1])) {
      throw core::InputError("", 0, "structure.nodes",
                             fmt::format("node x must increase strictly: node {} at {} m follows {} m", j,
                                         node_x[j], node_x[j - 1]));
    }
  }
  std::vector<double> nodal(node_x.size(), 0.0);
  for (std::size_t i = 0; i < strips.size(); ++i) {
    const double a = strips[i][0];
    const double b = strips[i][1];
    if (a < node_x.front() || b > node_x.back()) {
      throw core::InputError("", 0, "structure.nodes",
                             fmt::format("the beam [{}, {}] m does not cover the slamming strip [{}, {}] m",
                                         node_x.front(), node_x.back(), a, b));
    }
    for (std::size_t j = 0; j + 1 < node_x.size(); ++j) {
      const double lo = std::max(a, node_x[j]);
      const double hi = std::min(b, node_x[j + 1]);
      if (hi <= lo) continue;
      const double length = node_x[j + 1] - node_x[j];
      const double mid = 0.5 * (lo + hi);
      nodal[j] += sectional_force[i] * (hi - lo) * (node_x[j + 1] - mid) / length;
      nodal[j + 1] += sectional_force[i] * (hi - lo) * (mid - node_x[j]) / length;
    }
  }
  return nodal;
}

double project_on_mode(const std::vector<std::array<double, 2>>& strips,
                       const std::vector<double>& sectional_force, const std::vector<double>& node_x,
                       const std::vector<double>& mode_shape) {
  if (mode_shape.size() != node_x.size()) {
    throw core::InputError(
        "", 0, "structure.mode_shape",
        fmt::format("expected one value per node ({}), found {}", node_x.size(), mode_shape.size()));
  }
  const std::vector<double> nodal = project_on_nodes(strips, sectional_force, node_x);
  double q = 0.0;
  for (std::size_t j = 0; j < nodal.size(); ++j) q += nodal[j] * mode_shape[j];
  return q;
}

}  // namespace hydroflex::slamming
