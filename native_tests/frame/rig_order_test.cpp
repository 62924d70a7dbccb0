// The drawing order of a rigged model follows its bones' depths: the arm swinging behind the
// torso goes behind it, once it is deeper by more than the hysteresis, and small oscillations
// about the crossing never make the order flicker.
//
//   camera (z = -1000) ......>   torso midpoint (50, 0, 0)
//                               arm head (0, 50, -40), midpoint 50 px along the arm:
//                               yawed by -f degrees, the midpoint's z is -40 + 50 sin f
#include <gtest/gtest.h>

#include <glm/trigonometric.hpp>

#include "core/rig/depth_order.hpp"
#include "native_tests/frame/rig_fixtures.hpp"

namespace ink {
namespace {

using test::character;
using test::drawnInFront;

constexpr double kArmZ = -40;

// How much deeper the arm's midpoint is than the torso's with the arm yawed by -degrees.
double armDeeperBy(double degrees) { return kArmZ + 50 * std::sin(glm::radians(degrees)); }

Scene armYawed(double degrees) {
  Scene s;
  Instance inst = test::instanceOf("m");
  setBonePoses(inst, {{"b2", -degrees, 0, 0}, {"b1", 0, 0, 5}});  // the torso a little posed too
  s.instances = {inst};
  return s;
}

bool armInFront(FrameEvaluator& ev, const Scene& scene) {
  const EvaluatedFrame f = ev.evaluate(scene, {}, 0);
  EXPECT_EQ(f.instances.size(), 1u);
  return drawnInFront(f.instances.at(0).partOrder, "arm", "torso");
}

TEST(RiggedOrder, the_arm_goes_behind_the_torso_at_the_crossing_plus_the_hysteresis) {
  // One degree a frame; the crossing and the flip computed from the geometry.
  int crossing = -1, flip = -1;
  for (int f = 0; f <= 90 && flip < 0; ++f) {
    if (crossing < 0 && armDeeperBy(f) > 0) crossing = f;
    if (armDeeperBy(f) > kDepthHysteresis) flip = f;
  }
  ASSERT_GT(crossing, 0);
  ASSERT_GT(flip, crossing) << "the hysteresis must delay the flip for this test to mean anything";
  FrameEvaluator ev;
  ev.setModels({character(kArmZ)});
  for (int f = 0; f < flip; ++f) EXPECT_TRUE(armInFront(ev, armYawed(f))) << "frame " << f;
  EXPECT_FALSE(armInFront(ev, armYawed(flip))) << "frame " << flip;
  EXPECT_FALSE(armInFront(ev, armYawed(flip + 1)));
}

// The arm yawed so that it is `deeper` px deeper than the torso.
Scene armDeeper(double deeper) {
  return armYawed(glm::degrees(std::asin((deeper - kArmZ) / 50)));
}

TEST(RiggedOrder, hysteresis_keeps_the_order_under_small_oscillation) {
  FrameEvaluator ev;
  ev.setModels({character(kArmZ)});
  ASSERT_TRUE(armInFront(ev, armDeeper(-10)));
  for (int k = 0; k < 10; ++k) {
    EXPECT_TRUE(armInFront(ev, armDeeper(1))) << k;
    EXPECT_TRUE(armInFront(ev, armDeeper(-1))) << k;
  }
  EXPECT_FALSE(armInFront(ev, armDeeper(3)));
  for (int k = 0; k < 10; ++k) {
    EXPECT_FALSE(armInFront(ev, armDeeper(-1))) << k;
    EXPECT_FALSE(armInFront(ev, armDeeper(1))) << k;
  }
  EXPECT_TRUE(armInFront(ev, armDeeper(-3)));
}

TEST(RiggedOrder, each_instance_keeps_its_own_previous_order_and_setModels_keeps_them) {
  FrameEvaluator ev;
  const DocumentModel m = character(kArmZ);
  ev.setModels({m});
  ASSERT_FALSE(armInFront(ev, armDeeper(3)));
  EXPECT_FALSE(armInFront(ev, armDeeper(-1)));  // held behind by the hysteresis
  Scene other = armDeeper(-1);
  other.instances[0].id = "i2";
  EXPECT_TRUE(armInFront(ev, other)) << "a new instance starts from the drawn order and its depths";
  ev.setModels({m});
  EXPECT_FALSE(armInFront(ev, armDeeper(-1))) << "setModels with the same model keeps the order";
}

}  // namespace
}  // namespace ink
