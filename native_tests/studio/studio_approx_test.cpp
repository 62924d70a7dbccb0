// Approximate 3D models through the studio, as the 3D section drives it: New object arms the
// pen and a closed pen stroke becomes an object (no curve drawn); the extreme shows its
// silhouette as guides (toggled); the pen paints on it; silhouettes copied into curves; the
// model turned by numbers; a new extreme from the pose; each one undo step; everything through
// save and open; a hostile file refused with the project unchanged.
#include <cmath>

#include <gtest/gtest.h>

#include "core/io/project_json.hpp"
#include "core/render/view_transform.hpp"
#include "core/studio/approx_extreme_view.hpp"
#include "native_tests/studio/studio_script.hpp"

namespace ink {

namespace {

std::vector<Vec2> circlePoints(Vec2 c, double r) {
  std::vector<Vec2> out;
  for (int i = 0; i <= 48; ++i) {
    const double a = 2 * M_PI * i / 48;
    out.push_back({c.x + r * std::cos(a), c.y + r * std::sin(a)});
  }
  return out;
}

const DocumentModel& modelOf(const Studio& s, const std::string& id) {
  for (const DocumentModel& m : s.document().models)
    if (m.id == id) return m;
  static const DocumentModel none;
  return none;
}

struct ShownParts {
  int guides = 0, paint = 0, curves = 0;
  std::size_t dabs = 0;
};
ShownParts shownOf(Studio& s) {
  ShownParts out;
  for (std::size_t i = 0; i < s.shownStrokeCount(); ++i) {
    const Stroke* st = s.shownStroke(i);
    if (st->id.rfind(kGuideIdPrefix, 0) == 0) ++out.guides;
    else if (!st->paintDabs.empty()) ++out.paint, out.dabs += st->paintDabs.size();
    else ++out.curves;
  }
  return out;
}

/// A studio with a model "Head" whose first extreme holds one object drawn as a circle.
std::string studioWithObject(Studio& s) {
  (void)s.resize(800, 600, 1);
  Result<std::string> m = s.createModel("Head", false);
  EXPECT_TRUE(m.ok()) << m.error();
  EXPECT_TRUE(s.setApproxMode("object").ok());
  Result<> drawn = test::drawThrough(s, circlePoints({400, 300}, 80));
  EXPECT_TRUE(drawn.ok()) << drawn.error();
  return m.value();
}

}  // namespace

TEST(StudioApprox, a_closed_pen_stroke_in_object_mode_becomes_an_object_not_a_curve) {
  Studio s;
  const std::string id = studioWithObject(s);
  const DocumentModel& m = modelOf(s, id);
  ASSERT_EQ(m.approx.objects.size(), 1u);
  EXPECT_TRUE(m.extremes[0].curves.empty());
  EXPECT_EQ(s.undoLabel(), "New object");
  Result<ApproxInfo> info = s.approxInfo("");
  ASSERT_TRUE(info.ok()) << info.error();
  EXPECT_EQ(info.value().objects.size(), 1u);
  EXPECT_GT(info.value().objects[0].triangles, 100);
  EXPECT_TRUE(info.value().objects[0].ellipsoid);
  EXPECT_EQ(info.value().selectedObject, m.approx.objects[0].id);
  EXPECT_EQ(info.value().extreme, m.extremes[0].id);
  // An open stroke in object mode is refused, and draws nothing.
  Result<> open = test::drawLine(s, {100, 100}, {200, 120});
  EXPECT_FALSE(open.ok());
  EXPECT_EQ(modelOf(s, id).approx.objects.size(), 1u);
  EXPECT_TRUE(modelOf(s, id).extremes[0].curves.empty());
  ASSERT_TRUE(s.undo().ok());
  EXPECT_TRUE(modelOf(s, id).approx.empty());
}

TEST(StudioApprox, the_extreme_shows_the_silhouette_as_guides_that_toggle) {
  Studio s;
  studioWithObject(s);
  ShownParts shown = shownOf(s);
  EXPECT_EQ(shown.guides, 1);
  EXPECT_EQ(shown.curves, 0);
  s.setShowSilhouettes(false);
  EXPECT_EQ(shownOf(s).guides, 0);
  s.setShowSilhouettes(true);
  EXPECT_EQ(shownOf(s).guides, 1);
}

TEST(StudioApprox, paint_mode_paints_particles_that_the_extreme_shows) {
  Studio s;
  const std::string id = studioWithObject(s);
  ASSERT_TRUE(s.setApproxMode("paint").ok());
  ASSERT_TRUE(s.setBrushColour(0.6, 0.2, 0.1, 1).ok());
  Result<> painted = test::drawLine(s, {360, 300}, {440, 300});
  ASSERT_TRUE(painted.ok()) << painted.error();
  const ApproxSpec& a = modelOf(s, id).approx;
  ASSERT_EQ(a.paint.size(), 1u);
  EXPECT_GT(a.paint[0].particles.size(), 3u);
  EXPECT_EQ(s.undoLabel(), "Paint");
  ShownParts shown = shownOf(s);
  EXPECT_EQ(shown.paint, 1);
  EXPECT_GT(shown.dabs, 3u);
  Result<ApproxInfo> info = s.approxInfo("");
  ASSERT_TRUE(info.ok());
  EXPECT_EQ(info.value().paint[0].particles, int(a.paint[0].particles.size()));
  ASSERT_TRUE(s.deletePaintStroke(a.paint[0].id).ok());
  EXPECT_TRUE(modelOf(s, id).approx.paint.empty());
}

// The sliders between two painted extremes show the paint blended from both, as the frame
// does, so scrubbing a channel never loses it.
TEST(StudioApprox, the_inbetween_at_the_sliders_shows_the_paint_blended_from_its_extremes) {
  Studio s;
  (void)studioWithObject(s);
  ASSERT_TRUE(s.setApproxMode("paint").ok());
  ASSERT_TRUE(test::drawLine(s, {360, 300}, {440, 300}).ok());
  ASSERT_TRUE(s.setChannel("yaw", 60).ok());
  ASSERT_TRUE(s.newExtremeFromPose().ok());
  ASSERT_TRUE(s.selectApproxObject("").ok());
  ASSERT_TRUE(s.setApproxTransform("", {0, 0, 0, 40, 0, 0, 1, 1, 1}).ok());
  const auto firstDabX = [&] {
    for (std::size_t i = 0; i < s.shownStrokeCount(); ++i)
      if (!s.shownStroke(i)->paintDabs.empty()) return double(s.shownStroke(i)->paintDabs.front().x);
    return std::nan("");
  };
  s.frame();
  const double turned = firstDabX();
  ASSERT_TRUE(s.setChannel("yaw", 0).ok());
  s.frame();
  const double front = firstDabX();
  ASSERT_TRUE(s.setChannel("yaw", 30).ok());
  ASSERT_EQ(s.shown(), Shown::Inbetween);
  s.frame();
  const ShownParts between = shownOf(s);
  EXPECT_EQ(between.paint, 1);
  EXPECT_GT(between.dabs, 3u);
  EXPECT_EQ(between.guides, 0) << "no extreme poses the objects between extremes";
  const double x = firstDabX();
  ASSERT_NE(front, turned) << "the turn moved the paint";
  EXPECT_NEAR(x, (front + turned) / 2, std::abs(turned - front) * 0.01) << "halfway, as the extremes blend";
}

TEST(StudioApprox, paint_without_objects_is_refused_and_draws_nothing) {
  Studio s;
  (void)s.resize(800, 600, 1);
  Result<std::string> m = s.createModel("Empty", false);
  ASSERT_TRUE(m.ok());
  ASSERT_TRUE(s.setApproxMode("paint").ok());
  Result<> r = test::drawLine(s, {100, 100}, {200, 100});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error(), "Paint lands on objects: make one first");
  EXPECT_TRUE(modelOf(s, m.value()).extremes[0].curves.empty());
  EXPECT_FALSE(s.setApproxMode("sculpt").ok());
}

TEST(StudioApprox, silhouettes_copied_a_model_turned_and_a_new_extreme_from_the_pose) {
  Studio s;
  const std::string id = studioWithObject(s);
  ASSERT_TRUE(s.copySilhouettes().ok());
  EXPECT_EQ(s.undoLabel(), "Copy silhouettes");
  EXPECT_EQ(modelOf(s, id).extremes[0].curves.size(), 1u);
  ASSERT_TRUE(s.selectApproxObject("").ok());
  ASSERT_TRUE(s.setApproxTransform("", {0, 0, 0, 0, 0, 0, 1.5, 1, 1}).ok());
  Result<ApproxInfo> info = s.approxInfo("");
  ASSERT_TRUE(info.ok());
  EXPECT_TRUE(info.value().posed);
  EXPECT_EQ(info.value().modelTransform[6], 1.5);
  EXPECT_FALSE(s.setApproxTransform("", {0, 0, 0}).ok());
  EXPECT_FALSE(s.setApproxTransform("", {0, 0, 0, 0, 0, 0, 0, 1, 1}).ok());
  // Turn the sliders to a new view and make the extreme there from this pose.
  EXPECT_FALSE(s.newExtremeFromPose().ok());  // the sliders sit on this extreme
  ASSERT_TRUE(s.setChannel("yaw", 60).ok());
  Result<std::string> made = s.newExtremeFromPose();
  ASSERT_TRUE(made.ok()) << made.error();
  const DocumentModel& m = modelOf(s, id);
  ASSERT_EQ(m.extremes.size(), 2u);
  EXPECT_EQ(m.extremes[1].curves, m.extremes[0].curves);
  ASSERT_TRUE(m.approx.poseOf(made.value()));
  EXPECT_EQ(m.approx.poseOf(made.value())->model.scale.x, 1.5);
  EXPECT_EQ(s.approxInfo("").value().extreme, made.value());
}

TEST(StudioApprox, everything_survives_save_and_open_and_a_hostile_file_changes_nothing) {
  Studio s;
  studioWithObject(s);
  ASSERT_TRUE(s.setApproxMode("paint").ok());
  ASSERT_TRUE(test::drawLine(s, {360, 290}, {440, 310}).ok());
  ASSERT_TRUE(s.copySilhouettes().ok());
  const std::string text = s.saveProject();
  Studio t;
  ASSERT_TRUE(t.openProject(text).ok());
  // What was read saves to the very same text, and opens to the same document again.
  EXPECT_TRUE(t.saveProject() == text);
  const Document before = t.document();
  ASSERT_EQ(before.models[0].approx.objects.size(), 1u);
  EXPECT_EQ(before.models[0].approx.objects[0].id, s.document().models[0].approx.objects[0].id);
  EXPECT_EQ(before.models[0].approx.paint.size(), 1u);
  EXPECT_EQ(before.models[0].approx.paint[0].particles.size(), s.document().models[0].approx.paint[0].particles.size());
  EXPECT_EQ(before.models[0].approx.silhouettes, s.document().models[0].approx.silhouettes);
  // A hostile approx: refused with the path, the open project as it was.
  std::string bad = text;
  const std::size_t at = bad.find("\"depth\":1,");
  ASSERT_NE(at, std::string::npos);
  bad.replace(at, 10, "\"depth\":1e9,");
  Result<> r = t.openProject(bad);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().find("approx.objects[0].depth"), std::string::npos) << r.error();
  EXPECT_TRUE(t.document() == before);
}

}  // namespace ink

namespace ink {

TEST(StudioApprox, the_gizmo_moves_turns_and_scales_the_selected_object_one_step_per_drag) {
  Studio s;
  const std::string id = studioWithObject(s);
  const std::string object = modelOf(s, id).approx.objects[0].id;
  ASSERT_TRUE(s.setApproxMode("transform").ok());
  ASSERT_TRUE(s.selectApproxObject(object).ok());
  const std::string extreme = modelOf(s, id).extremes[0].id;
  // Where the centre is on the canvas: the view maps scene to CSS px.
  auto css = [&](Vec2 scene) { return sceneToScreen(scene, s.view()); };
  const Vec2 centre = screenToScene({400, 300}, s.view());
  ASSERT_TRUE(test::drag(s, css(centre), css(centre + Vec2{30, 0})).ok());
  const ApproxPose* pose = modelOf(s, id).approx.poseOf(extreme);
  ASSERT_TRUE(pose);
  EXPECT_NEAR(pose->objects[0].translate.x, 30, 1.5);
  EXPECT_NEAR(pose->objects[0].translate.y, 0, 1.5);
  EXPECT_EQ(s.undoLabel(), "Move Object 1");
  // The ring (radius about 80): a quarter turn clockwise in the picture is a roll of +90.
  const Vec2 c = centre + Vec2{30, 0};
  ASSERT_TRUE(test::drag(s, css(c + Vec2{80, 0}), css(c + Vec2{0, 80})).ok());
  EXPECT_NEAR(modelOf(s, id).approx.poseOf(extreme)->objects[0].rotate.z, 90, 3);
  // A pen-down away from the gizmo is refused and changes nothing.
  const Document before = s.document();
  EXPECT_FALSE(test::drag(s, css(c + Vec2{200, 200}), css(c + Vec2{220, 200})).ok());
  EXPECT_EQ(s.document(), before);
  ASSERT_TRUE(s.undo().ok());
  EXPECT_NEAR(modelOf(s, id).approx.poseOf(extreme)->objects[0].rotate.z, 0, 1e-9);
}

}  // namespace ink

namespace ink {

TEST(StudioApprox, paint_is_shown_right_after_its_primitive_and_the_guides_on_top) {
  Studio s;
  (void)s.resize(800, 600, 1);
  Result<std::string> m = s.createModel("Head", false);
  ASSERT_TRUE(m.ok());
  ASSERT_TRUE(test::drawLine(s, {300, 200}, {500, 200}).ok());
  ASSERT_TRUE(test::drawLine(s, {300, 400}, {500, 400}).ok());
  const std::vector<Stroke>& curves = modelOf(s, m.value()).extremes[0].curves;
  ASSERT_EQ(curves.size(), 2u);
  const std::string first = curves[0].id, second = curves[1].id;
  ASSERT_TRUE(s.setApproxMode("object").ok());
  ASSERT_TRUE(test::drawThrough(s, circlePoints({400, 300}, 80)).ok());
  ASSERT_TRUE(s.setApproxMode("paint").ok());
  ASSERT_TRUE(s.setPaintPrimitive(first).ok());
  ASSERT_TRUE(test::drawLine(s, {370, 300}, {430, 300}).ok());
  ASSERT_TRUE(s.setPaintPrimitive("").ok());
  ASSERT_TRUE(test::drawLine(s, {380, 320}, {420, 320}).ok());
  const ApproxSpec& a = modelOf(s, m.value()).approx;
  ASSERT_EQ(a.paint.size(), 2u);
  std::vector<std::string> order;
  for (std::size_t i = 0; i < s.shownStrokeCount(); ++i) order.push_back(s.shownStroke(i)->id);
  const std::vector<std::string> expected{first, a.paint[0].id, second, a.paint[1].id, std::string(kGuideIdPrefix) + "0"};
  EXPECT_EQ(order, expected);
  EXPECT_FALSE(s.setPaintPrimitive("s999").ok());
  // The primitive erased from the model: its paint goes on top in the same undo step.
  ASSERT_TRUE(s.setApproxMode("draw").ok());
  ASSERT_TRUE(s.selectAll().ok());
  ASSERT_TRUE(s.deleteSelection().ok());
  EXPECT_EQ(modelOf(s, m.value()).approx.paint[0].primitive, "");
  ASSERT_TRUE(s.undo().ok());
  EXPECT_EQ(modelOf(s, m.value()).approx.paint[0].primitive, first);
}

}  // namespace ink
