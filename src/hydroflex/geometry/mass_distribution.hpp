/// @file
/// Mass properties of a hull (issue 10 item 3): a lumped body (mass, centre of gravity, radii of
/// gyration) or a mass distribution of segments or stations, each a rigid element with its mass,
/// centre of gravity and inertia tensor about that centre. Gives the total mass, the centre of
/// gravity, the 6 × 6 rigid-body mass matrix about any reference point, the mass forward of a cut
/// (for sectional loads), and the check of the masses against the hull's hydrostatics.
///
/// Why in geometry/: the mass properties are rigid-body data of the hull, read beside it and
/// checked against its hydrostatics (hydrostatics.hpp); both the hydrodynamics (rankine/, the rigid
/// mass matrix of the motions) and the structure (structure/, sectional loads by force summation)
/// need them, and geometry is the lowest module that both depend on (docs/developer/overview.md).
///
/// Elements are lumped at their centres of gravity: the mass forward of a cut x_c is the sum over
/// the elements whose centre of gravity lies at x > x_c. This is exact for cuts at segment joints
/// (x_connection of the segmented-model files) and, for a station list, within half a station.
/// Equations: docs/theory/structure.md §8.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "hydroflex/core/error.hpp"
#include "hydroflex/geometry/hull_mesh.hpp"
#include "hydroflex/geometry/hydrostatics.hpp"

namespace hydroflex::geometry {

/// 6 × 6 rigid-body mass matrix about `reference` (dof order surge…yaw, rotations about axes
/// through `reference`) of a body of mass m with its centre of gravity at `cog` and inertia tensor
/// `inertia_about_cog` (kg m², about axes through the centre of gravity parallel to x, y, z):
/// [[m I, −m [r]×], [m [r]×, I_G + m (|r|² 1 − r rᵀ)]] with r = cog − reference.
[[nodiscard]] core::MatrixX rigid_mass_matrix(double mass, const Vec3& cog,
                                              const Eigen::Matrix3d& inertia_about_cog,
                                              const Vec3& reference = Vec3::Zero());

/// One rigid element of a mass distribution (a segment of a segmented model, or a station).
struct MassElement {
  std::string label;                                         ///< e.g. "S4"
  double mass = 0.0;                                         ///< kg
  Vec3 centre_of_gravity = Vec3::Zero();                     ///< m
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();         ///< about its centre of gravity, kg m²
  double x_fore = std::numeric_limits<double>::quiet_NaN();  ///< fore end (x_connection), NaN if unknown, m
};

/// Mass and centre of gravity of part of a distribution.
struct MassPart {
  double mass = 0.0;                      ///< kg
  Vec3 centre_of_gravity = Vec3::Zero();  ///< m (zero when the part is empty)
  std::size_t num_elements = 0;
};

/// A rigid body's mass as a list of elements (a single element for a lumped `mass:` description).
class MassDistribution {
 public:
  MassDistribution() = default;
  /// @throws core::InputError (naming `source` and the element) for a non-positive or non-finite
  /// mass, a non-finite centre of gravity or an inertia tensor that is not symmetric positive
  /// semi-definite.
  explicit MassDistribution(std::vector<MassElement> elements, std::string source = "");
  /// The `mass:` description: mass, centre of gravity and radii of gyration (m) about axes through
  /// the centre of gravity parallel to x, y, z.
  static MassDistribution lumped(double mass, const Vec3& cog, const Vec3& radii_of_gyration);

  [[nodiscard]] const std::vector<MassElement>& elements() const { return elements_; }
  [[nodiscard]] const std::string& source() const { return source_; }
  [[nodiscard]] double total_mass() const;
  [[nodiscard]] Vec3 centre_of_gravity() const;
  /// Σ of the elements' rigid mass matrices about `reference` (6 × 6).
  [[nodiscard]] core::MatrixX mass_matrix(const Vec3& reference = Vec3::Zero()) const;
  /// Elements with centre of gravity at x > cut_x.
  [[nodiscard]] MassPart forward_of(double cut_x) const;
  /// The same masses in another frame: positions moved by `offset` (e.g. from "x from AP, z from
  /// the base line" to the ship frame of method.md §1: origin on the waterplane below the CoG).
  [[nodiscard]] MassDistribution translated(const Vec3& offset) const;
  /// The same masses in the ship frame of method.md §1: shifted so that the centre of gravity lies
  /// at x = y = 0 and the calm waterline (at height `waterline_z` in the current frame, e.g. the
  /// draft when z is measured from the base line) at z = 0. The shift is returned in `offset` when
  /// given: apply the same to the hull mesh.
  [[nodiscard]] MassDistribution in_ship_frame(double waterline_z, Vec3* offset = nullptr) const;

 private:
  std::vector<MassElement> elements_;
  std::string source_;
};

/// Reads a mass distribution CSV in the format of ../shared/validation/issc2021_6750teu_segment_masses.csv
/// (`#` comment lines, then the header): columns segment (label), mass_kg, x_cog_m, y_cog_m,
/// z_cog_m, Ixx, Iyy, Izz, Ixz (kg m², about the element's centre of gravity) and optionally
/// x_connection_m (fore end; may be empty for the foremost segment). Positions stay in the file's
/// frame; use translated() to move them to the ship frame. A station list is the same format with
/// one row per station. Ixz is read as the xz component of the inertia tensor, −∫(x − x_G)(z − z_G) dm:
/// with it the segments of the ISSC file add up to the benchmark's published Rxz = −0.11 m
/// (docs/theory/structure.md §8).
/// @throws core::InputError naming the file, line and column for a missing column or a bad value.
[[nodiscard]] MassDistribution read_mass_distribution(const std::filesystem::path& csv);

/// Consistency of a mass distribution with the hydrostatics of the hull at its floating position
/// (both in the same frame): |m − ρ∇|/ρ∇ and |x_G − x_B|/L_wl must not exceed `tolerance`
/// (1 % by default, issue 10). Returns one problem per violation (file = the distribution's
/// source, key = `key_path`), empty when consistent; a caller throws core::InputError with them.
[[nodiscard]] std::vector<core::InputProblem> check_against_hydrostatics(const MassDistribution& masses,
                                                                         const Hydrostatics& hydrostatics,
                                                                         const std::string& key_path,
                                                                         double tolerance = 0.01);

}  // namespace hydroflex::geometry
