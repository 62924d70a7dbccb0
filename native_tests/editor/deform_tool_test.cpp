// The Deform tool driven by recorded pointer input: a source stroke, then a deformation stroke
// whose result shows while it is drawn and is committed on pen-up as one undo step; only the
// picked points (or the whole drawing when nothing is picked) move; strokes it cannot use change
// nothing and say why.
#include <gtest/gtest.h>

#include "native_tests/editor/group_script.hpp"

namespace ink {

using namespace ink::test;

namespace {

class Deform : public ::testing::Test {
 protected:
  void SetUp() override {
    draw(ed, line({100, 200}, {500, 200}));  // s1: the lamppost lying down
    draw(ed, line({100, 400}, {200, 400}));  // s2: further down
    DeformSettings global = ed.deformSettings();
    global.local = false;
    ASSERT_TRUE(ed.setDeformSettings(global).ok());
    before = ed.document();
    ed.setTool(Tool::Deform);
  }
  /// Draws the source along s1 and checks it is waiting for the deformation stroke.
  void drawSource() {
    send(ed, strokeRecords(line({100, 200}, {500, 200}, 4.0), Device::Mouse));
    ASSERT_TRUE(ed.deformSourceReady()) << ed.lastToolMessage();
  }
  const Stroke& stroke(std::size_t i) const { return ed.document().strokes.at(i); }
  void expectShifted(const Stroke& now, const Stroke& was, Vec2 by, double tol = 1e-6) {
    ASSERT_EQ(now.path.points.size(), was.path.points.size());
    for (std::size_t i = 0; i < now.path.points.size(); ++i) {
      EXPECT_NEAR(now.path.points[i].x, was.path.points[i].x + by.x, tol) << i;
      EXPECT_NEAR(now.path.points[i].y, was.path.points[i].y + by.y, tol) << i;
    }
  }
  Editor ed;
  Document before;
};

}  // namespace

TEST_F(Deform, the_result_shows_while_the_deformation_stroke_is_drawn_and_commits_on_pen_up) {
  drawSource();
  EXPECT_EQ(ed.document(), before) << "a source stroke changes nothing";
  std::vector<Record> deformation = strokeRecords(line({100, 240}, {500, 240}, 4.0), Device::Mouse);
  Record up = deformation.back();
  deformation.pop_back();
  send(ed, deformation);
  ASSERT_TRUE(ed.gestureActive());
  expectShifted(stroke(0), before.strokes[0], {0, 40}, 5.0);  // previewed from the stroke so far
  send(ed, {up});
  EXPECT_TRUE(ed.lastToolMessage().empty()) << ed.lastToolMessage();
  expectShifted(stroke(0), before.strokes[0], {0, 40});
  expectShifted(stroke(1), before.strokes[1], {0, 40});
  EXPECT_EQ(ed.undoLabel(), "Deform");
  EXPECT_FALSE(ed.deformSourceReady()) << "the next stroke is a new source";
  ASSERT_TRUE(ed.undo());
  EXPECT_EQ(ed.document(), before);
  ASSERT_TRUE(ed.redo());
  expectShifted(stroke(0), before.strokes[0], {0, 40});
}

TEST_F(Deform, only_the_picked_points_move) {
  ed.setTool(Tool::Group);
  Vec2 a{50, 150}, b{300, 250};
  lassoBox(ed, a, b);  // the left part of s1
  std::vector<std::uint32_t> picked = pickedOf(ed, before.strokes[0].id);
  ASSERT_FALSE(picked.empty());
  ed.setTool(Tool::Deform);
  drawSource();
  send(ed, strokeRecords(line({100, 240}, {500, 240}, 4.0), Device::Mouse));
  ASSERT_TRUE(ed.lastToolMessage().empty()) << ed.lastToolMessage();
  const Stroke& now = stroke(0);
  const Stroke& was = before.strokes[0];
  for (std::size_t i = 0; i < now.path.points.size(); ++i) {
    if (isPicked(picked, i)) EXPECT_NEAR(now.path.points[i].y, was.path.points[i].y + 40, 1e-6) << i;
    else EXPECT_EQ(now.path.points[i], was.path.points[i]) << "unpicked point " << i;
  }
  EXPECT_EQ(stroke(1), before.strokes[1]);
}

TEST_F(Deform, a_local_deformation_leaves_a_far_stroke_where_it_is) {
  DeformSettings local = ed.deformSettings();
  local.local = true;
  local.reach = 30;
  ASSERT_TRUE(ed.setDeformSettings(local).ok());
  drawSource();
  send(ed, strokeRecords(line({100, 230}, {500, 230}, 4.0), Device::Mouse));
  ASSERT_TRUE(ed.lastToolMessage().empty()) << ed.lastToolMessage();
  EXPECT_NE(stroke(0).path.points, before.strokes[0].path.points);
  expectShifted(stroke(1), before.strokes[1], {0, 0}, 1e-9);
}

TEST_F(Deform, strokes_it_cannot_use_change_nothing_and_say_why) {
  send(ed, strokeRecords({Sample{300, 300}}, Device::Mouse));  // a tap as the source
  EXPECT_FALSE(ed.deformSourceReady());
  EXPECT_FALSE(ed.lastToolMessage().empty());

  drawSource();
  send(ed, strokeRecords(line({50, 500}, {1050, 500}, 4.0), Device::Mouse));  // 2.5 x: fine
  EXPECT_TRUE(ed.lastToolMessage().empty()) << ed.lastToolMessage();
  ASSERT_TRUE(ed.undo());
  ASSERT_EQ(ed.document(), before);

  drawSource();
  send(ed, strokeRecords(line({0, 500}, {2200, 500}, 4.0), Device::Mouse));  // 5.5 x as long
  EXPECT_NE(ed.lastToolMessage().find("times"), std::string::npos) << ed.lastToolMessage();
  EXPECT_EQ(ed.document(), before);
  EXPECT_TRUE(ed.deformSourceReady()) << "the source waits for a better deformation stroke";

  send(ed, strokeRecords({Sample{300, 260}}, Device::Mouse));  // a tap as the deformation
  EXPECT_FALSE(ed.lastToolMessage().empty());
  EXPECT_EQ(ed.document(), before);
  EXPECT_EQ(ed.undoLabel(), "Deformation settings");
}

TEST(DeformEmpty, an_empty_drawing_has_nothing_to_deform) {
  Editor ed;
  ed.setTool(Tool::Deform);
  send(ed, strokeRecords(line({100, 200}, {500, 200}, 4.0), Device::Mouse));
  EXPECT_FALSE(ed.deformSourceReady());
  EXPECT_NE(ed.lastToolMessage().find("nothing to deform"), std::string::npos) << ed.lastToolMessage();
  EXPECT_TRUE(ed.document().strokes.empty());
  EXPECT_FALSE(ed.canUndo());
}

TEST_F(Deform, settings_are_validated_and_undoable) {
  DeformSettings s = ed.deformSettings();
  s.cellsX = 0;
  EXPECT_FALSE(ed.setDeformSettings(s).ok());
  s.cellsX = 3;
  s.reach = -1;
  EXPECT_FALSE(ed.setDeformSettings(s).ok());
  s.reach = 50;
  s.cellsY = 5;
  ASSERT_TRUE(ed.setDeformSettings(s).ok());
  EXPECT_EQ(ed.deformSettings(), s);
  ASSERT_TRUE(ed.undo());
  EXPECT_EQ(ed.deformSettings(), before.deform);
}

TEST_F(Deform, the_inspection_view_shows_the_lattice_and_the_source_is_dashed) {
  DeformSettings s = ed.deformSettings();
  s.cellsX = 3, s.cellsY = 5;
  ASSERT_TRUE(ed.setDeformSettings(s).ok());
  ed.setShowCurveStructure(true);
  ed.setTool(Tool::Pen);
  std::size_t withoutLattice = ed.overlay().lines.size();
  ed.setTool(Tool::Deform);
  EXPECT_EQ(ed.overlay().lines.size(), withoutLattice + (3 + 1) + (5 + 1));
  ed.setShowCurveStructure(false);
  drawSource();
  bool dashed = false;
  for (const OverlayLine& l : ed.overlay().lines) dashed = dashed || l.dashed;
  EXPECT_TRUE(dashed);
}

}  // namespace ink
