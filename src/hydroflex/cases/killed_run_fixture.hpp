/// @file
/// Test helper of the kill-and-resume tests: runs one disabled test of this test program in a fresh
/// process (exec of /proc/self/exe, so that no OpenMP thread pool crosses a fork) and SIGKILLs it
/// once the results.nc it writes holds a random number of time steps.
#pragma once

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <random>
#include <string>
#include <thread>

#include "hydroflex/core/error.hpp"
#include "hydroflex/io/results_writer.hpp"

namespace hydroflex::cases {

/// Starts `program --gtest_also_run_disabled_tests --gtest_filter=<test>`, polls
/// `directory`/results.nc every `poll_ms` and kills the process once its time dimension reaches a
/// random step in [first, last] (or after `timeout_s`). A run that ends on its own before, or is
/// killed only after writing its final file (the poll missed the target while the file was being
/// written), is started again in an emptied `directory`, up to `attempts` times. Returns whether a
/// run died of the signal in the middle.
inline bool kill_run_at_random_step(const char* program, const std::string& test,
                                    const std::filesystem::path& directory, int first, int last,
                                    int poll_ms = 2, double timeout_s = 60.0, int attempts = 3) {
  const std::string filter = "--gtest_filter=" + test;
  std::mt19937 random(static_cast<unsigned>(std::chrono::steady_clock::now().time_since_epoch().count()));
  for (int attempt = 0; attempt < attempts; ++attempt) {
    std::filesystem::remove_all(directory);
    const pid_t child = fork();
    if (child < 0) return false;
    if (child == 0) {
      execl("/proc/self/exe", program, "--gtest_also_run_disabled_tests", filter.c_str(),
            static_cast<char*>(nullptr));
      _exit(127);
    }
    const auto target = static_cast<std::size_t>(std::uniform_int_distribution<int>(first, last)(random));
    const auto polls = static_cast<int>(timeout_s * 1000.0 / poll_ms);
    for (int poll = 0; poll < polls; ++poll) {
      std::this_thread::sleep_for(std::chrono::milliseconds(poll_ms));
      try {
        if (io::ResultsFile(directory / "results.nc").dimension("time") >= target) break;
      } catch (const core::Error&) {  // not written yet, or no time dimension yet
      }
    }
    kill(child, SIGKILL);
    int status = 0;
    waitpid(child, &status, 0);
    if (!WIFSIGNALED(status)) continue;
    // Killed after its last step was written (the file already says "complete"): no test either.
    try {
      if (io::ResultsFile(directory / "results.nc").global_attribute("status") == "complete") continue;
    } catch (const core::Error&) {  // killed before the first flush: an incomplete run
    }
    return true;
  }
  return false;
}

/// Every value of each variable in `names` is the same double (or both NaN) in the two files.
inline void expect_bitwise_equal(const io::ResultsFile& a, const io::ResultsFile& b,
                                 std::initializer_list<const char*> names, std::size_t resumed_at) {
  for (const char* name : names) {
    const auto x = a.values(name);
    const auto y = b.values(name);
    ASSERT_EQ(x.size(), y.size()) << name;
    for (std::size_t i = 0; i < x.size(); ++i) {
      ASSERT_TRUE(x[i] == y[i] || (std::isnan(x[i]) && std::isnan(y[i])))
          << name << "[" << i << "] after resuming at step " << resumed_at;
    }
  }
}

}  // namespace hydroflex::cases
