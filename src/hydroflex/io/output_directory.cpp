#include "hydroflex/io/output_directory.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <map>
#include <mutex>
#include <utility>

#include "hydroflex/core/error.hpp"

namespace hydroflex::io {

namespace {

std::string describe_errno(int error) {
  switch (error) {
    case ENOSPC:
      return "disk full (no space left on device)";
    case EDQUOT:
      return "disk quota exceeded";
    case EACCES:
    case EPERM:
      return "permission denied";
    case EROFS:
      return "read-only file system";
    case EFBIG:
      return "file size limit exceeded";
    default:
      return std::strerror(error);
  }
}

}  // namespace

bool is_user_filesystem_error(int error) {
  return error == ENOSPC || error == EDQUOT || error == EACCES || error == EPERM || error == EROFS ||
         error == EFBIG || error == ENOTDIR || error == ENAMETOOLONG || error == ELOOP;
}

void throw_filesystem_error(int error, const std::string& action, const std::filesystem::path& path) {
  const std::string message = fmt::format("cannot {}: {}", action, describe_errno(error));
  if (is_user_filesystem_error(error)) throw core::InputError(path.string(), 0, "", message);
  throw core::InternalError(fmt::format("{} ({})", message, path.string()));
}

OutputDirectoryLock::OutputDirectoryLock(const std::filesystem::path& directory) : directory_(directory) {
  std::error_code ec;
  std::filesystem::create_directories(directory_, ec);
  if (ec) throw_filesystem_error(ec.value(), "create the output directory", directory_);
  const auto lock_file = directory_ / ".hydroflex.lock";
  fd_ = ::open(lock_file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw_filesystem_error(errno, "create the lock file of the output directory", lock_file);
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    std::string holder;
    std::ifstream(lock_file) >> holder;
    ::close(fd_);
    fd_ = -1;
    if (error == EWOULDBLOCK) {
      throw core::InputError(
          directory_.string(), 0, "",
          fmt::format("the output directory is in use by another hydroflex run{} (lock file {}): wait for "
                      "it to end or choose another output directory (-o)",
                      holder.empty() ? "" : " (process " + holder + ")", lock_file.string()));
    }
    throw_filesystem_error(error, "lock the output directory", lock_file);
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) != 0 ||
      ::pwrite(fd_, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
    const int error = errno;
    ::close(fd_);
    fd_ = -1;
    throw_filesystem_error(error, "write the lock file of the output directory", lock_file);
  }
}

OutputDirectoryLock::~OutputDirectoryLock() {
  if (fd_ >= 0) ::close(fd_);  // closing the descriptor releases the flock
}

std::shared_ptr<OutputDirectoryLock> lock_output_directory(const std::filesystem::path& directory) {
  static std::mutex mutex;
  // Keyed by process too: a forked child does not own its parent's lock.
  static std::map<std::pair<pid_t, std::string>, std::weak_ptr<OutputDirectoryLock>> held;
  std::error_code ec;
  std::filesystem::create_directories(directory, ec);
  if (ec) throw_filesystem_error(ec.value(), "create the output directory", directory);
  auto canonical = std::filesystem::weakly_canonical(directory, ec);
  const auto key =
      std::make_pair(::getpid(), ec ? std::filesystem::absolute(directory).string() : canonical.string());
  const std::scoped_lock guard(mutex);
  if (auto existing = held[key].lock()) return existing;
  auto lock = std::make_shared<OutputDirectoryLock>(directory);
  held[key] = lock;
  return lock;
}

}  // namespace hydroflex::io
