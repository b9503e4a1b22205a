#include "hydroflex/core/cache_file.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <atomic>
#include <cstring>
#include <system_error>
#include <vector>

#include "hydroflex/core/log.hpp"

namespace hydroflex::core {

namespace {

std::uint64_t word_of(double value) {
  std::uint64_t word = 0;
  std::memcpy(&word, &value, sizeof(word));
  return word;
}

double double_of(std::uint64_t word) {
  double value = 0.0;
  std::memcpy(&value, &word, sizeof(value));
  return value;
}

std::uint64_t magic_word(const CacheMagic& magic) {
  std::uint64_t word = 0;
  std::memcpy(&word, magic.data(), sizeof(word));
  return word;
}

constexpr std::size_t kChunk = 1 << 16;  ///< words per read or write of a large array

}  // namespace

void Fnv1a::add_double(double value) { add_word(word_of(value)); }

CacheFileWriter::CacheFileWriter(std::filesystem::path file, const CacheMagic& magic, std::string what)
    : file_(std::move(file)), what_(std::move(what)) {
  static std::atomic<int> counter{0};  // unique temporary names among writers of one process
  temporary_ = file_.string() + fmt::format(".tmp.{}.{}", static_cast<long>(::getpid()), ++counter);
  std::error_code error;
  if (file_.has_parent_path()) std::filesystem::create_directories(file_.parent_path(), error);
  out_.open(temporary_, std::ios::binary | std::ios::trunc);
  put(magic_word(magic));
}

CacheFileWriter::~CacheFileWriter() {
  if (!committed_) {
    out_.close();
    std::error_code error;
    std::filesystem::remove(temporary_, error);
  }
}

void CacheFileWriter::put(double value) { put(word_of(value)); }

void CacheFileWriter::put_words(const std::uint64_t* words, std::size_t count) {
  checksum_.add_words(words, count);
  out_.write(reinterpret_cast<const char*>(words),  // NOLINT(cppcoreguidelines-pro-type-reinterpret-cast)
             static_cast<std::streamsize>(count * sizeof(std::uint64_t)));
}

void CacheFileWriter::put_doubles(const double* values, std::size_t count) {
  std::vector<std::uint64_t> words(std::min(count, kChunk));
  for (std::size_t first = 0; first < count; first += kChunk) {
    const std::size_t n = std::min(kChunk, count - first);
    std::memcpy(words.data(), values + first, n * sizeof(double));
    put_words(words.data(), n);
  }
}

bool CacheFileWriter::commit() {
  const std::uint64_t sum = checksum_.value();
  out_.write(reinterpret_cast<const char*>(&sum),  // NOLINT(cppcoreguidelines-pro-type-reinterpret-cast)
             sizeof(sum));
  out_.close();
  std::error_code error;
  if (!out_) {
    warn("{} cache: cannot write {} (the data is used without caching)", what_, temporary_.string());
    std::filesystem::remove(temporary_, error);
    committed_ = true;
    return false;
  }
  std::filesystem::rename(temporary_, file_, error);
  committed_ = true;
  if (error) {
    warn("{} cache: cannot rename {} to {}: {}", what_, temporary_.string(), file_.string(), error.message());
    std::filesystem::remove(temporary_, error);
    return false;
  }
  return true;
}

CacheFileReader::CacheFileReader(const std::filesystem::path& file, const CacheMagic& magic)
    : name_(file.string()) {
  std::error_code error;
  const std::uintmax_t size = std::filesystem::file_size(file, error);
  if (error) {
    reason_ = "no file";
    return;
  }
  exists_ = true;
  in_.open(file, std::ios::binary);
  if (!in_) {
    fail("cannot be opened");
    return;
  }
  if (size < 2 * sizeof(std::uint64_t) || size % sizeof(std::uint64_t) != 0) {
    fail(fmt::format("truncated or not a cache file ({} bytes)", size));
    return;
  }
  remaining_ = size - sizeof(std::uint64_t);
  if (get_word() != magic_word(magic) && ok()) fail("not a cache file of this kind (magic tag)");
}

void CacheFileReader::fail(std::string reason) {
  if (ok()) reason_ = fmt::format("{}: {}", name_, reason);
}

bool CacheFileReader::take(std::size_t bytes) {
  if (!ok()) return false;
  if (remaining_ < bytes) {
    fail("truncated (shorter than its header says)");
    return false;
  }
  remaining_ -= bytes;
  return true;
}

std::uint64_t CacheFileReader::get_word() {
  std::uint64_t word = 0;
  if (!take(sizeof(word))) return 0;
  in_.read(reinterpret_cast<char*>(&word),
           sizeof(word));  // NOLINT(cppcoreguidelines-pro-type-reinterpret-cast)
  if (!in_) {
    fail("read error");
    return 0;
  }
  checksum_.add_word(word);
  return word;
}

double CacheFileReader::get_double() { return double_of(get_word()); }

void CacheFileReader::get_doubles(double* out, std::size_t count) {
  if (!take(count * sizeof(double))) {
    std::fill(out, out + count, 0.0);
    return;
  }
  std::vector<std::uint64_t> words(std::min(count, kChunk));
  for (std::size_t first = 0; first < count; first += kChunk) {
    const std::size_t n = std::min(kChunk, count - first);
    in_.read(reinterpret_cast<char*>(words.data()),  // NOLINT(cppcoreguidelines-pro-type-reinterpret-cast)
             static_cast<std::streamsize>(n * sizeof(std::uint64_t)));
    if (!in_) {
      fail("read error");
      std::fill(out, out + count, 0.0);
      return;
    }
    checksum_.add_words(words.data(), n);
    std::memcpy(out + first, words.data(), n * sizeof(double));
  }
}

void CacheFileReader::expect_words(const std::uint64_t* expected, std::size_t count,
                                   const std::string& mismatch) {
  for (std::size_t i = 0; i < count && ok(); ++i) {
    if (get_word() != expected[i] && ok()) fail(mismatch);
  }
}

bool CacheFileReader::finish() {
  if (!ok()) return false;
  if (remaining_ != 0) {
    fail("longer than its header says");
    return false;
  }
  std::uint64_t stored = 0;
  in_.read(reinterpret_cast<char*>(&stored),
           sizeof(stored));  // NOLINT(cppcoreguidelines-pro-type-reinterpret-cast)
  if (!in_ || stored != checksum_.value()) fail("checksum mismatch (truncated or corrupt file)");
  return ok();
}

}  // namespace hydroflex::core
