#pragma once
// Tests that read the workspace's shared data (../shared beside the checkout: real scan
// pairs and bags that are not part of the repository) skip with a clear message where it
// is absent, so a clone outside the workspace still passes `make test`.
// Use at the top of a test: LION_REQUIRE_SHARED_FILE(path);
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace lion::test {

/// The shared data folder the build was configured with (LION_SHARED_DIR).
inline std::string sharedDir() { return LION_SHARED_DIR; }

/// "" when `path` exists, else the skip message naming it.
inline std::string missingSharedFile(const std::string& path) {
  if (std::filesystem::exists(path)) return "";
  return "shared data not found: " + path + " (the workspace's ../shared is absent; this test needs it)";
}

}  // namespace lion::test

/// Skips the current test when the shared file is absent.
#define LION_REQUIRE_SHARED_FILE(path)                                          \
  do {                                                                          \
    const std::string lion_missing_ = ::lion::test::missingSharedFile(path);    \
    if (!lion_missing_.empty()) GTEST_SKIP() << lion_missing_;                  \
  } while (false)
