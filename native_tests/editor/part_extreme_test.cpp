// A new extreme drawn for a bound part starts as the part looks at that frame: the in-between
// the bone's view gave it, drawn in place (relative to the bone's rest head where the front
// has it), so that creating it changes nothing on the screen until the animator redraws it.
#include <gtest/gtest.h>

#include "core/rig/bone_property.hpp"
#include "core/frame/frame_evaluator.hpp"
#include "core/anim/scene_at_frame.hpp"
#include "core/editor/editor.hpp"
#include "native_tests/frame/rig_fixtures.hpp"

namespace ink {
namespace {

// The test character with its arm's bone head off the model's origin (each whole-model extreme
// starts the arm where it has the head: x = 60 from the front, -40 from the right, the front
// turned about the origin), its instance posing the arm out of the picture plane.
Document posedCharacter(BonePose armPose) {
  Document d;
  DocumentModel m = test::character();
  m.skeleton.bones[1].head = {60, 50, -40};
  for (Extreme& e : m.extremes)
    for (Stroke& s : e.curves)
      if (s.id == "a0" || s.id == "a1")
        for (Vec2& q : s.path.points) q.x += e.id == "e0" ? 60 : -40;
  d.models = {m};
  Instance inst = test::instanceOf("m", {30, -20, 100});
  inst.orientation = {15, 5, 0};
  setBonePoses(inst, {armPose});
  d.scene.instances = {inst};
  d.nextId = 100;
  return d;
}

std::vector<Stroke> frameOf(const Document& d) {
  FrameEvaluator ev;
  ev.setModels(d.models);
  return ev.evaluate(sceneAtFrame(d.scene, d.timeline, 0), d.timeline, 0).drawing;
}

void expectSameFrame(const std::vector<Stroke>& before, const std::vector<Stroke>& after, const std::string& what) {
  ASSERT_EQ(before.size(), after.size()) << what;
  for (std::size_t k = 0; k < before.size(); ++k) {
    const Stroke& b = before[k];
    const Stroke& a = after[k];
    ASSERT_EQ(b.id, a.id) << what;
    ASSERT_EQ(b.path.points.size(), a.path.points.size()) << what << " " << b.id;
    for (std::size_t p = 0; p < b.path.points.size(); ++p) {
      // The new extreme sits on the file's 1e-4 channel grid, a hair from the pose it was made at.
      EXPECT_NEAR(a.path.points[p].x, b.path.points[p].x, 1e-4) << what << " " << b.id << " point " << p;
      EXPECT_NEAR(a.path.points[p].y, b.path.points[p].y, 1e-4) << what << " " << b.id << " point " << p;
    }
    for (std::size_t p = 0; p < b.path.widths.size(); ++p)
      EXPECT_NEAR(a.path.widths[p], b.path.widths[p], 1e-5) << what << " " << b.id << " width " << p;
  }
}

TEST(PartExtreme, made_between_two_whole_model_extremes_it_draws_the_frame_it_was_made_at) {
  Editor ed;
  ed.replaceDocument(posedCharacter({"b2", 40, 10, 20}));
  const std::vector<Stroke> before = frameOf(ed.document());
  const auto r = ed.createPartExtreme("i1", "arm", 0);
  ASSERT_TRUE(r.ok()) << r.error();
  expectSameFrame(before, frameOf(ed.document()), "after");

  // The new extreme holds the arm in place: its curves start where the front has them
  // (x = 60, at the bone's head), turned and foreshortened by the view between 0 and 90.
  const Extreme& made = ed.document().models[0].extremes.back();
  ASSERT_EQ(made.id, r.value());
  const Extreme& front = ed.document().models[0].extremes[0];
  for (const Stroke& s : made.curves) {
    if (s.id != "a0" && s.id != "a1") continue;
    const Stroke& was = *std::find_if(front.curves.begin(), front.curves.end(), [&](const Stroke& f) { return f.id == s.id; });
    EXPECT_NEAR(s.path.points[0].x, 60, 1e-9) << s.id;
    EXPECT_LT(s.path.points.back().x, was.path.points.back().x - 5) << s.id << " is seen turned away";
  }
}

TEST(PartExtreme, made_between_extremes_of_the_part_it_draws_the_frame_it_was_made_at) {
  Editor ed;
  ed.replaceDocument(posedCharacter({"b2", 10, 0, 0}));
  ASSERT_TRUE(ed.createPartExtreme("i1", "arm", 0).ok());
  Document d = ed.document();
  setBonePoses(d.scene.instances[0], {{"b2", 100, -20, 30}});
  ed.replaceDocument(d);
  ASSERT_TRUE(ed.createPartExtreme("i1", "arm", 0).ok());
  // Redraw the second one (the arm bent at its end), then make a third between them.
  d = ed.document();
  for (Stroke& s : d.models[0].extremes.back().curves)
    if (s.id == "a0") s.path.points.back() += Vec2{0, 30};
  setBonePoses(d.scene.instances[0], {{"b2", 55, -10, 15}});
  ed.replaceDocument(d);
  const std::vector<Stroke> before = frameOf(ed.document());
  ASSERT_TRUE(ed.createPartExtreme("i1", "arm", 0).ok());
  EXPECT_EQ(ed.document().models[0].extremes.size(), 5u);
  expectSameFrame(before, frameOf(ed.document()), "after the third");
}

}  // namespace
}  // namespace ink
