// Edits that reach into models, the scene and the timeline apply and revert exactly.
#include <gtest/gtest.h>

#include "core/doc/history.hpp"
#include "core/doc/pending_edit.hpp"
#include "core/commands/scene_edits.hpp"

namespace ink {

namespace {
Stroke dot(const std::string& id, double x) {
  Stroke s;
  s.id = id;
  s.path.points = {{x, 0}};
  s.path.widths = {2};
  s.path.alphas = {1};
  return s;
}

Document withModel() {
  Document doc;
  DocumentModel m = makeDocumentModel("m1", "ball");
  m.extremes.push_back({"e1", {0, 0}, {dot("a", 0), dot("b", 1)}});
  m.extremes.push_back({"e2", {90, 0}, {dot("a", 5), dot("b", 6)}});
  doc.models.push_back(m);
  doc.nextId = 10;
  return doc;
}
}  // namespace

TEST(ModelEdit, a_drawing_edit_applies_to_its_target_extreme_only) {
  Document doc = withModel();
  Document before = doc;
  History h;
  h.commit(doc, addStrokeEdit(doc, DrawingRef{"m1", "e2"}, dot("c", 9), "Draw"));
  EXPECT_EQ(doc.models[0].extremes[1].curves.back().id, "c");
  EXPECT_EQ(doc.models[0].extremes[0], before.models[0].extremes[0]);
  EXPECT_TRUE(doc.strokes.empty());
  ASSERT_TRUE(h.undo(doc));
  EXPECT_EQ(doc, before);
}

TEST(ModelEdit, a_pending_gesture_in_an_extreme_becomes_one_edit_on_that_extreme) {
  Document doc = withModel();
  Document before = doc;
  PendingEdit pending(doc, DrawingRef{"m1", "e1"}, "Erase");
  pending.replace(doc, 0, {dot("a1", 0), dot("a2", 0.5)});
  Edit e = pending.finish(doc);
  EXPECT_EQ(e.target, (DrawingRef{"m1", "e1"}));
  Document after = doc;
  revertEdit(doc, e);
  EXPECT_EQ(doc, before);
  applyEdit(doc, e);
  EXPECT_EQ(doc, after);
}

TEST(ModelEdit, scene_and_timeline_snapshots_and_model_steps_revert_in_one_undo) {
  Document doc = withModel();
  Document before = doc;
  History h;
  EditPlan add = planAddInstance(doc, "m1", {1, 2, 3}, {10, 0, 0});
  ASSERT_TRUE(add.ok());
  h.commit(doc, add.value().edit);
  EditPlan key = planSetKey(doc, {add.value().id, "position.x"}, {4, 100});
  ASSERT_TRUE(key.ok()) << key.error();
  key.value().edit.modelSteps.push_back(step::SetVisible{"m1", "e2", 1, true, false});
  h.commit(doc, key.value().edit);
  EXPECT_FALSE(doc.models[0].extremes[1].curves[1].visible);
  EXPECT_EQ(doc.timeline.tracks.at(0).keys.at(0).value, 100);
  Document after = doc;
  ASSERT_TRUE(h.undo(doc));
  ASSERT_TRUE(h.undo(doc));
  EXPECT_EQ(doc, before);
  ASSERT_TRUE(h.redo(doc));
  ASSERT_TRUE(h.redo(doc));
  EXPECT_EQ(doc, after);
}

TEST(ModelEdit, an_edit_of_only_model_steps_is_not_empty) {
  Document doc = withModel();
  Edit e = modelEdit(doc, {step::SetVisible{"m1", "e1", 0, true, false}}, "Hide curve");
  EXPECT_FALSE(e.empty());
  EXPECT_TRUE(modelEdit(doc, {}, "nothing").empty());
}

}  // namespace ink
