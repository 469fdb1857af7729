// "Move back" and the room rule at the target's boundary (src/insert/insert_volume.cpp, beyond
// the paper). Room rounds never remove a target cell with a node on the target's boundary (such
// a node never moves, so an S'' face on it is rigid); where the hole cannot grow around a
// pocket the front cannot fill, its nodes move away from the tool into their kept cells. The
// case is a campaign find (nhmd_volume_campaign, hybrid seed 60): a prism cylinder low in a
// hybrid box, its S' a little more than a cell above the bottom boundary layer, so that the
// pockets under it are thin. With the remedy it inserts (move_back_rounds > 0) and the output
// passes our own checks and the reference oracles; without it the case is reported and
// nothing is written.
#include <gtest/gtest.h>

#include "generators/volume_case.hpp"
#include "insert/insert.hpp"
#include "support/volume_cases.hpp"

namespace nhmd::test {
namespace {

gen::VolumeCaseSpec tool_low_in_a_hybrid_box() {
  return volume_case_spec(60, "target=hybrid tool=prism-cylinder cells=5,9,6 split=6 jitter=3 res=3 "
                              "elongation=1000 rotation=3,-3,-5,-2 size=181 at=311,743,68");
}

TEST(VolumeMoveBack, ThinPocketsNearTheBoundaryLayerInsertOnceTheirNodesMoveBack) {
  const gen::VolumeCaseSpec spec = tool_low_in_a_hybrid_box();
  const gen::VolumeCase c = gen::build_volume_case(spec);
  const insert::InsertResult r = insert::insert_mesh(c.target, c.tool, insert::InsertOptions{});
  ASSERT_TRUE(inserted_and_valid(spec, c, r));
  EXPECT_GT(r.report.remedy_move_back, 0u) << "no node moved back: the case no longer tests it";
  EXPECT_EQ(r.report.remedy_offset, 0u) << "the paper's S' run should insert";
}

TEST(VolumeMoveBack, WithoutItTheSameCaseIsReportedAndNothingIsWritten) {
  const gen::VolumeCaseSpec spec = tool_low_in_a_hybrid_box();
  const gen::VolumeCase c = gen::build_volume_case(spec);
  insert::InsertOptions o;
  o.move_back = false;
  const insert::InsertResult r = insert::insert_mesh(c.target, c.tool, o);
  EXPECT_FALSE(r.report.ok()) << spec.command();
  EXPECT_EQ(r.report.remedy_move_back, 0u);
  EXPECT_EQ(r.mesh.num_cells(), 0u);
}

}  // namespace
}  // namespace nhmd::test
