// Drawing in the extremes of a 2.5D model through the editor: every tool works on the target
// extreme, and the other extremes are reconciled in the same undo step.
#include <gtest/gtest.h>

#include "core/editor/editor.hpp"
#include "native_tests/editor/pointer_script.hpp"

namespace ink {

using namespace ink::test;

namespace {

const DocumentModel& model(const Editor& ed) { return ed.document().models.at(0); }
const Extreme& extreme(const DocumentModel& m, const std::string& id) { return m.extremes.at(*m.extremeIndex(id)); }
const Extreme& extreme(const Editor& ed, const std::string& id) { return extreme(model(ed), id); }
const Stroke* curve(const Extreme& e, const std::string& id) {
  for (const Stroke& s : e.curves)
    if (s.id == id) return &s;
  return nullptr;
}
std::vector<std::string> ids(const Extreme& e) {
  std::vector<std::string> out;
  for (const Stroke& s : e.curves) out.push_back(s.id);
  return out;
}

/// A model "m" with extreme A holding two drawn curves, and extreme B at yaw 90 copied from it.
class ModelDrawing : public ::testing::Test {
 protected:
  void SetUp() override {
    auto m = ed.createModel("ball", false);
    ASSERT_TRUE(m.ok()) << m.error();
    modelId = m.value();
    a = ed.target().extremeId;
    ASSERT_EQ(ed.target().modelId, modelId);
    draw(ed, line({100, 100}, {500, 100}));
    draw(ed, line({100, 300}, {500, 300}));
    ASSERT_EQ(extreme(ed, a).curves.size(), 2u);
    top = extreme(ed, a).curves[0].id;
    bottom = extreme(ed, a).curves[1].id;
    auto e = ed.createExtreme(modelId, {90, 0});
    ASSERT_TRUE(e.ok()) << e.error();
    b = e.value();
  }
  Editor ed;
  std::string modelId, a, b, top, bottom;
};

}  // namespace

TEST_F(ModelDrawing, strokes_drawn_in_an_extreme_go_there_not_to_the_sketch_layer) {
  EXPECT_TRUE(ed.document().strokes.empty());
  EXPECT_EQ(ed.targetCurves().size(), 2u);
}

TEST_F(ModelDrawing, a_new_extreme_copies_the_nearest_with_the_same_curve_ids) {
  EXPECT_EQ(ed.target(), (DrawingRef{modelId, b}));
  EXPECT_EQ(ids(extreme(ed, b)), ids(extreme(ed, a)));
  EXPECT_EQ(extreme(ed, b).curves, extreme(ed, a).curves);
  EXPECT_EQ(extreme(ed, b).coords, (std::vector<double>{90, 0}));
}

TEST_F(ModelDrawing, oversketch_in_one_extreme_leaves_the_other_unchanged) {
  Stroke inA = *curve(extreme(ed, a), top);
  draw(ed, line({250, 104}, {350, 104}));
  ASSERT_EQ(ed.undoLabel(), "Oversketch");
  const Stroke* inB = curve(extreme(ed, b), top);
  ASSERT_NE(inB, nullptr);
  EXPECT_NE(inB->path.segmentCount(), inA.path.segmentCount());
  EXPECT_EQ(*curve(extreme(ed, a), top), inA);
  EXPECT_EQ(extreme(ed, a).curves.size(), 2u);
}

TEST_F(ModelDrawing, a_curve_drawn_in_one_extreme_appears_hidden_in_the_others) {
  draw(ed, line({100, 500}, {500, 500}));
  ASSERT_EQ(extreme(ed, b).curves.size(), 3u);
  const Stroke& drawn = extreme(ed, b).curves.back();
  EXPECT_TRUE(drawn.visible);
  const Stroke* inA = curve(extreme(ed, a), drawn.id);
  ASSERT_NE(inA, nullptr);
  EXPECT_FALSE(inA->visible);
  EXPECT_EQ(inA->path, drawn.path);
  EXPECT_EQ(extreme(ed, a).curves.back().id, drawn.id);  // top, as it has no part
  // The tools don't see the hidden copy in A.
  ASSERT_TRUE(ed.setTarget({modelId, a}));
  EXPECT_EQ(ed.hiddenCurves(), std::vector<std::string>{drawn.id});
  ed.selectAll();
  EXPECT_EQ(ed.selection().size(), 2u);
}

TEST_F(ModelDrawing, erasing_hides_in_that_extreme_and_erasing_everywhere_removes_the_curve) {
  ed.setTool(Tool::Eraser);
  ed.setEraser(EraserMode::WholeStroke, 8);
  tap(ed, {300, 300});
  ASSERT_EQ(ed.undoLabel(), "Erase");
  ASSERT_NE(curve(extreme(ed, b), bottom), nullptr);
  EXPECT_FALSE(curve(extreme(ed, b), bottom)->visible);
  EXPECT_EQ(ids(extreme(ed, b)), ids(extreme(ed, a)));  // still in its place
  EXPECT_TRUE(curve(extreme(ed, a), bottom)->visible);
  // Hidden in B: the eraser passes over it there.
  Document before = ed.document();
  tap(ed, {300, 300});
  EXPECT_EQ(ed.document(), before);
  // Erased in A too: hidden everywhere, so it leaves the model.
  ASSERT_TRUE(ed.setTarget({modelId, a}));
  tap(ed, {300, 300});
  EXPECT_EQ(curve(extreme(ed, a), bottom), nullptr);
  EXPECT_EQ(curve(extreme(ed, b), bottom), nullptr);
  EXPECT_EQ(extreme(ed, a).curves.size(), 1u);
}

TEST_F(ModelDrawing, a_partial_erase_hides_the_original_and_adds_its_pieces_hidden_elsewhere) {
  ed.setTool(Tool::Eraser);
  ed.setEraser(EraserMode::Partial, 8);
  drag(ed, {300, 60}, {300, 140});
  const Extreme& eb = extreme(ed, b);
  ASSERT_EQ(eb.curves.size(), 4u);  // top hidden, its two pieces, bottom
  EXPECT_EQ(eb.curves[0].id, top);
  EXPECT_FALSE(eb.curves[0].visible);
  EXPECT_TRUE(eb.curves[1].visible && eb.curves[2].visible);
  const Extreme& ea = extreme(ed, a);
  ASSERT_EQ(ids(ea), ids(eb));  // pieces right after the curve they came from
  EXPECT_TRUE(ea.curves[0].visible);
  EXPECT_FALSE(ea.curves[1].visible || ea.curves[2].visible);
  EXPECT_EQ(ea.curves[1].path, eb.curves[1].path);
}

TEST_F(ModelDrawing, new_curves_join_the_current_part_at_its_end_in_every_extreme) {
  auto p = ed.addPart(modelId, "head");
  ASSERT_TRUE(p.ok()) << p.error();
  ed.select({top});
  ASSERT_TRUE(ed.assignSelectionToPart(p.value()).ok());
  ed.setCurrentPart(p.value());
  draw(ed, line({100, 700}, {500, 700}));
  std::string drawn = extreme(ed, b).curves[1].id;
  EXPECT_NE(drawn, bottom);
  EXPECT_EQ(model(ed).partOf(drawn)->id, p.value());
  EXPECT_EQ(ids(extreme(ed, a)), (std::vector<std::string>{top, drawn, bottom}));
  EXPECT_FALSE(extreme(ed, a).curves[1].visible);
}

TEST_F(ModelDrawing, select_tools_work_on_the_target_extreme) {
  ed.selectAll();
  ed.transformSelection(10, 0, 0, 1, 1);
  EXPECT_EQ(curve(extreme(ed, b), top)->path.points[0].x, curve(extreme(ed, a), top)->path.points[0].x + 10);
  ed.setSelectionColor({1, 0, 0, 1});
  EXPECT_EQ(curve(extreme(ed, b), top)->style.color, (Rgba{1, 0, 0, 1}));
  EXPECT_NE(curve(extreme(ed, a), top)->style.color, (Rgba{1, 0, 0, 1}));
  ed.select({top});
  ed.duplicateSelection();
  ASSERT_EQ(extreme(ed, b).curves.size(), 3u);
  EXPECT_FALSE(extreme(ed, a).curves.back().visible);
  ed.select({top});
  ed.deleteSelection();
  EXPECT_FALSE(curve(extreme(ed, b), top)->visible);
  EXPECT_TRUE(curve(extreme(ed, a), top)->visible);
}

TEST_F(ModelDrawing, every_drawing_edit_in_an_extreme_undoes_and_redoes_exactly) {
  std::vector<Document> states{ed.document()};
  auto step = [&](auto f) {
    f();
    states.push_back(ed.document());
  };
  step([&] { draw(ed, line({250, 104}, {350, 104})); });
  step([&] { draw(ed, line({100, 500}, {500, 500})); });
  ed.setTool(Tool::Eraser);
  ed.setEraser(EraserMode::Partial, 8);
  step([&] { drag(ed, {300, 260}, {300, 340}); });
  ed.setEraser(EraserMode::WholeStroke, 8);
  step([&] { tap(ed, {120, 500}); });
  step([&] { ed.setTarget({modelId, a}); tap(ed, {120, 300}); });
  ed.setTool(Tool::Select);
  step([&] { drag(ed, {150, 100}, {150, 140}); });
  step([&] { ed.duplicateSelection(); });
  step([&] { ed.deleteSelection(); });
  for (std::size_t i = 1; i < states.size(); ++i) ASSERT_NE(states[i], states[i - 1]) << "step " << i;
  for (std::size_t i = states.size() - 1; i-- > 0;) {
    ASSERT_TRUE(ed.undo());
    ASSERT_EQ(ed.document(), states[i]) << "undo to state " << i;
  }
  for (std::size_t i = 1; i < states.size(); ++i) {
    ASSERT_TRUE(ed.redo());
    ASSERT_EQ(ed.document(), states[i]) << "redo to state " << i;
  }
}

TEST_F(ModelDrawing, undo_brings_back_the_drawing_where_the_edit_was_made_as_the_target) {
  draw(ed, line({100, 500}, {500, 500}));  // in B
  ASSERT_TRUE(ed.setTarget({}));
  draw(ed, line({100, 600}, {500, 600}));  // in the sketch layer
  ASSERT_TRUE(ed.setTarget({modelId, a}));
  ASSERT_TRUE(ed.undo());
  EXPECT_TRUE(ed.target().isSketch());
  EXPECT_TRUE(ed.document().strokes.empty());
  ASSERT_TRUE(ed.undo());
  EXPECT_EQ(ed.target(), (DrawingRef{modelId, b}));
  EXPECT_EQ(extreme(ed, b).curves.size(), 2u);
  // Undoing the extreme's creation leaves a target that no longer exists: back to the sketch.
  ASSERT_TRUE(ed.undo());
  EXPECT_TRUE(ed.target().isSketch());
  EXPECT_FALSE(ed.setTarget({modelId, b}));
}

TEST_F(ModelDrawing, hidden_curves_are_not_hit_by_the_pen_oversketch) {
  ASSERT_TRUE(ed.setCurveVisible({modelId, b}, top, false).ok());
  draw(ed, line({250, 104}, {350, 104}));
  EXPECT_EQ(ed.undoLabel(), "Draw");  // a new curve, not an oversketch of the hidden one
  EXPECT_EQ(*curve(extreme(ed, b), top), [&] { Stroke s = *curve(extreme(ed, a), top); s.visible = false; return s; }());
}

TEST_F(ModelDrawing, a_pen_drag_of_the_select_tool_moves_a_curve_of_the_target_extreme_only) {
  const Document start = ed.document();
  ed.setTool(Tool::Select);
  drag(ed, {200, 100}, {230, 180}, Device::Pen);  // the top curve, not yet selected
  ASSERT_EQ(ed.selection(), std::vector<std::string>{top});
  const Stroke& moved = *curve(extreme(ed, b), top);
  const Stroke& was = *curve(extreme(start.models.at(0), b), top);
  ASSERT_EQ(moved.path.points.size(), was.path.points.size());
  for (std::size_t k = 0; k < moved.path.points.size(); ++k) {
    EXPECT_NEAR(moved.path.points[k].x, was.path.points[k].x + 30, 1e-6);
    EXPECT_NEAR(moved.path.points[k].y, was.path.points[k].y + 80, 1e-6);
  }
  EXPECT_EQ(*curve(extreme(ed, a), top), *curve(extreme(start.models.at(0), a), top));
  ASSERT_TRUE(ed.undo());
  EXPECT_EQ(ed.document(), start);
}

}  // namespace ink
