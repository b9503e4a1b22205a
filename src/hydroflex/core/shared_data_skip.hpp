/// @file
/// For tests only: skip a test (GTEST_SKIP) whose reference file in ../shared is absent, naming the
/// missing file, instead of failing a clone that has no ../shared beside it. `.ci/run` requires
/// ../shared, so CI never skips these tests.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>

/// `relative_path` is relative to ../shared (HYDROFLEX_SHARED_DIR), e.g. "validation/x.csv".
#define HYDROFLEX_SKIP_WITHOUT_SHARED_FILE(relative_path)                           \
  do {                                                                              \
    const std::filesystem::path hydroflex_shared_file_ =                            \
        std::filesystem::path(HYDROFLEX_SHARED_DIR) / (relative_path);              \
    if (!std::filesystem::exists(hydroflex_shared_file_)) {                         \
      GTEST_SKIP() << "reference data missing: " << hydroflex_shared_file_.string() \
                   << " (the ../shared folder beside the checkout)";                \
    }                                                                               \
  } while (false)
