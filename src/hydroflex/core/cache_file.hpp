/// @file
/// Binary cache files of set-up data (the slamming tables, the flow operators): a hash for keys and
/// checksums, and a streaming writer and reader of one file layout.
///
/// Layout: an 8-byte magic tag, then 8-byte values and arrays (native byte order: a cache belongs
/// to one machine), then a checksum of every byte before it (Fnv1a over 8-byte words). The writer
/// streams to a temporary name and renames on commit(), so that a reader never sees a half-written
/// file; the reader checks the size before each array and the checksum at finish(). A cache is an
/// optimisation: every failure is reported (a reason string, a warning) and never stops a run.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace hydroflex::core {

/// 64-bit FNV-1a (Fowler–Noll–Vo): byte by byte (add) or by 8-byte words (add_words: the same
/// recurrence on words, eight times fewer multiplications for large arrays; a different value).
class Fnv1a {
 public:
  void add(const void* data, std::size_t size) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i) {
      value_ ^= bytes[i];
      value_ *= kPrime;
    }
  }
  void add_words(const std::uint64_t* words, std::size_t count) {
    for (std::size_t i = 0; i < count; ++i) {
      value_ ^= words[i];
      value_ *= kPrime;
    }
  }
  void add_word(std::uint64_t word) { add_words(&word, 1); }
  void add_double(double value);
  [[nodiscard]] std::uint64_t value() const { return value_; }

 private:
  static constexpr std::uint64_t kPrime = 1099511628211ULL;
  std::uint64_t value_ = 14695981039346656037ULL;
};

using CacheMagic = std::array<char, 8>;

/// Streams one cache file (see the file comment). `what` names the data in warnings.
class CacheFileWriter {
 public:
  CacheFileWriter(std::filesystem::path file, const CacheMagic& magic, std::string what);
  ~CacheFileWriter();
  CacheFileWriter(const CacheFileWriter&) = delete;
  CacheFileWriter& operator=(const CacheFileWriter&) = delete;

  void put(std::uint64_t value) { put_words(&value, 1); }
  void put(double value);
  void put_words(const std::uint64_t* words, std::size_t count);
  void put_doubles(const double* values, std::size_t count);
  /// Writes the checksum and renames the file into place. false (and a warning) on any failure.
  bool commit();

 private:
  std::filesystem::path file_;
  std::filesystem::path temporary_;
  std::string what_;
  std::ofstream out_;
  Fnv1a checksum_;
  bool committed_ = false;
};

/// Reads one cache file (see the file comment). After the first failure every get returns zeros
/// and ok() is false with reason() saying why ("no file", "truncated", …).
class CacheFileReader {
 public:
  CacheFileReader(const std::filesystem::path& file, const CacheMagic& magic);

  [[nodiscard]] bool ok() const { return reason_.empty(); }
  [[nodiscard]] const std::string& reason() const { return reason_; }
  /// The file existed (a miss for another reason is a bad file, worth a warning).
  [[nodiscard]] bool exists() const { return exists_; }

  std::uint64_t get_word();
  double get_double();
  /// `count` values into `out` (the caller sized it from what it expects, not from the file).
  void get_doubles(double* out, std::size_t count);
  /// The next words must equal `expected` (an identity block); a mismatch fails with `mismatch`.
  void expect_words(const std::uint64_t* expected, std::size_t count, const std::string& mismatch);
  /// The stored checksum must match and nothing may follow it. Returns ok().
  bool finish();

 private:
  void fail(std::string reason);
  [[nodiscard]] bool take(std::size_t bytes);  ///< room for `bytes` before the checksum
  std::ifstream in_;
  std::string name_;
  std::string reason_;
  bool exists_ = false;
  std::uintmax_t remaining_ = 0;  ///< bytes before the checksum not read yet
  Fnv1a checksum_;
};

}  // namespace hydroflex::core
