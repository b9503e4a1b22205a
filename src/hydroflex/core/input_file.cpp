/// @file
/// Safe whole-file reading with size limits and capped gunzip.
#include "hydroflex/core/input_file.hpp"

#include <zlib.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <fstream>

#include "hydroflex/core/error.hpp"

namespace hydroflex::core {

namespace {

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& message) {
  throw InputError(file.string(), 0, "", message);
}

std::string describe_type(std::filesystem::file_type type) {
  switch (type) {
    case std::filesystem::file_type::directory:
      return "a directory";
    case std::filesystem::file_type::fifo:
      return "a FIFO (named pipe)";
    case std::filesystem::file_type::character:
      return "a character device";
    case std::filesystem::file_type::block:
      return "a block device";
    case std::filesystem::file_type::socket:
      return "a socket";
    default:
      return "not a regular file";
  }
}

}  // namespace

InputFileLimits case_file_limits() {
  InputFileLimits limits;
  limits.max_file_bytes = std::size_t{16} << 20U;
  limits.max_decompressed_bytes = limits.max_file_bytes;
  limits.allow_gzip = false;
  return limits;
}

std::string describe_bytes(std::size_t bytes) {
  constexpr std::size_t kKiB = 1024;
  if (bytes >= kKiB * kKiB * kKiB && bytes % (kKiB * kKiB * kKiB) == 0)
    return std::to_string(bytes / (kKiB * kKiB * kKiB)) + " GiB";
  if (bytes >= kKiB * kKiB && bytes % (kKiB * kKiB) == 0)
    return std::to_string(bytes / (kKiB * kKiB)) + " MiB";
  if (bytes >= kKiB && bytes % kKiB == 0) return std::to_string(bytes / kKiB) + " KiB";
  return std::to_string(bytes) + " B";
}

bool is_gzip(std::string_view bytes) {
  return bytes.size() >= 2 && static_cast<unsigned char>(bytes[0]) == 0x1f &&
         static_cast<unsigned char>(bytes[1]) == 0x8b;
}

std::size_t check_regular_input_file(const std::filesystem::path& file, std::string_view what,
                                     std::size_t max_file_bytes) {
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (status.type() == std::filesystem::file_type::not_found)
    fail(file, std::string(what) + " not found: expected an existing regular file");
  if (ec) fail(file, std::string(what) + " cannot be examined: " + ec.message());
  if (status.type() != std::filesystem::file_type::regular) {
    fail(file, "expected the " + std::string(what) + " to be a regular file, found " +
                   describe_type(status.type()));
  }
  const auto size = std::filesystem::file_size(file, ec);
  if (ec) fail(file, std::string(what) + " cannot be examined: " + ec.message());
  if (size > max_file_bytes) {
    fail(file, "expected a " + std::string(what) + " of at most " + describe_bytes(max_file_bytes) +
                   ", found " + std::to_string(size) + " bytes");
  }
  return static_cast<std::size_t>(size);
}

std::string gunzip_capped(std::string_view data, const std::filesystem::path& file,
                          std::size_t max_decompressed_bytes) {
  z_stream stream{};
  if (inflateInit2(&stream, 15 + 32) != Z_OK) fail(file, "cannot initialise zlib");
  // The output grows as data arrives: the gzip trailer's size is never trusted.
  std::string out;
  std::array<char, std::size_t{1} << 16U> chunk{};
  std::size_t offset = 0;
  int status = Z_OK;
  const auto give = [&] {
    const std::size_t n = std::min<std::size_t>(data.size() - offset, std::size_t{1} << 30U);
    // zlib's interface takes a non-const pointer but does not write through next_in.
    stream.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data() + offset));  // NOLINT
    stream.avail_in = static_cast<uInt>(n);
    offset += n;
  };
  give();
  while (status != Z_STREAM_END) {
    if (stream.avail_in == 0 && offset < data.size()) give();
    stream.next_out = reinterpret_cast<Bytef*>(chunk.data());  // NOLINT(*-reinterpret-cast)
    stream.avail_out = static_cast<uInt>(chunk.size());
    status = inflate(&stream, Z_NO_FLUSH);
    const std::size_t produced = chunk.size() - stream.avail_out;
    if (status != Z_OK && status != Z_STREAM_END && !(status == Z_BUF_ERROR && produced > 0)) {
      inflateEnd(&stream);
      if (status == Z_BUF_ERROR) fail(file, "truncated gzip data: the compressed stream ends early");
      fail(file, "corrupt gzip data (zlib error " + std::to_string(status) + ")");
    }
    if (out.size() + produced > max_decompressed_bytes) {
      inflateEnd(&stream);
      fail(file, "expected gzip data that decompresses to at most " + describe_bytes(max_decompressed_bytes) +
                     ", found more (decompression stopped there)");
    }
    out.append(chunk.data(), produced);
    if (status != Z_STREAM_END && produced == 0 && stream.avail_in == 0 && offset >= data.size()) {
      inflateEnd(&stream);
      fail(file, "truncated gzip data: the compressed stream ends early");
    }
  }
  inflateEnd(&stream);
  return out;
}

std::string read_input_file(const std::filesystem::path& file, std::string_view what,
                            const InputFileLimits& limits) {
  const std::size_t size = check_regular_input_file(file, what, limits.max_file_bytes);
  std::ifstream in(file, std::ios::binary);
  if (!in)
    fail(file, std::string(what) + " cannot be opened for reading: " + std::strerror(errno));  // NOLINT
  std::string data(size, '\0');
  in.read(data.data(), static_cast<std::streamsize>(size));
  if (in.bad() || static_cast<std::size_t>(in.gcount()) != size) {
    fail(file, "error while reading the " + std::string(what) + " (expected " + std::to_string(size) +
                   " bytes, read " + std::to_string(in.gcount()) + ")");
  }
  if (limits.allow_gzip && is_gzip(data)) return gunzip_capped(data, file, limits.max_decompressed_bytes);
  return data;
}

}  // namespace hydroflex::core
