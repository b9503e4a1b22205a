#include "hydroflex/structure/calculix_modes.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <atomic>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <csignal>
#include <fstream>
#include <optional>
#include <sstream>
#include <string_view>
#include <thread>
#include <unordered_map>

#include "hydroflex/core/error.hpp"
#include "hydroflex/core/input_file.hpp"

namespace hydroflex::structure {
namespace {

/// Fixed-width fields of a .frd data record: " -1" + I10 + n × E12.5.
struct FrdRecord {
  long id = 0;
  std::vector<double> values;
};

/// A whole field (blanks around it allowed) as an integer / a finite number; nullopt otherwise.
std::optional<long> parse_long(std::string_view field) {
  while (!field.empty() && field.front() == ' ') field.remove_prefix(1);
  while (!field.empty() && (field.back() == ' ' || field.back() == '\r')) field.remove_suffix(1);
  long value = 0;
  const auto result = std::from_chars(field.data(), field.data() + field.size(), value);
  if (field.empty() || result.ec != std::errc() || result.ptr != field.data() + field.size())
    return std::nullopt;
  return value;
}

std::optional<double> parse_finite(std::string_view field) {
  while (!field.empty() && field.front() == ' ') field.remove_prefix(1);
  while (!field.empty() && (field.back() == ' ' || field.back() == '\r')) field.remove_suffix(1);
  if (!field.empty() && field.front() == '+') field.remove_prefix(1);
  double value = 0.0;
  const auto result = std::from_chars(field.data(), field.data() + field.size(), value);
  if (field.empty() || result.ec != std::errc() || result.ptr != field.data() + field.size() ||
      !std::isfinite(value)) {
    return std::nullopt;
  }
  return value;
}

bool parse_frd_record(const std::string& line, std::size_t fields, FrdRecord& record) {
  if (line.size() < 13 + 12 * fields) return false;
  const std::string_view text(line);
  const auto id = parse_long(text.substr(3, 10));
  if (!id) return false;
  record.id = *id;
  record.values.resize(fields);
  for (std::size_t k = 0; k < fields; ++k) {
    const auto value = parse_finite(text.substr(13 + 12 * k, 12));
    if (!value) return false;
    record.values[k] = *value;
  }
  return true;
}

std::vector<std::string> split_whitespace(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> tokens;
  std::string token;
  while (in >> token) tokens.push_back(token);
  return tokens;
}

constexpr int kExecFailed = 127;

/// Runs `program args...` in `directory` with stdout and stderr to `log`, without a shell (the
/// paths are arguments, never parsed); kills it after `timeout_s`. Returns its exit status
/// (kExecFailed when it could not be executed). @throws core::InputError on timeout.
int run_program(const std::string& program, const std::vector<std::string>& args,
                const std::filesystem::path& directory, const std::filesystem::path& log, double timeout_s,
                const std::filesystem::path& deck) {
  std::vector<std::string> words{program};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  const std::string log_text = log.string();
  const std::string directory_text = directory.string();
  const pid_t child = ::fork();
  if (child < 0) throw core::InputError(deck.string(), 0, "", "cannot start CalculiX (fork failed)");
  if (child == 0) {
    // Child: only async-signal-safe calls until exec.
    const int fd = ::open(log_text.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);  // NOLINT(*-vararg)
    if (fd < 0 || ::chdir(directory_text.c_str()) != 0) ::_exit(kExecFailed);
    ::dup2(fd, STDOUT_FILENO);
    ::dup2(fd, STDERR_FILENO);
    ::close(fd);
    ::execvp(argv[0], argv.data());
    ::_exit(kExecFailed);
  }
  const auto start = std::chrono::steady_clock::now();
  int status = 0;
  while (true) {
    const pid_t done = ::waitpid(child, &status, WNOHANG);
    if (done == child) break;
    if (done < 0 && errno != EINTR) return kExecFailed;
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > timeout_s) {
      ::kill(child, SIGKILL);
      ::waitpid(child, &status, 0);
      throw core::InputError(
          deck.string(), 0, "",
          fmt::format("CalculiX ('{}') did not finish within {} s and was stopped (log: {})", program,
                      timeout_s, log.string()));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

[[noreturn]] void malformed(const std::filesystem::path& file, int line, const std::string& message) {
  throw core::InputError(file.string(), line, "", "malformed CalculiX .frd file: " + message);
}

}  // namespace

FeModes read_frd(const std::filesystem::path& frd) {
  // Regular files only, at most 16 GiB (an .frd is streamed, never held whole).
  (void)core::check_regular_input_file(frd, "CalculiX result file (.frd)", std::size_t{16} << 30U);
  std::ifstream in(frd);
  if (!in) throw core::InputError(frd.string(), 0, "", "cannot open the CalculiX result file (.frd)");
  FeModes modes;
  std::unordered_map<long, Eigen::Index> row_of;
  std::vector<core::Vec3> coordinates;
  std::string line;
  int number = 0;
  auto next = [&]() {
    const bool ok = static_cast<bool>(std::getline(in, line));
    if (ok) ++number;
    return ok;
  };
  double pending_frequency = std::numeric_limits<double>::quiet_NaN();
  bool saw_nodes = false;
  while (next()) {
    const std::string head = line.size() >= 6 ? line.substr(0, 6) : line;
    if (head == "    2C") {  // nodes
      saw_nodes = true;
      while (next() && line.rfind(" -3", 0) != 0) {
        FrdRecord r;
        if (line.rfind(" -1", 0) != 0 || !parse_frd_record(line, 3, r))
          malformed(frd, number, "bad node record");
        if (!row_of.emplace(r.id, static_cast<Eigen::Index>(coordinates.size())).second)
          malformed(frd, number, fmt::format("node {} defined twice", r.id));
        modes.node_ids.push_back(r.id);
        coordinates.emplace_back(r.values[0], r.values[1], r.values[2]);
      }
      if (line.rfind(" -3", 0) != 0) malformed(frd, number, "node block not closed by -3");
    } else if (head == "    3C") {  // elements: " -1 id type group material", then " -2 nodes…"
      while (next() && line.rfind(" -3", 0) != 0) {
        if (line.rfind(" -1", 0) == 0) {
          const auto tokens = split_whitespace(line);
          if (tokens.size() < 3) malformed(frd, number, "bad element record");
          modes.elements.emplace_back();
          continue;
        }
        if (line.rfind(" -2", 0) != 0 || modes.elements.empty())
          malformed(frd, number, "bad element node record");
        const auto tokens = split_whitespace(line);
        for (std::size_t k = 1; k < tokens.size(); ++k) {
          const auto node = parse_long(tokens[k]);
          if (!node)
            malformed(frd, number, "expected a node number in an element record, found '" + tokens[k] + "'");
          const auto it = row_of.find(*node);
          if (it == row_of.end()) malformed(frd, number, "element refers to an unknown node " + tokens[k]);
          modes.elements.back().push_back(it->second);
        }
      }
      // Keep surface elements (3, 4, 6 or 8 nodes: corners used); solids are not interpolated on.
      for (auto& element : modes.elements) {
        if (element.size() == 6) element.resize(3);
        if (element.size() == 8) element.resize(4);
      }
      std::erase_if(modes.elements, [](const auto& e) { return e.size() != 3 && e.size() != 4; });
    } else if (line.rfind("  100CL", 0) == 0) {
      const auto tokens = split_whitespace(line);
      const auto frequency = tokens.size() > 2 ? parse_finite(tokens[2]) : std::nullopt;
      if (!frequency) malformed(frd, number, "bad 100CL header (no frequency value)");
      pending_frequency = *frequency;
      if (!next() || line.rfind(" -4", 0) != 0)
        malformed(frd, number, "100CL header not followed by a -4 record");
      const auto name = split_whitespace(line);
      if (name.size() < 2 || name[1] != "DISP") continue;  // other result blocks are skipped below
      while (next() && line.rfind(" -5", 0) == 0) {
      }
      if (!saw_nodes) malformed(frd, number, "results before the node block");
      core::MatrixX shape = core::MatrixX::Zero(static_cast<Eigen::Index>(coordinates.size()), 3);
      std::size_t count = 0;
      do {
        if (line.rfind(" -3", 0) == 0) break;
        FrdRecord r;
        if (line.rfind(" -1", 0) != 0 || !parse_frd_record(line, 3, r))
          malformed(frd, number, "bad DISP record");
        const auto it = row_of.find(r.id);
        if (it == row_of.end()) malformed(frd, number, fmt::format("DISP of unknown node {}", r.id));
        shape.row(it->second) = Eigen::RowVector3d(r.values[0], r.values[1], r.values[2]);
        ++count;
      } while (next());
      if (line.rfind(" -3", 0) != 0) malformed(frd, number, "DISP block not closed by -3 (file truncated?)");
      if (count != coordinates.size()) {
        malformed(frd, number,
                  fmt::format("DISP block has {} nodes, the mesh {}", count, coordinates.size()));
      }
      modes.shapes.push_back(std::move(shape));
      const auto m = static_cast<Eigen::Index>(modes.shapes.size());
      modes.frequencies_hz.conservativeResize(m);
      modes.frequencies_hz(m - 1) = pending_frequency;
    }
  }
  if (!saw_nodes) malformed(frd, number, "no node block (2C)");
  if (modes.shapes.empty()) malformed(frd, number, "no mode shapes (DISP blocks after 100CL headers)");
  modes.node_coordinates.resize(static_cast<Eigen::Index>(coordinates.size()), 3);
  for (std::size_t i = 0; i < coordinates.size(); ++i) {
    modes.node_coordinates.row(static_cast<Eigen::Index>(i)) = coordinates[i].transpose();
  }
  return modes;
}

FeModes read_modes_csv(const std::filesystem::path& csv) {
  std::istringstream in(core::read_input_file(csv, "mode-shape CSV file"));
  std::string line;
  int number = 0;
  auto fail = [&](const std::string& message) { throw core::InputError(csv.string(), number, "", message); };
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line[0] != '#') break;
  }
  if (line.rfind("mode,frequency_hz,node,x,y,z,ux,uy,uz", 0) != 0) {
    fail("expected the header 'mode,frequency_hz,node,x,y,z,ux,uy,uz', found '" + line + "'");
  }
  FeModes modes;
  std::vector<core::Vec3> coordinates;
  std::vector<std::vector<core::Vec3>> shapes;
  std::vector<double> frequencies;
  long current_mode = std::numeric_limits<long>::min();
  std::size_t node_in_mode = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    std::vector<double> v;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) {
      const auto value = parse_finite(cell);
      if (!value) fail("expected a finite number in every column, found '" + cell + "' in '" + line + "'");
      v.push_back(*value);
    }
    if (v.size() != 9) fail(fmt::format("expected 9 columns, found {}", v.size()));
    // Mode and node numbers are integers: checked before they are converted.
    for (const std::size_t k : {std::size_t{0}, std::size_t{2}})
      if (v[k] != std::floor(v[k]) || std::abs(v[k]) > 1e15)
        fail(fmt::format("expected an integer {} number, found {}", k == 0 ? "mode" : "node", v[k]));
    const auto mode = static_cast<long>(v[0]);
    if (mode != current_mode) {
      if (!shapes.empty() && mode <= current_mode) fail("modes must be in ascending order");
      if (shapes.size() == 1) modes.node_ids.resize(coordinates.size());
      if (shapes.size() > 1 && node_in_mode != coordinates.size())
        fail("every mode must list the same nodes");
      current_mode = mode;
      shapes.emplace_back();
      frequencies.push_back(v[1]);
      node_in_mode = 0;
    }
    if (shapes.size() == 1) {
      modes.node_ids.push_back(static_cast<long>(v[2]));
      coordinates.emplace_back(v[3], v[4], v[5]);
    } else if (node_in_mode >= coordinates.size() ||
               modes.node_ids[node_in_mode] != static_cast<long>(v[2])) {
      fail("every mode must list the same nodes in the same order");
    }
    shapes.back().emplace_back(v[6], v[7], v[8]);
    ++node_in_mode;
  }
  if (shapes.empty()) fail("no mode rows");
  if (node_in_mode != coordinates.size()) fail("the last mode lists fewer nodes than the first");
  modes.node_coordinates.resize(static_cast<Eigen::Index>(coordinates.size()), 3);
  for (std::size_t i = 0; i < coordinates.size(); ++i) {
    modes.node_coordinates.row(static_cast<Eigen::Index>(i)) = coordinates[i].transpose();
  }
  modes.frequencies_hz =
      Eigen::Map<core::VectorX>(frequencies.data(), static_cast<Eigen::Index>(frequencies.size()));
  for (const auto& s : shapes) {
    core::MatrixX shape(static_cast<Eigen::Index>(s.size()), 3);
    for (std::size_t i = 0; i < s.size(); ++i) shape.row(static_cast<Eigen::Index>(i)) = s[i].transpose();
    modes.shapes.push_back(std::move(shape));
  }
  return modes;
}

FeModes run_calculix(const std::filesystem::path& deck, const CalculixOptions& options) {
  namespace fs = std::filesystem;
  if (!fs::is_regular_file(deck))
    throw core::InputError(deck.string(), 0, "", "CalculiX input deck not found");
  if (deck.extension() != ".inp") {
    throw core::InputError(deck.string(), 0, "", "a CalculiX input deck must end in .inp");
  }
  fs::path work = options.work_directory;
  if (work.empty()) {
    static std::atomic<int> counter{0};
    work = fs::temp_directory_path() / fmt::format("hydroflex-ccx-{}-{}", ::getpid(), counter++);
  }
  fs::create_directories(work);
  const std::string job = deck.stem().string();
  fs::copy_file(deck, work / deck.filename(), fs::copy_options::overwrite_existing);
  fs::remove(work / (job + ".frd"));
  const fs::path log = work / "ccx.log";
  const int status = run_program(options.executable, {"-i", job}, work, log, options.timeout_s, deck);
  std::string output;
  {
    std::ifstream in(log);
    std::stringstream ss;
    ss << in.rdbuf();
    output = ss.str();
  }
  // CalculiX's own error lines (and the few lines after each) for the message.
  std::string errors;
  {
    std::istringstream lines(output);
    std::string l;
    int after = 0;
    while (std::getline(lines, l)) {
      if (l.find("*ERROR") != std::string::npos) after = 4;
      if (after > 0) {
        errors += "\n    " + l;
        --after;
      }
    }
  }
  if (status != 0 || !errors.empty()) {
    std::string tail = output.size() > 600 ? output.substr(output.size() - 600) : output;
    throw core::InputError(
        deck.string(), 0, "",
        fmt::format("CalculiX ('{}') failed ({}) in {} (log: {}){}", options.executable,
                    status == kExecFailed ? std::string("could not be started")
                                          : fmt::format("exit status {}", status),
                    work.string(), log.string(),
                    errors.empty() ? (tail.empty() ? std::string(": no output (is calculix-ccx installed?)")
                                                   : ":\n" + tail)
                                   : ":" + errors));
  }
  const fs::path frd = work / (job + ".frd");
  if (!fs::exists(frd)) {
    throw core::InputError(
        deck.string(), 0, "",
        "CalculiX wrote no .frd file: the deck needs '*NODE FILE, OUTPUT=2D' with 'U' in its "
        "*FREQUENCY step");
  }
  return read_frd(frd);
}

SectionMotion fit_section_motion(const FeModes& modes, std::size_t mode, double x, double half_width,
                                 double centre_y, double centre_z) {
  HYDROFLEX_VERIFY(mode < modes.num_modes(), "fit_section_motion: mode out of range");
  // Unknowns (u, v, w, θx): δ = (u, v − θx (z − z_c), w + θx (y − y_c)); least squares.
  Eigen::Matrix4d normal = Eigen::Matrix4d::Zero();
  Eigen::Vector4d rhs = Eigen::Vector4d::Zero();
  double total = 0.0;
  const core::MatrixX& shape = modes.shapes[mode];
  for (Eigen::Index i = 0; i < modes.node_coordinates.rows(); ++i) {
    if (std::abs(modes.node_coordinates(i, 0) - x) > half_width) continue;
    const double dy = modes.node_coordinates(i, 1) - centre_y;
    const double dz = modes.node_coordinates(i, 2) - centre_z;
    Eigen::Matrix<double, 3, 4> a;
    a << 1, 0, 0, 0, 0, 1, 0, -dz, 0, 0, 1, dy;
    const Eigen::Vector3d d = shape.row(i).transpose();
    normal += a.transpose() * a;
    rhs += a.transpose() * d;
    total += d.squaredNorm();
  }
  SectionMotion motion;
  if (total == 0.0) return motion;
  const Eigen::Vector4d p = normal.ldlt().solve(rhs);
  motion.translation = p.head<3>();
  motion.twist = p(3);
  motion.rigid_share = std::clamp(p.dot(rhs) / total, 0.0, 1.0);
  return motion;
}

ModeInterpolator::ModeInterpolator(const FeModes& modes) : modes_(&modes) {
  for (const auto& e : modes.elements) {
    triangles_.push_back({e[0], e[1], e[2]});
    if (e.size() == 4) triangles_.push_back({e[0], e[2], e[3]});
  }
  HYDROFLEX_VERIFY(!triangles_.empty(), "ModeInterpolator: the FE modes have no surface elements");
}

core::MatrixX ModeInterpolator::at(const core::Vec3& point) const {
  const core::MatrixX& xyz = modes_->node_coordinates;
  double best_distance = std::numeric_limits<double>::infinity();
  std::array<Eigen::Index, 3> best_triangle{};
  Eigen::Vector3d best_weights = Eigen::Vector3d::Zero();
  for (const auto& t : triangles_) {
    const core::Vec3 a = xyz.row(t[0]).transpose(), b = xyz.row(t[1]).transpose(),
                     c = xyz.row(t[2]).transpose();
    // Closest point on the triangle: minimise |a + s(b − a) + r(c − a) − p|² over the triangle.
    const core::Vec3 e1 = b - a, e2 = c - a, d = point - a;
    Eigen::Matrix2d g;
    g << e1.dot(e1), e1.dot(e2), e1.dot(e2), e2.dot(e2);
    Eigen::Vector2d sr = g.ldlt().solve(Eigen::Vector2d(e1.dot(d), e2.dot(d)));
    if (sr(0) < 0 || sr(1) < 0 || sr.sum() > 1) {
      // Outside: the closest point lies on an edge; clamp onto the best of the three edges.
      auto on_edge = [&](const core::Vec3& p0, const core::Vec3& p1) {
        const double s = std::clamp((point - p0).dot(p1 - p0) / (p1 - p0).squaredNorm(), 0.0, 1.0);
        return std::pair{(p0 + s * (p1 - p0) - point).squaredNorm(), s};
      };
      const auto [dab, sab] = on_edge(a, b);
      const auto [dac, sac] = on_edge(a, c);
      const auto [dbc, sbc] = on_edge(b, c);
      if (dab <= dac && dab <= dbc) {
        sr = Eigen::Vector2d(sab, 0.0);
      } else if (dac <= dbc) {
        sr = Eigen::Vector2d(0.0, sac);
      } else {
        sr = Eigen::Vector2d(1.0 - sbc, sbc);
      }
    }
    const double distance = (a + sr(0) * e1 + sr(1) * e2 - point).squaredNorm();
    if (distance < best_distance) {
      best_distance = distance;
      best_triangle = t;
      best_weights = Eigen::Vector3d(1.0 - sr(0) - sr(1), sr(0), sr(1));
    }
  }
  core::MatrixX values(3, static_cast<Eigen::Index>(modes_->num_modes()));
  for (std::size_t m = 0; m < modes_->num_modes(); ++m) {
    const core::MatrixX& s = modes_->shapes[m];
    values.col(static_cast<Eigen::Index>(m)) =
        (best_weights(0) * s.row(best_triangle[0]) + best_weights(1) * s.row(best_triangle[1]) +
         best_weights(2) * s.row(best_triangle[2]))
            .transpose();
  }
  return values;
}

}  // namespace hydroflex::structure
