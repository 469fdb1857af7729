// --format NAME and '-' (issue 18): a file without a known extension is read and written in the
// format --format names; '-' is stdin (IN) and stdout (convert's OUT), and gives the same bytes
// as the named files; formats that need a seekable file or a set of files are refused on them
// (exit 3, nothing written on stdout); bad stdin data names "<stdin>" and the line (exit 2).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "api.hpp"
#include "io/io_test_util.hpp"
#include "io/mesh_io.hpp"
#include "mesh/error.hpp"

namespace nhmd::test {
namespace {

const std::string kMsh = std::string(NHMD_SOURCE_DIR) + "/data/msh40/hybrid-41.msh";

std::string nhmd(const std::string& args) { return std::string(NHMD_CLI) + " " + args; }

TEST(FormatOption, StdinAndStdoutGiveTheBytesOfNamedFiles) {
  const TempDir d;
  const std::string in = shell_quote(kMsh);
  for (const std::string& binary : {std::string(""), std::string(" --binary")}) {
    SCOPED_TRACE(binary);
    for (const char* fmt : {"vtu", "vtk", "msh", "mesh"}) {
      SCOPED_TRACE(fmt);
      if (!binary.empty() && std::string(fmt) == "mesh") continue;  // MEDIT has no binary form: --binary is refused (usage_errors_test)
      const std::string named = d.file(std::string("named.") + fmt), from_stdin = d.file(std::string("stdin.") + fmt);
      const std::string to_stdout = d.file(std::string("stdout-") + fmt), both = d.file(std::string("both-") + fmt);
      ASSERT_EQ(run_command(nhmd("convert " + in + " " + shell_quote(named) + binary)).exit_code, 0);
      auto r = run_command(nhmd("convert - " + shell_quote(from_stdin) + " --format msh" + binary + " < " + in + " 2>&1"));
      ASSERT_EQ(r.exit_code, 0) << r.output;
      r = run_command(nhmd("convert " + in + " - --format " + fmt + binary + " > " + shell_quote(to_stdout)));
      ASSERT_EQ(r.exit_code, 0);
      r = run_command(nhmd("convert - - --format " + std::string(fmt) + binary + " < " + shell_quote(named) + " > " +
                           shell_quote(both)));
      ASSERT_EQ(r.exit_code, 0);
      const std::string want = read_text_file(named);
      ASSERT_FALSE(want.empty());
      EXPECT_EQ(read_text_file(from_stdin), want);
      EXPECT_EQ(read_text_file(to_stdout), want);
      EXPECT_EQ(read_text_file(both), want);
    }
  }
}

TEST(FormatOption, AFileWithoutExtensionNeedsFormat) {
  const TempDir d;
  const std::string noext = d.file("mesh_without_extension");
  std::filesystem::copy_file(kMsh, noext);
  auto r = run_command(nhmd("info " + shell_quote(noext) + " 2>&1"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(noext + ": has no extension: name its format with --format NAME"), std::string::npos) << r.output;
  r = run_command(nhmd("info " + shell_quote(noext) + " --format msh 2>&1"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("cells              109"), std::string::npos) << r.output;
  // Written: the format --format names (VTK here), read back the same.
  const std::string out = d.file("out_without_extension");
  r = run_command(nhmd("convert " + shell_quote(kMsh) + " " + shell_quote(out) + " --format vtk 2>&1"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read_text_file(out).rfind("# vtk DataFile Version", 0), 0u);
  const MeshArrays a = io::read_mesh(kMsh), b = io::read_mesh(out, {.format = "vtk"});
  EXPECT_EQ(a.points, b.points);
  EXPECT_EQ(a.connectivity, b.connectivity);
  // A known extension keeps its own format: --format is for the names without one.
  EXPECT_EQ(io::read_mesh(kMsh, {.format = "vtk"}).num_cells(), a.num_cells());
  // The library: an unknown extension without a format names the path and the option.
  try {
    (void)io::read_mesh(d.file("a.txt"));
    ADD_FAILURE() << "read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("has the unknown extension '.txt'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(io::write_mesh(d.file("b"), a), UsageError);
  EXPECT_FALSE(std::filesystem::exists(d.file("b")));
}

TEST(FormatOption, RefusalsOnStdinAndStdout) {
  const TempDir d;
  const std::string in = shell_quote(kMsh), out = d.file("stdout");
  struct Bad {
    std::string args;
    int code;
    const char* says;
  };
  const Bad cases[] = {
      {"convert " + in + " - --format exo", 3, "need a seekable file"},
      {"convert " + in + " - --format cgns", 3, "need a seekable file"},
      {"convert " + in + " -", 3, "'-' (stdout) needs the format: give --format NAME"},
      {"convert " + in + " - --format off", 3, "surface formats hold triangles and quads only"},  // nothing half-written
      {"info - --format cgns < " + in, 3, "'-' (stdin) cannot be read as 'cgns'"},
      {"info - < " + in, 3, "'-' (stdin) needs the format"},
      {"info - --format xyz < " + in, 3, "xyz not in"},
      {"info - --format vtk < " + in, 2, "<stdin>:1: not a legacy VTK file"},
  };
  for (const Bad& b : cases) {
    SCOPED_TRACE(b.args);
    const auto r = run_command(nhmd(b.args) + " 2>&1 > " + shell_quote(out));
    EXPECT_EQ(r.exit_code, b.code) << r.output;
    EXPECT_NE(r.output.find(b.says), std::string::npos) << r.output;
    EXPECT_EQ(read_text_file(out), "");  // nothing on stdout
  }
  // TetGen on stdin: a set of named files.
  EXPECT_THROW(
      {
        (void)io::read_mesh("-", {.format = "node"});
      },
      UsageError);
}

TEST(FormatOption, ApiReadMeshTakesTheReadOptions) {
  // api.hpp's overload: --linear and --format as the command line has them, and the report.
  const std::string o2 = std::string(NHMD_SOURCE_DIR) + "/data/second-order/hybrid-o2.msh";
  EXPECT_THROW((void)api::read_mesh(o2), InputError);
  io::ReadReport report;
  const MeshArrays m = api::read_mesh(o2, {.linear = true}, &report);
  EXPECT_EQ(report.linearized_cells, m.num_cells());
  EXPECT_GT(report.dropped_nodes, 0u);
  const MeshArrays o1 = api::read_mesh(std::string(NHMD_SOURCE_DIR) + "/data/second-order/hybrid-o1.msh");
  EXPECT_EQ(m.connectivity, o1.connectivity);
  const TempDir d;
  const std::string noext = d.file("noext");
  std::filesystem::copy_file(kMsh, noext);
  EXPECT_THROW((void)api::read_mesh(noext), InputError);
  EXPECT_EQ(api::read_mesh(noext, {.format = "msh"}).num_cells(), 109u);
}

}  // namespace
}  // namespace nhmd::test
