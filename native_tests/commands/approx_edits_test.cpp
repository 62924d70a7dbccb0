// The approximate 3D models' edits (core/commands/approx_edits.hpp): each one undo step that
// applies and reverts exactly; refusals change nothing and say why; deleting a curve, an
// extreme or an object cleans what named it in the same step.
#include <cmath>

#include <gtest/gtest.h>

#include "core/approx/posed_objects.hpp"
#include "core/commands/approx_edits.hpp"
#include "core/commands/extreme_ops.hpp"
#include "core/doc/history.hpp"
#include "native_tests/commands/undo_check.hpp"

namespace ink {

namespace {

/// A closed circle of radius r about (cx, cy), 4 segments (an ellipse to Auto).
Stroke circle(double cx, double cy, double r) {
  const double k = 0.5523 * r;
  Stroke s;
  s.closed = true;
  s.path.points = {{cx + r, cy},     {cx + r, cy + k}, {cx + k, cy + r}, {cx, cy + r},     {cx - k, cy + r},
                   {cx - r, cy + k}, {cx - r, cy},     {cx - r, cy - k}, {cx - k, cy - r}, {cx, cy - r},
                   {cx + k, cy - r}, {cx + r, cy - k}, {cx + r, cy}};
  s.path.widths.assign(13, 2);
  s.path.alphas.assign(13, 1);
  return s;
}

Stroke line(const std::string& id, double x0, double y0, double x1, double y1) {
  Stroke s;
  s.id = id;
  s.path.points = {{x0, y0}, {x0 + (x1 - x0) / 3, y0 + (y1 - y0) / 3}, {x0 + 2 * (x1 - x0) / 3, y0 + 2 * (y1 - y0) / 3}, {x1, y1}};
  s.path.widths = {2, 2, 2, 2};
  s.path.alphas = {1, 1, 1, 1};
  return s;
}

/// A model "m1" with extremes e1 (yaw 0) and e2 (yaw 90), both with curve s1.
Document headDocument() {
  Document doc;
  DocumentModel m = makeDocumentModel("m1", "Head");
  m.extremes.push_back({"e1", {0, 0}, {line("s1", 0, 0, 30, 0)}, {}, {}});
  m.extremes.push_back({"e2", {90, 0}, {line("s1", 0, 0, 30, 0)}, {}, {}});
  doc.models.push_back(m);
  doc.nextId = 10;
  return doc;
}

const DocumentModel& head(const Document& doc) { return doc.models[0]; }

/// A paint stroke of round Paint dabs along a line (model px).
Stroke paintLine(double x0, double y0, double x1, double y1, float width) {
  Stroke s = line("", x0, y0, x1, y1);
  s.style.brush.kind = BrushKind::Paint;
  s.path.widths.assign(4, width);
  return s;
}

std::string withObject(Document& doc, History& h, Stroke outline = circle(100, 100, 50)) {
  EditPlan p = planNewApproxObject(doc, "m1", "e1", std::move(outline));
  EXPECT_TRUE(p.ok()) << p.error();
  if (!p) return {};
  test::commitAndCheckUndo(doc, h, p);
  return p.value().id;
}

}  // namespace

TEST(ApproxEdits, a_closed_stroke_becomes_an_object_and_the_first_sets_the_pivot) {
  Document doc = headDocument();
  History h;
  const std::string id = withObject(doc, h);
  const ApproxSpec& a = head(doc).approx;
  ASSERT_EQ(a.objects.size(), 1u);
  EXPECT_EQ(a.objects[0].id, id);
  EXPECT_EQ(a.objects[0].name, "Object 1");
  EXPECT_EQ(a.objects[0].shape, ApproxShape::Auto);
  EXPECT_NEAR(a.pivot.x, 100, 0.5);
  EXPECT_NEAR(a.pivot.y, 100, 0.5);
  EXPECT_EQ(doc.nextId, 11u);
  // The second is "Object 2" and leaves the pivot where the first put it.
  withObject(doc, h, circle(200, 100, 20));
  EXPECT_EQ(head(doc).approx.objects[1].name, "Object 2");
  EXPECT_NEAR(head(doc).approx.pivot.x, 100, 0.5);
  // Undo takes the second away; the first stays.
  ASSERT_TRUE(h.undo(doc));
  EXPECT_EQ(head(doc).approx.objects.size(), 1u);
}

TEST(ApproxEdits, open_strokes_and_strokes_that_build_nothing_are_refused_and_change_nothing) {
  Document doc = headDocument();
  const Document before = doc;
  EXPECT_FALSE(planNewApproxObject(doc, "m1", "e1", line("", 0, 0, 50, 0)).ok());
  Stroke flat = circle(0, 0, 10);
  for (Vec2& p : flat.path.points) p.y = 0;  // no area
  EXPECT_FALSE(planNewApproxObject(doc, "m1", "e1", flat).ok());
  EXPECT_FALSE(planNewApproxObject(doc, "m1", "e9", circle(0, 0, 10)).ok());
  EXPECT_FALSE(planNewApproxObject(doc, "m9", "e1", circle(0, 0, 10)).ok());
  EXPECT_EQ(doc, before);
}

TEST(ApproxEdits, a_transform_in_an_extreme_makes_its_pose_from_the_nearest_posed_one) {
  Document doc = headDocument();
  History h;
  const std::string id = withObject(doc, h);
  Transform3 turn;
  turn.rotate = {30, 0, 0};
  test::commitAndCheckUndo(doc, h, planSetApproxTransform(doc, "m1", "e1", "", turn));
  ASSERT_EQ(head(doc).approx.poses.size(), 1u);
  EXPECT_EQ(head(doc).approx.poses[0].model, turn);
  // e2 has no pose: moving its object starts from e1's (the nearest posed one).
  Transform3 moved;
  moved.translate = {10, 0, 0};
  test::commitAndCheckUndo(doc, h, planSetApproxTransform(doc, "m1", "e2", id, moved));
  const ApproxPose* p2 = head(doc).approx.poseOf("e2");
  ASSERT_TRUE(p2);
  EXPECT_EQ(p2->model, turn);
  EXPECT_EQ(p2->objects[0], moved);
  // Out of range: refused with the number's path.
  Transform3 bad;
  bad.scale = {0, 1, 1};
  EditPlan refused = planSetApproxTransform(doc, "m1", "e1", id, bad);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().find("scale[0]"), std::string::npos) << refused.error();
  bad.scale = {1, 1, 1};
  bad.rotate.x = std::nan("");
  EXPECT_FALSE(planSetApproxTransform(doc, "m1", "e1", id, bad).ok());
}

TEST(ApproxEdits, an_outline_is_redrawn_at_rest_and_refused_where_the_extreme_turns_the_object) {
  Document doc = headDocument();
  History h;
  const std::string id = withObject(doc, h);
  ObjectMeshes meshes = buildObjectMeshes(head(doc).approx);
  // In e1, at rest: the new outline is the object's source.
  test::commitAndCheckUndo(doc, h, planRedrawApproxObject(doc, "m1", id, circle(100, 100, 60), meshes.meshes, "e1"));
  EXPECT_NEAR(head(doc).approx.objects[0].source.path.points[0].x, 160, 1e-9);
  // e2 turns the model: an outline drawn there is not the form at rest, so it is refused.
  Transform3 turn;
  turn.rotate = {40, 0, 0};
  test::commitAndCheckUndo(doc, h, planSetApproxTransform(doc, "m1", "e2", "", turn));
  meshes = buildObjectMeshes(head(doc).approx);
  const Document before = doc;
  EditPlan refused = planRedrawApproxObject(doc, "m1", id, circle(100, 100, 40), meshes.meshes, "e2");
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().find("at rest"), std::string::npos) << refused.error();
  EXPECT_EQ(doc, before);
}

TEST(ApproxEdits, shape_depth_and_name_are_checked_and_one_step_each) {
  Document doc = headDocument();
  History h;
  const std::string id = withObject(doc, h);
  ObjectMeshes meshes = buildObjectMeshes(head(doc).approx);
  ApproxObjectChange c;
  c.depth = 0.5;
  test::commitAndCheckUndo(doc, h, planSetApproxObject(doc, "m1", id, c, meshes.meshes));
  EXPECT_EQ(head(doc).approx.objects[0].depth, 0.5);
  c = {};
  c.depth = 9;
  EXPECT_FALSE(planSetApproxObject(doc, "m1", id, c, meshes.meshes).ok());
  c = {};
  c.shape = ApproxShape::Inflated;
  c.name = "head";
  meshes = buildObjectMeshes(head(doc).approx);
  test::commitAndCheckUndo(doc, h, planSetApproxObject(doc, "m1", id, c, meshes.meshes));
  EXPECT_EQ(head(doc).approx.objects[0].shape, ApproxShape::Inflated);
  EXPECT_EQ(head(doc).approx.objects[0].name, "head");
  c = {};
  c.name = "";
  EXPECT_FALSE(planSetApproxObject(doc, "m1", id, c, meshes.meshes).ok());
}

TEST(ApproxEdits, paint_lands_on_the_object_and_is_refused_without_one) {
  Document doc = headDocument();
  History h;
  EditPlan none = planPaintOnObjects(doc, "m1", "e1", paintLine(80, 100, 120, 100, 6), "", {});
  ASSERT_FALSE(none.ok());
  EXPECT_EQ(none.error(), "Paint lands on objects: make one first");
  withObject(doc, h);
  ObjectMeshes meshes = buildObjectMeshes(head(doc).approx);
  EditPlan p = planPaintOnObjects(doc, "m1", "e1", paintLine(80, 100, 120, 100, 6), "s1", meshes.meshes);
  test::commitAndCheckUndo(doc, h, p);
  const ApproxSpec& a = head(doc).approx;
  ASSERT_EQ(a.paint.size(), 1u);
  EXPECT_EQ(a.paint[0].id, p.value().id);
  EXPECT_EQ(a.paint[0].primitive, "s1");
  EXPECT_EQ(a.paint[0].style.brush.kind, BrushKind::Paint);
  ASSERT_FALSE(a.paint[0].particles.empty());
  for (const SurfaceParticle& q : a.paint[0].particles) {
    // On the front of a sphere of radius 50 about (100, 100): z = -sqrt(r^2 - d^2), within a few %.
    const double dx = q.position.x - 100, dy = q.position.y - 100;
    const double z = -std::sqrt(std::max(0.0, 2500 - dx * dx - dy * dy));
    EXPECT_NEAR(q.position.z, z, 3.0);
    EXPECT_LT(q.normal.z, 0);
  }
  // A Solid pen stroke paints as Paint; a primitive the model lacks is refused.
  Stroke solid = paintLine(90, 90, 110, 90, 4);
  solid.style.brush.kind = BrushKind::Solid;
  EditPlan asPaint = planPaintOnObjects(doc, "m1", "e1", solid, "", meshes.meshes);
  ASSERT_TRUE(asPaint.ok()) << asPaint.error();
  EXPECT_FALSE(planPaintOnObjects(doc, "m1", "e1", solid, "s9", meshes.meshes).ok());
  // Deleting the paint stroke is one step.
  test::commitAndCheckUndo(doc, h, planDeletePaintStroke(doc, "m1", a.paint[0].id));
  EXPECT_TRUE(head(doc).approx.paint.empty());
  EXPECT_FALSE(planDeletePaintStroke(doc, "m1", "s999").ok());
}

TEST(ApproxEdits, copied_silhouettes_are_the_same_curves_in_every_extreme) {
  Document doc = headDocument();
  History h;
  withObject(doc, h);
  ObjectMeshes meshes = buildObjectMeshes(head(doc).approx);
  test::commitAndCheckUndo(doc, h, planCopySilhouettes(doc, "m1", "e1", meshes.meshes));
  const DocumentModel& m = head(doc);
  ASSERT_EQ(m.approx.silhouettes.size(), 1u);
  const std::string curve = m.approx.silhouettes[0].curveId;
  const Extreme& e1 = m.extremes[0];
  auto at = curveIndex(e1, curve);
  ASSERT_TRUE(at);
  EXPECT_TRUE(e1.curves[*at].visible);
  EXPECT_TRUE(e1.curves[*at].closed);  // a whole sphere's outline is one closed run
  // Hidden in e2 until copied there, in a part named after the object.
  auto at2 = curveIndex(m.extremes[1], curve);
  ASSERT_TRUE(at2);
  EXPECT_FALSE(m.extremes[1].curves[*at2].visible);
  ASSERT_TRUE(m.partOf(curve));
  EXPECT_EQ(m.partOf(curve)->name, "Object 1");
  // The outline lies on the circle drawn (radius 50 about (100, 100)): its pieces' ends.
  const std::vector<Vec2>& pts = e1.curves[*at].path.points;
  for (std::size_t i = 0; i < pts.size(); i += 3) EXPECT_NEAR(std::hypot(pts[i].x - 100, pts[i].y - 100), 50, 1.5);
  // Turned in e2 and copied again there: the same curve id, now visible there.
  Transform3 scaled;
  scaled.scale = {1.5, 1, 1};
  test::commitAndCheckUndo(doc, h, planSetApproxTransform(doc, "m1", "e2", "", scaled));
  test::commitAndCheckUndo(doc, h, planCopySilhouettes(doc, "m1", "e2", meshes.meshes));
  const DocumentModel& after = head(doc);
  EXPECT_EQ(after.approx.silhouettes.size(), 1u);
  EXPECT_EQ(after.approx.silhouettes[0].curveId, curve);
  const Stroke& c2 = after.extremes[1].curves[*curveIndex(after.extremes[1], curve)];
  EXPECT_TRUE(c2.visible);
  double widest = 0;
  for (std::size_t i = 0; i < c2.path.points.size(); i += 3) widest = std::max(widest, std::abs(c2.path.points[i].x - 100));
  EXPECT_GT(widest, 70);  // 1.5 x 50 about the pivot
}

TEST(ApproxEdits, a_new_extreme_from_the_pose_copies_curves_and_pose) {
  Document doc = headDocument();
  History h;
  withObject(doc, h);
  Transform3 turn;
  turn.rotate = {20, 0, 0};
  test::commitAndCheckUndo(doc, h, planSetApproxTransform(doc, "m1", "e1", "", turn));
  EditPlan p = planNewExtremeFromPose(doc, "m1", "e1", {45, 0});
  test::commitAndCheckUndo(doc, h, p);
  const DocumentModel& m = head(doc);
  ASSERT_EQ(m.extremes.size(), 3u);
  EXPECT_EQ(m.extremes[2].id, p.value().id);
  EXPECT_EQ(m.extremes[2].curves, m.extremes[0].curves);
  ASSERT_TRUE(m.approx.poseOf(p.value().id));
  EXPECT_EQ(m.approx.poseOf(p.value().id)->model, turn);
  EXPECT_FALSE(planNewExtremeFromPose(doc, "m1", "e1", {0, 0}).ok());  // e1 sits there
}

TEST(ApproxEdits, deleting_an_object_takes_its_transforms_particles_and_records) {
  Document doc = headDocument();
  History h;
  const std::string first = withObject(doc, h);
  const std::string second = withObject(doc, h, circle(300, 100, 30));
  ObjectMeshes meshes = buildObjectMeshes(head(doc).approx);
  test::commitAndCheckUndo(doc, h, planSetApproxTransform(doc, "m1", "e1", second, Transform3{{5, 0, 0}, {0, 0, 0}, {1, 1, 1}}));
  test::commitAndCheckUndo(doc, h, planPaintOnObjects(doc, "m1", "e1", paintLine(290, 100, 310, 100, 4), "", meshes.meshes));
  test::commitAndCheckUndo(doc, h, planPaintOnObjects(doc, "m1", "e1", paintLine(90, 100, 110, 100, 4), "", meshes.meshes));
  test::commitAndCheckUndo(doc, h, planCopySilhouettes(doc, "m1", "e1", meshes.meshes));
  ASSERT_EQ(head(doc).approx.paint.size(), 2u);
  test::commitAndCheckUndo(doc, h, planDeleteApproxObject(doc, "m1", first));
  const ApproxSpec& a = head(doc).approx;
  ASSERT_EQ(a.objects.size(), 1u);
  EXPECT_EQ(a.objects[0].id, second);
  ASSERT_EQ(a.poses.size(), 1u);
  EXPECT_EQ(a.poses[0].objects.size(), 1u);
  EXPECT_EQ(a.poses[0].objects[0].translate.x, 5);
  ASSERT_EQ(a.paint.size(), 1u);  // the first object's stroke had only its particles: gone
  for (const SurfaceParticle& q : a.paint[0].particles) EXPECT_EQ(q.object, 0u);
  for (const SilhouetteCurve& c : a.silhouettes) EXPECT_EQ(c.objectId, second);
  // The last object takes the whole spec; its silhouette curves stay as curves.
  const std::size_t curves = head(doc).extremes[0].curves.size();
  test::commitAndCheckUndo(doc, h, planDeleteApproxObject(doc, "m1", second));
  EXPECT_TRUE(head(doc).approx == ApproxSpec{});
  EXPECT_EQ(head(doc).extremes[0].curves.size(), curves);
}

TEST(ApproxEdits, what_a_deleted_curve_or_extreme_named_is_cleaned_in_the_same_step) {
  Document doc = headDocument();
  History h;
  withObject(doc, h);
  ObjectMeshes meshes = buildObjectMeshes(head(doc).approx);
  test::commitAndCheckUndo(doc, h, planSetApproxTransform(doc, "m1", "e2", "", Transform3{{0, 0, 0}, {30, 0, 0}, {1, 1, 1}}));
  test::commitAndCheckUndo(doc, h, planPaintOnObjects(doc, "m1", "e1", paintLine(90, 100, 110, 100, 4), "s1", meshes.meshes));
  // The extreme goes: its pose with it.
  StepsPlan gone = planDeleteExtreme(head(doc), "e2");
  ASSERT_TRUE(gone.ok());
  Edit e = modelEdit(doc, gone.value(), "Delete extreme");
  keepApproxReferences(doc, e);
  const Document before = doc;
  h.commit(doc, e);
  EXPECT_TRUE(head(doc).approx.poses.empty());
  // The curve goes from the model: the paint is on top now.
  Edit c = modelEdit(doc, {step::RemoveCurve{"m1", "e1", 0, head(doc).extremes[0].curves[0]}}, "Erase");
  keepApproxReferences(doc, c);
  h.commit(doc, c);
  EXPECT_EQ(head(doc).approx.paint[0].primitive, "");
  ASSERT_TRUE(h.undo(doc));
  ASSERT_TRUE(h.undo(doc));
  EXPECT_EQ(doc, before);
}

}  // namespace ink
