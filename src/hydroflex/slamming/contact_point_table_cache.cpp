#include "hydroflex/slamming/contact_point_table_cache.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <system_error>
#include <vector>

#include "hydroflex/core/cache_file.hpp"
#include "hydroflex/core/log.hpp"

namespace hydroflex::slamming {

namespace {

constexpr char kMagic[8] = {'H', 'F', 'X', 'G', 'W', 'M', 'T', 'B'};

using core::Fnv1a;

/// Appends plain values to a byte buffer (native byte order: the cache is local to a machine).
class Writer {
 public:
  template <typename T>
  void put(const T& value) {
    const auto* bytes =
        reinterpret_cast<const char*>(&value);  // NOLINT(cppcoreguidelines-pro-type-reinterpret-cast)
    buffer_.insert(buffer_.end(), bytes, bytes + sizeof(T));
  }
  void put(const std::vector<double>& values) {
    put(static_cast<std::uint64_t>(values.size()));
    for (double v : values) put(v);
  }
  [[nodiscard]] std::vector<char>& buffer() { return buffer_; }

 private:
  std::vector<char> buffer_;
};

/// Reads plain values back; `ok()` turns false at the first read past the end.
class Reader {
 public:
  Reader(const char* data, std::size_t size) : data_(data), size_(size) {}
  template <typename T>
  T get() {
    T value{};
    if (!ok_ || size_ - position_ < sizeof(T)) {
      ok_ = false;
      return value;
    }
    std::memcpy(&value, data_ + position_, sizeof(T));
    position_ += sizeof(T);
    return value;
  }
  /// A vector whose stored length must equal `expected`.
  std::vector<double> get_vector(std::size_t expected) {
    const auto n = get<std::uint64_t>();
    if (n != expected) ok_ = false;
    std::vector<double> values;
    if (!ok_) return values;
    values.resize(expected);
    for (auto& v : values) v = get<double>();
    return values;
  }
  [[nodiscard]] bool ok() const { return ok_; }
  [[nodiscard]] bool at_end() const { return position_ == size_; }

 private:
  const char* data_;
  std::size_t size_;
  std::size_t position_ = 0;
  bool ok_ = true;
};

/// The header fields that identify a table: version, contour, options (also hashed for the key).
void put_identity(Writer& w, const SectionContour& contour, const ContactPointTableOptions& options) {
  w.put(kTableCacheVersion);
  w.put(static_cast<std::uint64_t>(contour.vertices().size()));
  for (const auto& v : contour.vertices()) {
    w.put(v.x());
    w.put(v.y());
  }
  w.put(static_cast<std::uint64_t>(contour.separation_vertex()));
  w.put(static_cast<std::int32_t>(options.num_contact_points));
  w.put(static_cast<std::int32_t>(options.num_body_nodes));
  w.put(static_cast<std::int32_t>(options.contact_condition));
  w.put(options.derivative_step);
}

std::vector<double>* node_arrays(NodeField& e, std::size_t i) {
  std::vector<double>* arrays[] = {&e.girth, &e.y, &e.z, &e.weight_y, &e.weight_girth, &e.pw, &e.pv0, &e.pc};
  return arrays[i];
}
constexpr std::size_t kNumNodeArrays = 8;

}  // namespace

std::uint64_t table_cache_key(const SectionContour& contour, const ContactPointTableOptions& options) {
  Writer w;
  put_identity(w, contour, options);
  Fnv1a hash;
  hash.add(w.buffer().data(), w.buffer().size());
  return hash.value();
}

std::filesystem::path table_cache_file(const std::filesystem::path& directory, std::uint64_t key) {
  return directory / fmt::format("gwm_{:016x}.table", key);
}

TableCacheLoad load_cached_table(const std::filesystem::path& directory, const SectionContour& contour,
                                 const ContactPointTableOptions& options) {
  TableCacheLoad result;
  const std::uint64_t key = table_cache_key(contour, options);
  const std::filesystem::path file = table_cache_file(directory, key);
  std::ifstream in(file, std::ios::binary | std::ios::ate);
  if (!in) {
    result.reason = "no file";
    return result;
  }
  result.bad_file = true;
  std::vector<char> bytes(static_cast<std::size_t>(std::max<std::streamoff>(in.tellg(), 0)));
  in.seekg(0);
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!in) bytes.clear();  // unreadable: reported as truncated below
  const std::size_t tail = sizeof(std::uint64_t);
  if (bytes.size() < sizeof(kMagic) + tail || std::memcmp(bytes.data(), kMagic, sizeof(kMagic)) != 0) {
    result.reason =
        fmt::format("{}: not a table cache file or truncated ({} bytes)", file.string(), bytes.size());
    return result;
  }
  Fnv1a checksum;
  checksum.add(bytes.data(), bytes.size() - tail);
  std::uint64_t stored_checksum = 0;
  std::memcpy(&stored_checksum, bytes.data() + bytes.size() - tail, tail);
  if (stored_checksum != checksum.value()) {
    result.reason = fmt::format("{}: checksum mismatch (truncated or corrupt file)", file.string());
    return result;
  }
  // Identity: the file must describe this very contour and these options.
  Writer expected;
  put_identity(expected, contour, options);
  const std::size_t identity_size = expected.buffer().size();
  const std::size_t body_start = sizeof(kMagic) + sizeof(std::uint64_t);
  Reader header(bytes.data() + sizeof(kMagic), bytes.size() - sizeof(kMagic) - tail);
  const auto stored_key = header.get<std::uint64_t>();
  if (!header.ok() || stored_key != key || bytes.size() < body_start + identity_size + tail ||
      std::memcmp(bytes.data() + body_start, expected.buffer().data(), identity_size) != 0) {
    result.reason =
        fmt::format("{}: written for another section geometry, options or cache version", file.string());
    return result;
  }
  Reader r(bytes.data() + body_start + identity_size, bytes.size() - body_start - identity_size - tail);
  const auto num = static_cast<std::size_t>(options.num_contact_points);
  const auto nodes = static_cast<std::size_t>(options.num_body_nodes);
  ContactPointTable::Tabulation t;
  t.contact = r.get_vector(num + 1);
  t.penetration = r.get_vector(num + 1);
  t.penetration_rate = r.get_vector(num + 1);
  t.scale = r.get_vector(num);
  t.entries.resize(num);
  for (NodeField& e : t.entries) {
    e.contact_half_width = r.get<double>();
    for (std::size_t a = 0; a < kNumNodeArrays && r.ok(); ++a) *node_arrays(e, a) = r.get_vector(nodes);
  }
  if (!r.ok() || !r.at_end()) {
    result.reason = fmt::format("{}: table arrays do not match the header", file.string());
    return result;
  }
  result.table = std::make_shared<const ContactPointTable>(contour, options, std::move(t));
  result.bad_file = false;
  return result;
}

bool store_cached_table(const std::filesystem::path& directory, const ContactPointTable& table,
                        const std::string& tag) {
  const std::uint64_t key = table_cache_key(table.contour(), table.options());
  Writer w;
  for (char c : kMagic) w.put(c);
  w.put(key);
  put_identity(w, table.contour(), table.options());
  ContactPointTable::Tabulation t = table.tabulation();
  w.put(t.contact);
  w.put(t.penetration);
  w.put(t.penetration_rate);
  w.put(t.scale);
  for (NodeField& e : t.entries) {
    w.put(e.contact_half_width);
    for (std::size_t a = 0; a < kNumNodeArrays; ++a) w.put(*node_arrays(e, a));
  }
  Fnv1a checksum;
  checksum.add(w.buffer().data(), w.buffer().size());
  w.put(checksum.value());

  const std::filesystem::path file = table_cache_file(directory, key);
  const std::filesystem::path temporary =
      file.string() + fmt::format(".tmp.{}.{}", static_cast<long>(::getpid()), tag);
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out.write(w.buffer().data(), static_cast<std::streamsize>(w.buffer().size()));
    if (!out) {
      core::warn("slamming table cache: cannot write {} (the table is used without caching)",
                 temporary.string());
      std::filesystem::remove(temporary, error);
      return false;
    }
  }
  std::filesystem::rename(temporary, file, error);
  if (error) {
    core::warn("slamming table cache: cannot rename {} to {}: {}", temporary.string(), file.string(),
               error.message());
    std::filesystem::remove(temporary, error);
    return false;
  }
  return true;
}

}  // namespace hydroflex::slamming
