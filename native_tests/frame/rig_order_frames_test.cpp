// The drawing order's hysteresis over frames: it carries from a frame to its neighbour (playback,
// the same frame again after an edit), survives setModels, and starts afresh from the drawn order
// (the nearest extreme's) after a jump, so a frame scrubbed to is drawn as when the project is
// opened there. Onion frames drawn aside leave
// it alone. Frame f shows the arm yawed by -f degrees (see rig_order_test.cpp for the geometry).
#include <gtest/gtest.h>

#include <glm/trigonometric.hpp>

#include "core/rig/depth_order.hpp"
#include "native_tests/frame/rig_fixtures.hpp"

namespace ink {
namespace {

constexpr double kFramesArmZ = -40;

double framesArmDeeperBy(double degrees) { return kFramesArmZ + 50 * std::sin(glm::radians(degrees)); }

Scene atFrame(int f) {
  Scene s;
  Instance inst = test::instanceOf("m");
  setBonePoses(inst, {{"b2", -double(f), 0, 0}, {"b1", 0, 0, 5}});
  s.instances = {inst};
  return s;
}

std::vector<std::string> orderAt(FrameEvaluator& ev, int f) { return ev.evaluate(atFrame(f), {}, f).instances.at(0).partOrder; }
bool armInFront(const std::vector<std::string>& order) { return test::drawnInFront(order, "arm", "torso"); }

struct Crossing {
  int crossing = -1, flip = -1;  // first frame the arm is deeper; first frame deeper by the hysteresis
  Crossing() {
    for (int f = 0; f <= 90 && flip < 0; ++f) {
      if (crossing < 0 && framesArmDeeperBy(f) > 0) crossing = f;
      if (framesArmDeeperBy(f) > kDepthHysteresis) flip = f;
    }
  }
};

// Plays frames 0 .. last.
void play(FrameEvaluator& ev, int last) {
  for (int f = 0; f <= last; ++f) orderAt(ev, f);
}

// Plays past the flip (the arm goes behind), then steps back frame by frame to `held`: the arm
// is carried behind there, unlike the drawn order (torso, arm, unbound) that puts it in front.
void playBackTo(FrameEvaluator& ev, const Crossing& c, int held) {
  play(ev, c.flip + 2);
  for (int f = c.flip + 1; f >= held; --f) orderAt(ev, f);
}

TEST(RiggedOrderFrames, playback_flips_at_the_crossing_plus_the_hysteresis) {
  const Crossing c;
  ASSERT_GT(c.flip, c.crossing + 1) << "the test needs frames held by the hysteresis";
  FrameEvaluator ev;
  ev.setModels({test::character(kFramesArmZ)});
  for (int f = 0; f < c.flip; ++f) EXPECT_TRUE(armInFront(orderAt(ev, f))) << "frame " << f;
  EXPECT_FALSE(armInFront(orderAt(ev, c.flip)));
}

TEST(RiggedOrderFrames, a_frame_reached_by_a_jump_is_ordered_as_a_fresh_evaluation_there) {
  // Was: opened there the arm (deeper by less than the hysteresis) went behind, a plain depth
  // sort. Now a fresh evaluation starts from the drawn order, so within the hysteresis the arm
  // stays in front; played back to the frame from past the flip it is carried behind instead.
  const Crossing c;
  const int held = c.flip - 1;  // past the crossing, within the hysteresis
  FrameEvaluator fresh;
  fresh.setModels({test::character(kFramesArmZ)});
  const std::vector<std::string> opened = orderAt(fresh, held);
  ASSERT_TRUE(armInFront(opened)) << "opened there, the arm keeps the drawn order: in front";

  FrameEvaluator ev;
  ev.setModels({test::character(kFramesArmZ)});
  playBackTo(ev, c, held);
  ASSERT_FALSE(armInFront(orderAt(ev, held))) << "carried behind by the hysteresis";
  orderAt(ev, 0);  // scrub back to the start
  EXPECT_EQ(orderAt(ev, held), opened) << "jumped to, the frame is drawn as when opened there";
}

TEST(RiggedOrderFrames, setModels_with_the_same_models_keeps_the_order_of_a_drag_in_progress) {
  const Crossing c;
  const int held = c.flip - 1;
  FrameEvaluator ev;
  const DocumentModel m = test::character(kFramesArmZ);
  ev.setModels({m});
  play(ev, held);
  ASSERT_TRUE(armInFront(orderAt(ev, held)));
  ev.setModels({m});  // what the App does on every revision (each pose edit of a drag)
  EXPECT_TRUE(armInFront(orderAt(ev, held)));
}

TEST(RiggedOrderFrames, setModels_forgets_an_order_whose_model_lost_a_view) {
  const Crossing c;
  const int held = c.flip - 1;
  FrameEvaluator ev;
  DocumentModel m = test::character(kFramesArmZ);
  ev.setModels({m});
  playBackTo(ev, c, held);
  ASSERT_FALSE(armInFront(orderAt(ev, held)));
  m.extremes[0].curves.pop_back(), m.extremes[1].curves.pop_back();  // no unbound curve: one view fewer
  ev.setModels({m});
  EXPECT_TRUE(armInFront(orderAt(ev, held))) << "the order starts again from the drawn one";
}

TEST(RiggedOrderFrames, onion_frames_drawn_aside_leave_the_order_of_the_frame_on_show) {
  const Crossing c;
  const int held = c.flip - 1;
  FrameEvaluator ev;
  ev.setModels({test::character(kFramesArmZ)});
  play(ev, held);
  for (int f : {held - 2, held - 1, held + 1, held + 2}) ev.evaluateAside(atFrame(f), {}, f);
  EXPECT_TRUE(armInFront(orderAt(ev, held)));
  // An onion frame next to the frame on show starts from its order, as playback would.
  EXPECT_TRUE(armInFront(ev.evaluateAside(atFrame(held), {}, held + 1).instances.at(0).partOrder));
}

}  // namespace
}  // namespace ink
