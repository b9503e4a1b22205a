#include "hydroflex/geometry/mesh_readers.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <unordered_map>

#include "hydroflex/core/error.hpp"
#include "hydroflex/core/input_file.hpp"
#include "hydroflex/core/log.hpp"

namespace hydroflex::geometry {

namespace {

[[noreturn]] void fail(const std::filesystem::path& file, int line, const std::string& message) {
  throw core::InputError(file.string(), line, "", message);
}

/// Largest count (points, cells, panels, nodes) a hull file may declare: far beyond what the panel
/// methods can solve, small enough that reserving it cannot exhaust memory (docs/user/hydrostatics.md).
constexpr long long kMaxMeshItems = 10'000'000;
/// Largest |coordinate| accepted in a hull file, in file units (10⁹: a 400 m ship in µm fits).
constexpr double kMaxCoordinate = 1e9;

std::string lower(std::string_view text) {
  std::string out(text);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == ',' || c == ';'; }

/// Line-by-line tokenizer over a text buffer, tracking 1-based line numbers.
class LineReader {
 public:
  LineReader(const std::string& text, std::filesystem::path file) : text_(text), file_(std::move(file)) {}

  /// Next line (without the newline); false at the end.
  bool next(std::string_view& line) {
    if (pos_ >= text_.size()) return false;
    const std::size_t end = text_.find('\n', pos_);
    const std::size_t stop = end == std::string::npos ? text_.size() : end;
    line = std::string_view(text_).substr(pos_, stop - pos_);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos_ = stop + 1;
    ++line_number_;
    return true;
  }
  [[nodiscard]] int line_number() const { return line_number_; }
  [[nodiscard]] const std::filesystem::path& file() const { return file_; }
  /// Bytes after the current line: an upper bound on what is left to read.
  [[nodiscard]] std::size_t bytes_left() const { return pos_ >= text_.size() ? 0 : text_.size() - pos_; }

 private:
  const std::string& text_;
  std::filesystem::path file_;
  std::size_t pos_ = 0;
  int line_number_ = 0;
};

/// The tokens of a line (separators: blanks, commas, semicolons), without allocating; lines with
/// more than kMax tokens report size() == kMax + 1 and keep the first kMax.
class Tokens {
 public:
  static constexpr std::size_t kMax = 8;
  explicit Tokens(std::string_view line) {
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && is_space(line[i])) ++i;
      const std::size_t start = i;
      while (i < line.size() && !is_space(line[i])) ++i;
      if (i > start) {
        if (n_ == kMax) {
          overflow_ = true;
          break;
        }
        t_[n_++] = line.substr(start, i - start);
      }
    }
  }
  [[nodiscard]] std::size_t size() const { return overflow_ ? kMax + 1 : n_; }
  [[nodiscard]] bool empty() const { return n_ == 0; }
  std::string_view operator[](std::size_t i) const { return t_[i]; }

 private:
  std::array<std::string_view, kMax> t_;
  std::size_t n_ = 0;
  bool overflow_ = false;
};

/// Calls f(token) for every token of the line (any number of them).
template <typename F>
void for_each_token(std::string_view line, F&& f) {
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_space(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !is_space(line[i])) ++i;
    if (i > start) f(line.substr(start, i - start));
  }
}

/// A number token; nullopt when it is not one. Subnormal and underflowing values read as 0, and
/// overflowing ones as ±inf (callers that use the value check finiteness).
std::optional<double> parse_double(std::string_view token) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  double value = 0.0;
  const auto result = std::from_chars(token.data(), token.data() + token.size(), value);
  if (result.ptr != token.data() + token.size()) return std::nullopt;
  if (result.ec == std::errc::result_out_of_range) {
    // Decide by the exponent whether it underflowed or overflowed.
    const auto e = token.find_first_of("eE");
    if (e == std::string_view::npos) return std::nullopt;
    const bool negative_exponent = e + 1 < token.size() && token[e + 1] == '-';
    if (negative_exponent) return 0.0;
    return token.front() == '-' ? -HUGE_VAL : HUGE_VAL;
  }
  if (result.ec != std::errc()) return std::nullopt;
  return value;
}

double number(std::string_view token, const LineReader& reader, const char* what) {
  const auto value = parse_double(token);
  if (!value || !std::isfinite(*value)) {
    fail(reader.file(), reader.line_number(),
         std::string("expected a number for ") + what + ", found '" + std::string(token) + "'");
  }
  return *value;
}

long long integer(std::string_view token, const LineReader& reader, const char* what) {
  long long value = 0;
  const auto result = std::from_chars(token.data(), token.data() + token.size(), value);
  if (result.ec != std::errc() || result.ptr != token.data() + token.size()) {
    fail(reader.file(), reader.line_number(),
         std::string("expected an integer for ") + what + ", found '" + std::string(token) + "'");
  }
  return value;
}

/// A count read from a file, checked before anything is sized by it: within [minimum,
/// kMaxMeshItems]. Whether the file really holds that many items is found while reading them.
std::size_t checked_count(long long count, long long minimum, const LineReader& reader,
                          const std::string& what, long long maximum = kMaxMeshItems) {
  if (count < minimum || count > maximum) {
    fail(reader.file(), reader.line_number(),
         "expected " + what + " in [" + std::to_string(minimum) + ", " + std::to_string(maximum) +
             "], found " + std::to_string(count));
  }
  return static_cast<std::size_t>(count);
}

/// How many of `count` values to reserve: no more than the rest of the file can hold (a value
/// takes at least one character and a separator), so that a count the file does not back up
/// never allocates.
std::size_t bounded_reserve(std::size_t count, const LineReader& reader) {
  return std::min(count, reader.bytes_left() / 2 + 1);
}

/// Every coordinate finite and of magnitude ≤ kMaxCoordinate: checked before any geometry (vertex
/// merging quantises coordinates to integers) is computed from them.
void check_coordinates(const std::vector<Vec3>& vertices, const std::filesystem::path& file) {
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const Vec3& p = vertices[i];
    if (!p.allFinite() || p.cwiseAbs().maxCoeff() > kMaxCoordinate) {
      fail(file, 0,
           "expected vertex coordinates of magnitude at most 1e9 (file units), found (" +
               std::to_string(p.x()) + ", " + std::to_string(p.y()) + ", " + std::to_string(p.z()) + ")");
    }
  }
}

/// Orient the faces (normals into the hull). A file whose panels are all reversed simply uses the
/// outward convention (STL, GDF, HydroStar); a warning is given only when some panels disagreed
/// with their neighbours.
HullMesh finish_mesh(const HullMesh& mesh, const std::filesystem::path& file) {
  if (mesh.num_panels() == 0) fail(file, 0, "the file holds no panels");
  if (mesh.num_panels() > static_cast<std::size_t>(kMaxMeshItems)) {
    fail(file, 0,
         "expected at most " + std::to_string(kMaxMeshItems) + " panels, found " +
             std::to_string(mesh.num_panels()));
  }
  check_coordinates(mesh.vertices(), file);

  std::size_t flipped = 0;
  HullMesh oriented = mesh.oriented(&flipped);
  if (flipped > 0 && flipped < mesh.num_panels()) {
    core::warn(
        "{}: {} of {} panels had normals inconsistent with their neighbours; reoriented (normals into "
        "the hull, method.md §1.5)",
        file.string(), flipped, mesh.num_panels());
  }
  return oriented;
}

struct VertexKeyHash {
  std::size_t operator()(const std::array<std::uint64_t, 3>& k) const {
    return static_cast<std::size_t>(k[0] * 0x9E3779B97F4A7C15ULL ^
                                    (k[1] + 0x7F4A7C15ULL) * 0xBF58476D1CE4E5B9ULL ^
                                    k[2] * 0x94D049BB133111EBULL);
  }
};

/// Triangle soup → indexed mesh, merging bit-identical vertices (STL repeats them exactly).
HullMesh from_triangle_soup(const std::vector<Vec3>& corners, const std::filesystem::path& file) {
  std::unordered_map<std::array<std::uint64_t, 3>, std::size_t, VertexKeyHash> index;
  index.reserve(corners.size() / 3);
  std::vector<Vec3> vertices;
  std::vector<Face> faces;
  faces.reserve(corners.size() / 3);
  std::size_t degenerate = 0;
  for (std::size_t t = 0; t + 2 < corners.size(); t += 3) {
    Face f;
    for (std::size_t k = 0; k < 3; ++k) {
      const Vec3& p = corners[t + k];
      std::array<std::uint64_t, 3> key{};
      for (int d = 0; d < 3; ++d) {
        const double value = p[d] == 0.0 ? 0.0 : p[d];  // −0 and +0 are the same point
        std::memcpy(&key[static_cast<std::size_t>(d)], &value, sizeof(double));
      }
      auto [it, inserted] = index.try_emplace(key, vertices.size());
      if (inserted) vertices.push_back(p);
      f.vertex[k] = it->second;
    }
    if (f.vertex[0] == f.vertex[1] || f.vertex[1] == f.vertex[2] || f.vertex[0] == f.vertex[2]) {
      ++degenerate;
      continue;
    }
    faces.push_back(f);
  }
  if (degenerate > 0)
    core::warn("{}: {} degenerate triangles (repeated vertices) dropped", file.string(), degenerate);
  return HullMesh(std::move(vertices), std::move(faces), Symmetry::none, file.filename().string());
}

}  // namespace

std::string_view to_string(HullFormat format) {
  switch (format) {
    case HullFormat::stl:
      return "stl";
    case HullFormat::gdf:
      return "gdf";
    case HullFormat::hst:
      return "hst";
    case HullFormat::vtk:
      return "vtk";
    case HullFormat::offsets:
      return "offsets";
  }
  return "?";
}

std::optional<HullFormat> hull_format_from_string(std::string_view name) {
  for (HullFormat f :
       {HullFormat::stl, HullFormat::gdf, HullFormat::hst, HullFormat::vtk, HullFormat::offsets})
    if (name == to_string(f)) return f;
  return std::nullopt;
}

HullFormat infer_hull_format(const std::filesystem::path& file) {
  std::filesystem::path p = file;
  if (lower(p.extension().string()) == ".gz") p = p.stem();
  const std::string ext = lower(p.extension().string());
  if (ext == ".stl") return HullFormat::stl;
  if (ext == ".gdf") return HullFormat::gdf;
  if (ext == ".hst") return HullFormat::hst;
  if (ext == ".vtk") return HullFormat::vtk;
  if (ext == ".csv" || ext == ".txt" || ext == ".off") return HullFormat::offsets;
  fail(file, 0,
       "unknown hull format of extension '" + ext +
           "'; known: .stl, .gdf, .hst, .vtk, .csv (offsets), optionally .gz; or give `format:`");
}

std::string read_file_text(const std::filesystem::path& file) {
  return core::read_input_file(file, "hull file");
}

// ---------------------------------------------------------------------------------------------- STL

HullMesh read_stl(const std::filesystem::path& file) {
  const std::string data = read_file_text(file);
  std::vector<Vec3> corners;
  corners.reserve(data.size() / 80);
  // Binary STL: 80-byte header, uint32 count, 50 bytes per triangle. Some binary files begin with
  // "solid" too, so decide by the size.
  bool binary = false;
  if (data.size() >= 84) {
    std::uint32_t count = 0;
    std::memcpy(&count, data.data() + 80, 4);
    binary = data.size() == 84 + 50 * static_cast<std::size_t>(count);
  }
  if (binary) {
    std::uint32_t count = 0;
    std::memcpy(&count, data.data() + 80, 4);
    corners.reserve(3 * std::size_t{count});
    for (std::size_t t = 0; t < count; ++t) {
      const char* record = data.data() + 84 + 50 * t;
      for (std::size_t k = 0; k < 3; ++k) {
        std::array<float, 3> v{};
        std::memcpy(v.data(), record + 12 + 12 * k, 12);
        corners.emplace_back(static_cast<double>(v[0]), static_cast<double>(v[1]), static_cast<double>(v[2]));
        if (!corners.back().allFinite())
          fail(file, 0, "triangle " + std::to_string(t + 1) + " has a non-finite vertex");
      }
    }
  } else {
    LineReader reader(data, file);
    std::string_view line;
    bool seen_solid = false;
    int vertices_in_facet = 0;
    while (reader.next(line)) {
      // Fast path for the vertex lines that make up most of the file.
      std::size_t lead = 0;
      while (lead < line.size() && (line[lead] == ' ' || line[lead] == '\t')) ++lead;
      if (line.compare(lead, 7, "vertex ") == 0 && seen_solid) {
        const char* p = line.data() + lead + 7;
        const char* end = line.data() + line.size();
        std::array<double, 3> xyz{};
        bool ok = true;
        for (double& value : xyz) {
          while (p < end && (*p == ' ' || *p == '\t')) ++p;
          if (p < end && *p == '+') ++p;
          const auto r = std::from_chars(p, end, value);
          ok = ok && r.ec == std::errc() && std::isfinite(value);
          p = r.ptr;
        }
        while (p < end && (*p == ' ' || *p == '\t' || *p == '\r')) ++p;
        if (ok && p == end) {
          corners.emplace_back(xyz[0], xyz[1], xyz[2]);
          ++vertices_in_facet;
          continue;
        }
        // Otherwise fall through to the checked parser for the error message.
      }
      const Tokens tokens(line);
      if (tokens.empty()) continue;
      const std::string_view key = tokens[0];
      if (key == "vertex") {
        if (tokens.size() != 4)
          fail(file, reader.line_number(), "expected 'vertex x y z', found '" + std::string(line) + "'");
        corners.emplace_back(number(tokens[1], reader, "vertex x"), number(tokens[2], reader, "vertex y"),
                             number(tokens[3], reader, "vertex z"));
        ++vertices_in_facet;
      } else if (key == "solid") {
        seen_solid = true;
      } else if (key == "facet" || key == "outer") {
        if (!seen_solid) fail(file, reader.line_number(), "ASCII STL must begin with 'solid'");
      } else if (key == "endloop") {
        if (vertices_in_facet != 3) {
          fail(file, reader.line_number(),
               "a facet needs 3 vertices, found " + std::to_string(vertices_in_facet) +
                   " (only triangles are valid STL)");
        }
        vertices_in_facet = 0;
      } else if (key == "endfacet" || key == "endsolid") {
      } else if (!seen_solid) {
        fail(file, reader.line_number(),
             "not an STL file: neither binary (" + std::to_string(data.size()) +
                 " bytes, not 84 + 50 × the declared triangle count) nor ASCII (no 'solid' line first)");
      } else {
        fail(file, reader.line_number(), "unexpected STL line '" + std::string(line) + "'");
      }
    }
    if (!seen_solid) fail(file, 1, "not an STL file: neither binary (size mismatch) nor ASCII ('solid')");
    if (vertices_in_facet != 0) fail(file, reader.line_number(), "file ends inside a facet");
  }
  return finish_mesh(from_triangle_soup(corners, file), file);
}

// ---------------------------------------------------------------------------------------------- GDF

HullMesh read_gdf(const std::filesystem::path& file) {
  const std::string data = read_file_text(file);
  LineReader reader(data, file);
  std::string_view line;
  auto next_line = [&](const char* what) {
    if (!reader.next(line)) fail(file, reader.line_number(), std::string("file ends before ") + what);
    return Tokens(line);
  };
  next_line("the header line");
  Tokens t = next_line("the ULEN GRAV line");
  if (t.size() < 2) fail(file, reader.line_number(), "expected 'ULEN GRAV'");
  const double ulen = number(t[0], reader, "ULEN");
  t = next_line("the ISX ISY line");
  if (t.size() < 2) fail(file, reader.line_number(), "expected 'ISX ISY'");
  const long long isx = integer(t[0], reader, "ISX");
  const long long isy = integer(t[1], reader, "ISY");
  t = next_line("the NPAN line");
  if (t.empty()) fail(file, reader.line_number(), "expected 'NPAN'");
  const std::size_t npan = checked_count(integer(t[0], reader, "NPAN"), 1, reader, "NPAN");
  std::vector<Vec3> vertices;
  std::vector<Face> faces;
  std::vector<double> values;
  const auto wanted = static_cast<std::size_t>(12 * npan);
  values.reserve(bounded_reserve(wanted, reader));
  while (values.size() < wanted && reader.next(line)) {
    for_each_token(line, [&](std::string_view token) {
      values.push_back(number(token, reader, "a vertex coordinate"));
    });
  }
  if (values.size() < wanted) {
    fail(file, reader.line_number(),
         "expected " + std::to_string(npan) + " panels of 4 vertices, the file ends after " +
             std::to_string(values.size() / 12) + " panels");
  }
  for (std::size_t p = 0; p < npan; ++p) {
    Face f;
    for (std::size_t k = 0; k < 4; ++k) {
      f.vertex[k] = vertices.size();
      vertices.emplace_back(values[12 * p + 3 * k], values[12 * p + 3 * k + 1], values[12 * p + 3 * k + 2]);
    }
    faces.push_back(f);
  }
  (void)ulen;
  check_coordinates(vertices, file);
  HullMesh mesh(std::move(vertices), std::move(faces), isy == 1 ? Symmetry::port_starboard : Symmetry::none,
                file.filename().string());
  // GDF triangles repeat a vertex: merging collapses them to triangles.
  const BoundingBox box = mesh.bounding_box();
  mesh = mesh.merged_vertices(1e-9 * std::max(1.0, box.extent().norm()));
  if (isx == 1) {
    // Mirror about x = 0 explicitly.
    std::vector<Vec3> v = mesh.vertices();
    std::vector<Face> f = mesh.faces();
    const std::size_t n = v.size();
    for (std::size_t i = 0; i < n; ++i) v.emplace_back(-v[i].x(), v[i].y(), v[i].z());
    for (std::size_t i = 0, m = f.size(); i < m; ++i) {
      Face g = f[i];
      for (std::size_t k = 0; k < g.size(); ++k) g.vertex[k] += n;
      std::reverse(g.vertex.begin(), g.vertex.begin() + static_cast<std::ptrdiff_t>(g.size()));
      f.push_back(g);
    }
    mesh = HullMesh(std::move(v), std::move(f), mesh.symmetry(), mesh.name())
               .merged_vertices(1e-9 * std::max(1.0, box.extent().norm()));
  }
  return finish_mesh(mesh, file);
}

// ---------------------------------------------------------------------------------------------- HST

HullMesh read_hst(const std::filesystem::path& file) {
  const std::string data = read_file_text(file);
  LineReader reader(data, file);
  std::string_view line;
  std::unordered_map<long long, std::size_t> node_index;
  std::vector<Vec3> vertices;
  std::vector<Face> faces;
  bool symmetric = false;
  enum class Block { none, coordinates, panels } block = Block::none;
  int panel_type = 0;
  bool seen_coordinates = false;
  while (reader.next(line)) {
    const Tokens tokens(line);
    if (tokens.empty() || tokens[0].front() == '#') continue;
    const std::string key = lower(tokens[0]);
    if (block == Block::coordinates) {
      if (key == "endcoordinates") {
        block = Block::none;
        continue;
      }
      if (tokens.size() != 4) {
        fail(file, reader.line_number(),
             "expected 'id x y z' in COORDINATES, found '" + std::string(line) + "'");
      }
      const long long id = integer(tokens[0], reader, "the node id");
      if (!node_index.emplace(id, vertices.size()).second)
        fail(file, reader.line_number(), "node id " + std::to_string(id) + " defined twice");
      vertices.emplace_back(number(tokens[1], reader, "x"), number(tokens[2], reader, "y"),
                            number(tokens[3], reader, "z"));
      continue;
    }
    if (block == Block::panels) {
      if (key == "endpanel") {
        block = Block::none;
        continue;
      }
      const std::size_t first = panel_type == 1 ? 1 : 0;
      const std::size_t count = tokens.size() - std::min(tokens.size(), first);
      if (count != 3 && count != 4) {
        fail(file, reader.line_number(),
             "expected " + std::string(panel_type == 1 ? "'id n1 n2 n3 [n4]'" : "'n1 n2 n3 [n4]'") +
                 " in PANEL TYPE " + std::to_string(panel_type) + ", found '" + std::string(line) + "'");
      }
      Face f;
      for (std::size_t k = 0; k < count; ++k) {
        const long long id = integer(tokens[first + k], reader, "a node id");
        const auto it = node_index.find(id);
        if (it == node_index.end()) {
          fail(file, reader.line_number(),
               "panel refers to node " + std::to_string(id) + ", not in COORDINATES");
        }
        f.vertex[k] = it->second;
      }
      faces.push_back(f);
      continue;
    }
    if (key == "coordinates") {
      block = Block::coordinates;
      seen_coordinates = true;
    } else if (key == "panel") {
      if (!seen_coordinates) fail(file, reader.line_number(), "PANEL block before COORDINATES");
      block = Block::panels;
      panel_type = tokens.size() >= 3 ? static_cast<int>(integer(tokens[2], reader, "the PANEL TYPE")) : 0;
      if (panel_type != 0 && panel_type != 1) {
        fail(file, reader.line_number(),
             "PANEL TYPE " + std::to_string(panel_type) + " is not supported (0 or 1)");
      }
    } else if (key == "symmetry_body") {
      if (tokens.size() >= 3) symmetric = integer(tokens[2], reader, "SYMMETRY_BODY") == 1;
    } else if (key == "symmetry") {
      if (tokens.size() >= 2) symmetric = integer(tokens[1], reader, "SYMMETRY") >= 1;
    } else if (key == "endfile") {
      break;
    }
    // Other keywords (NBBODY, NUMPANEL, NUMFPONT, ...) carry no geometry.
  }
  if (block != Block::none) fail(file, reader.line_number(), "file ends inside a block (missing END line)");
  return finish_mesh(
      HullMesh(std::move(vertices), std::move(faces), symmetric ? Symmetry::port_starboard : Symmetry::none,
               file.filename().string()),
      file);
}

// ---------------------------------------------------------------------------------------------- VTK

HullMesh read_vtk(const std::filesystem::path& file) {
  const std::string data = read_file_text(file);
  LineReader reader(data, file);
  std::string_view line;
  if (!reader.next(line) || line.find("vtk DataFile") == std::string_view::npos)
    fail(file, 1, "not a legacy VTK file (first line must be '# vtk DataFile Version ...')");
  reader.next(line);  // title
  if (!reader.next(line) || Tokens(line).empty() || lower(Tokens(line)[0]) != "ascii")
    fail(file, 3, "only ASCII legacy VTK is supported");
  std::vector<Vec3> points;
  std::vector<bool> point_finite;
  std::vector<std::vector<long long>> cells;
  std::vector<long long> cell_types;
  std::string dataset;
  // Reads `count` values across lines, each token converted by `parse` (which fails on a bad one).
  auto read_values = [&](std::size_t count, auto& out, const char* what, auto&& parse) {
    out.clear();
    out.reserve(bounded_reserve(count, reader));
    while (out.size() < count) {
      if (!reader.next(line)) {
        fail(file, reader.line_number(),
             std::string("file ends while reading ") + what + " (" + std::to_string(out.size()) + " of " +
                 std::to_string(count) + " values)");
      }
      for_each_token(line, [&](std::string_view token) { out.push_back(parse(token)); });
    }
  };
  // Integers (cell lists, cell types), each in [min, max], exactly `count` of them.
  auto read_integers = [&](std::size_t count, std::vector<long long>& out, const char* what, long long min,
                           long long max) {
    read_values(count, out, what, [&](std::string_view token) {
      const long long v = integer(token, reader, what);
      if (v < min || v > max) {
        fail(file, reader.line_number(),
             std::string("expected ") + what + " values in [" + std::to_string(min) + ", " +
                 std::to_string(max) + "], found " + std::to_string(v));
      }
      return v;
    });
    if (out.size() > count) {
      fail(file, reader.line_number(),
           std::string(what) + " holds more values than declared (" + std::to_string(count) + ")");
    }
  };
  // Numbers (point coordinates); non-finite ones are kept and reported only if a cell uses them.
  auto read_numbers = [&](std::size_t count, std::vector<double>& out, const char* what) {
    read_values(count, out, what, [&](std::string_view token) {
      const auto v = parse_double(token);
      if (!v) {
        fail(file, reader.line_number(),
             std::string("expected a number in ") + what + ", found '" + std::string(token) + "'");
      }
      return *v;
    });
  };
  std::vector<double> values;
  std::vector<long long> list;
  while (reader.next(line)) {
    const Tokens tokens(line);
    if (tokens.empty()) continue;
    const std::string key = lower(tokens[0]);
    if (key == "dataset") {
      if (tokens.size() < 2) fail(file, reader.line_number(), "DATASET needs a type");
      dataset = lower(tokens[1]);
      if (dataset != "polydata" && dataset != "unstructured_grid") {
        fail(file, reader.line_number(),
             "DATASET " + std::string(tokens[1]) + " is not supported (POLYDATA, UNSTRUCTURED_GRID)");
      }
    } else if (key == "points") {
      if (tokens.size() < 2) fail(file, reader.line_number(), "POINTS needs a count");
      const std::size_t n =
          checked_count(integer(tokens[1], reader, "the point count"), 1, reader, "the POINTS count");
      read_numbers(3 * n, values, "POINTS");
      points.resize(n);
      point_finite.resize(n);
      for (std::size_t i = 0; i < n; ++i) {
        points[i] = Vec3(values[3 * i], values[3 * i + 1], values[3 * i + 2]);
        point_finite[i] = points[i].allFinite();
      }
    } else if (key == "polygons" || key == "cells") {
      if (tokens.size() < 3) fail(file, reader.line_number(), std::string(tokens[0]) + " needs two counts");
      const std::string section(tokens[0]);
      const std::size_t n = checked_count(integer(tokens[1], reader, "the cell count"), 1, reader,
                                          "the " + section + " cell count");
      const std::size_t size = checked_count(
          integer(tokens[2], reader, "the cell list size"), 2 * static_cast<long long>(n), reader,
          "the " + section + " list size", 5 * kMaxMeshItems);  // ≤ 4 ids + a count per cell
      const int header_line = reader.line_number();
      // Entries are vertex counts and point ids: never negative, never beyond the list itself.
      read_integers(size, list, section.c_str(), 0, 5 * kMaxMeshItems);
      std::size_t pos = 0;
      for (std::size_t c = 0; c < n; ++c) {
        if (pos >= list.size()) fail(file, header_line, "cell list shorter than its declared cell count");
        const auto k = static_cast<std::size_t>(list[pos++]);
        if (k > list.size() - pos) {
          fail(file, header_line,
               "cell " + std::to_string(c + 1) + " declares " + std::to_string(k) +
                   " vertices, which runs past the end of the list");
        }
        cells.emplace_back(list.begin() + static_cast<std::ptrdiff_t>(pos),
                           list.begin() + static_cast<std::ptrdiff_t>(pos + k));
        pos += k;
      }
      if (pos != list.size()) {
        fail(file, header_line,
             "the cell list size is " + std::to_string(list.size()) + ", but its " + std::to_string(n) +
                 " cells use " + std::to_string(pos) + " values");
      }
    } else if (key == "cell_types") {
      const std::size_t n =
          checked_count(integer(tokens.size() > 1 ? tokens[1] : "", reader, "the cell type count"), 1, reader,
                        "the CELL_TYPES count");
      read_integers(n, list, "CELL_TYPES", 0, 100);
      cell_types.insert(cell_types.end(), list.begin(), list.end());
    } else if (key == "cell_data" || key == "point_data") {
      break;  // attributes are not needed
    } else if (key == "lines" || key == "vertices" || key == "triangle_strips") {
      fail(file, reader.line_number(),
           std::string(tokens[0]) + " are not supported for hull surfaces (use POLYGONS)");
    }
  }
  if (points.empty()) fail(file, reader.line_number(), "no POINTS section");
  if (cells.empty()) fail(file, reader.line_number(), "no POLYGONS or CELLS section");
  if ((dataset == "unstructured_grid" || !cell_types.empty()) && cell_types.size() != cells.size()) {
    fail(file, reader.line_number(),
         "expected as many CELL_TYPES as cells (" + std::to_string(cells.size()) + "), found " +
             std::to_string(cell_types.size()));
  }
  // Keep only used points.
  std::vector<std::size_t> map(points.size(), kNoVertex);
  std::vector<Vec3> vertices;
  std::vector<Face> faces;
  for (std::size_t c = 0; c < cells.size(); ++c) {
    if (!cell_types.empty()) {
      const long long type = cell_types[c];
      if (type != 5 && type != 7 && type != 9) {
        fail(file, 0,
             "cell " + std::to_string(c + 1) + " has VTK type " + std::to_string(type) +
                 "; only triangles (5), quads (9) and 3-4 sided polygons (7) are hull panels");
      }
    }
    if (cells[c].size() != 3 && cells[c].size() != 4) {
      fail(file, 0,
           "cell " + std::to_string(c + 1) + " has " + std::to_string(cells[c].size()) +
               " vertices (3 or 4 expected)");
    }
    Face f;
    for (std::size_t k = 0; k < cells[c].size(); ++k) {
      const long long id = cells[c][k];
      if (id < 0 || static_cast<std::size_t>(id) >= points.size()) {
        fail(file, 0,
             "cell " + std::to_string(c + 1) + " refers to point " + std::to_string(id) + " of " +
                 std::to_string(points.size()));
      }
      const auto i = static_cast<std::size_t>(id);
      if (!point_finite[i]) {
        fail(file, 0,
             "cell " + std::to_string(c + 1) + " uses point " + std::to_string(id) + ", which is not finite");
      }
      if (map[i] == kNoVertex) {
        map[i] = vertices.size();
        vertices.push_back(points[i]);
      }
      f.vertex[k] = map[i];
    }
    faces.push_back(f);
  }
  return finish_mesh(
      HullMesh(std::move(vertices), std::move(faces), Symmetry::none, file.filename().string()), file);
}

// ------------------------------------------------------------------------------------------ offsets

OffsetsTable read_offsets(const std::filesystem::path& file) {
  const std::string data = read_file_text(file);
  LineReader reader(data, file);
  std::string_view line;
  struct Row {
    double key;
    double x, y, z;
    int line;
  };
  std::vector<Row> rows;
  bool header_allowed = true;
  std::size_t columns = 0;
  while (reader.next(line)) {
    const Tokens tokens(line);
    if (tokens.empty() || tokens[0].front() == '#') continue;
    if (header_allowed && !parse_double(tokens[0])) {
      header_allowed = false;  // one header line
      continue;
    }
    header_allowed = false;
    if (columns == 0) columns = tokens.size();
    if (tokens.size() != columns || (columns != 3 && columns != 4)) {
      fail(file, reader.line_number(),
           "expected " +
               std::string(columns == 4 ? "4 values (section, x, y, z)"
                                        : "3 values (x, y, z) or 4 (section, x, y, z)") +
               ", found " + std::to_string(tokens.size()));
    }
    const std::size_t o = columns == 4 ? 1 : 0;
    Row r{};
    r.x = number(tokens[o], reader, "x");
    r.y = number(tokens[o + 1], reader, "the half-breadth y");
    r.z = number(tokens[o + 2], reader, "z");
    r.key = columns == 4 ? number(tokens[0], reader, "the section id") : r.x;
    r.line = reader.line_number();
    if (r.y < 0.0) fail(file, r.line, "half-breadth must be ≥ 0, found " + std::string(tokens[o + 1]));
    if (std::max({std::abs(r.x), r.y, std::abs(r.z)}) > kMaxCoordinate) {
      fail(file, r.line,
           "expected coordinates of magnitude at most 1e9 (file units), found '" + std::string(line) + "'");
    }
    rows.push_back(r);
  }
  if (rows.empty()) fail(file, reader.line_number(), "no offsets found");
  std::map<double, OffsetsTable::Station> by_key;
  for (const Row& r : rows) {
    auto& s = by_key[r.key];
    if (!s.points.empty() && s.x != r.x)
      fail(file, r.line, "section " + std::to_string(r.key) + " has two x values");
    s.x = r.x;
    s.points.emplace_back(r.y, r.z);
  }
  OffsetsTable table;
  for (auto& [key, station] : by_key) {
    if (station.points.size() < 2)
      fail(file, 0, "station at x = " + std::to_string(station.x) + " has fewer than 2 points");
    const core::Vec2 first = station.points.front();
    const bool all_coincide = std::all_of(station.points.begin(), station.points.end(),
                                          [first](const core::Vec2& q) { return q == first; });
    if (all_coincide) {
      fail(file, 0,
           "station at x = " + std::to_string(station.x) +
               ": expected a contour of distinct points, found all its points at one place (zero girth)");
    }
    if (station.points.front().y() > station.points.back().y())
      std::reverse(station.points.begin(), station.points.end());
    table.stations.push_back(std::move(station));
  }
  std::sort(table.stations.begin(), table.stations.end(),
            [](const auto& a, const auto& b) { return a.x < b.x; });
  for (std::size_t i = 1; i < table.stations.size(); ++i)
    if (table.stations[i].x == table.stations[i - 1].x)
      fail(file, 0, "two sections at the same x = " + std::to_string(table.stations[i].x));
  if (table.stations.size() < 2) fail(file, 0, "an offsets table needs at least 2 stations");
  return table;
}

namespace {

/// Contour re-sampled at `n` points, starting on the centreline. Every offset point is kept (so
/// knuckles and chines stay sharp) and each segment is split into pieces, giving the pieces to the
/// segments with the longest pieces first; a contour with more than n − 1 segments is re-sampled
/// uniformly in girth instead.
std::vector<core::Vec2> resample_by_girth(std::vector<core::Vec2> points, std::size_t n) {
  if (points.front().x() > 0.0) points.insert(points.begin(), core::Vec2(0.0, points.front().y()));
  std::vector<core::Vec2> p;
  for (const auto& q : points)
    if (p.empty() || (q - p.back()).norm() > 0.0) p.push_back(q);
  const std::size_t segments = p.size() - 1;
  std::vector<core::Vec2> out;
  out.reserve(n);
  if (segments >= 1 && segments <= n - 1) {
    std::vector<std::size_t> pieces(segments, 1);
    std::vector<double> length(segments);
    for (std::size_t j = 0; j < segments; ++j) length[j] = (p[j + 1] - p[j]).norm();
    for (std::size_t extra = n - 1 - segments; extra > 0; --extra) {
      std::size_t best = 0;
      for (std::size_t j = 1; j < segments; ++j)
        if (length[j] / static_cast<double>(pieces[j]) > length[best] / static_cast<double>(pieces[best]))
          best = j;
      ++pieces[best];
    }
    for (std::size_t j = 0; j < segments; ++j)
      for (std::size_t k = 0; k < pieces[j]; ++k)
        out.push_back(p[j] + (static_cast<double>(k) / static_cast<double>(pieces[j])) * (p[j + 1] - p[j]));
    out.push_back(p.back());
    return out;
  }
  std::vector<double> s(p.size(), 0.0);
  for (std::size_t i = 1; i < p.size(); ++i) s[i] = s[i - 1] + (p[i] - p[i - 1]).norm();
  std::size_t seg = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double target = s.back() * static_cast<double>(k) / static_cast<double>(n - 1);
    while (seg + 2 < p.size() && s[seg + 1] < target) ++seg;
    const double len = s[seg + 1] - s[seg];
    const double t = len > 0.0 ? std::clamp((target - s[seg]) / len, 0.0, 1.0) : 0.0;
    out.push_back(p[seg] + t * (p[seg + 1] - p[seg]));
  }
  return out;
}

}  // namespace

HullMesh mesh_from_offsets(const OffsetsTable& table, const OffsetsMeshOptions& options,
                           const std::string& name) {
  HYDROFLEX_VERIFY(options.num_girth >= 3, "at least 3 girth points per station");
  HYDROFLEX_VERIFY(table.stations.size() >= 2, "at least 2 stations");
  const std::size_t n = options.num_girth;
  std::vector<Vec3> vertices;
  std::vector<Face> faces;
  for (const auto& station : table.stations) {
    for (const auto& p : resample_by_girth(station.points, n)) vertices.emplace_back(station.x, p.x(), p.y());
  }
  auto id = [n](std::size_t station, std::size_t k) { return station * n + k; };
  for (std::size_t i = 0; i + 1 < table.stations.size(); ++i)
    for (std::size_t k = 0; k + 1 < n; ++k) {
      Face f;
      f.vertex = {id(i, k), id(i + 1, k), id(i + 1, k + 1), id(i, k + 1)};
      faces.push_back(f);
    }
  if (options.close_ends) {
    // Strip of quads from each contour point to its projection on the centreplane (exact for a
    // contour whose height increases along the girth, as offsets tables do).
    for (std::size_t end : {std::size_t{0}, table.stations.size() - 1}) {
      const double x = table.stations[end].x;
      std::vector<std::size_t> centre(n);
      for (std::size_t k = 0; k < n; ++k) {
        const Vec3& p = vertices[id(end, k)];
        if (p.y() <= 0.0) {
          centre[k] = id(end, k);
        } else {
          centre[k] = vertices.size();
          vertices.emplace_back(x, 0.0, p.z());
        }
      }
      for (std::size_t k = 0; k + 1 < n; ++k) {
        std::array<std::size_t, 4> q{centre[k], id(end, k), id(end, k + 1), centre[k + 1]};
        Face f;
        std::size_t m = 0;
        for (std::size_t v : q)
          if (m == 0 || f.vertex[m - 1] != v) f.vertex[m++] = v;
        if (m > 1 && f.vertex[m - 1] == f.vertex[0]) --m;
        if (m < 3) continue;
        for (std::size_t j = m; j < 4; ++j) f.vertex[j] = kNoVertex;
        faces.push_back(f);
      }
    }
  }
  HullMesh mesh(std::move(vertices), std::move(faces), Symmetry::port_starboard, name);
  const BoundingBox box = mesh.bounding_box();
  mesh = mesh.merged_vertices(1e-9 * std::max(1.0, box.extent().norm()));
  // Drop zero-area panels (a contour point on the centreplane gives collapsed cap strips).
  std::vector<Face> kept;
  for (std::size_t i = 0; i < mesh.num_panels(); ++i)
    if (mesh.panel(i).area > 1e-14 * box.extent().squaredNorm()) kept.push_back(mesh.faces()[i]);
  mesh = HullMesh(mesh.vertices(), std::move(kept), Symmetry::port_starboard, name);
  return mesh.oriented();
}

HullMesh read_hull_mesh(const std::filesystem::path& file, HullFormat format) {
  switch (format) {
    case HullFormat::stl:
      return read_stl(file);
    case HullFormat::gdf:
      return read_gdf(file);
    case HullFormat::hst:
      return read_hst(file);
    case HullFormat::vtk:
      return read_vtk(file);
    case HullFormat::offsets:
      return mesh_from_offsets(read_offsets(file), {}, file.filename().string());
  }
  fail(file, 0, "unknown hull format");
}

}  // namespace hydroflex::geometry
