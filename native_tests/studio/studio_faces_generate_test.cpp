// Generate expressions through the studio, as the Models section calls it: the report, one undo
// step, the extremes' generated and edited marks in model info, and the marks kept by Save and
// Open (the fingerprint lives on the file's grid).
#include <gtest/gtest.h>

#include "core/io/project_json.hpp"
#include "core/studio/studio.hpp"
#include "native_tests/face/viewpoint_faces.hpp"

namespace ink {
namespace {

using namespace test::viewpoints;

// A face with a smile and a surprise drawn at the front and one hint at Y 90, opened in a studio.
void openFace(Studio& s) {
  Model m = faceModel({{"smile", {"mouth"}}, {"surprise", {"brows"}}});
  addExtreme(m, "e1", at(m, 0, 0), faceCurves(0, 0));
  addExtreme(m, "e2", at(m, 0, 0, {100, 0}), faceCurves(0, 0, smile));
  addExtreme(m, "e3", at(m, 0, 0, {0, 100}), faceCurves(0, 0, surprise));
  addExtreme(m, "e4", at(m, 90, 0), faceCurves(90, 0));
  Document doc;
  doc.models.push_back(DocumentModel(m));
  doc.nextId = 10;
  ASSERT_TRUE(s.openProject(saveProject(doc)).ok());
}

const ExtremeInfo* extremeAt(const ModelInfo& info, std::vector<double> coords) {
  for (const ExtremeInfo& e : info.extremes)
    if (e.coords == coords) return &e;
  return nullptr;
}

TEST(StudioFacesGenerate, generates_reports_marks_and_undoes_in_one_step) {
  Studio s;
  openFace(s);
  Result<ExpressionReport> r = s.generateExpressions("face", "robust");
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r.value().message, "Generated 2 expressions.");
  EXPECT_EQ(s.undoLabel(), "Generate expressions");
  ModelInfo info = *s.modelInfo("face");
  ASSERT_EQ(info.extremes.size(), 6u);
  const ExtremeInfo* smileAt90 = extremeAt(info, {90, 0, 100, 0});
  ASSERT_NE(smileAt90, nullptr);
  EXPECT_EQ(smileAt90->generated, "c1");
  EXPECT_FALSE(smileAt90->edited);
  EXPECT_EQ(extremeAt(info, {0, 0, 100, 0})->generated, "") << "a drawn version is no generated one";
  ASSERT_TRUE(s.undo().ok());
  EXPECT_EQ(s.modelInfo("face")->extremes.size(), 4u);
  ASSERT_TRUE(s.redo().ok());
  EXPECT_EQ(s.modelInfo("face")->extremes.size(), 6u);
}

TEST(StudioFacesGenerate, an_edited_version_is_marked_kept_and_survives_save_and_open) {
  Studio s;
  openFace(s);
  ASSERT_TRUE(s.generateExpressions("face", "ratio").ok());
  const std::string id = extremeAt(*s.modelInfo("face"), {90, 0, 100, 0})->id;
  // Edit the generated smile: select its lips and move them, as the Select tool would.
  ASSERT_TRUE(s.editExtreme(id).ok());
  ASSERT_TRUE(s.selectAll().ok());
  ASSERT_TRUE(s.transformSelection(0, 4, 0, 1, 1).ok());
  EXPECT_TRUE(extremeAt(*s.modelInfo("face"), {90, 0, 100, 0})->edited);
  EXPECT_FALSE(extremeAt(*s.modelInfo("face"), {90, 0, 0, 100})->edited) << "moving every curve moved the brows too";

  Studio reopened;
  ASSERT_TRUE(reopened.openProject(s.saveProject()).ok());
  const ModelInfo info = *reopened.modelInfo("face");
  EXPECT_TRUE(extremeAt(info, {90, 0, 100, 0})->edited);
  EXPECT_EQ(extremeAt(info, {90, 0, 100, 0})->generated, "c1");
  Result<ExpressionReport> again = reopened.generateExpressions("face", "robust");
  ASSERT_TRUE(again.ok()) << again.error();
  EXPECT_EQ(again.value().keptEdited, std::vector<std::string>{"mouth smile 100 % at Y 90°, X 0°"});
  EXPECT_NE(again.value().message.find("mouth smile 100 % at Y 90°, X 0°: edited, kept"), std::string::npos);
}

TEST(StudioFacesGenerate, unchanged_versions_after_save_and_open_are_still_the_generators_own) {
  Studio s;
  openFace(s);
  ASSERT_TRUE(s.generateExpressions("face", "robust").ok());
  Studio reopened;
  ASSERT_TRUE(reopened.openProject(s.saveProject()).ok());
  for (const ExtremeInfo& e : reopened.modelInfo("face")->extremes) EXPECT_FALSE(e.edited) << e.id;
  const std::uint64_t revision = reopened.documentRevision();
  Result<ExpressionReport> again = reopened.generateExpressions("face", "robust");
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(again.value().replaced.size(), 2u);
  EXPECT_TRUE(again.value().keptEdited.empty());
  EXPECT_FALSE(reopened.canUndo()) << "nothing changed, so no undo step";
  EXPECT_EQ(reopened.documentRevision(), revision);
}

TEST(StudioFacesGenerate, refusals_change_nothing) {
  Studio s;
  openFace(s);
  const std::string before = s.saveProject();
  EXPECT_EQ(s.generateExpressions("face", "magic").error(), "no generation method magic (robust or ratio)");
  EXPECT_EQ(s.generateExpressions("m404", "robust").error(), "no model m404");
  EXPECT_EQ(s.saveProject(), before);
  EXPECT_FALSE(s.canUndo());
}

}  // namespace
}  // namespace ink
