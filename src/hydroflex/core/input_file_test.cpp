// Safe input-file reading: regular files only, size limits, capped gunzip.
#include "hydroflex/core/input_file.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "hydroflex/core/error.hpp"

namespace hydroflex::core {
namespace {

namespace fs = std::filesystem;

std::string gzip(const std::string& plain) {
  z_stream stream{};
  EXPECT_EQ(deflateInit2(&stream, Z_BEST_COMPRESSION, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY), Z_OK);
  std::string out(deflateBound(&stream, plain.size()) + 64, '\0');
  stream.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(plain.data()));  // NOLINT
  stream.avail_in = static_cast<uInt>(plain.size());
  stream.next_out = reinterpret_cast<Bytef*>(out.data());  // NOLINT(*-reinterpret-cast)
  stream.avail_out = static_cast<uInt>(out.size());
  EXPECT_EQ(deflate(&stream, Z_FINISH), Z_STREAM_END);
  out.resize(stream.total_out);
  deflateEnd(&stream);
  return out;
}

std::string message_of(const InputError& e) { return e.problems().front().to_string(); }

fs::path scratch(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("hydroflex_input_file_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

TEST(InputFile, ReadsAPlainAndAGzipFileAlike) {
  const std::string text = "solid x\nendsolid x\n";
  std::ofstream(scratch("plain.txt"), std::ios::binary) << text;
  std::ofstream(scratch("packed.txt.gz"), std::ios::binary) << gzip(text);
  EXPECT_EQ(read_input_file(scratch("plain.txt"), "table file"), text);
  EXPECT_EQ(read_input_file(scratch("packed.txt.gz"), "table file"), text);
}

TEST(InputFile, DecompressionStopsAtTheLimit) {
  // 1 MiB of zeros compresses to about 1 KiB; a 64 KiB limit stops it long before the end.
  const std::string packed = gzip(std::string(std::size_t{1} << 20U, '\0'));
  try {
    (void)gunzip_capped(packed, "bomb.gz", std::size_t{64} << 10U);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(message_of(e).find("decompresses to at most 64 KiB"), std::string::npos) << message_of(e);
  }
  EXPECT_EQ(gunzip_capped(packed, "bomb.gz", std::size_t{1} << 20U).size(), std::size_t{1} << 20U);
}

TEST(InputFile, AGzipTrailerClaimingGigabytesAllocatesNothingForIt) {
  // The trailer says 4 GiB − 1: the output grows only with what really inflates, and the
  // mismatched trailer is reported as corrupt.
  std::string packed = gzip("tiny");
  std::memset(packed.data() + packed.size() - 4, 0xff, 4);
  try {
    (void)gunzip_capped(packed, "liar.gz", std::size_t{1} << 30U);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(message_of(e).find("gzip data"), std::string::npos) << message_of(e);
  }
}

TEST(InputFile, TruncatedAndEmptyGzipAreErrors) {
  const std::string packed = gzip(std::string(5000, 'a') + "b");
  EXPECT_THROW((void)gunzip_capped(packed.substr(0, packed.size() / 2), "cut.gz", 1U << 20U), InputError);
  EXPECT_THROW((void)gunzip_capped(packed.substr(0, 2), "cut.gz", 1U << 20U), InputError);
}

TEST(InputFile, OnlyRegularFilesAreOpened) {
  const fs::path fifo = scratch("fifo");
  fs::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  for (const auto& [path, found] : {std::pair<fs::path, std::string>{"/dev/zero", "a character device"},
                                    {fifo, "a FIFO"},
                                    {fs::temp_directory_path(), "a directory"}}) {
    try {
      (void)read_input_file(path, "hull file");
      FAIL() << path;
    } catch (const InputError& e) {
      EXPECT_NE(message_of(e).find("expected the hull file to be a regular file, found " + found),
                std::string::npos)
          << message_of(e);
    }
  }
  EXPECT_THROW((void)read_input_file(scratch("missing"), "hull file"), InputError);
}

TEST(InputFile, FileSizeLimit) {
  std::ofstream(scratch("big.yaml"), std::ios::binary) << std::string(2048, '#');
  InputFileLimits limits;
  limits.max_file_bytes = 1024;
  try {
    (void)read_input_file(scratch("big.yaml"), "case file", limits);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(message_of(e).find("at most 1 KiB, found 2048 bytes"), std::string::npos) << message_of(e);
  }
}

}  // namespace
}  // namespace hydroflex::core
