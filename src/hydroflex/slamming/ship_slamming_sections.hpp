/// @file
/// ShipSlammingSections: the GWM slamming sections of a ship hull (issue 12 item 4; theory §10).
///
/// Sections are cut from the hull perpendicular to the calm free surface (geometry::cut_section),
/// converted to GWM contours (ship_section_from_cut), preprocessed once each (ContactPointTable, in
/// parallel over sections, optionally through the on-disk cache of contact_point_table_cache.hpp),
/// and stepped together: relative motion from the rigid, elastic and wave motion (seed eqs. 20–22,
/// method.md §4.6), compute() → sectional forces, commit() once per converged step.
///
/// Section order and strips (ship frame, x forward):
///
///     region 0 (stern)          region 1 (bow flare)
///     |--s0--|--s1--|--s2--|    |--s3--|--s4--| …      section i sits at the centre of its strip
///     x_aft            x_fore   x_aft         x_fore   [x_i − Δx_i/2, x_i + Δx_i/2]
///
/// Sensors (ShipSensor) read the section whose strip holds them, at the girth of the contour point
/// nearest to them: they see the same pressure the structure is loaded with over that strip.
///
/// The strips of a region tile it; sectional forces (N/m) are uniform over their strip when they
/// are projected onto beam nodes or modes (project_on_nodes, project_on_mode).
#pragma once

#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hydroflex/geometry/hull_mesh.hpp"
#include "hydroflex/geometry/section_cut.hpp"
#include "hydroflex/slamming/slamming_section.hpp"
#include "hydroflex/waves/incident_wave.hpp"

namespace hydroflex::slamming {

/// A slamming section of a ship: its GWM contour and where it sits.
struct ShipSection {
  double x = 0.0;  ///< station (ship frame), m
  /// z_k0: height of the contour's keel in the calm-water position (< 0 when immersed), m; below
  /// the cut's keel where from_offsets tilted a flat bottom to the minimum deadrise.
  double keel_height = 0.0;
  SectionContour contour;                  ///< keel → deck edge, heights above the keel
  std::vector<std::string> substitutions;  ///< envelopes and tilts made on the way (also warned)
};

/// The contour options of ship sections: the defaults, with keel_strip_girth = 0.05.
[[nodiscard]] inline SectionContourOptions ship_contour_options() {
  SectionContourOptions o;
  o.keel_strip_girth = 0.05;
  return o;
}

/// How a hull cut becomes a GWM section (theory §10.1).
struct ShipSectionOptions {
  /// The GWM contour options, with knuckles in the first 5 % of the girth not taken for chines (a
  /// flat keel strip or the V closing a cut; SectionContourOptions::keel_strip_girth).
  SectionContourOptions contour = ship_contour_options();
  /// Douglas–Peucker tolerance, relative to the girth of the cut: the GWM contour keeps every cut
  /// point within this distance (the cut of an STL hull has 50–100 vertices, some 10⁻⁵ m apart,
  /// which the Schwarz–Christoffel parameter problem does not resolve). 0: no simplification.
  double simplify_tolerance = 1e-3;
  /// A bulb below a waist (half-breadth falling below the bulb's and rising above it again
  /// higher up) whose narrowest point is below z = bulb_level is left out: the section starts at
  /// the waist, closed below it by a V whose sides turn into the stem by 0.8 × knuckle_angle (no
  /// false knuckle). The monotone envelope would otherwise end the wetted range at the bulb's
  /// maximum breadth, and the flare above could never slam.
  bool start_above_bulb = true;
  double bulb_level = 0.0;  ///< m, earth frame (calm waterline)
  /// Subtracted from the station x in warnings and errors (ShipSlammingSectionsOptions::message_offset):
  /// they quote the user's frame.
  double message_x_offset = 0.0;
};

/// Converts a cut of a hull placed in the earth frame (calm waterplane z = 0, port–starboard
/// symmetric, the port half y ≥ 0 of the cut) into a GWM section: simplified, heights that fall
/// along the contour (an overhang facing down) raised to the running maximum, a submerged bulb
/// left out (options), then from_offsets makes the monotone envelope and the minimum deadrise.
/// Each substitution is reported and warned. Throws core::InputError with `key` when the cut is
/// empty (the station misses the hull) or the contour has no height.
[[nodiscard]] ShipSection ship_section_from_cut(const geometry::SectionContour& cut,
                                                const ShipSectionOptions& options, const std::string& key);

/// ḣ and ḧ of method.md §4.6: (a) ship-fixed section (the seed's choice) or (b) earth-fixed strip.
enum class RelativeVelocity { ship_fixed, earth_fixed_strip };
[[nodiscard]] std::string_view to_string(RelativeVelocity definition);
[[nodiscard]] std::optional<RelativeVelocity> relative_velocity_from_string(std::string_view name);

/// Which parts of the GWM sectional force are handed to the structure (theory §10.4: with the
/// Rankine and Froude–Krylov/restoring pressures in the same run, only the impact part).
enum class AppliedSlammingForce {
  impact,   ///< ρ ḣ² (Pv0 + N Pc) part only (default: no counterpart in the linear flow)
  dynamic,  ///< impact + added-mass (ρ ḧ Pw) parts
  total,    ///< impact + added-mass + hydrostatic (stand-alone strip runs without a flow solver)
};
[[nodiscard]] std::string_view to_string(AppliedSlammingForce parts);
[[nodiscard]] std::optional<AppliedSlammingForce> applied_slamming_force_from_string(std::string_view name);

/// Heave ξ3 (m, up) and pitch ξ5 (rad, bow down, method.md §1.3) with their rates, pitch about
/// the reference station x_ref.
struct HeavePitchMotion {
  double heave = 0.0, heave_velocity = 0.0, heave_acceleration = 0.0;
  double pitch = 0.0, pitch_velocity = 0.0, pitch_acceleration = 0.0;
};

/// Elastic vertical deflection w_e (m, up) at a section and its derivatives. Slope and curvature
/// (∂/∂x) enter only the earth-fixed strip definition (b).
struct ElasticDeflection {
  double deflection = 0.0;      ///< w_e
  double velocity = 0.0;        ///< ẇ_e
  double acceleration = 0.0;    ///< ẅ_e
  double slope = 0.0;           ///< w_e'
  double slope_velocity = 0.0;  ///< ẇ_e'
  double curvature = 0.0;       ///< w_e''
};

/// Incident-wave elevation at a section and its first two time derivatives, taken in the frame of
/// the chosen definition: ∂/∂t in the ship frame (a), (∂t − U∂x) (b).
struct WaveAtSection {
  double elevation = 0.0;
  double rate = 0.0;
  double acceleration = 0.0;
};

/// ζ_I at (x, y = 0) and its derivatives by central differences over ±`time_step` (s) — along the
/// ship frame's x = const for (a), along the earth-fixed point x − U(t' − t) for (b); error
/// O((ω time_step)²) relative. Works for any IncidentWave (ramped, irregular).
[[nodiscard]] WaveAtSection wave_at_section(const waves::IncidentWave& wave, double x, double t, double speed,
                                            RelativeVelocity definition, double time_step = 1e-3);

/// Relative motion of the section at x (seed eqs. 20–22, method.md §4.6), a pure function:
///   z_keel = z_k0 + ξ3 − (x − x_ref) ξ5 + w_e,   h = ζ_I − z_keel,
///   (a) ḣ = ∂tζ_I − (ξ̇3 − (x − x_ref) ξ̇5 + ẇ_e),   ḧ = ∂t²ζ_I − (ξ̈3 − (x − x_ref) ξ̈5 + ẅ_e);
///   (b) ḣ = Dζ_I − (ξ̇3 − (x − x_ref) ξ̇5 + U ξ5 + ẇ_e − U w_e'),
///       ḧ = D²ζ_I − (ξ̈3 − (x − x_ref) ξ̈5 + 2U ξ̇5 + ẅ_e − 2U ẇ_e' + U² w_e''),  D = ∂t − U∂x.
[[nodiscard]] SectionState relative_motion(double x, double keel_height, double reference_x,
                                           const HeavePitchMotion& rigid, const ElasticDeflection& elastic,
                                           const WaveAtSection& wave, double speed,
                                           RelativeVelocity definition);

/// A hull sensor (theory §10.5). A pressure gauge at a point of the hull surface, or, with a
/// panel `length` × `girth` > 0, a force panel centred there that measures the normal force of
/// the GWM pressure over its area (the seed's force sensors on the bow flare).
struct ShipSensor {
  std::string name;
  core::Vec3 position = core::Vec3::Zero();  ///< m, in the frame of the hull given to ShipSlammingSections
  double length = 0.0;                       ///< panel extent along x, m (0: pressure sensor)
  double girth = 0.0;                        ///< panel extent along the girth, m (0: pressure sensor)
  [[nodiscard]] bool is_force_sensor() const { return length > 0.0 && girth > 0.0; }
  [[nodiscard]] double area() const { return length * girth; }
};

/// Where a ShipSensor reads the loads: the section whose strip holds its x (theory §10.5).
struct SensorPlacement {
  std::size_t section = 0;   ///< index of the section
  double girth = 0.0;        ///< girth from the section's GWM keel of the contour point nearest the sensor, m
  double girth_start = 0.0;  ///< force panel on the section's girth, m (clipped at the keel)
  double girth_end = 0.0;    ///< m
  double hull_distance = 0.0;  ///< distance of the sensor from the hull cut at its own x, m
  /// Distance from the section's GWM contour (the hull's change of shape over the half strip, a
  /// left-out bulb, the envelope), m.
  double section_distance = 0.0;
};

/// Loads of the sensors for one trial state, one value per sensor (the sensor order of the
/// options). Pressures in Pa at the sensor's girth; forces in N: the section's normal force per
/// length over the panel's girth interval times the panel length (NaN for pressure sensors).
struct ShipSensorLoads {
  std::vector<double> pressure, pressure_impact, pressure_added_mass, pressure_hydrostatic;
  std::vector<double> force, force_impact, force_added_mass, force_hydrostatic;
};

/// Mean of the `count` largest distinct peaks of a series (theory §10.5): the peaks are the maxima
/// of the excursions of the series above `level_fraction` times its largest value (an excursion:
/// a maximal run of samples above that level), so the wiggles of one slam count once. Fewer
/// excursions than `count`: the mean of those there are; none (a series ≤ 0 or empty, NaN
/// ignored): 0.
[[nodiscard]] double mean_of_largest_peaks(const std::vector<double>& series, std::size_t count = 3,
                                           double level_fraction = 0.1);

/// A stretch of hull with its own sections.
struct SlammingRegion {
  std::array<double, 2> x_range{0.0, 0.0};  ///< [x_aft, x_fore], m
  int num_sections = 41;
};

struct ShipSlammingSectionsOptions {
  /// Used when `regions` is empty: one region x_range with num_sections sections.
  int num_sections = 41;
  std::array<double, 2> x_range{0.0, 0.0};
  /// Several regions (bow flare, stern), sorted by x and not overlapping.
  std::vector<SlammingRegion> regions;
  /// table.num_contact_points ≥ kMinContactPoints (key "slamming.contact_points").
  ContactPointTableOptions table;
  ShipSectionOptions section;
  geometry::SectionOptions cut;
  /// Directory of the table cache; empty: no cache.
  std::filesystem::path cache_directory;
  double density = 1025.0;
  double gravity = core::kGravity;
  double forward_speed = 0.0;      ///< U, m/s
  double pitch_reference_x = 0.0;  ///< x_ref of the pitch rotation, m
  RelativeVelocity relative_velocity = RelativeVelocity::ship_fixed;
  AppliedSlammingForce applied_force = AppliedSlammingForce::impact;
  /// Pressure and force sensors (keys "sensors[i].…"); they read the loads and do not change them.
  std::vector<ShipSensor> sensors;
  /// A sensor farther than this fraction of the hull cut's girth from the hull surface (at its own
  /// x) is bad input (theory §10.5).
  static constexpr double kSensorHullTolerance = 0.01;
  /// Subtracted from the sensor x and z in messages: the offset of the frame of `hull` from the
  /// caller's input frame (the case's hull file frame), so that errors quote the user's numbers.
  core::Vec3 message_offset = core::Vec3::Zero();

  static constexpr int kMinContactPoints = 10;
  /// The regions actually used (x_range / num_sections when `regions` is empty).
  [[nodiscard]] std::vector<SlammingRegion> resolved_regions() const;
  /// Collects every problem, then throws core::InputError (keys "slamming.sections",
  /// "slamming.x_range", "slamming.regions[i].x_range", "slamming.regions[i].sections",
  /// "slamming.contact_points", "slamming.body_nodes", "slamming.density", "gravity").
  void validate() const;
};

/// What the table preprocessing did.
struct TablePreprocessing {
  int computed = 0;      ///< tables built (distinct geometries)
  int loaded = 0;        ///< tables read from the cache
  int recovered = 0;     ///< bad cache files replaced by a recomputed table (each warned)
  int shared = 0;        ///< sections reusing the table of an identical section
  int retried = 0;       ///< rebuilds of a failed table on a coarser contour (each warned)
  double seconds = 0.0;  ///< wall time of the preprocessing
};

/// Loads of all sections for one trial state.
struct ShipSlammingLoads {
  std::vector<SectionLoads> sections;  ///< per section: total and its impact, added-mass, hydrostatic parts
  std::vector<double> applied_force;   ///< N/m, vertical, upward: the part options.applied_force selects
  ShipSensorLoads sensors;             ///< one value per options.sensors entry
};

class ShipSlammingSections {
 public:
  /// Cuts `hull` (earth frame, calm waterplane z = 0, x forward; see ship_section_from_cut) at the
  /// stations of the options and preprocesses the tables. Throws core::InputError for bad options
  /// and for a station where the hull has no section (key of its region's x_range). A section
  /// whose table fails (the Schwarz–Christoffel map of a many-vertex contour) is simplified again
  /// with the tolerance doubled, up to kTableRetries times, each warned; then core::NumericalError.
  /// Each section starts in the calm-water position (last committed penetration −z_k0), so that
  /// the first entry of an immersed section starts at its draught (offset rule). Bad sensors
  /// (keys "sensors[i].name", ".position", ".size"; theory §10.5) are reported before the tables
  /// are built.
  static constexpr int kTableRetries = 3;
  ShipSlammingSections(const geometry::HullMesh& hull, const ShipSlammingSectionsOptions& options);
  /// What `hydroflex check` can say without the tables: cuts every station, converts the cuts and
  /// places every sensor, throwing the constructor's core::InputError for a bad option, station or
  /// sensor. No table is built (cheap).
  static void check(const geometry::HullMesh& hull, const ShipSlammingSectionsOptions& options);

  [[nodiscard]] std::size_t num_sections() const { return sections_.size(); }
  [[nodiscard]] const ShipSection& section(std::size_t i) const { return sections_[i]; }
  [[nodiscard]] const std::vector<std::array<double, 2>>& strips() const { return strips_; }
  [[nodiscard]] const SlammingSection& slamming_section(std::size_t i) const { return slamming_[i]; }
  [[nodiscard]] const ShipSlammingSectionsOptions& options() const { return options_; }
  [[nodiscard]] const TablePreprocessing& preprocessing() const { return preprocessing_; }
  /// One per options().sensors entry.
  [[nodiscard]] const std::vector<SensorPlacement>& sensor_placements() const { return placements_; }

  /// Relative motion of every section (pure). `elastic` is empty (rigid hull) or one per section;
  /// the wave is sampled by wave_at_section at the sections' x.
  [[nodiscard]] std::vector<SectionState> relative_motions(const HeavePitchMotion& rigid,
                                                           const std::vector<ElasticDeflection>& elastic,
                                                           const waves::IncidentWave& wave, double t) const;
  /// Loads for trial states, one per section (pure; `loads` is reused). Not thread-safe on one
  /// object: each SlammingSection keeps scratch arrays (as SlammingSection::compute).
  void compute(const std::vector<SectionState>& states, ShipSlammingLoads& loads) const;
  /// Accepts a converged step (event start, end, separation of each section).
  void commit(const std::vector<SectionState>& states);
  /// The sections' event states (the checkpoint of a resumable run), and their restore.
  [[nodiscard]] std::vector<SlammingSection::EventState> event_states() const;
  void restore(const std::vector<SlammingSection::EventState>& events);

 private:
  struct GeometryOnly {};
  ShipSlammingSections(const geometry::HullMesh& hull, const ShipSlammingSectionsOptions& options,
                       GeometryOnly /*tag*/);
  void check_size(std::size_t n, const char* what) const;
  /// The tables of the converted sections (retrying failed ones on coarser contours), then the
  /// SlammingSections.
  void build_tables(const geometry::HullMesh& hull);
  /// Places every sensor (InputError with every bad one) and gives each section its sensors.
  void place_sensors(const geometry::HullMesh& hull, std::vector<std::vector<PressureSensor>>& pressure,
                     std::vector<std::vector<ForceSensor>>& force);
  void gather_sensors(ShipSlammingLoads& loads) const;
  ShipSlammingSectionsOptions options_;
  std::vector<ShipSection> sections_;
  std::vector<std::array<double, 2>> strips_;
  std::vector<SlammingSection> slamming_;
  TablePreprocessing preprocessing_;
  // Construction only (between the geometry and the tables): the raw cuts, their option keys and
  // stations, the sensors of each section.
  std::vector<geometry::SectionContour> cuts_;
  std::vector<std::string> keys_;
  std::vector<double> stations_;
  std::vector<std::vector<PressureSensor>> pressure_sensors_;
  std::vector<std::vector<ForceSensor>> force_sensors_;
  std::vector<SensorPlacement> placements_;
  /// Index of each sensor among its section's pressure sensors and force sensors (or npos).
  std::vector<std::size_t> pressure_index_, force_index_;
};

/// Builds one table per contour in parallel (OpenMP); identical contours share one table; with a
/// non-empty `cache_directory` each table is loaded from the cache or computed and stored, and a
/// bad cache file is recomputed with a warning. A table that cannot be built rethrows its error,
/// or, with `failures` given, leaves a null table and its message in (*failures)[i].
[[nodiscard]] std::vector<std::shared_ptr<const ContactPointTable>> preprocess_tables(
    const std::vector<SectionContour>& contours, const ContactPointTableOptions& options,
    const std::filesystem::path& cache_directory, TablePreprocessing* report = nullptr,
    std::vector<std::string>* failures = nullptr);

/// Consistent loads on beam nodes at `node_x` (strictly increasing) of sectional forces f_i
/// (N/m) uniform over strips [a_i, b_i]: F_j = Σ_i f_i ∫_{a_i}^{b_i} N_j(x) dx with the linear
/// (hat) shape functions N_j of the nodes. Keeps the total force and its first moment. Throws
/// core::InputError (key "structure.nodes") when the nodes do not cover every strip.
[[nodiscard]] std::vector<double> project_on_nodes(const std::vector<std::array<double, 2>>& strips,
                                                   const std::vector<double>& sectional_force,
                                                   const std::vector<double>& node_x);

/// Generalised force Q_k = ∫ f(x) w_k(x) dx of the strip forces on a mode shape sampled at the
/// nodes (linear between them): Σ_j F_j w_k(x_j) with F from project_on_nodes, which is exact.
[[nodiscard]] double project_on_mode(const std::vector<std::array<double, 2>>& strips,
                                     const std::vector<double>& sectional_force,
                                     const std::vector<double>& node_x,
                                     const std::vector<double>& mode_shape);

}  // namespace hydroflex::slamming
