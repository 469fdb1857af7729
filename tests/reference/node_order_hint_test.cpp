// One bad cell is one violation (issue 17): an inverted tet is one validity violation, not one
// per corner plus the faces it shares the wrong way; a cell valid in the mirrored node order gets
// a hint naming the convention: data/check/wedges-gmsh-order.vtk, a VTK file whose wedges are in
// Gmsh's prism order (made by data/check/make.sh from Gmsh 4.8.4's mesh).
#include <gtest/gtest.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <string>

#include "generators/box.hpp"
#include "io/mesh_io.hpp"
#include "mesh_cases.hpp"
#include "reference/check.hpp"
#include "report_schema.hpp"
#include "support/files.hpp"
#include "support/verdicts.hpp"

namespace nhmd::test {
namespace {

TEST(NodeOrderHint, AnInvertedTetIsOneViolation) {
  MeshArrays m = gen::tet_box({{0, 0, 0}, {1, 1, 1}, {3, 3, 3}}, 6);
  // A tet of the middle hex (all four of its faces shared) mirrored: nodes 1 and 2 swapped.
  const std::size_t bad = m.num_cells() / 2;
  std::swap(m.connectivity[m.offsets[bad] + 1], m.connectivity[m.offsets[bad] + 2]);
  const ref::CheckReport r = ref::check_mesh(m);
  ASSERT_EQ(r.verdicts.size(), 3u);
  const ref::Verdict& validity = r.verdicts[0];
  ASSERT_EQ(validity.violations, 1u) << why(validity);
  EXPECT_EQ(validity.offenders[0].cells, std::vector<index_t>{static_cast<index_t>(bad)});
  EXPECT_NE(validity.offenders[0].detail.find(": inverted (all 4 corner tets negative)"), std::string::npos)
      << validity.offenders[0].detail;
  EXPECT_NE(validity.offenders[0].hint.find("mirrored node order ({0,2,1,3})"), std::string::npos)
      << validity.offenders[0].hint;
  const ref::Verdict& conformity = r.verdicts[1];
  EXPECT_EQ(conformity.violations, 0u) << why(conformity);
  EXPECT_EQ(conformity.tallies.at("same_orientation_faces_of_invalid_cells"), 4u);
  EXPECT_TRUE(r.verdicts[2].passed()) << why(r.verdicts[2]);
  std::size_t total = 0;
  for (const auto& v : r.verdicts) total += v.violations;
  EXPECT_EQ(total, 1u);
}

TEST(NodeOrderHint, VtkWedgesInGmshsOrderAreNamedSo) {
  const std::string file = std::string(NHMD_SOURCE_DIR) + "/data/check/wedges-gmsh-order.vtk";
  const MeshArrays m = io::read_mesh(file);
  ASSERT_EQ(m.count_by_type()[static_cast<int>(CellType::prism)], m.num_cells());
  TempDir d;
  const CommandResult c = run_command(std::string(NHMD_CLI) + " check " + shell_quote(file) + " --quiet --json " +
                                      shell_quote(d / "r.json") + " 2>&1");
  ASSERT_EQ(c.exit_code, 1) << c.output;
  const nlohmann::json j = nlohmann::json::parse(read_text_file(d / "r.json"));
  expect_valid_check_report(j, "wedges");
  const auto& validity = j["oracles"][0];
  EXPECT_EQ(validity["violations"], m.num_cells());  // one per wedge, not one per corner
  EXPECT_EQ(j["oracles"][1]["violations"], 0);
  for (const auto& f : validity["offenders"]) {
    EXPECT_EQ(f["kind"], "negative_corner");
    EXPECT_NE(f["hint"].get<std::string>().find("valid if read in Gmsh's prism order (nodes 1-2 and 4-5 swapped)"),
              std::string::npos)
        << f;
  }
  EXPECT_NE(c.output.find(fmt::format("hint: {0} of the {0} invalid wedge cells are valid in the mirrored node order",
                                      m.num_cells())),
            std::string::npos)
      << c.output;
  EXPECT_NE(c.output.find("wedge cell 0: inverted (all 6 corner tets negative); hint: valid if read in Gmsh's prism order"),
            std::string::npos)
      << c.output;
  // The hint is right: in the mirrored order every wedge is valid and the file passes.
  MeshArrays fixed = m;
  for (std::size_t cell = 0; cell < fixed.num_cells(); ++cell) {
    auto* n = fixed.connectivity.data() + fixed.offsets[cell];
    std::swap(n[1], n[2]);
    std::swap(n[4], n[5]);
  }
  const ref::CheckReport r = ref::check_mesh(fixed);
  EXPECT_TRUE(r.passed()) << ref::summary_text(r);
}

}  // namespace
}  // namespace nhmd::test
