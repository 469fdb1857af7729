// `nhmd check --tolerance D` / `--tolerance-rel R` (README "Tolerance"): nodes at most D apart are
// duplicates (coincident_nodes), not hanging nodes; the default is exact. The file is Gmsh's
// (data/duplicates/two-boxes.geo): two boxes whose 25 interface nodes are duplicated 1e-9 apart,
// which `gmsh -check` counts as 25 duplicate nodes.
#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <regex>

#include "io/mesh_io.hpp"
#include "reference/check.hpp"
#include "reference/conformity.hpp"
#include "support/files.hpp"

namespace nhmd::test {
namespace {
using ::testing::HasSubstr;

const std::string kBoxes = std::string(NHMD_SOURCE_DIR) + "/data/duplicates/two-boxes.msh";

std::size_t count(const ref::Verdict& v, const std::string& kind) {
  const auto it = v.counts.find(kind);
  return it == v.counts.end() ? 0 : it->second;
}

ref::Verdict conformity(const ref::CheckReport& r) {
  for (const auto& v : r.verdicts)
    if (v.oracle == "conformity") return v;
  throw std::runtime_error("no conformity verdict");
}

/// The boxes with the second one's interface nodes moved onto x = 1, then by `dy` along y,
/// within the interface plane.
MeshArrays boxes_shifted(double dy) {
  MeshArrays m = io::read_mesh(kBoxes);
  for (auto& p : m.points)
    if (p[0] > 1 && p[0] < 1 + 2e-9) p[0] = 1, p[1] += dy;
  return m;
}

TEST(Tolerance, DuplicatesWithinTheTolerance) {
  const MeshArrays m = io::read_mesh(kBoxes);
  ref::CheckOptions exact;
  EXPECT_TRUE(ref::check_mesh(m, exact).passed());  // nothing coincides, nothing hangs
  ref::CheckOptions rel;
  rel.tolerance_rel = 1e-8;  // gmsh -check's: 1e-8 of the bounding box's diagonal
  const ref::Verdict v = conformity(ref::check_mesh(m, rel));
  EXPECT_EQ(count(v, "coincident_nodes"), 25u);
  EXPECT_EQ(count(v, "hanging_node"), 0u);
  EXPECT_NEAR(v.measures.at("tolerance"), 1e-8 * std::sqrt(6.0), 1e-15);
  ASSERT_FALSE(v.offenders.empty());
  EXPECT_THAT(v.offenders[0].detail, HasSubstr("are duplicates: 1e-09 apart"));
  ref::CheckOptions below;
  below.tolerance = 5e-10;  // closer than any pair: none
  EXPECT_EQ(count(conformity(ref::check_mesh(m, below)), "coincident_nodes"), 0u);
  ref::CheckOptions at;
  at.tolerance = 2e-9;
  EXPECT_EQ(count(conformity(ref::check_mesh(m, at)), "coincident_nodes"), 25u);
}

TEST(Tolerance, NearDuplicatesAreNotHangingNodes) {
  // 1e-12 apart within the interface plane: the moved nodes lie exactly on the other box's
  // edges and faces, so the exact check names them as hanging (issue 17 saw "node 12 lies inside
  // edge 216-239"); with the tolerance each is one duplicate instead.
  const MeshArrays m = boxes_shifted(1e-12);
  const ref::Verdict x = conformity(ref::check_mesh(m, ref::CheckOptions{}));
  EXPECT_EQ(count(x, "coincident_nodes"), 0u);
  EXPECT_GT(count(x, "hanging_node"), 20u);
  ref::CheckOptions tol;
  tol.tolerance = 1e-9;
  const ref::Verdict v = conformity(ref::check_mesh(m, tol));
  EXPECT_EQ(count(v, "coincident_nodes"), 25u);
  EXPECT_EQ(count(v, "hanging_node"), 0u);
  // Moved onto x = 1 alone: Gmsh placed the inner nodes of the two faces up to about 1e-12 apart
  // along y and z (0.499999999998694 against 0.5000000000020591), so exactly only the 10 nodes on
  // the face's edges coincide and the others hang on each other's triangles; with the tolerance
  // all 25 are duplicates and none hangs.
  const MeshArrays z = boxes_shifted(0);
  const ref::Verdict ze = conformity(ref::check_mesh(z, ref::CheckOptions{}));
  EXPECT_EQ(count(ze, "coincident_nodes"), 10u);
  EXPECT_GT(count(ze, "hanging_node"), 0u);
  const ref::Verdict zt = conformity(ref::check_mesh(z, tol));
  EXPECT_EQ(count(zt, "coincident_nodes"), 25u);
  EXPECT_EQ(count(zt, "hanging_node"), 0u);
}

TEST(Tolerance, AgreesWithGmshCheck) {
  if (std::system("gmsh --version > /dev/null 2>&1") != 0) GTEST_SKIP() << "gmsh not found";
  TempDir d;
  const CommandResult g = run_command(fmt::format("cd {} && gmsh -check {} 2>&1", shell_quote(d.path().string()), shell_quote(kBoxes)));
  std::smatch s;
  ASSERT_TRUE(std::regex_search(g.output, s, std::regex("([0-9]+) duplicate nodes"))) << g.output;
  const CommandResult n = run_command(fmt::format("{} check {} --tolerance-rel 1e-8 --quiet 2>&1", NHMD_CLI, kBoxes));
  EXPECT_EQ(n.exit_code, 1) << n.output;
  EXPECT_THAT(n.output, HasSubstr(fmt::format("coincident_nodes {}", s[1].str()))) << n.output;
}

TEST(Tolerance, OptionErrorsAreUsage) {
  auto run = [](const std::string& args) {
    return run_command(fmt::format("{} check {} {} 2>&1", NHMD_CLI, kBoxes, args));
  };
  EXPECT_EQ(run("").exit_code, 0);
  EXPECT_EQ(run("--tolerance 1e-8").exit_code, 1);
  EXPECT_EQ(run("--tolerance -1").exit_code, 3);
  EXPECT_EQ(run("--tolerance abc").exit_code, 3);
  EXPECT_EQ(run("--tolerance-rel inf").exit_code, 3);
  const CommandResult both = run("--tolerance 1e-8 --tolerance-rel 1e-8");
  EXPECT_EQ(both.exit_code, 3);
  EXPECT_THAT(both.output, HasSubstr("give one of the two"));
}

}  // namespace
}  // namespace nhmd::test
