// An insertion's output keeps its cell data "origin" in MSH and MEDIT (issue 18): MSH as an
// $ElementData read back as integer cell data, MEDIT as the element reference with the comment
// line that names it (medit::origin_marker), read back as "origin". The command-line test
// inserts a corpus case with a 3D filled gap (paper-fig11) to .vtu, .msh and .mesh and runs
// `nhmd check OUT --target T --tool S` on each: the insertion oracle must judge the filled gap
// alike (same figures as for .vtu, no note that "origin" is missing).
#include <gtest/gtest.h>

#include <regex>
#include <sstream>
#include <string>

#include "io/io_test_util.hpp"
#include "io/mesh_io.hpp"

namespace nhmd::test {
namespace {

MeshArrays with_origin() {
  MeshArrays m = one_cell_of_each_type();
  m.cell_data.clear();
  std::vector<std::int64_t> o;
  for (std::size_t c = 0; c < m.num_cells(); ++c) o.push_back(static_cast<std::int64_t>(c % 4));
  m.cell_data["origin"] = o;
  return m;
}

std::string to_medit(const MeshArrays& m) {
  std::ostringstream os;
  io::format_medit(os, m);
  return os.str();
}

TEST(InsertOutputOrigin, MeditWritesOriginAsTheReferenceAndReadsItBack) {
  const MeshArrays m = with_origin();
  const std::string text = to_medit(m);
  EXPECT_NE(text.find("\n# nhmd: the element references are the cell data \"origin\"\n"), std::string::npos) << text;
  const MeshArrays r = io::parse_medit(text, "o.mesh");
  ASSERT_EQ(r.cell_data.count("origin"), 1u);
  EXPECT_EQ(r.cell_data.count("medit:ref"), 0u);
  // MEDIT groups the cells by type: each cell's origin travels with it (matched by its nodes'
  // coordinates, which are distinct per cell in this mesh).
  ASSERT_EQ(r.num_cells(), m.num_cells());
  for (std::size_t a = 0; a < r.num_cells(); ++a) {
    bool found = false;
    for (std::size_t b = 0; b < m.num_cells() && !found; ++b) {
      if (m.cell_types[b] != r.cell_types[a]) continue;
      if (r.points[r.cell(a)[0]] != m.points[m.cell(b)[0]]) continue;
      found = true;
      EXPECT_EQ(r.cell_data.at("origin")[a], m.cell_data.at("origin")[b]) << a;
    }
    EXPECT_TRUE(found) << a;
  }
  EXPECT_EQ(to_medit(r), text);  // stable: written again the same way
}

TEST(InsertOutputOrigin, AnotherReferenceWinsAndNoMarkerIsWritten) {
  MeshArrays m = with_origin();
  m.cell_data["medit:ref"] = std::vector<std::int64_t>(m.num_cells(), 7);
  const std::string text = to_medit(m);
  EXPECT_EQ(text.find("# nhmd"), std::string::npos);
  const MeshArrays r = io::parse_medit(text, "r.mesh");
  EXPECT_EQ(r.cell_data.count("origin"), 0u);
  EXPECT_EQ(r.cell_data.at("medit:ref"), std::vector<std::int64_t>(m.num_cells(), 7));
  // Another comment is only a comment.
  const MeshArrays c = io::parse_medit("MeshVersionFormatted 2\n# nhmd: something else\nDimension 3\nVertices\n0\nEnd\n", "c.mesh");
  EXPECT_EQ(c.cell_data.count("origin"), 0u);
}

TEST(InsertOutputOrigin, MshKeepsOriginAsIntegerCellData) {
  const MeshArrays m = with_origin();
  const TempDir d;
  for (const bool binary : {false, true})
    for (const char* version : {"4.1", "2.2"}) {
      const std::string f = d.file(std::string("o") + version + (binary ? "b" : "a") + ".msh");
      io::write_mesh(f, m, {.binary = binary, .msh_version = version});
      const MeshArrays r = io::read_mesh(f);
      ASSERT_EQ(r.cell_data.count("origin"), 1u) << f;
      EXPECT_EQ(r.cell_data.at("origin"), m.cell_data.at("origin")) << f;  // MSH keeps the cell order
    }
}

// The check's report without its timings.
std::string without_timings(const std::string& s) {
  std::string out = std::regex_replace(s, std::regex(R"(  \(\d+\.\d+ s\))"), "");
  out = std::regex_replace(out, std::regex(R"(check \S+\n)"), "check OUT\n");
  return out;
}

TEST(InsertOutputOrigin, CheckJudgesTheFilledGapOfMshAndMeditOutputsAsOfVtu) {
#ifndef NHMD_HAVE_REFERENCE
  GTEST_SKIP() << "nhmd check needs the reference oracles (not built)";
#else
  const std::string cases = std::string(NHMD_SOURCE_DIR) + "/corpus/cases/";
  const std::string target = shell_quote(cases + "paper-fig11.target.vtk"), tool = shell_quote(cases + "paper-fig11.tool.vtk");
  const TempDir d;
  std::string vtu_report;
  for (const char* ext : {"vtu", "msh", "mesh"}) {
    SCOPED_TRACE(ext);
    const std::string out = d.file(std::string("out.") + ext);
    const auto ins = run_command(std::string(NHMD_CLI) + " insert " + target + " " + tool + " -o " + shell_quote(out) +
                                 " --quiet 2>&1");
    ASSERT_EQ(ins.exit_code, 0) << ins.output;
    const auto chk = run_command(std::string(NHMD_CLI) + " check " + shell_quote(out) + " --target " + target +
                                 " --tool " + tool + " --quiet 2>&1");
    EXPECT_EQ(chk.exit_code, 0) << chk.output;
    EXPECT_EQ(chk.output.find("no \"origin\" cell data"), std::string::npos) << chk.output;
    EXPECT_NE(chk.output.find("filler_cells.3d "), std::string::npos) << chk.output;
    EXPECT_NE(chk.output.find("gap_tetgen_volume "), std::string::npos) << chk.output;
    if (vtu_report.empty()) {
      vtu_report = without_timings(chk.output);
    } else {
      EXPECT_EQ(without_timings(chk.output), vtu_report);
    }
  }
#endif
}

}  // namespace
}  // namespace nhmd::test
