#include "core/doc/history.hpp"

#include <gtest/gtest.h>

namespace ink {

namespace {

Stroke line(Document& doc, double y) {
  Stroke s;
  s.id = doc.newStrokeId();
  s.samples = {Sample{0, y}, Sample{10, y}};
  s.path.points = {{0, y}, {3, y}, {7, y}, {10, y}};
  s.path.widths = {2, 2, 2, 2};
  s.path.alphas = {1, 1, 1, 1};
  return s;
}

Document threeStrokes() {
  Document doc;
  for (double y : {0.0, 10.0, 20.0}) doc.strokes.push_back(line(doc, y));
  return doc;
}

}  // namespace

TEST(History, undo_of_an_added_stroke_gives_back_the_exact_document) {
  Document doc = threeStrokes();
  const Document before = doc;
  History h;
  auto nextBefore = doc.nextId;
  Stroke s = line(doc, 30);
  Edit e = addStrokeEdit(doc, s, "Draw");
  e.nextIdBefore = nextBefore;
  h.commit(doc, e);
  ASSERT_EQ(doc.strokes.size(), 4u);
  EXPECT_EQ(doc.strokes.back().id, s.id);
  ASSERT_TRUE(h.undo(doc));
  EXPECT_EQ(doc, before);
  ASSERT_TRUE(h.redo(doc));
  EXPECT_EQ(doc.strokes.back(), s);
  EXPECT_EQ(doc.nextId, nextBefore + 1);
}

TEST(History, removal_and_insertion_at_scattered_indices_are_exact_inverses) {
  Document doc = threeStrokes();
  doc.strokes.push_back(line(doc, 30));
  const Document before = doc;
  // Remove strokes 0 and 2; put two new ones at positions 1 and 3 of the new order.
  Edit e;
  e.label = "Erase";
  e.nextIdBefore = doc.nextId;
  e.removed = {{0, doc.strokes[0]}, {2, doc.strokes[2]}};
  Stroke a = line(doc, 40), b = line(doc, 50);
  e.nextIdAfter = doc.nextId;
  e.added = {{1, a}, {3, b}};
  History h;
  Document work = before;
  h.commit(work, e);
  ASSERT_EQ(work.strokes.size(), 4u);
  EXPECT_EQ(work.strokes[0].id, before.strokes[1].id);
  EXPECT_EQ(work.strokes[1].id, a.id);
  EXPECT_EQ(work.strokes[2].id, before.strokes[3].id);
  EXPECT_EQ(work.strokes[3].id, b.id);
  const Document after = work;
  h.undo(work);
  EXPECT_EQ(work, before);
  h.redo(work);
  EXPECT_EQ(work, after);
}

TEST(History, a_new_edit_clears_the_redo_stack) {
  Document doc = threeStrokes();
  History h;
  h.commit(doc, addStrokeEdit(doc, line(doc, 30), "Draw"));
  h.undo(doc);
  EXPECT_TRUE(h.canRedo());
  h.commit(doc, addStrokeEdit(doc, line(doc, 40), "Draw"));
  EXPECT_FALSE(h.canRedo());
  EXPECT_FALSE(h.redo(doc));
}

TEST(History, depth_is_bounded_and_the_oldest_steps_go_first) {
  Document doc;
  History h(5);
  for (int i = 0; i < 8; ++i) h.commit(doc, addStrokeEdit(doc, line(doc, i), "Draw"));
  EXPECT_EQ(h.undoCount(), 5u);
  int undone = 0;
  while (h.undo(doc)) ++undone;
  EXPECT_EQ(undone, 5);
  EXPECT_EQ(doc.strokes.size(), 3u);  // the three oldest strokes can no longer be undone
}

TEST(History, default_depth_is_500) {
  Document doc;
  History h;
  for (int i = 0; i < 520; ++i) h.commit(doc, addStrokeEdit(doc, line(doc, i), "Draw"));
  EXPECT_EQ(h.undoCount(), 500u);
}

TEST(History, document_properties_are_an_undoable_edit_too) {
  Document doc = threeStrokes();
  const Document before = doc;
  Edit e;
  e.label = "Paper colour";
  e.nextIdBefore = e.nextIdAfter = doc.nextId;
  e.propsBefore = DocumentProps{doc.name, doc.paper};
  e.propsAfter = DocumentProps{"walk cycle", Rgba{0.9f, 0.9f, 0.8f, 1}};
  History h;
  h.commit(doc, e);
  EXPECT_EQ(doc.name, "walk cycle");
  EXPECT_EQ(doc.paper, (Rgba{0.9f, 0.9f, 0.8f, 1}));
  h.undo(doc);
  EXPECT_EQ(doc, before);
}

TEST(History, every_change_bumps_the_revision) {
  Document doc;
  History h;
  auto r0 = h.revision();
  h.commit(doc, addStrokeEdit(doc, line(doc, 0), "Draw"));
  auto r1 = h.revision();
  h.undo(doc);
  auto r2 = h.revision();
  h.redo(doc);
  auto r3 = h.revision();
  h.noteChange();
  auto r4 = h.revision();
  h.clear();
  EXPECT_LT(r0, r1);
  EXPECT_LT(r1, r2);
  EXPECT_LT(r2, r3);
  EXPECT_LT(r3, r4);
  EXPECT_LT(r4, h.revision());
}

TEST(History, an_empty_edit_is_not_recorded) {
  Document doc;
  History h;
  Edit e;
  e.nextIdBefore = e.nextIdAfter = doc.nextId;
  h.commit(doc, e);
  EXPECT_FALSE(h.canUndo());
}

TEST(History, labels_name_the_next_undo_and_redo) {
  Document doc;
  History h;
  h.commit(doc, addStrokeEdit(doc, line(doc, 0), "Draw"));
  EXPECT_EQ(h.undoLabel(), "Draw");
  h.undo(doc);
  EXPECT_EQ(h.undoLabel(), "");
  EXPECT_EQ(h.redoLabel(), "Draw");
}

}  // namespace ink
