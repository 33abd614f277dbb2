#pragma once
// Where tests find the project, the build tree and the shared real-data logs.
//
// The real logs (Victoria Park, the Radish CARMEN logs, DP-SLAM) are third-party data that is
// not in the repository. They are found at $PARKMAP_DATA when that is set, else at the build's
// default (../shared/data beside the project root, CMake's PARKMAP_DATA_DIR). A test that needs
// one names it with PARKMAP_REAL_DATA: without the file the test is skipped with one line that
// names the file and PARKMAP_DATA, or fails when PARKMAP_REQUIRE_DATA=1 (CI: never pass by
// skipping).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace parkmap::test {

inline std::string source_dir() { return PARKMAP_SOURCE_DIR; }
inline std::string binary_dir() { return PARKMAP_BINARY_DIR; }
inline std::string data_dir() {
  const char* env = std::getenv("PARKMAP_DATA");
  return env != nullptr && *env != '\0' ? std::string(env) : std::string(PARKMAP_TEST_DATA_DIR);
}
inline std::string data_file(const std::string& rel) { return data_dir() + "/" + rel; }
inline bool data_required() {
  const char* env = std::getenv("PARKMAP_REQUIRE_DATA");
  return env != nullptr && std::string(env) == "1";
}
// The one line a skipped (or failed) real-data test prints; scripts/test counts it.
inline std::string missing_data_message(const std::string& path) {
  return "real data missing: " + path + " (set PARKMAP_DATA to the folder of the real logs)";
}

}  // namespace parkmap::test

// Declares `const std::string var` = the path of the real log `rel` (relative to the data
// folder). When it does not exist, skips the current test (GTEST_SKIP; in SetUp or
// SetUpTestSuite it skips the fixture's tests) or, under PARKMAP_REQUIRE_DATA=1, fails it.
#define PARKMAP_REAL_DATA(var, rel)                                                        \
  const std::string var = ::parkmap::test::data_file(rel);                                 \
  if (!std::filesystem::exists(var)) {                                                     \
    if (::parkmap::test::data_required()) {                                                \
      FAIL() << ::parkmap::test::missing_data_message(var) << " [PARKMAP_REQUIRE_DATA=1]"; \
    } else {                                                                               \
      GTEST_SKIP() << ::parkmap::test::missing_data_message(var);                          \
    }                                                                                      \
  }                                                                                        \
  static_assert(true, "")
