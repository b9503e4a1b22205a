/// @file
/// Seven-point low-pass filter on a structured rings × sectors grid.
#include "hydroflex/rankine/free_surface_filter.hpp"

#include <array>
#include <vector>

#include "hydroflex/core/error.hpp"

namespace hydroflex::rankine {
namespace {

constexpr std::array<double, 7> kSeven{1.0 / 64,  -6.0 / 64, 15.0 / 64, 44.0 / 64,
                                       15.0 / 64, -6.0 / 64, 1.0 / 64};

/// Open line (no continuation): shrinking stencils at the ends, end values kept.
void filter_open_line(std::vector<double>& line) {
  const auto n = static_cast<int>(line.size());
  const std::vector<double> f = line;
  auto at = [&](int i) { return f[static_cast<std::size_t>(i)]; };
  for (int i = 1; i < n - 1; ++i) {
    const int reach = std::min(i, n - 1 - i);
    double value = 0.0;
    if (reach >= 3) {
      for (int k = -3; k <= 3; ++k) {
        const int tap = k + 3;
        value += kSeven[static_cast<std::size_t>(tap)] * at(i + k);
      }
    } else if (reach == 2) {
      value = (-at(i - 2) + 4 * at(i - 1) + 10 * at(i) + 4 * at(i + 1) - at(i + 2)) / 16.0;
    } else {
      value = (at(i - 1) + 2 * at(i) + at(i + 1)) / 4.0;
    }
    line[static_cast<std::size_t>(i)] = value;
  }
}

/// Line continued by mirror images (parity ±1) at both ends, or periodic.
void filter_mirrored_line(std::vector<double>& line, double first_sign, double last_sign, bool periodic) {
  const auto n = static_cast<int>(line.size());
  const std::vector<double> f = line;
  auto at = [&](int i) {
    if (periodic) return f[static_cast<std::size_t>(((i % n) + n) % n)];
    double sign = 1.0;
    // Reflect about the edge before sector 0 and after sector n−1 (cell-centred mirror).
    while (i < 0 || i >= n) {
      if (i < 0) {
        i = -1 - i;
        sign *= first_sign;
      } else {
        i = 2 * n - 1 - i;
        sign *= last_sign;
      }
    }
    return sign * f[static_cast<std::size_t>(i)];
  };
  for (int i = 0; i < n; ++i) {
    double value = 0.0;
    for (int k = -3; k <= 3; ++k) {
      const int tap = k + 3;
      value += kSeven[static_cast<std::size_t>(tap)] * at(i + k);
    }
    line[static_cast<std::size_t>(i)] = value;
  }
}

}  // namespace

void low_pass_filter(const StructuredGrid& grid, core::VectorX& field) {
  HYDROFLEX_VERIFY(
      field.size() == static_cast<Eigen::Index>(grid.num_rings) * grid.num_sectors,
      "field of size " << field.size() << " on a " << grid.num_rings << "x" << grid.num_sectors << " grid");
  auto index = [&](int ring, int sector) {
    return static_cast<Eigen::Index>(ring) * grid.num_sectors + sector;
  };
  std::vector<double> line;
  // Radial lines (open at both ends: waterline and outer edge).
  line.resize(static_cast<std::size_t>(grid.num_rings));
  for (int s = 0; s < grid.num_sectors; ++s) {
    for (int r = 0; r < grid.num_rings; ++r) line[static_cast<std::size_t>(r)] = field[index(r, s)];
    filter_open_line(line);
    for (int r = 0; r < grid.num_rings; ++r) field[index(r, s)] = line[static_cast<std::size_t>(r)];
  }
  // Azimuthal lines.
  line.resize(static_cast<std::size_t>(grid.num_sectors));
  const bool mirrored = grid.periodic_sectors ||
                        (grid.first_sector_mirror != Parity::none && grid.last_sector_mirror != Parity::none);
  for (int r = 0; r < grid.num_rings; ++r) {
    for (int s = 0; s < grid.num_sectors; ++s) line[static_cast<std::size_t>(s)] = field[index(r, s)];
    if (mirrored) {
      filter_mirrored_line(line, static_cast<double>(static_cast<int>(grid.first_sector_mirror)),
                           static_cast<double>(static_cast<int>(grid.last_sector_mirror)),
                           grid.periodic_sectors);
    } else {
      filter_open_line(line);
    }
    for (int s = 0; s < grid.num_sectors; ++s) field[index(r, s)] = line[static_cast<std::size_t>(s)];
  }
}

void low_pass_filter(const std::vector<FilterPatch>& patches, core::VectorX& field) {
  for (const auto& patch : patches) {
    const Eigen::Index size = static_cast<Eigen::Index>(patch.grid.num_rings) * patch.grid.num_sectors;
    HYDROFLEX_VERIFY(
        patch.first >= 0 && patch.first + size <= field.size(),
        "filter patch " << patch.first << " + " << size << " beyond a field of " << field.size());
    core::VectorX block = field.segment(patch.first, size);
    low_pass_filter(patch.grid, block);
    field.segment(patch.first, size) = block;
  }
}

}  // namespace hydroflex::rankine
