// Drawn arcs of motion: arc-length evaluation, the keys' easing along the path, keys placed on
// the path in key order, holding outside the keys.
#include "core/anim/motion_path.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/anim/key_interpolation.hpp"
#include "core/anim/scene_at_frame.hpp"
#include "core/anim/track.hpp"

namespace ink {

namespace {

// A straight line from (0,0) to (300,0) as one cubic with uneven handles: its parameter does not
// run evenly along it, so anything that steps by parameter instead of arc length shows.
std::vector<Vec2> unevenLine() { return {{0, 0}, {10, 0}, {20, 0}, {300, 0}}; }

// A half circle of radius 100 about (100, 0), from (0,0) over the top to (200,0): two cubics.
std::vector<Vec2> arch() {
  const double k = 0.5522847498 * 100;
  return {{0, 0}, {0, -k}, {100 - k, -100}, {100, -100}, {100 + k, -100}, {200, -k}, {200, 0}};
}

Track track(std::string property, std::vector<std::pair<double, double>> keys,
            KeyInterpolation how = KeyInterpolation::Linear) {
  Track t;
  t.target = {"i1", std::move(property)};
  for (auto [f, v] : keys) {
    Key k;
    k.frame = f, k.value = v, k.interpolation = how;
    t.keys.push_back(k);
  }
  return t;
}

Timeline pathTimeline(std::vector<Vec2> curve, Track x, Track y) {
  Timeline tl;
  tl.tracks = {std::move(x), std::move(y)};
  tl.motionPaths.push_back({"i1", curve, curve});
  return tl;
}

Scene oneInstance() {
  Scene s;
  Instance i;
  i.id = "i1", i.modelId = "m1", i.position = {0, 0, 40};
  s.instances = {i};
  return s;
}

}  // namespace

TEST(MotionPath, arc_length_runs_evenly_along_an_unevenly_parametrised_curve) {
  const ArcLength a(unevenLine());
  EXPECT_NEAR(a.length(), 300, 1e-6);
  for (double s : {0.0, 37.5, 150.0, 299.0, 300.0}) EXPECT_NEAR(a.pointAt(s).x, s, 0.02) << s;
  EXPECT_DOUBLE_EQ(a.pointAt(-5).x, 0);    // clamped
  EXPECT_DOUBLE_EQ(a.pointAt(900).x, 300);
}

TEST(MotionPath, points_by_arc_length_lie_on_the_curve) {
  const ArcLength a(arch());
  EXPECT_NEAR(a.length(), M_PI * 100, 0.1);
  for (int k = 0; k <= 20; ++k) {
    const Vec2 p = a.pointAt(a.length() * k / 20);
    EXPECT_NEAR(glm::distance(p, Vec2{100, 0}), 100, 0.05) << k;                  // on the circle
    const double a = M_PI * (1 - k / 20.0);  // evenly round it
    EXPECT_NEAR(p.x, 100 + 100 * std::cos(a), 0.3) << k;
    EXPECT_NEAR(p.y, -100 * std::sin(a), 0.3) << k;
  }
  EXPECT_NEAR(a.directionAt(a.length() / 2).x, 1, 1e-6);  // across the top, left to right
}

TEST(MotionPath, nearest_point_searches_from_the_previous_place_on) {
  // A hairpin: out to (200,0), back to (0,10). The point (50,5) is nearest the way out, but
  // searched from beyond the turn it is found on the way back.
  const std::vector<Vec2> hairpin{{0, 0}, {100, 0}, {200, 0}, {200, 0}, {200, 0}, {200, 10}, {200, 10},
                                  {200, 10}, {100, 10}, {0, 10}};
  const ArcLength a(hairpin);
  const double out = a.nearest({50, 4});
  EXPECT_NEAR(out, 50, 0.5);
  const double back = a.nearest({50, 4}, 250);
  EXPECT_NEAR(a.pointAt(back).y, 10, 1e-6);
  EXPECT_NEAR(a.pointAt(back).x, 50, 0.5);
}

TEST(MotionPath, linear_keys_travel_evenly_along_the_path_not_the_chord) {
  // Keys at the arch's two ends, frames 0 and 10: at frame 5 the instance is at the arch's top,
  // not half way along the straight line between the keys.
  const Timeline tl = pathTimeline(arch(), track("position.x", {{0, 0}, {10, 200}}),
                                   track("position.y", {{0, 0}, {10, 0}}));
  const Scene s = oneInstance();
  const Vec2 mid{sceneAtFrame(s, tl, 5).instances[0].position.x, sceneAtFrame(s, tl, 5).instances[0].position.y};
  EXPECT_NEAR(mid.x, 100, 0.05);
  EXPECT_NEAR(mid.y, -100, 0.05);
  for (int f = 0; f <= 10; ++f) {  // every frame on the arch, equal steps of arc
    const glm::dvec3 p = sceneAtFrame(s, tl, f).instances[0].position;
    EXPECT_NEAR(glm::distance(Vec2{p.x, p.y}, Vec2{100, 0}), 100, 0.05) << f;
    const double a = M_PI * (1 - f / 10.0);
    EXPECT_NEAR(p.x, 100 + 100 * std::cos(a), 0.3) << f;
    EXPECT_NEAR(p.y, -100 * std::sin(a), 0.3) << f;
    EXPECT_DOUBLE_EQ(p.z, 40);  // depth is its own
  }
}

TEST(MotionPath, ease_in_out_keeps_its_spacing_along_the_path) {
  const Timeline tl = pathTimeline(unevenLine(), track("position.x", {{0, 0}, {8, 300}}, KeyInterpolation::EaseInOut),
                                   track("position.y", {{0, 0}, {8, 0}}, KeyInterpolation::EaseInOut));
  const Scene s = oneInstance();
  for (int f = 0; f <= 8; ++f)
    EXPECT_NEAR(sceneAtFrame(s, tl, f).instances[0].position.x, 300 * easeInOut(f / 8.0), 0.05) << f;
  // at a quarter of the time, 0.15625 of the way (docs/animation.md)
  EXPECT_NEAR(sceneAtFrame(s, tl, 2).instances[0].position.x, 300 * 0.15625, 0.05);
}

TEST(MotionPath, hold_keys_jump_along_the_path) {
  const Timeline tl = pathTimeline(arch(), track("position.x", {{0, 0}, {10, 200}}, KeyInterpolation::Hold),
                                   track("position.y", {{0, 0}, {10, 0}}, KeyInterpolation::Hold));
  const Scene s = oneInstance();
  EXPECT_NEAR(sceneAtFrame(s, tl, 9.5).instances[0].position.x, 0, 1e-9);
  EXPECT_NEAR(sceneAtFrame(s, tl, 10).instances[0].position.x, 200, 1e-6);
}

TEST(MotionPath, keys_off_the_path_are_placed_at_its_nearest_point_in_key_order) {
  // A key 30 px above the arch's top goes to the top; keys stay on the path at their frames.
  const Timeline tl = pathTimeline(arch(), track("position.x", {{0, -20}, {6, 100}, {12, 230}}),
                                   track("position.y", {{0, 5}, {6, -130}, {12, 0}}));
  const Scene s = oneInstance();
  const auto at = [&](double f) {
    const glm::dvec3 p = sceneAtFrame(s, tl, f).instances[0].position;
    return Vec2{p.x, p.y};
  };
  EXPECT_NEAR(glm::distance(at(0), Vec2{0, 0}), 0, 1e-6);
  EXPECT_NEAR(glm::distance(at(6), Vec2{100, -100}), 0, 0.05);
  EXPECT_NEAR(glm::distance(at(12), Vec2{200, 0}), 0, 1e-6);
}

TEST(MotionPath, frames_before_the_first_key_and_after_the_last_hold) {
  const Timeline tl = pathTimeline(arch(), track("position.x", {{4, 0}, {10, 200}}),
                                   track("position.y", {{4, 0}, {10, 0}}));
  const Scene s = oneInstance();
  for (double f : {0.0, 2.0, 4.0}) EXPECT_NEAR(sceneAtFrame(s, tl, f).instances[0].position.x, 0, 1e-9);
  for (double f : {10.0, 30.0}) EXPECT_NEAR(sceneAtFrame(s, tl, f).instances[0].position.x, 200, 1e-6);
}

TEST(MotionPath, keys_on_only_one_axis_still_key_the_path) {
  // Only x keyed; y rests at 0: the keys' targets are (0,0) and (200,0), the arch's ends.
  Timeline tl = pathTimeline(arch(), track("position.x", {{0, 0}, {10, 200}}), track("position.y", {}));
  const Scene s = oneInstance();
  EXPECT_NEAR(sceneAtFrame(s, tl, 5).instances[0].position.y, -100, 0.05);
}

TEST(MotionPath, without_position_keys_the_path_moves_nothing) {
  Timeline tl = pathTimeline(arch(), track("position.x", {}), track("position.y", {}));
  Scene s = oneInstance();
  s.instances[0].position = {7, 8, 9};
  EXPECT_EQ(sceneAtFrame(s, tl, 5).instances[0].position, (glm::dvec3{7, 8, 9}));
}

TEST(MotionPath, a_path_of_one_point_or_nan_is_named_and_moves_nothing) {
  EXPECT_NE(motionCurveProblem({{1, 1}}), "");
  EXPECT_NE(motionCurveProblem({{1, 1}, {1, 1}, {1, 1}, {1, 1}}), "");
  EXPECT_NE(motionCurveProblem({{0, 0}, {NAN, 0}, {2, 0}, {3, 0}}), "");
  EXPECT_NE(motionCurveProblem({{0, 0}, {1, 0}, {2e7, 0}, {3, 0}}), "");
  EXPECT_EQ(motionCurveProblem(arch()), "");
  Timeline tl = pathTimeline({{0, 0}, {NAN, 0}, {2, 0}, {3, 0}}, track("position.x", {{0, 0}, {10, 200}}),
                             track("position.y", {}));
  EXPECT_NEAR(sceneAtFrame(oneInstance(), tl, 5).instances[0].position.x, 100, 1e-9);  // the keys as they are
  const ArcLength one({{3, 4}});
  EXPECT_EQ(one.length(), 0);
  EXPECT_EQ(one.pointAt(10), (Vec2{3, 4}));
}

}  // namespace ink
