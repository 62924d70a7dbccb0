// An extreme's pose as one map from object space to the view (docs/approximate-3d.md, "Poses"):
// the model turned about the pivot, each object about its own centre.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "core/anim/rotation.hpp"
#include "core/approx/object_pose.hpp"

namespace ink {
namespace {

void expectNear(glm::dvec3 a, glm::dvec3 b, double tol = 1e-9) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

TEST(ObjectPose, at_rest_every_point_stays_where_it_was_drawn) {
  ApproxPose rest;
  rest.objects.resize(2);
  const ObjectToView v = objectToView(rest, 1, {40, 50, 0}, {10, 10, 0});
  expectNear(v.point({3, -7, 11}), {3, -7, 11});
  expectNear(restToView().point({3, -7, 11}), {3, -7, 11});
}

TEST(ObjectPose, an_object_turns_and_scales_about_its_own_centre_then_moves) {
  ApproxPose p;
  p.objects.resize(1);
  p.objects[0].rotate = {0, 0, 90};  // roll: +x towards +y
  p.objects[0].scale = {2, 2, 2};
  p.objects[0].translate = {5, 0, 0};
  const glm::dvec3 c{100, 100, 0};
  const ObjectToView v = objectToView(p, 0, c, {0, 0, 0});
  expectNear(v.point(c), c + glm::dvec3(5, 0, 0));
  expectNear(v.point(c + glm::dvec3(10, 0, 0)), c + glm::dvec3(5, 20, 0));
}

TEST(ObjectPose, the_model_turns_about_the_pivot_after_the_object_is_placed) {
  ApproxPose p;
  p.model.rotate = {90, 0, 0};  // yaw: +z towards +x
  p.model.translate = {0, 0, 7};
  p.objects.resize(1);
  p.objects[0].translate = {0, 0, 10};
  const glm::dvec3 pivot{50, 0, 0}, c{60, 0, 0};
  const ObjectToView v = objectToView(p, 0, c, pivot);
  // O(c) = c + (0,0,10) = (60, 0, 10); about the pivot: (10, 0, 10) yawed 90 -> (10, 0, -10).
  const glm::dvec3 turned = glm::dvec3(rotationOf({90, 0, 0}) * glm::dvec3(10, 0, 10));
  expectNear(v.point(c), pivot + glm::dvec3(0, 0, 7) + turned);
  // Normals go through the inverse transpose: a non-uniform scale tips them the other way.
  ApproxPose squash;
  squash.objects.resize(1);
  squash.objects[0].scale = {2, 1, 1};
  const ObjectToView s = objectToView(squash, 0, {0, 0, 0}, {0, 0, 0});
  const glm::dvec3 n = glm::normalize(s.normals * glm::dvec3(1, 1, 0));
  expectNear(n, glm::normalize(glm::dvec3(0.5, 1, 0)));
}

TEST(ObjectPose, an_object_beyond_the_poses_transforms_is_placed_as_at_rest_under_the_model) {
  ApproxPose p;
  p.model.translate = {1, 2, 3};
  const ObjectToView v = objectToView(p, 4, {9, 9, 0}, {0, 0, 0});
  expectNear(v.point({0, 0, 0}), {1, 2, 3});
}

}  // namespace
}  // namespace ink
