// The history's journal of what each revision did to the drawings' strokes, which the render
// caches follow instead of reading every stroke again.
#include "core/doc/drawing_journal.hpp"

#include <gtest/gtest.h>

#include "native_tests/support/dot_stroke.hpp"

#include "core/doc/history.hpp"
#include "core/doc/pending_edit.hpp"

namespace ink {

namespace {

Document dots(int n) {
  Document doc;
  for (int i = 0; i < n; ++i) doc.strokes.push_back(test::dotStroke(doc, i));
  return doc;
}

// `steps` applied to `order` (stroke ids) as applyEdit applies an edit's strokes.
std::vector<std::string> applied(std::vector<std::string> order, const std::vector<DrawingStep>& steps,
                                 const std::vector<std::string>& after) {
  for (const DrawingStep& s : steps) {
    for (auto it = s.removed.rbegin(); it != s.removed.rend(); ++it) order.erase(order.begin() + *it);
    for (std::uint32_t a : s.added) order.insert(order.begin() + a, after[a]);
  }
  return order;
}

std::vector<std::string> idsOf(const Document& doc) {
  std::vector<std::string> ids;
  for (const Stroke& s : doc.strokes) ids.push_back(s.id);
  return ids;
}

}  // namespace

TEST(DrawingJournal, commits_undo_and_redo_say_which_places_of_the_sketch_changed) {
  Document doc = dots(6);
  History h;
  const std::uint64_t start = h.revision();
  const std::vector<std::string> before = idsOf(doc);
  h.commit(doc, addStrokeEdit(doc, test::dotStroke(doc, 9), "Draw"));
  Stroke recoloured = doc.strokes[2];
  recoloured.style.color = {1, 0, 0, 1};
  h.commit(doc, replaceStrokesEdit(doc, {2}, {recoloured}, "Colour"));
  auto steps = h.drawingSteps(DrawingRef{}, start, h.revision());
  ASSERT_TRUE(steps);
  ASSERT_EQ(steps->size(), 2u);
  EXPECT_EQ((*steps)[0], (DrawingStep{{}, {6}}));
  EXPECT_EQ((*steps)[1], (DrawingStep{{2}, {2}}));
  EXPECT_EQ(applied(before, *steps, idsOf(doc)), idsOf(doc));
  // Undo takes the recolour back: the same place again.
  const std::uint64_t r = h.revision();
  h.undo(doc);
  EXPECT_EQ(h.drawingSteps(DrawingRef{}, r, h.revision()), (std::vector<DrawingStep>{{{2}, {2}}}));
  // Nothing between a revision and itself.
  EXPECT_EQ(h.drawingSteps(DrawingRef{}, r, r), std::vector<DrawingStep>{});
}

TEST(DrawingJournal, a_change_that_does_not_say_what_it_did_is_not_known) {
  Document doc = dots(4);
  History h;
  const std::uint64_t start = h.revision();
  h.commit(doc, addStrokeEdit(doc, test::dotStroke(doc, 9), "Draw"));
  h.noteChange();
  h.commit(doc, addStrokeEdit(doc, test::dotStroke(doc, 10), "Draw"));
  EXPECT_FALSE(h.drawingSteps(DrawingRef{}, start, h.revision()));
  EXPECT_TRUE(h.drawingSteps(DrawingRef{}, h.revision() - 1, h.revision()));
  // New, Open: nothing is known across them.
  const std::uint64_t r = h.revision();
  h.clear();
  EXPECT_FALSE(h.drawingSteps(DrawingRef{}, r, h.revision()));
}

TEST(DrawingJournal, only_so_far_back) {
  Document doc = dots(2);
  History h;
  const std::uint64_t start = h.revision();
  for (std::size_t k = 0; k <= DrawingJournal::kDepth; ++k) h.commit(doc, addStrokeEdit(doc, test::dotStroke(doc, 3), "Draw"));
  EXPECT_FALSE(h.drawingSteps(DrawingRef{}, start, h.revision()));
  EXPECT_TRUE(h.drawingSteps(DrawingRef{}, h.revision() - 10, h.revision()));
  // A revision ahead of the journal is not known either.
  EXPECT_FALSE(h.drawingSteps(DrawingRef{}, h.revision(), h.revision() + 1));
}

TEST(DrawingJournal, an_edit_of_another_drawing_leaves_the_sketch_alone_but_model_steps_touch_every_extreme) {
  Document doc = dots(3);
  DrawingJournal j;
  Edit e = modelEdit(doc, {}, "Rename model");
  e.modelSteps.push_back(step::SetHeader{});
  j.edit(2, e, false);
  EXPECT_EQ(j.between(DrawingRef{}, 1, 2), std::vector<DrawingStep>{});
  EXPECT_FALSE(j.between(DrawingRef{"m1", "e1"}, 1, 2));
  // An edit in one extreme without model steps: that extreme follows it, the others are untouched.
  Edit inExtreme = addStrokeEdit(doc, DrawingRef{"m1", "e1"}, test::dotStroke(doc, 5), "Draw");
  j.edit(3, inExtreme, false);
  EXPECT_EQ(j.between(DrawingRef{"m1", "e1"}, 2, 3), (std::vector<DrawingStep>{{{}, {0}}}));
  EXPECT_EQ(j.between(DrawingRef{"m1", "e2"}, 2, 3), std::vector<DrawingStep>{});
  EXPECT_EQ(j.between(DrawingRef{}, 2, 3), std::vector<DrawingStep>{});
}

TEST(DrawingJournal, a_gesture_says_each_replacement_and_its_record_changes_nothing_more) {
  Document doc = dots(8);
  History h;
  const std::uint64_t start = h.revision();
  const std::vector<std::string> before = idsOf(doc);
  PendingEdit pending(doc, "Erase");
  Stroke a = test::dotStroke(doc, 3.2), b = test::dotStroke(doc, 3.8);
  pending.replace(doc, 3, {a, b});
  h.noteChange(pending.target(), pending.takeSteps());
  pending.replace(doc, 6, {});  // the stroke first at 5
  pending.replace(doc, 0, {});
  h.noteChange(pending.target(), pending.takeSteps());
  h.record(pending.finish(doc));
  auto steps = h.drawingSteps(DrawingRef{}, start, h.revision());
  ASSERT_TRUE(steps);
  EXPECT_EQ(applied(before, *steps, idsOf(doc)), idsOf(doc));
  // The record itself names its strokes again, in their places, as changed in place at most.
  auto last = h.drawingSteps(DrawingRef{}, h.revision() - 1, h.revision());
  ASSERT_TRUE(last);
  ASSERT_EQ(last->size(), 1u);
  EXPECT_EQ((*last)[0].removed, (*last)[0].added);
}

TEST(DrawingJournal, a_step_naming_too_many_strokes_is_journalled_as_unknown) {
  Document doc = dots(DrawingJournal::kMaxPositions + 2);
  History h;
  const std::uint64_t start = h.revision();
  std::vector<std::size_t> all;
  std::vector<Stroke> recoloured;
  for (std::size_t i = 0; i < doc.strokes.size(); ++i) {
    all.push_back(i);
    recoloured.push_back(doc.strokes[i]);
    recoloured.back().style.color.g = 0.5f;
  }
  h.commit(doc, replaceStrokesEdit(doc, all, recoloured, "Colour"));
  EXPECT_FALSE(h.drawingSteps(DrawingRef{}, start, h.revision()));
}

}  // namespace ink
