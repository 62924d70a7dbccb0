// A grouped curve removed by an edit (deleted, partly erased, moved into a model, erased from a
// model's extremes): the project still saves and opens, and the group keeps its other spans.
#include <gtest/gtest.h>

#include "core/io/project_json.hpp"
#include "native_tests/editor/group_script.hpp"

namespace ink {

using namespace ink::test;

namespace {

/// Two lines in the target drawing, both in one group "both".
class GroupedPair : public ::testing::Test {
 protected:
  void drawAndGroup() {
    ed.setTool(Tool::Pen);
    draw(ed, line({100, 100}, {400, 100}));
    draw(ed, line({100, 300}, {400, 300}));
    ASSERT_EQ(ed.targetCurves().size(), 2u);
    top = ed.targetCurves()[0].id;
    bottom = ed.targetCurves()[1].id;
    ed.setTool(Tool::Group);
    lassoBox(ed, {80, 80}, {420, 320});
    auto r = ed.saveGroup("both", false);
    ASSERT_TRUE(r.ok()) << r.error();
    ASSERT_EQ(ed.groups().size(), 1u);
    ASSERT_EQ(ed.groups()[0].spans.size(), 2u);
  }
  /// Saves and opens the project: it must open, with the group holding only spans on `kept`.
  void expectReopensKeeping(const std::vector<PointGroup>& (*groupsOf)(const Document&), const std::string& kept) {
    LoadResult back = loadProject(saveProject(ed.document()));
    ASSERT_TRUE(back.ok()) << back.error();
    const std::vector<PointGroup>& groups = groupsOf(back.value());
    ASSERT_EQ(groups.size(), 1u);
    EXPECT_EQ(groups[0].name, "both");
    ASSERT_EQ(groups[0].spans.size(), 1u);
    EXPECT_EQ(groups[0].spans[0].curveId, kept);
    EXPECT_EQ(groups[0].spans[0].from, 0.0);
    EXPECT_EQ(groups[0].spans[0].to, 1.0);
  }
  static const std::vector<PointGroup>& sketchGroups(const Document& d) { return d.groups; }
  static const std::vector<PointGroup>& modelGroups(const Document& d) { return d.models.at(0).groups; }
  Editor ed;
  std::string top, bottom;
};

}  // namespace

TEST_F(GroupedPair, deleting_a_grouped_stroke_leaves_a_project_that_opens) {
  drawAndGroup();
  ed.setTool(Tool::Select);
  ed.select({top});
  ed.deleteSelection();
  ASSERT_EQ(ed.document().strokes.size(), 1u);
  expectReopensKeeping(sketchGroups, bottom);
}

TEST_F(GroupedPair, partly_erasing_a_grouped_stroke_leaves_a_project_that_opens) {
  drawAndGroup();
  ed.setTool(Tool::Eraser);
  ed.setEraser(EraserMode::Partial, 8);
  drag(ed, {250, 60}, {250, 140});
  ASSERT_EQ(ed.document().strokes.size(), 3u);  // top's two pieces (new ids) and bottom
  for (const Stroke& s : ed.document().strokes) EXPECT_NE(s.id, top);
  expectReopensKeeping(sketchGroups, bottom);
}

TEST_F(GroupedPair, moving_grouped_strokes_into_a_model_leaves_a_project_that_opens) {
  drawAndGroup();
  ed.setTool(Tool::Select);
  ed.select({bottom});
  auto m = ed.createModel("ball", true);
  ASSERT_TRUE(m.ok()) << m.error();
  ASSERT_EQ(ed.document().strokes.size(), 1u);
  expectReopensKeeping(sketchGroups, top);
}

TEST_F(GroupedPair, erasing_a_grouped_curve_from_every_extreme_leaves_a_project_that_opens) {
  auto m = ed.createModel("ball", false);
  ASSERT_TRUE(m.ok()) << m.error();
  drawAndGroup();
  ASSERT_EQ(ed.document().models[0].groups.size(), 1u);
  ed.setTool(Tool::Eraser);
  ed.setEraser(EraserMode::WholeStroke, 8);
  tap(ed, {250, 100});
  ASSERT_EQ(ed.document().models[0].extremes[0].curves.size(), 1u);
  expectReopensKeeping(modelGroups, bottom);
}

TEST_F(GroupedPair, undo_brings_the_curve_back_into_the_group) {
  drawAndGroup();
  ed.setTool(Tool::Select);
  ed.select({top});
  ed.deleteSelection();
  ed.undo();
  LoadResult back = loadProject(saveProject(ed.document()));
  ASSERT_TRUE(back.ok()) << back.error();
  ASSERT_EQ(back.value().groups.size(), 1u);
  EXPECT_EQ(back.value().groups[0].spans.size(), 2u);
}

}  // namespace ink
