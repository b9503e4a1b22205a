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
#include <filesystem>
#include <random>
#include <string>
#include <thread>

#include "hydroflex/core/error.hpp"
#include "hydroflex/io/results_writer.hpp"

namespace hydroflex::cases {

/// Starts `program --gtest_also_run_disabled_tests --gtest_filter=<test>`, polls
/// `directory`/results.nc every `poll_ms` and kills the process once its time dimension reaches a
/// random step in [first, last] (or after `timeout_s`). Returns whether the process died of the
/// signal (false: it ended on its own before, the run is too short for the test).
inline bool kill_run_at_random_step(const char* program, const std::string& test,
                                    const std::filesystem::path& directory, int first, int last,
                                    int poll_ms = 2, double timeout_s = 60.0) {
  const std::string filter = "--gtest_filter=" + test;
  const pid_t child = fork();
  if (child < 0) return false;
  if (child == 0) {
    execl("/proc/self/exe", program, "--gtest_also_run_disabled_tests", filter.c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  std::mt19937 random(static_cast<unsigned>(std::chrono::steady_clock::now().time_since_epoch().count()));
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
  return WIFSIGNALED(status);
}

}  // namespace hydroflex::cases
