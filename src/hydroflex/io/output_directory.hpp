/// @file
/// The output directory of a run: an exclusive lock (flock on `.hydroflex.lock`) so that a second
/// run into the same folder is refused, and the filesystem errors of writing there named as what
/// they are (disk full, permission denied, read-only file system, file size limit).
#pragma once

#include <filesystem>
#include <memory>
#include <string>

namespace hydroflex::io {

/// Holds the lock of one output directory while alive. The lock file stays (an flock on a file
/// that others may unlink is not a lock); its text is the holder's process id.
class OutputDirectoryLock {
 public:
  /// Creates the directory if needed and takes the lock; InputError (exit 2) if another process
  /// holds it or the directory cannot be created or written.
  explicit OutputDirectoryLock(const std::filesystem::path& directory);
  OutputDirectoryLock(const OutputDirectoryLock&) = delete;
  OutputDirectoryLock& operator=(const OutputDirectoryLock&) = delete;
  OutputDirectoryLock(OutputDirectoryLock&&) = delete;
  OutputDirectoryLock& operator=(OutputDirectoryLock&&) = delete;
  ~OutputDirectoryLock();
  [[nodiscard]] const std::filesystem::path& directory() const { return directory_; }

 private:
  std::filesystem::path directory_;
  int fd_ = -1;
};

/// The lock of `directory` for this process: shared by every caller in the process (the CLI takes
/// it before writing case.resolved.yaml, the results writer takes it again), released when the last
/// holder lets go.
[[nodiscard]] std::shared_ptr<OutputDirectoryLock> lock_output_directory(
    const std::filesystem::path& directory);

/// Throws the error for a failed filesystem operation with errno `error`: core::InputError (exit 2)
/// when the cause is the user's path or disk — "disk full (no space left on device)", "disk quota
/// exceeded", "permission denied", "read-only file system", "file size limit exceeded" — naming
/// `action` and `path`; core::InternalError otherwise.
[[noreturn]] void throw_filesystem_error(int error, const std::string& action,
                                         const std::filesystem::path& path);

/// True for the errno values throw_filesystem_error reports as input errors.
[[nodiscard]] bool is_user_filesystem_error(int error);

}  // namespace hydroflex::io
