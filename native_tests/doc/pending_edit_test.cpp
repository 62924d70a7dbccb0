#include "core/doc/pending_edit.hpp"

#include <gtest/gtest.h>

#include "native_tests/support/dot_stroke.hpp"

#include "core/doc/history.hpp"

namespace ink {

TEST(PendingEdit, a_whole_gesture_becomes_one_edit_that_undo_takes_back) {
  Document doc;
  for (int i = 0; i < 5; ++i) doc.strokes.push_back(test::dotStroke(doc, i));
  const Document before = doc;
  PendingEdit pending(doc, "Erase");
  // Split stroke 1 into two pieces, then delete one of those pieces and stroke 3.
  Stroke a = test::dotStroke(doc, 1.2), b = test::dotStroke(doc, 1.8);
  pending.replace(doc, 1, {a, b});
  pending.replace(doc, 1, {});  // piece a
  pending.replace(doc, 3, {});  // original stroke 3 (now at index 3 after the split)
  ASSERT_EQ(doc.strokes.size(), 4u);
  const Document after = doc;
  History h;
  Edit e = pending.finish(doc);
  EXPECT_EQ(e.removed.size(), 2u);
  EXPECT_EQ(e.added.size(), 1u);
  h.record(e);
  h.undo(doc);
  EXPECT_EQ(doc, before);
  h.redo(doc);
  EXPECT_EQ(doc, after);
}

TEST(PendingEdit, replacing_a_stroke_by_itself_changed_keeps_its_original) {
  Document doc;
  for (int i = 0; i < 3; ++i) doc.strokes.push_back(test::dotStroke(doc, i));
  const Document before = doc;
  PendingEdit pending(doc, "Move");
  for (int step = 1; step <= 3; ++step) {
    Stroke moved = *(pending.original("s2") ? pending.original("s2") : &doc.strokes[1]);
    moved.path.points[0].y = step;
    pending.replace(doc, 1, {moved});
  }
  ASSERT_NE(pending.original("s2"), nullptr);
  EXPECT_EQ(pending.original("s2")->path.points[0].y, 0.0);
  EXPECT_EQ(doc.strokes[1].path.points[0].y, 3.0);
  pending.revert(doc);
  EXPECT_EQ(doc, before);
}

}  // namespace ink
