#include "cli/check_outputs.hpp"

#include <fcntl.h>
#include <cerrno>
#include <cstring>
#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "io/file_util.hpp"
#include "io/mesh_io.hpp"
#include "mesh/error.hpp"

namespace nhmd::cli {
namespace {
namespace fs = std::filesystem;

// The folder of `path` takes a new file: made (O_EXCL, so nothing of anyone's is touched) and
// removed again. Catches read-only folders and file systems that refuse files (/proc), which a
// permission test alone would not.
void require_writable(const std::string& option, const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec))
    throw UsageError(fmt::format("check: {} {}: is a folder, not a file", option, path));
  fs::path dir = fs::path(path).parent_path();
  if (dir.empty()) dir = ".";
  if (!fs::is_directory(dir, ec))
    throw UsageError(fmt::format("check: {} {}: folder '{}' does not exist", option, path, dir.string()));
  const fs::path probe = dir / fmt::format(".nhmd-check-probe-{}", static_cast<long>(::getpid()));
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
  if (fd < 0)
    throw UsageError(fmt::format("check: {} {}: cannot write in folder '{}': {}", option, path, dir.string(),
                                 std::strerror(errno)));
  ::close(fd);
  fs::remove(probe, ec);
}
}  // namespace

void validate_check_outputs(const CheckOutputs& o) {
  if (!o.violations.empty()) {
    if (o.violations == "-") throw UsageError("check: --violations -: the violations mesh goes to a file (.vtu or .vtk)");
    const std::string ext = io::extension_of(o.violations);
    if (ext != "vtu" && ext != "vtk")
      throw UsageError(fmt::format("check: --violations {}: unsupported format '.{}' (known: .vtu .vtk)",
                                   o.violations, ext));
    require_writable("--violations", o.violations);
  }
  if (!o.json.empty() && !o.json_to_stdout()) require_writable("--json", o.json);
  if (!o.json.empty() && !o.violations.empty()) {
    std::error_code ec;
    if (fs::absolute(o.json, ec).lexically_normal() == fs::absolute(o.violations, ec).lexically_normal())
      throw UsageError(fmt::format("check: --json and --violations name the same file {}", o.json));
  }
}

int finish_check(const CheckOutputs& o, bool passed, const std::string& text,
                 const std::function<std::string()>& json, const std::function<io::AnnotatedVtk()>& violations) {
  bool output_failed = false;
  auto failed = [&](const std::string& what) {
    output_failed = true;
    std::cerr.flush();
    fmt::print(stderr, "nhmd: error: {}{}\n", what,
               passed ? "" : " (the exit code stays 1: the check found violations)");
  };
  std::ostream& human = o.json_to_stdout() ? std::cerr : std::cout;
  human << text << std::flush;
  if (!human) failed(o.json_to_stdout() ? "cannot write the report's text to stderr" : "cannot write the report's text to stdout");
  if (!o.json.empty()) {
    try {
      if (o.json_to_stdout()) {
        std::cout.clear();
        std::cout << json() << std::flush;
        if (!std::cout) failed("--json -: cannot write the JSON report to stdout");
      } else {
        io::write_file_atomically(o.json, [&](std::ostream& out) { out << json(); });
      }
    } catch (const std::exception& e) {
      failed(fmt::format("--json: {}", e.what()));
    }
  }
  if (!o.violations.empty()) {
    try {
      io::write_annotated_vtk(o.violations, violations());
    } catch (const std::exception& e) {
      failed(fmt::format("--violations: {}", e.what()));
    }
  }
  if (!passed) return static_cast<int>(ExitCode::check_failed);
  return output_failed ? static_cast<int>(ExitCode::bad_input) : 0;
}

}  // namespace nhmd::cli
