// "Generate expressions" as a command: one undo step, ids from the document's id source, a
// report that names what it made, replaced and kept, and a refusal that says why.
#include <gtest/gtest.h>

#include "core/commands/expression_edits.hpp"
#include "core/commands/model_soundness.hpp"
#include "native_tests/face/viewpoint_faces.hpp"

namespace ink {
namespace {

using namespace test::viewpoints;

Document faceDocument(double hintYaw = 60) {
  Model m = faceModel({{"smile", {"mouth"}}, {"surprise", {"brows"}}});
  addExtreme(m, "e1", at(m, 0, 0), faceCurves(0, 0));
  addExtreme(m, "e2", at(m, 0, 0, {100, 0}), faceCurves(0, 0, smile));
  addExtreme(m, "e3", at(m, 0, 0, {0, 100}), faceCurves(0, 0, surprise));
  addExtreme(m, "e4", at(m, hintYaw, 0), faceCurves(hintYaw, 0));
  Document doc;
  doc.models.push_back(DocumentModel(m));
  doc.nextId = 20;
  return doc;
}

TEST(ExpressionEdits, one_undo_step_with_fresh_ids_and_a_report) {
  Document doc = faceDocument();
  const Document before = doc;
  Result<PlannedExpressions> p = planGenerateExpressions(doc, "face", ExpressionMethod::Robust);
  ASSERT_TRUE(p.ok()) << p.error();
  const ExpressionReport& r = p.value().report;
  EXPECT_EQ(r.made, (std::vector<std::string>{"mouth smile 100 % at Y 60°, X 0°", "brows surprise 100 % at Y 60°, X 0°"}));
  EXPECT_EQ(r.message, "Generated 2 expressions.");
  const Edit& edit = p.value().edit.edit;
  EXPECT_EQ(edit.label, "Generate expressions");
  EXPECT_FALSE(modelsStaySound(doc, edit).has_value());
  applyEdit(doc, edit);
  EXPECT_EQ(doc.nextId, 22u);
  ASSERT_EQ(doc.models[0].extremes.size(), 6u);
  EXPECT_EQ(doc.models[0].extremes[4].id, "e20");
  EXPECT_EQ(doc.models[0].extremes[5].id, "e21");
  EXPECT_EQ(doc.models[0].extremes[5].generated->channelId, "c2");
  revertEdit(doc, edit);
  EXPECT_EQ(doc, before);
}

TEST(ExpressionEdits, regenerating_an_unchanged_model_is_no_edit) {
  Document doc = faceDocument();
  applyEdit(doc, planGenerateExpressions(doc, "face", ExpressionMethod::Robust).value().edit.edit);
  Result<PlannedExpressions> again = planGenerateExpressions(doc, "face", ExpressionMethod::Robust);
  ASSERT_TRUE(again.ok());
  EXPECT_TRUE(again.value().edit.edit.empty());
  EXPECT_EQ(again.value().report.message, "Regenerated 2 (2 unchanged).");
  // The other method gives other shapes: both replaced in place, ids kept.
  Result<PlannedExpressions> ratio = planGenerateExpressions(doc, "face", ExpressionMethod::Ratio);
  ASSERT_TRUE(ratio.ok());
  EXPECT_EQ(ratio.value().report.message, "Regenerated 2.");
  const Document generated = doc;
  applyEdit(doc, ratio.value().edit.edit);
  ASSERT_EQ(doc.models[0].extremes.size(), 6u);
  EXPECT_EQ(doc.models[0].extremes[4].id, "e20");
  EXPECT_NE(doc.models[0].extremes[4], generated.models[0].extremes[4]);
}

TEST(ExpressionEdits, an_edited_version_is_kept_and_the_message_says_so) {
  Document doc = faceDocument();
  applyEdit(doc, planGenerateExpressions(doc, "face", ExpressionMethod::Robust).value().edit.edit);
  for (Stroke& s : doc.models[0].extremes[4].curves)
    if (s.id == "lipLow") s.style.color = Rgba{1, 0, 0, 1};
  Result<PlannedExpressions> p = planGenerateExpressions(doc, "face", ExpressionMethod::Ratio);
  ASSERT_TRUE(p.ok());
  EXPECT_EQ(p.value().report.keptEdited, std::vector<std::string>{"mouth smile 100 % at Y 60°, X 0°"});
  EXPECT_EQ(p.value().report.message, "Regenerated 1; mouth smile 100 % at Y 60°, X 0°: edited, kept.");
}

TEST(ExpressionEdits, refusals_say_why_and_change_nothing) {
  Document doc = faceDocument();
  EXPECT_EQ(planGenerateExpressions(doc, "nope", ExpressionMethod::Robust).error(), "no model nope");
  doc.models[0].extremes.pop_back();  // no hint left
  Result<PlannedExpressions> p = planGenerateExpressions(doc, "face", ExpressionMethod::Robust);
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.error(),
            "Nothing generated; smile: no hint at another viewpoint: copy the neutral at Y 0°, X 0° to another Y or X "
            "rotation and redraw it there; surprise: no hint at another viewpoint: copy the neutral at Y 0°, X 0° to "
            "another Y or X rotation and redraw it there.");
  Document plain;
  plain.models.push_back(makeDocumentModel("m", "M"));
  EXPECT_EQ(planGenerateExpressions(plain, "m", ExpressionMethod::Robust).error(),
            "the model has no emotion channels: add one with the parts it changes first");
}

}  // namespace
}  // namespace ink
