// Without a previous order (the first frame, a frame jumped to) the hysteresis starts from the
// order the animator drew: the nearest whole extreme's. Parts at equal depth (a flat rig, every
// bone in the z = 0 plane) keep that order, the same after a jump as in playback; a part clearly
// deeper than another (by more than the hysteresis) still goes behind it.
#include <gtest/gtest.h>

#include "core/rig/depth_order.hpp"
#include "native_tests/frame/rig_fixtures.hpp"

namespace ink {
namespace {

using test::character;
using test::drawnInFront;

// The character with every bone at z 0 and its extremes drawn unbound curve first, then the arm,
// then the torso: not the part list's order (torso, arm, unbound last).
DocumentModel flatCharacter() {
  DocumentModel m = character(0);
  for (Extreme& e : m.extremes) {
    std::vector<Stroke> c = e.curves;  // t0 t1 a0 a1 u0
    e.curves = {c[4], c[2], c[3], c[0], c[1]};
  }
  return m;
}

// Frame f: the arm rolled by f degrees, the torso by 5 (in the picture plane: depths unchanged).
Scene seedSceneAt(int f) {
  Scene s;
  Instance inst = test::instanceOf("m");
  setBonePoses(inst, {{"b2", 0, 0, double(f)}, {"b1", 0, 0, 5}});
  s.instances = {inst};
  return s;
}

std::vector<std::string> seedOrderAt(FrameEvaluator& ev, int f) { return ev.evaluate(seedSceneAt(f), {}, f).instances.at(0).partOrder; }

const std::vector<std::string> kDrawn = {"", "arm", "torso"};

TEST(RiggedOrderSeed, a_flat_rig_is_drawn_in_the_extremes_order_on_a_fresh_evaluation) {
  FrameEvaluator ev;
  ev.setModels({flatCharacter()});
  EXPECT_EQ(seedOrderAt(ev, 12), kDrawn);
}

TEST(RiggedOrderSeed, a_flat_rig_looks_the_same_after_a_jump_as_in_playback) {
  FrameEvaluator played;
  played.setModels({flatCharacter()});
  for (int f = 0; f < 12; ++f) EXPECT_EQ(seedOrderAt(played, f), kDrawn) << "frame " << f;
  const std::vector<std::string> inPlayback = seedOrderAt(played, 12);

  FrameEvaluator jumped;
  jumped.setModels({flatCharacter()});
  seedOrderAt(jumped, 0);
  EXPECT_EQ(seedOrderAt(jumped, 12), inPlayback);
  EXPECT_EQ(inPlayback, kDrawn);
}

// The default character, drawn torso, arm, unbound: the arm in front of the torso.
bool armInFrontFresh(double armZ) {
  FrameEvaluator ev;
  ev.setModels({character(armZ)});
  return drawnInFront(seedOrderAt(ev, 3), "arm", "torso");
}

TEST(RiggedOrderSeed, an_arm_clearly_deeper_goes_behind_on_a_fresh_evaluation) {
  EXPECT_FALSE(armInFrontFresh(kDepthHysteresis + 1)) << "deeper by more than the hysteresis";
  EXPECT_TRUE(armInFrontFresh(kDepthHysteresis / 2)) << "deeper, within the hysteresis: drawn order";
  EXPECT_TRUE(armInFrontFresh(-(kDepthHysteresis + 1))) << "nearer: in front";
}

}  // namespace
}  // namespace ink
