// The binary cache file layout (cache_file.hpp): a round trip, and the refusals of a missing,
// truncated, corrupt, foreign or overlong file — a cache may be killed half-way or edited, and a
// bad file must be a miss with its reason, never data.
#include "hydroflex/core/cache_file.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "hydroflex/core/scratch_folder_fixture.hpp"

namespace hydroflex::core {
namespace {

namespace fs = std::filesystem;

constexpr CacheMagic kMagic = {'H', 'F', 'X', 'T', 'E', 'S', 'T', '1'};

/// A file in this process's scratch folder (removed when the test program ends).
fs::path scratch(const std::string& name) { return scratch_folder("hydroflex_cache_file_test") / name; }

void write_sample(const fs::path& file) {
  CacheFileWriter out(file, kMagic, "test");
  out.put(std::uint64_t{42});
  const std::vector<double> values = {1.5, -2.25, 1e-300, 3.0};
  out.put_doubles(values.data(), values.size());
  out.put(0.125);
  ASSERT_TRUE(out.commit());
}

struct Sample {
  std::uint64_t word = 0;
  std::vector<double> values = std::vector<double>(4);
  double last = 0.0;
};

Sample read_sample(CacheFileReader& in) {
  Sample s;
  s.word = in.get_word();
  in.get_doubles(s.values.data(), s.values.size());
  s.last = in.get_double();
  return s;
}

TEST(CacheFile, RoundTripIsExact) {
  const fs::path file = scratch("round_trip.bin");
  write_sample(file);
  CacheFileReader in(file, kMagic);
  const Sample s = read_sample(in);
  ASSERT_TRUE(in.finish()) << in.reason();
  EXPECT_EQ(s.word, 42U);
  EXPECT_EQ(s.values, (std::vector<double>{1.5, -2.25, 1e-300, 3.0}));
  EXPECT_EQ(s.last, 0.125);
  // No temporary file is left beside it.
  int files = 0;
  for (const auto& entry : fs::directory_iterator(file.parent_path()))
    files += entry.path().filename().string().rfind("round_trip.bin", 0) == 0 ? 1 : 0;
  EXPECT_EQ(files, 1);
}

TEST(CacheFile, AMissingFileIsAMissWithoutABadFile) {
  CacheFileReader in(scratch("never_written.bin"), kMagic);
  EXPECT_FALSE(in.ok());
  EXPECT_FALSE(in.exists());
  EXPECT_EQ(in.reason(), "no file");
}

TEST(CacheFile, AWriterThatIsNotCommittedLeavesNoFile) {
  const fs::path file = scratch("abandoned.bin");
  {
    CacheFileWriter out(file, kMagic, "test");
    out.put(1.0);
  }
  EXPECT_FALSE(fs::exists(file));
  for (const auto& entry : fs::directory_iterator(file.parent_path()))
    EXPECT_EQ(entry.path().filename().string().find("abandoned.bin.tmp"), std::string::npos);
}

TEST(CacheFile, TruncatedCorruptForeignAndOverlongFilesAreRefused) {
  const fs::path file = scratch("damaged.bin");
  const auto bytes_of = [&] {
    write_sample(file);
    std::ifstream in(file, std::ios::binary);
    return std::vector<char>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  const auto rewrite = [&](const std::vector<char>& bytes) {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  };
  const auto refused = [&](const std::string& expected_reason) {
    CacheFileReader in(file, kMagic);
    (void)read_sample(in);
    EXPECT_FALSE(in.finish());
    EXPECT_TRUE(in.exists());
    EXPECT_NE(in.reason().find(expected_reason), std::string::npos) << in.reason();
  };
  std::vector<char> bytes = bytes_of();
  ASSERT_GT(bytes.size(), 24U);
  bytes.erase(bytes.end() - 16, bytes.end());  // killed while writing (without the rename)
  rewrite(bytes);
  refused("truncated");
  bytes = bytes_of();
  bytes[20] ^= 0x10;  // one bit of the first array
  rewrite(bytes);
  refused("checksum");
  bytes = bytes_of();
  bytes[0] = 'X';
  rewrite(bytes);
  refused("magic");
  bytes = bytes_of();
  bytes.insert(bytes.end() - 8, 8, '\0');  // a word more than the reader takes
  rewrite(bytes);
  refused("longer");
  rewrite({'H', 'F'});
  refused("truncated");
}

}  // namespace
}  // namespace hydroflex::core
