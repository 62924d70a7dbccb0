// From the paper to the surface (dissertation 5.3.3; docs/approximate-3d.md, "Ray casting"):
// the view ray's nearest hit, checked against the analytic ellipsoid, and a miss tied to the
// nearest rim.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "core/approx/surface_ray.hpp"
#include "native_tests/approx/approx_fixtures.hpp"

namespace ink {
namespace {

using namespace approx_test;

ApproxMesh rayEllipsoid(Vec2 centre, double a, double b, double angle = 0) {
  return buildApproxObject(objectOf(closedStroke(ellipsePoints(centre, a, b, angle, 160)), ApproxShape::Ellipsoid))
      .value();
}

TEST(CastRay, a_ray_hits_the_front_of_an_ellipsoid_where_the_analytic_surface_is) {
  const ApproxMesh m = rayEllipsoid({0, 0}, 100, 60);
  const std::vector<PosedObject> objects{{&m, restToView()}};
  for (Vec2 p : {Vec2{0, 0}, Vec2{50, 20}, Vec2{-80, -10}, Vec2{10, -50}}) {
    auto hit = castRay(objects, p);
    ASSERT_TRUE(hit) << p.x << " " << p.y;
    // x^2/100^2 + y^2/60^2 + z^2/60^2 = 1, front: z < 0
    const double z = -60 * std::sqrt(1 - p.x * p.x / 1e4 - p.y * p.y / 3600);
    EXPECT_NEAR(hit->depth, z, 0.01 * 60) << p.x << " " << p.y;
    EXPECT_NEAR(hit->position.x, p.x, 1e-6);
    EXPECT_NEAR(hit->position.z, z, 0.01 * 60);
    const glm::dvec3 n = glm::normalize(glm::dvec3(p.x / 1e4, p.y / 3600, z / 3600));
    EXPECT_GT(glm::dot(hit->normal, n), 0.999) << p.x << " " << p.y;
  }
  EXPECT_FALSE(castRay(objects, {120, 0}));
  EXPECT_FALSE(castRay(objects, {NAN, 0}));
}

TEST(CastRay, a_turned_object_is_hit_in_its_own_space) {
  const ApproxMesh m = rayEllipsoid({0, 0}, 100, 50);
  ApproxPose pose = turned(90, 0, 0);  // yaw 90: the long axis now points along the view
  const ObjectToView place = objectToView(pose, 0, glm::dvec3(m.centre), {0, 0, 0});
  const std::vector<PosedObject> objects{{&m, place}};
  EXPECT_FALSE(castRay(objects, {70, 0}));  // the seen width is now the depth, 50
  auto hit = castRay(objects, {0, 0});
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->depth, -100, 1.5);
  // The hit is the end of the long axis, in object space.
  EXPECT_NEAR(std::abs(hit->position.x), 100, 1.5);
  EXPECT_NEAR(std::abs(hit->normal.x), 1, 0.01);
  const glm::dvec3 seen = place.point(hit->position);
  EXPECT_NEAR(seen.x, 0, 1e-6);
  EXPECT_NEAR(seen.z, hit->depth, 1e-6);
}

TEST(CastRay, the_nearest_object_wins_unless_one_is_asked_for) {
  const ApproxMesh big = rayEllipsoid({0, 0}, 100, 100), small = rayEllipsoid({0, 0}, 20, 20);
  ApproxPose pose;
  pose.objects.resize(2);
  pose.objects[1].translate = {0, 0, -150};  // in front of the big one
  const std::vector<PosedObject> objects{
      {&big, objectToView(pose, 0, glm::dvec3(big.centre), {0, 0, 0})},
      {&small, objectToView(pose, 1, glm::dvec3(small.centre), {0, 0, 0})}};
  auto hit = castRay(objects, {0, 0});
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->object, 1u);
  EXPECT_NEAR(hit->depth, -170, 0.5);
  auto behind = castRay(objects, {0, 0}, 0u);
  ASSERT_TRUE(behind);
  EXPECT_EQ(behind->object, 0u);
  EXPECT_NEAR(behind->depth, -100, 0.5);
}

TEST(CastRay, a_mesh_without_its_lookups_is_still_hit_the_same) {
  ApproxMesh m = rayEllipsoid({0, 0}, 100, 60);
  const std::vector<PosedObject> indexed{{&m, restToView()}};
  const auto a = castRay(indexed, {30, 30});
  ApproxMesh bare = m;
  bare.tree = TriangleTree{};
  bare.neighbours.clear();
  const std::vector<PosedObject> plain{{&bare, restToView()}};
  const auto b = castRay(plain, {30, 30});
  ASSERT_TRUE(a && b);
  EXPECT_DOUBLE_EQ(a->depth, b->depth);
}

TEST(NearestRim, a_miss_is_tied_to_the_nearest_point_of_the_outline_as_seen) {
  const ApproxMesh m = rayEllipsoid({0, 0}, 100, 60);
  const std::vector<PosedObject> objects{{&m, restToView()}};
  auto rim = nearestRim(objects, {110, 0});
  ASSERT_TRUE(rim);
  // The rim point (100, 0, 0), its normal +x, and the 10 px miss kept as an offset.
  EXPECT_NEAR(rim->position.x, 110, 0.5);
  EXPECT_NEAR(rim->position.y, 0, 0.5);
  EXPECT_NEAR(rim->position.z, 0, 0.5);
  EXPECT_GT(rim->normal.x, 0.99);
  EXPECT_NEAR(rim->depth, 0, 0.5);
  // Turned 90 degrees by roll, the offset turns with the object: the particle follows it.
  ApproxPose pose = turned(0, 0, 90);
  const ObjectToView place = objectToView(pose, 0, glm::dvec3(m.centre), {0, 0, 0});
  const glm::dvec3 seen = place.point(rim->position);
  EXPECT_NEAR(seen.x, 0, 0.5);
  EXPECT_NEAR(seen.y, 110, 0.5);
  EXPECT_FALSE(nearestRim({}, {0, 0}));
}

TEST(NearestRim, the_rim_of_a_turned_object_is_its_outline_in_that_view) {
  const ApproxMesh m = rayEllipsoid({0, 0}, 100, 50);
  const ObjectToView place = objectToView(turned(90, 0, 0), 0, glm::dvec3(m.centre), {0, 0, 0});
  auto rim = nearestRim({{&m, place}}, {80, 0});
  ASSERT_TRUE(rim);
  // Seen from the side the outline's half-width is the depth, 50: the point lies 30 px beyond.
  const glm::dvec3 seenRim = place.point(rim->position - glm::inverse(place.linear) * glm::dvec3(30, 0, 0));
  EXPECT_NEAR(seenRim.x, 50, 1);
  EXPECT_NEAR(std::abs(glm::dot(place.normals * rim->normal, glm::dvec3(0, 0, 1))), 0, 0.1);
}

}  // namespace
}  // namespace ink
