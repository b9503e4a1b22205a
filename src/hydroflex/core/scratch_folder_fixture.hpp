/// @file
/// Test fixture: a folder of this test process under the system's temporary folder, removed with
/// everything in it when the test program ends.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>

namespace hydroflex::core {

/// `<tmp>/<prefix>_<pid>`, created on first use and removed at exit.
inline std::filesystem::path scratch_folder(const std::string& prefix) {
  struct RemovedAtExit {
    std::filesystem::path root;
    ~RemovedAtExit() {
      std::error_code error;
      std::filesystem::remove_all(root, error);
    }
  };
  static const RemovedAtExit scratch{std::filesystem::temp_directory_path() /
                                     (prefix + "_" + std::to_string(::getpid()))};
  std::filesystem::create_directories(scratch.root);
  return scratch.root;
}

}  // namespace hydroflex::core
