// The local front (src/insert/front_fill.cpp, remedy_split, beyond the paper): pockets that no
// single cell and no star from one point fills are split cell by cell. The case is a campaign
// find (nhmd_volume_campaign, hex seed 17): a fine pyramid/tet cylinder (714 cells) inside a
// coarse 4x4x7 hex box, whose S'' faces each cover a wide part of the tool (the pocket's kernel
// is empty). Before the local front it failed in every run (the paper's S' and both thicker
// ones); with it, it inserts, the split pockets are counted, and the output passes our own
// checks and the reference oracles. The paper's recipe alone still fails it, reported.
#include <gtest/gtest.h>

#include "generators/volume_case.hpp"
#include "insert/insert.hpp"
#include "support/volume_cases.hpp"

namespace nhmd::test {
namespace {

gen::VolumeCaseSpec fine_tool_in_coarse_box() {
  return volume_case_spec(17, "target=hex tool=pyramid-tet-cylinder cells=4,4,7 split=6 jitter=8 res=2 "
                              "elongation=1000 rotation=-3,-1,-2,-4 size=159 at=730,399,164");
}

TEST(VolumeFrontFill, PocketsNoStarFillsAreSplitByTheLocalFront) {
  const gen::VolumeCaseSpec spec = fine_tool_in_coarse_box();
  const gen::VolumeCase c = gen::build_volume_case(spec);
  const insert::InsertResult r = insert::insert_mesh(c.target, c.tool, insert::InsertOptions{});
  ASSERT_TRUE(inserted_and_valid(spec, c, r));
  EXPECT_GT(r.report.remedy_split, 0u) << "no pocket needed the local front: the case no longer tests it";
}

TEST(VolumeFrontFill, ThePapersRecipeAloneReportsTheSameCaseAndWritesNothing) {
  const gen::VolumeCase c = gen::build_volume_case(fine_tool_in_coarse_box());
  insert::InsertOptions o;
  o.paper_only = true;
  const insert::InsertResult r = insert::insert_mesh(c.target, c.tool, o);
  EXPECT_FALSE(r.report.ok());
  EXPECT_EQ(r.report.remedy_split, 0u);
  EXPECT_EQ(r.mesh.num_cells(), 0u);
}

}  // namespace
}  // namespace nhmd::test
