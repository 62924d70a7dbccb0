#include <gtest/gtest.h>

#include "core/editor/editor.hpp"
#include "core/editor/view_fit.hpp"
#include "native_tests/editor/pointer_script.hpp"
#include "native_tests/support/corpus.hpp"

namespace ink {

using namespace ink::test;

TEST(Editor, every_edit_kind_undoes_to_the_exact_document_and_redoes_again) {
  Editor ed;
  std::vector<Document> states{ed.document()};
  auto step = [&](const char* label, auto f) {
    f();
    EXPECT_EQ(ed.undoLabel(), label);
    states.push_back(ed.document());
  };
  step("Draw", [&] { draw(ed, line({100, 100}, {500, 100})); });
  step("Draw", [&] { draw(ed, line({100, 300}, {500, 300})); });
  step("Oversketch", [&] { draw(ed, line({250, 104}, {350, 104})); });
  step("Oversketch", [&] { draw(ed, line({500, 300}, {600, 350})); });  // extend
  step("Draw", [&] { tap(ed, {700, 700}, Device::Pen); });
  ed.setTool(Tool::Eraser);
  ed.setEraser(EraserMode::Partial, 8);
  step("Erase", [&] { drag(ed, {200, 80}, {200, 320}); });  // partial erase
  ed.setEraser(EraserMode::WholeStroke, 8);
  step("Erase", [&] { tap(ed, {700, 700}); });
  ed.setTool(Tool::Select);
  step("Move", [&] { drag(ed, {150, 100}, {150, 140}); });
  step("Transform", [&] { ed.transformSelection(5, 5, 30, 1.5, 1.5); });
  step("Duplicate", [&] { ed.duplicateSelection(); });
  step("Colour", [&] { ed.setSelectionColor({0.5f, 0, 0, 1}); });
  step("Fill", [&] { ed.setSelectionFill(Rgba{0, 0, 1, 1}); });
  step("Width", [&] { ed.scaleSelectionWidth(0.5); });
  step("Delete", [&] { ed.deleteSelection(); });
  step("Paper colour", [&] { ed.setPaper({0.95f, 0.93f, 0.85f, 1}); });
  step("Rename", [&] { ed.rename("walk cycle"); });
  for (std::size_t i = 1; i < states.size(); ++i)
    ASSERT_NE(states[i], states[i - 1]) << "step " << i << " changed nothing";
  for (std::size_t i = states.size() - 1; i-- > 0;) {
    ASSERT_TRUE(ed.undo()) << "undo to state " << i;
    ASSERT_EQ(ed.document(), states[i]) << "undo to state " << i;
  }
  EXPECT_FALSE(ed.undo());
  for (std::size_t i = 1; i < states.size(); ++i) {
    ASSERT_TRUE(ed.redo()) << "redo to state " << i;
    ASSERT_EQ(ed.document(), states[i]) << "redo to state " << i;
  }
  EXPECT_FALSE(ed.redo());
}

TEST(Editor, the_revision_moves_on_every_change_including_live_previews) {
  Editor ed;
  auto r0 = ed.documentRevision();
  draw(ed, line({100, 100}, {500, 100}));
  auto r1 = ed.documentRevision();
  EXPECT_GT(r1, r0);
  ed.setTool(Tool::Eraser);
  std::vector<Record> r = strokeRecords(line({300, 80}, {300, 120}));
  r.pop_back();
  send(ed, r);  // still erasing
  EXPECT_TRUE(ed.document().strokes.empty());
  EXPECT_GT(ed.documentRevision(), r1);
  ed.undo();  // ends the gesture (cancel) and undoes the drawing
  EXPECT_TRUE(ed.document().strokes.empty());
  EXPECT_FALSE(ed.canUndo());
}

TEST(Editor, replacing_the_document_clears_history_and_selection) {
  Editor ed;
  draw(ed, line({100, 100}, {500, 100}));
  ed.selectAll();
  auto rev = ed.documentRevision();
  ed.replaceDocument(Document{});
  EXPECT_FALSE(ed.canUndo());
  EXPECT_TRUE(ed.selection().empty());
  EXPECT_GT(ed.documentRevision(), rev);
}

TEST(Editor, fit_to_drawing_shows_every_stroke_with_a_margin) {
  Editor ed;
  View v;
  v.widthCss = 800, v.heightCss = 600, v.zoom = 3, v.panX = 40;
  ed.setView(v);
  ed.fitToDrawing();
  EXPECT_EQ(ed.view().zoom, 1.0);  // empty drawing: identity
  EXPECT_EQ(ed.view().panX, 0.0);
  EXPECT_EQ(ed.view().panY, 0.0);
  draw(ed, corpus().at("scribble"));
  draw(ed, line({-500, 900}, {-400, 950}));
  ed.fitToDrawing();
  const View& f = ed.view();
  for (const Stroke& s : ed.document().strokes)
    for (Vec2 p : s.path.points) {
      Vec2 css = p * f.zoom + Vec2(f.panX, f.panY);
      EXPECT_GE(css.x, kFitMarginCss - 1);
      EXPECT_LE(css.x, f.widthCss - kFitMarginCss + 1);
      EXPECT_GE(css.y, kFitMarginCss - 1);
      EXPECT_LE(css.y, f.heightCss - kFitMarginCss + 1);
    }
}

TEST(Editor, control_points_show_only_in_the_curve_structure_view) {
  Editor ed;
  draw(ed, corpus().at("waves"));
  EXPECT_TRUE(ed.overlay().handles.empty());
  ed.setShowCurveStructure(true);
  const Overlay& o = ed.overlay();
  const StrokePath& p = ed.document().strokes[0].path;
  ASSERT_EQ(o.handles.size(), p.points.size());
  std::size_t squares = 0;
  for (const auto& h : o.handles) squares += h.shape == HandleShape::Square;
  EXPECT_EQ(squares, p.segmentCount() + 1);  // anchors
  ASSERT_EQ(o.lines.size(), 1u);
  EXPECT_EQ(o.lines[0].points, p.points);  // the control polygon
  ed.setShowCurveStructure(false);
  EXPECT_TRUE(ed.overlay().handles.empty());
}

TEST(Editor, switching_tools_mid_stroke_abandons_the_stroke) {
  Editor ed;
  std::vector<Record> r = strokeRecords(line({100, 100}, {500, 100}));
  r.pop_back();
  send(ed, r);
  EXPECT_TRUE(ed.gestureActive());
  ed.setTool(Tool::Select);
  EXPECT_FALSE(ed.gestureActive());
  EXPECT_TRUE(ed.document().strokes.empty());
}

}  // namespace ink
