// Test helpers for files and programs: a per-test temporary folder, writing and reading a
// file byte for byte, and running a command through /bin/sh with its stdout captured (the
// nhmd binary under test, gmsh, meshio).
#pragma once
#include <filesystem>
#include <string>

namespace nhmd::test {

/// Fresh empty folder under temp_directory_path(), named after the running test. Removed when
/// the object dies unless the test failed (then kept and its path printed) or NHMD_KEEP_TMP is set.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  /// path() / name, as a string.
  [[nodiscard]] std::string file(const std::string& name) const;
  /// The same as file(name).
  [[nodiscard]] std::string operator/(const std::string& name) const { return file(name); }

 private:
  std::filesystem::path path_;
};

/// Writes `content` to `path` byte for byte (binary mode). Throws std::runtime_error on failure.
void write_text_file(const std::string& path, const std::string& content);
/// The bytes of `path` ("" if it cannot be read).
[[nodiscard]] std::string read_text_file(const std::string& path);

struct CommandResult {
  int exit_code = -1;   // the program's exit status (WEXITSTATUS), or -1 if it did not exit normally
  std::string output;   // everything the command wrote to stdout (append 2>&1 to get stderr too)
};

/// Runs `command` through /bin/sh (popen) and captures its stdout.
[[nodiscard]] CommandResult run_command(const std::string& command);

/// Single-quotes `s` for /bin/sh.
[[nodiscard]] std::string shell_quote(const std::string& s);

}  // namespace nhmd::test
