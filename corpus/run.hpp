// Running the real nhmd binary for a corpus case: the row's provenance command (nhmd
// generate) and nhmd insert, with exit code, stderr and whatever files they leave.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "manifest.hpp"

namespace nhmd::corpus {

/// Runs the provenance command of `row` in `dir` (created), with 'nhmd' the binary under
/// test. Throws InputError if it is not an `nhmd generate` command, runtime_error if it fails.
void run_provenance(const CaseRow& row, const std::string& nhmd_bin, const std::filesystem::path& dir);

struct InsertRun {
  int exit_code = -1;
  std::string stderr_text;
  std::filesystem::path dir, out, report;
  std::vector<std::string> stray;  // files in dir other than the output, the report, stdout, stderr
};

/// nhmd insert TARGET TOOL -o DIR/out.vtk --report DIR/report.json --quiet EXTRA, in `dir`
/// (created); stdout and stderr go to files there.
[[nodiscard]] InsertRun run_insert(const std::string& nhmd_bin, const std::string& target, const std::string& tool,
                                   const std::filesystem::path& dir, const std::string& extra_args = "");

struct CheckRun {
  int exit_code = -1;
  std::string text;  // stdout and stderr together
};

/// nhmd check FILE EXTRA in `dir` (created); stdout and stderr go to DIR/TAG.out.
[[nodiscard]] CheckRun run_check(const std::string& nhmd_bin, const std::string& file, const std::filesystem::path& dir,
                                 const std::string& tag, const std::string& extra_args = "");

}  // namespace nhmd::corpus
