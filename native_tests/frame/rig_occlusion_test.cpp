// A bound part drawn from extremes of its own fades as a whole model does: a curve of the part
// hidden in one of its extremes goes behind what covers it there, not over it.
#include <gtest/gtest.h>

#include "native_tests/frame/rig_fixtures.hpp"

namespace ink {
namespace {

// A filled square of `size` px at (x, y).
Stroke square(std::string id, double x, double y, double size) {
  Stroke s;
  s.id = std::move(id);
  const float w[4] = {2, 2, 2, 2}, al[4] = {1, 1, 1, 1};
  const Vec2 c[5] = {{x, y}, {x + size, y}, {x + size, y + size}, {x, y + size}, {x, y}};
  for (int i = 0; i < 4; ++i) s.path.append({{c[i], c[i] + (c[i + 1] - c[i]) / 3.0, c[i] + (c[i + 1] - c[i]) * (2.0 / 3), c[i + 1]}}, w, al);
  s.closed = true;
  s.style.fill = Rgba{0.8f, 0.6f, 0.5f, 1};
  return s;
}

// The arm's own extremes: at yaw 0 the sleeve and the cuff beside it (drawn after it), at yaw 90
// the cuff turned away under the sleeve, hidden and sorted behind it.
DocumentModel armTurningAway() {
  DocumentModel m = test::character();
  m.skeleton.bones[1].head = {0, 0, 0};
  for (double yaw : {0.0, 90.0}) {
    Extreme e;
    e.id = yaw == 0 ? "arm0" : "arm90";
    e.coords = {0, 0};
    e.curves = test::characterCurves(0);
    Stroke sleeve = square("a0", 0, 30, 60), cuff = square("a1", 60, 30, 20);
    if (yaw == 90) {
      cuff = square("a1", 20, 40, 20);
      cuff.visible = false;
      std::swap(sleeve, cuff);
    }
    e.curves[2] = sleeve, e.curves[3] = cuff;
    e.partCoords = {{"arm", {yaw, 0}}};
    m.extremes.push_back(e);
  }
  return m;
}

TEST(RiggedOcclusion, a_curve_of_a_part_turning_away_goes_behind_what_covers_it_in_the_parts_extreme) {
  const DocumentModel m = armTurningAway();
  FrameEvaluator ev;
  ev.setModels({m});
  for (double yaw : {10.0, 30.0, 60.0}) {
    Scene s;
    Instance inst = test::instanceOf("m", {0, 0, 0});
    setBonePoses(inst, {{"b2", yaw, 0, 0}});
    s.instances = {inst};
    const EvaluatedFrame f = ev.evaluate(s, {}, 0);
    std::size_t sleeve = f.drawing.size(), cuff = f.drawing.size();
    for (std::size_t i = 0; i < f.drawing.size(); ++i) {
      if (f.drawing[i].id == "a0") sleeve = i;
      if (f.drawing[i].id == "a1") cuff = i;
    }
    ASSERT_LT(sleeve, f.drawing.size()) << yaw;
    ASSERT_LT(cuff, f.drawing.size()) << yaw;
    EXPECT_LT(cuff, sleeve) << "yaw " << yaw << ": the fading cuff is drawn behind the sleeve";
    EXPECT_NEAR(f.drawing[cuff].style.fill->a, 1 - yaw / 90, 1e-6) << yaw;
  }
}

}  // namespace
}  // namespace ink
