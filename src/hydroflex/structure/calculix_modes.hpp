/// @file
/// 3-D FE dry modes from CalculiX (`ccx`, Debian package calculix-ccx) or from a CSV file, and
/// their mapping onto arbitrary points (panel centroids, section keels) by linear interpolation
/// on the FE surface (the seed's Fig. 5).
///
/// CalculiX: an input deck with a *FREQUENCY step and `*NODE FILE, OUTPUT=2D` + `U` (shell
/// results on the original shell nodes) writes a .frd file: node block (2C), element block (3C),
/// then per mode a `100CL` header whose value is the frequency in cycles per time (Hz in SI) and a
/// DISP block (D1–D3 per node). CalculiX mass-normalises the eigenvectors (its `1PGM` record,
/// the generalised mass, is 1). docs/theory/structure.md §4 describes the subset read here.
///
/// CSV (docs/user/beam.md): a header line `mode,frequency_hz,node,x,y,z,ux,uy,uz`, then one row
/// per mode and node, modes in ascending order with the same nodes in the same order each time.
#pragma once

#include <array>
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "hydroflex/core/constants.hpp"

namespace hydroflex::structure {

struct FeModes {
  std::vector<long> node_ids;                       ///< FE node numbers, in row order
  core::MatrixX node_coordinates;                   ///< nodes × 3, m
  std::vector<std::vector<Eigen::Index>> elements;  ///< surface elements as row indices (3 or 4 nodes)
  core::VectorX frequencies_hz;                     ///< per mode
  std::vector<core::MatrixX> shapes;                ///< per mode: nodes × 3 translations (mass-normalised)

  [[nodiscard]] std::size_t num_modes() const { return shapes.size(); }
  [[nodiscard]] std::size_t num_nodes() const { return node_ids.size(); }
};

/// Reads nodes, shell/surface elements and every DISP block of a .frd file.
/// @throws core::InputError with file and line for a missing or malformed file.
FeModes read_frd(const std::filesystem::path& frd);

/// Reads modes from the CSV format above. @throws core::InputError with file and line.
FeModes read_modes_csv(const std::filesystem::path& csv);

struct CalculixOptions {
  std::string executable = "ccx";
  /// Where ccx runs (the deck is copied there). Empty: a fresh folder under the system temp dir.
  std::filesystem::path work_directory;
  /// Wall-clock limit of the ccx run, s: beyond it ccx is killed and the run fails (InputError).
  double timeout_s = 3600.0;
};

/// Runs `ccx` on the deck (a copy of it, in the work directory) and reads the .frd it writes.
/// @throws core::InputError when ccx is missing, exits with an error or reports `*ERROR`
/// (its own messages are quoted), or when the .frd is missing or malformed.
FeModes run_calculix(const std::filesystem::path& deck, const CalculixOptions& options = {});

/// Least-squares rigid motion of the section at x (nodes with |x_node − x| ≤ half_width): the
/// translation of the point (x, centre_y, centre_z) and the twist about the x axis through it,
/// plus the share of the section's squared displacement that this rigid motion explains (1 for a
/// rigidly moving section, ~0 for local plate or distortion modes).
struct SectionMotion {
  core::Vec3 translation = core::Vec3::Zero();
  double twist = 0.0;      ///< rad per unit modal amplitude
  double rigid_share = 0;  ///< in [0, 1]
};
SectionMotion fit_section_motion(const FeModes& modes, std::size_t mode, double x, double half_width,
                                 double centre_y = 0.0, double centre_z = 0.0);

/// Linear interpolation of the mode shapes at points: each point is projected onto the closest
/// surface triangle (quads split in two) and the nodal values are blended with its barycentric
/// coordinates.
class ModeInterpolator {
 public:
  explicit ModeInterpolator(const FeModes& modes);
  /// 3 × modes: the displacement of every mode at the point.
  [[nodiscard]] core::MatrixX at(const core::Vec3& point) const;

 private:
  const FeModes* modes_;
  std::vector<std::array<Eigen::Index, 3>> triangles_;
};

}  // namespace hydroflex::structure
