/// @file
/// Reading an input file (case file, hull file, table) whole into memory, safely: only a regular
/// file is opened (a directory, FIFO, character device such as /dev/zero or a socket is refused
/// before opening, so nothing blocks or reads forever), its size must be within a limit, and a
/// gzip-compressed file is inflated as a stream that stops at a decompressed-size limit (a small
/// file whose gzip trailer claims gigabytes allocates nothing beyond the limit). Every failure is a
/// core::InputError naming the file, what was expected and what was found (docs/user/case-file.md,
/// "Input limits").
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

namespace hydroflex::core {

/// Size limits of one input file.
struct InputFileLimits {
  std::size_t max_file_bytes = std::size_t{1} << 30U;          ///< on disk: 1 GiB
  std::size_t max_decompressed_bytes = std::size_t{1} << 30U;  ///< after gunzip: 1 GiB
  bool allow_gzip = true;  ///< false: a gzip file is read as it is (e.g. a YAML case file)
};

/// Limits of a case file (YAML): 16 MiB, no gzip.
InputFileLimits case_file_limits();

/// True when the bytes begin with the gzip magic number (1f 8b).
bool is_gzip(std::string_view bytes);

/// Whole file as bytes, gunzipped when it is gzip data and `limits.allow_gzip`.
/// `what` names the file's role in messages ("hull file", "table file", ...).
/// @throws InputError: missing, not a regular file, unreadable, beyond a limit, corrupt gzip.
std::string read_input_file(const std::filesystem::path& file, std::string_view what,
                            const InputFileLimits& limits = {});

/// Inflate gzip (or zlib) data with the decompressed-size cap; `file` names it in messages.
/// @throws InputError when corrupt, truncated or larger than `max_decompressed_bytes`.
std::string gunzip_capped(std::string_view data, const std::filesystem::path& file,
                          std::size_t max_decompressed_bytes);

/// Refuses anything but an existing regular file (symbolic links followed), with the size limit.
/// Returns the file's size in bytes. Used by readers that stream a file instead of loading it.
std::size_t check_regular_input_file(const std::filesystem::path& file, std::string_view what,
                                     std::size_t max_file_bytes);

/// "1 GiB", "16 MiB", "512 B": a byte count for messages.
std::string describe_bytes(std::size_t bytes);

}  // namespace hydroflex::core
