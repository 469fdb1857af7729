// Merged pockets (src/insert/front_pockets.cpp, remedy_merge, beyond the paper): where a side
// face of an S'' edge crosses a kept cell, the tool or another side face, neither pocket on that
// edge can be formed; the two S'' faces are then one pocket without that edge's side faces
// (and where that fails, or a pocket no cell fills, the failed faces with their neighbours).
// The case is a campaign find (nhmd_volume_campaign, tet seed 17): the fine pyramid/tet
// cylinder of front_fill_test.cpp, in a coarse 4x4x7 tet box. Before the merge it failed in
// every run, in the front ("a side face of its edges crosses a kept cell, the tool or another
// filler" with the default remedies; "an S''' face it encloses is in another pocket" with 4
// rounds); with it, it inserts, the merged pockets are counted, and the output passes our own checks
// and the reference oracles. Without the merge (the switch, and the paper's recipe) it is
// reported and nothing is written. Both runs have 4 rounds of remedies (--room-rounds 4; the
// merge needs 3 move-less rounds and the local front's turn): the same outcome as the default
// 32, but the run without the merge gives up in a second instead of a minute.
#include <gtest/gtest.h>

#include "generators/volume_case.hpp"
#include "insert/insert.hpp"
#include "support/insert_cases.hpp"
#include "support/volume_cases.hpp"

namespace nhmd::test {
namespace {

gen::VolumeCaseSpec fine_tool_in_coarse_tets() {
  return volume_case_spec(17, "target=tet tool=pyramid-tet-cylinder cells=4,4,7 split=6 jitter=8 res=2 "
                              "elongation=1000 rotation=-3,-1,-2,-4 size=159 at=730,399,164");
}

TEST(VolumeFrontMerge, PocketsAcrossAFailedSideFaceAreFilledAsOne) {
  const gen::VolumeCaseSpec spec = fine_tool_in_coarse_tets();
  const gen::VolumeCase c = gen::build_volume_case(spec);
  insert::InsertOptions o;
  o.room_rounds = 4;
  const insert::InsertResult r = insert::insert_mesh(c.target, c.tool, o);
  ASSERT_TRUE(inserted_and_valid(spec, c, r));
  EXPECT_GT(r.report.remedy_merge, 0u) << "no pocket was merged: the case no longer tests the merge";
}

TEST(VolumeFrontMerge, WithoutTheMergeTheSameCaseFailsInTheFrontAndWritesNothing) {
  const gen::VolumeCaseSpec spec = fine_tool_in_coarse_tets();
  const gen::VolumeCase c = gen::build_volume_case(spec);
  insert::InsertOptions o;
  o.room_rounds = 4;
  o.merge_pockets = false;
  const insert::InsertResult r = insert::insert_mesh(c.target, c.tool, o);
  EXPECT_FALSE(r.report.ok()) << spec.command();
  EXPECT_EQ(r.report.remedy_merge, 0u);
  EXPECT_EQ(r.mesh.num_cells(), 0u);
  EXPECT_NE(joined(r.report.failures, 1000).find("connect volume: pocket over the face"), std::string::npos)
      << joined(r.report.failures, 5);
  insert::InsertOptions paper;
  paper.paper_only = true;
  const insert::InsertResult p = insert::insert_mesh(c.target, c.tool, paper);
  EXPECT_FALSE(p.report.ok());
  EXPECT_EQ(p.report.remedy_merge, 0u);
  EXPECT_EQ(p.mesh.num_cells(), 0u);
}

}  // namespace
}  // namespace nhmd::test
