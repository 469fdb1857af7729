// Where the tests find their surface files: data/surfaces of the repository (always there:
// libigl's cube.off and the stand-ins, see data/README.md), and the optional folder of the
// original libigl-tutorial-data files (-DNHMD_TEST_DATA=DIR at configure time, or the
// environment variable NHMD_TEST_DATA, which wins; fetched by scripts/fetch-test-data.sh). A
// test that needs an original skips, naming the file, when the folder is not set or does not
// hold it.
#pragma once
#include <cstdlib>
#include <filesystem>
#include <string>

namespace nhmd::test {

/// A file of the repository's data/surfaces.
inline std::string data_surface(const std::string& file) {
  return std::string(NHMD_SOURCE_DIR) + "/data/surfaces/" + file;
}

/// The folder of the originals: $NHMD_TEST_DATA, else the configured one ("" if neither).
inline std::string test_data_dir() {
  const char* env = std::getenv("NHMD_TEST_DATA");
  return env != nullptr && *env != '\0' ? std::string(env) : std::string(NHMD_TEST_DATA);
}

/// The path of an original libigl-tutorial-data file in NHMD_TEST_DATA, or "" when the folder
/// is not set or lacks the file.
inline std::string original_surface(const std::string& file) {
  const std::string dir = test_data_dir();
  if (dir.empty()) return "";
  const std::string path = dir + "/" + file;
  return std::filesystem::is_regular_file(path) ? path : "";
}

/// The skip message of a test that needs an original file.
inline std::string missing_original(const std::string& file) {
  const std::string dir = test_data_dir();
  return "needs " + file + " of libigl-tutorial-data (commit c1f9ede), not in the repository: " +
         (dir.empty() ? std::string("NHMD_TEST_DATA is not set")
                      : "not found in NHMD_TEST_DATA=" + dir) +
         "; run scripts/fetch-test-data.sh and configure with -DNHMD_TEST_DATA=DIR";
}

}  // namespace nhmd::test

/// Declares `const std::string var` = the original file's path, or skips the test with
/// missing_original(file).
#define NHMD_ORIGINAL_SURFACE_OR_SKIP(var, file)                                \
  const std::string var = ::nhmd::test::original_surface(file);                 \
  if (var.empty()) GTEST_SKIP() << ::nhmd::test::missing_original(file)
