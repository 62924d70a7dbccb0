// An edit whose drawing change is made on an extreme the same edit puts in first (an in-between
// edited becomes an extreme): applied and reverted as one, through the history.
#include <gtest/gtest.h>

#include "core/doc/history.hpp"

namespace ink {

TEST(EditStepsBefore, the_extreme_goes_in_before_the_stroke_and_out_after_it_on_undo) {
  Document doc;
  DocumentModel m = makeDocumentModel("m1", "box");
  Stroke line;
  line.id = "s2";
  line.path.points = {{0, 0}, {1, 0}, {2, 0}, {3, 0}};
  m.extremes.push_back({"e3", {0, 0}, {line}});
  doc.models.push_back(m);
  doc.nextId = 4;
  const Document before = doc;

  Extreme made{"e4", {45, 0}, {line}};
  Stroke drawn = line;
  drawn.id = "s5";
  Edit e;
  e.label = "Draw";
  e.target = {"m1", "e4"};
  e.stepsBefore = {step::InsertExtreme{"m1", 1, made}};
  e.added = {{1, drawn}};
  e.nextIdBefore = 4;
  e.nextIdAfter = 6;
  EXPECT_FALSE(e.empty());

  History h;
  h.commit(doc, e);
  ASSERT_EQ(doc.models[0].extremes.size(), 2u);
  EXPECT_EQ(doc.models[0].extremes[1].curves.size(), 2u) << "the stroke is in the new extreme";
  EXPECT_EQ(doc.nextId, 6u);
  ASSERT_TRUE(h.undo(doc));
  EXPECT_EQ(doc, before) << "one undo takes the stroke and the extreme back";
  ASSERT_TRUE(h.redo(doc));
  EXPECT_EQ(doc.models[0].extremes[1].curves[1].id, "s5");
}

}  // namespace ink
