// `nhmd check`'s outputs (issue 17): every option is checked before any mesh is read (a bad
// one is exit 3 even where the input is missing or failing), an output error never turns a
// failed check's exit 1 into another code, and `--json -` writes the JSON to stdout with the
// text on stderr.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "io/mesh_io.hpp"
#include "mesh_cases.hpp"
#include "report_schema.hpp"
#include "support/files.hpp"

namespace nhmd::test {
namespace {
namespace fs = std::filesystem;

struct CheckRun {
  int code = -1;
  std::string out, err;
};

// nhmd check ARGS, stdout and stderr apart; `redirect` replaces the capture of stdout.
CheckRun check(const TempDir& d, const std::string& args, const std::string& redirect = "") {
  const std::string out = d.file("stdout.txt"), err = d.file("stderr.txt");
  const std::string cmd = std::string(NHMD_CLI) + " check " + args + (redirect.empty() ? " > " + shell_quote(out) : redirect) +
                          " 2> " + shell_quote(err);
  CheckRun r;
  r.code = run_command(cmd).exit_code;
  r.out = read_text_file(out);
  r.err = read_text_file(err);
  fs::remove(out);
  fs::remove(err);
  return r;
}

MeshArrays overlapping() {  // a hex with a tet inside it: the overlap oracle fails
  Builder b;
  b.hex({0, 0, 0}, {1, 1, 1});
  b.cell(CellType::tetrahedron, {{0.4, 0.4, 0.4}, {0.6, 0.4, 0.4}, {0.4, 0.6, 0.4}, {0.4, 0.4, 0.6}});
  return b.m;
}

TEST(CheckOutputsCli, BadOptionsAreUsageErrorsBeforeAnythingIsRead) {
  TempDir d;
  const std::string bad = d / "bad.vtk", missing = shell_quote(d / "missing.vtk");
  io::write_mesh(bad, overlapping());
  // Each bad option: exit 3 with the input missing (so nothing was read: that would be exit 2)
  // and with a failing input (nothing checked: no verdict line, no 'check: FAIL').
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--violations " + shell_quote(d / "v.xyz"), "unsupported format '.xyz'"},
      {"--violations " + shell_quote(d / "v"), "unsupported format"},
      {"--violations -", "--violations -"},
      {"--json " + shell_quote(d / "no-such-folder/r.json"), "does not exist"},
      {"--json " + shell_quote(d.path().string()), "is a folder"},
      {"--json /proc/r.json", "cannot write in folder"},
      {"--violations /proc/v.vtu", "cannot write in folder"},
      {"--json " + shell_quote(d / "same.vtu") + " --violations " + shell_quote(d / "same.vtu"), "same file"},
      {"--validity sampled", "sampled"},
  };
  for (const auto& [opt, says] : cases) {
    for (const std::string& input : {missing, shell_quote(bad)}) {
      const CheckRun r = check(d, input + " " + opt);
      EXPECT_EQ(r.code, 3) << opt << " on " << input << "\n" << r.out << r.err;
      EXPECT_NE(r.err.find(says), std::string::npos) << opt << "\n" << r.err;
      EXPECT_EQ(r.out.find("check:"), std::string::npos) << opt << ": a check ran\n" << r.out;
      EXPECT_EQ(r.out.find("overlap"), std::string::npos) << opt << ": a check ran\n" << r.out;
    }
  }
  // The probes leave nothing behind, and nothing was written.
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(d.path())) left.push_back(e.path().filename().string());
  EXPECT_EQ(left, std::vector<std::string>{"bad.vtk"});
}

TEST(CheckOutputsCli, JsonToStdoutTextToStderr) {
  TempDir d;
  io::write_mesh(d / "bad.vtk", overlapping());
  const CheckRun r = check(d, shell_quote(d / "bad.vtk") + " --json -");
  EXPECT_EQ(r.code, 1) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);  // all of stdout is the JSON
  expect_valid_check_report(j);
  EXPECT_EQ(j["schema"], "nhmd-check");
  EXPECT_FALSE(j["passed"].get<bool>());
  EXPECT_NE(r.err.find("overlap:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("check: FAIL"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d / "-"));
}

// stdout on /dev/full: the JSON cannot be written. A failing check still exits 1 (the error is
// named on stderr); a passing one exits 2, the code of an output error.
TEST(CheckOutputsCli, OutputErrorsNeverMaskAFailedCheck) {
  TempDir d;
  io::write_mesh(d / "bad.vtk", overlapping());
  io::write_mesh(d / "good.vtk", hybrid_box());
  CheckRun r = check(d, shell_quote(d / "bad.vtk") + " --json -", " > /dev/full");
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("cannot write the JSON report to stdout (the exit code stays 1"), std::string::npos) << r.err;
  r = check(d, shell_quote(d / "good.vtk") + " --json -", " > /dev/full");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("cannot write the JSON report to stdout"), std::string::npos) << r.err;
  // The text on a full stdout: the same order.
  r = check(d, shell_quote(d / "bad.vtk"), " > /dev/full");
  EXPECT_EQ(r.code, 1) << r.err;
  r = check(d, shell_quote(d / "good.vtk"), " > /dev/full");
  EXPECT_EQ(r.code, 2) << r.err;
  // A bad input is still exit 2 and bad options exit 3, before it.
  r = check(d, shell_quote(d / "missing.vtk") + " --json " + shell_quote(d / "r.json"));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_FALSE(fs::exists(d / "r.json"));
}

}  // namespace
}  // namespace nhmd::test
