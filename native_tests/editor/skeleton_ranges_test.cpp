// Skeleton and pose edits stay inside what the file holds (angles within +-1e6 degrees, bones
// 1..1e5 px long, positions within +-1e9 px), part extremes sit on the file's grid, override
// ranges read one way, and re-posing at a key keeps how the key eases.
#include <gtest/gtest.h>

#include "core/editor/editor.hpp"
#include "core/io/project_json.hpp"
#include "core/model/channel_values.hpp"
#include "native_tests/frame/rig_fixtures.hpp"

namespace ink {
namespace {

void rig(Editor& ed) {
  Document d;
  d.models = {test::character()};
  d.scene.instances = {test::instanceOf("m")};
  d.nextId = 100;
  ed.replaceDocument(d);
}

OrderOverride inFront(std::string channel, double from, double to) {
  OrderOverride o;
  o.kind = OrderOverrideKind::InFront;
  o.frontPart = "arm";
  o.backPart = "torso";
  o.rangeChannel = std::move(channel);
  o.from = from;
  o.to = to;
  return o;
}

}  // namespace

TEST(SkeletonRanges, poses_and_bones_outside_the_files_ranges_are_refused) {
  Editor ed;
  rig(ed);
  Document before = ed.document();
  EXPECT_FALSE(ed.poseBone("i1", "b2", {2e6, 0, 0}, 0).ok());
  EXPECT_FALSE(ed.setBoneRest("m", "b2", 2e5, {0, 0, 0}).ok());
  EXPECT_FALSE(ed.addBone("m", "", {2e9, 0}, {2e9 + 10, 0}, "far").ok());
  EXPECT_FALSE(ed.addBone("m", "", {0, 0}, {2e5, 0}, "long").ok());
  EXPECT_EQ(ed.document(), before);
  EXPECT_TRUE(ed.poseBone("i1", "b2", {9e5, 0, 0}, 0).ok());
  EXPECT_TRUE(ed.setBoneRest("m", "b2", 9e4, {0, 0, 0}).ok());
  LoadResult back = loadProject(saveProject(ed.document()));
  EXPECT_TRUE(back.ok()) << back.error();
}

TEST(SkeletonRanges, a_frame_range_that_ends_before_it_starts_is_refused) {
  Editor ed;
  rig(ed);
  auto r = ed.addOrderOverride("m", inFront("", 20, 10));
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.error(), "from must not be after to");
  EXPECT_TRUE(ed.addOrderOverride("m", inFront("", 10, 20)).ok());
}

TEST(SkeletonRanges, a_yaw_range_is_brought_round_into_0_to_360) {
  Editor ed;
  rig(ed);
  ASSERT_TRUE(ed.addOrderOverride("m", inFront("yaw", -30, 30)).ok());
  const OrderOverride& o = ed.document().models[0].skeleton.overrides.back();
  EXPECT_EQ(o.from, 330);
  EXPECT_EQ(o.to, 30);
  ASSERT_TRUE(ed.addOrderOverride("m", inFront("yaw", 0, 360)).ok());
  EXPECT_EQ(ed.document().models[0].skeleton.overrides.back().to, 360) << "all the way round stays so";
}

TEST(SkeletonRanges, a_part_extreme_sits_on_the_file_grid_and_clashes_there) {
  Editor ed;
  rig(ed);
  ASSERT_TRUE(ed.poseBone("i1", "b2", {30, 10, 0}, 0).ok());
  auto made = ed.createPartExtreme("i1", "arm", 0);
  ASSERT_TRUE(made.ok()) << made.error();
  const DocumentModel& m = ed.document().models[0];
  for (double c : m.extremes.back().partCoords.at(0).coords) EXPECT_EQ(c, snapChannelValue(c));
  ASSERT_TRUE(ed.poseBone("i1", "b2", {30.000001, 10, 0}, 0).ok());
  auto again = ed.createPartExtreme("i1", "arm", 0);
  EXPECT_FALSE(again.ok()) << "a millionth of a degree away is the same place in the file";
  LoadResult back = loadProject(saveProject(ed.document()));
  EXPECT_TRUE(back.ok()) << back.error();
}

TEST(SkeletonRanges, re_posing_at_a_key_keeps_its_easing) {
  Editor ed;
  rig(ed);
  ASSERT_TRUE(ed.poseBone("i1", "b2", {10, 0, 0}, 5).ok());
  const TrackTarget yaw{"i1", "bone:b2.yaw"};
  Key eased;
  eased.frame = 5;
  eased.value = 10;
  eased.interpolation = KeyInterpolation::KochanekBartels;
  eased.tension = 0.5;
  eased.bias = -0.25;
  ASSERT_TRUE(ed.setKey(yaw, eased).ok());
  ASSERT_TRUE(ed.poseBone("i1", "b2", {25, 0, 0}, 5).ok());
  const Track* t = ed.document().timeline.find(yaw);
  ASSERT_TRUE(t);
  ASSERT_EQ(t->keys.size(), 1u);
  EXPECT_EQ(t->keys[0].value, 25);
  EXPECT_EQ(t->keys[0].interpolation, KeyInterpolation::KochanekBartels);
  EXPECT_EQ(t->keys[0].tension, 0.5);
  EXPECT_EQ(t->keys[0].bias, -0.25);
}

}  // namespace ink
