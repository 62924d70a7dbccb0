// What the Group tool's commands refuse or leave out: a transform that would move points or
// widths beyond what the file holds, a transform that moves nothing (no empty undo step), a
// name longer than the file holds, a group hanging from itself; and deleting a model group
// takes its pose (tracks and instance angles) with it, in one undoable edit.
#include <gtest/gtest.h>

#include "core/doc/name_limit.hpp"
#include "core/io/project_json.hpp"
#include "native_tests/editor/group_script.hpp"

namespace ink {

using namespace ink::test;

namespace {

/// One line, all of its points picked with the Group tool.
class PickedLine : public ::testing::Test {
 protected:
  void SetUp() override {
    draw(ed, line({100, 100}, {400, 100}));
    ASSERT_EQ(ed.targetCurves().size(), 1u);
    ed.setTool(Tool::Group);
    lassoBox(ed, {80, 80}, {420, 120});
    ASSERT_EQ(ed.pickedPointCount(), ed.targetCurves()[0].path.points.size());
    before = ed.document();
  }
  Editor ed;
  Document before;
};

}  // namespace

TEST_F(PickedLine, a_transform_beyond_the_files_ranges_is_refused_and_changes_nothing) {
  auto huge = ed.transformPoints(0, 0, 0, 1e300, 1e300);
  EXPECT_FALSE(huge.ok());
  EXPECT_EQ(huge.error(), "the transform would move points beyond 1e9 px or widths beyond 10,000 px");
  EXPECT_EQ(ed.document(), before);
  EXPECT_FALSE(ed.transformPoints(1e308, 0, 0, 1, 1).ok());
  EXPECT_EQ(ed.document(), before);
  // Two moves each inside the range, together beyond it: the second is refused.
  ASSERT_TRUE(ed.transformPoints(6e8, 0, 0, 1, 1).ok());
  Document once = ed.document();
  EXPECT_FALSE(ed.transformPoints(6e8, 0, 0, 1, 1).ok());
  EXPECT_EQ(ed.document(), once);
  LoadResult back = loadProject(saveProject(ed.document()));
  ASSERT_TRUE(back.ok()) << back.error();
}

TEST_F(PickedLine, a_transform_that_moves_nothing_records_no_undo_step) {
  const std::string label = ed.undoLabel();
  auto r = ed.transformPoints(0, 0, 0, 1, 1);
  EXPECT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(ed.document(), before);
  EXPECT_EQ(ed.undoLabel(), label);
  ASSERT_TRUE(ed.transformPoints(5, 0, 0, 1, 1).ok());
  EXPECT_EQ(ed.undoLabel(), "Transform points");
}

TEST_F(PickedLine, a_group_name_longer_than_the_file_holds_is_refused) {
  auto r = ed.saveGroup(std::string(kMaxNameBytes + 1, 'g'), false);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.error(), "a group name is at most 4096 bytes");
  EXPECT_TRUE(ed.groups().empty());
  r = ed.saveGroup(std::string(kMaxNameBytes, 'g'), false);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(ed.renameGroup(r.value(), std::string(kMaxNameBytes + 1, 'h')).error(), "a group name is at most 4096 bytes");
  EXPECT_EQ(ed.groups()[0].name, std::string(kMaxNameBytes, 'g'));
}

TEST_F(PickedLine, a_group_cannot_hang_from_itself) {
  auto g = ed.saveGroup("arm", false);
  ASSERT_TRUE(g.ok()) << g.error();
  Document saved = ed.document();
  auto r = ed.setGroupParent(g.value(), g.value());
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.error(), "a group cannot hang from itself");
  EXPECT_EQ(ed.document(), saved);
}

TEST(ModelGroupPose, deleting_a_model_group_removes_its_tracks_and_angles_in_one_undoable_edit) {
  Editor ed;
  auto m = ed.createModel("arm", false);
  ASSERT_TRUE(m.ok()) << m.error();
  draw(ed, line({100, 100}, {400, 100}));
  ed.setTool(Tool::Group);
  lassoBox(ed, {80, 80}, {420, 120});
  auto upper = ed.saveGroup("upper", false), other = ed.saveGroup("other", false);
  ASSERT_TRUE(upper.ok() && other.ok());
  auto i = ed.addInstance(m.value(), {0, 0, 0}, {});
  ASSERT_TRUE(i.ok()) << i.error();
  ASSERT_TRUE(ed.setKey({i.value(), "group:" + upper.value()}, {0, 30}).ok());
  ASSERT_TRUE(ed.setKey({i.value(), "group:" + other.value()}, {0, 10}).ok());
  ASSERT_TRUE(ed.setKey({i.value(), "yaw"}, {0, 45}).ok());
  // The instance's resting angles (no editor command sets them; a file does).
  Document posed = ed.document();
  posed.scene.instances[0].values = {{"group:" + upper.value(), 20}, {"group:" + other.value(), 5}};
  DrawingRef target = ed.target();
  ed.replaceDocument(posed);
  ASSERT_TRUE(ed.setTarget(target));
  ASSERT_TRUE(ed.deleteGroup(upper.value()).ok());
  const Document& d = ed.document();
  ASSERT_EQ(d.timeline.tracks.size(), 2u);
  for (const Track& t : d.timeline.tracks) EXPECT_NE(t.target.property, "group:" + upper.value());
  EXPECT_EQ(d.scene.instances[0].values, (PropertyValues{{"group:" + other.value(), 5}}));
  LoadResult back = loadProject(saveProject(d));
  ASSERT_TRUE(back.ok()) << back.error();
  ASSERT_TRUE(ed.undo());
  EXPECT_EQ(ed.document(), posed);
}

}  // namespace ink
