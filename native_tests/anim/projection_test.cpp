#include "core/anim/projection.hpp"

#include <gtest/gtest.h>

namespace ink {

namespace {

Stroke segment(Vec2 a, Vec2 b, float width) {
  Stroke s;
  s.id = "s1";
  s.samples = {Sample{a.x, a.y}, Sample{b.x, b.y}};
  s.path.points = {a, a + (b - a) / 3.0, a + (b - a) * (2.0 / 3), b};
  s.path.widths = {width, width, width, width};
  s.path.alphas = {1, 1, 1, 1};
  return s;
}

}  // namespace

TEST(Projection, the_rest_camera_shows_the_z0_plane_as_drawn) {
  ProjectedPoint p = project(cameraView(Camera{}), {120, -40, 0});
  ASSERT_TRUE(p.inFront);
  EXPECT_DOUBLE_EQ(p.picture.x, 120);
  EXPECT_DOUBLE_EQ(p.picture.y, -40);
  EXPECT_DOUBLE_EQ(p.scale, 1);
  EXPECT_DOUBLE_EQ(p.depth, 1000);
}

TEST(Projection, an_instance_twice_as_far_appears_half_the_size) {
  CameraView view = cameraView(Camera{});
  ProjectedPoint near = project(view, {100, 50, 0}), far = project(view, {100, 50, 1000});
  EXPECT_DOUBLE_EQ(far.scale, near.scale / 2);
  EXPECT_DOUBLE_EQ(far.picture.x, near.picture.x / 2);  // and twice as close to the axis
  EXPECT_DOUBLE_EQ(far.depth, 2 * near.depth);
}

TEST(Projection, zoom_scales_the_picture) {
  Camera cam;
  cam.zoom = 2;
  ProjectedPoint p = project(cameraView(cam), {10, 20, 0});
  EXPECT_DOUBLE_EQ(p.scale, 2);
  EXPECT_DOUBLE_EQ(p.picture.x, 20);
  EXPECT_DOUBLE_EQ(p.picture.y, 40);
}

TEST(Projection, a_camera_pan_moves_the_picture_the_other_way) {
  Camera cam;
  cam.position.x = 300;
  EXPECT_DOUBLE_EQ(project(cameraView(cam), {0, 0, 0}).picture.x, -300);
}

TEST(Projection, points_behind_the_camera_are_not_in_front) {
  EXPECT_FALSE(project(cameraView(Camera{}), {0, 0, -1500}).inFront);
  EXPECT_FALSE(project(cameraView(Camera{}), {0, 0, -1000}).inFront);
}

TEST(Projection, a_turned_camera_sees_depth_along_its_own_axis) {
  Camera cam;
  cam.position = {0, 0, 0};
  cam.orientation.yaw = 90;  // looking along +x
  ProjectedPoint p = project(cameraView(cam), {500, 0, 0});
  ASSERT_TRUE(p.inFront);
  EXPECT_NEAR(p.depth, 500, 1e-9);
  EXPECT_NEAR(p.picture.x, 0, 1e-9);
}

TEST(Projection, placement_scales_points_and_widths_about_the_origin) {
  std::vector<Stroke> d = {segment({0, 0}, {30, 0}, 4)};
  placeDrawing(d, {{100, 200}, 0.5, 0, 2000});
  EXPECT_DOUBLE_EQ(d[0].path.points.front().x, 100);
  EXPECT_DOUBLE_EQ(d[0].path.points.back().x, 115);
  EXPECT_DOUBLE_EQ(d[0].path.points.back().y, 200);
  EXPECT_FLOAT_EQ(d[0].path.widths[2], 2);
  EXPECT_TRUE(d[0].samples.empty());
}

TEST(Projection, roll_rotates_the_drawing_clockwise_on_screen) {
  std::vector<Stroke> d = {segment({0, 0}, {10, 0}, 1)};
  placeDrawing(d, {{0, 0}, 1, 90, 1000});
  // +x turns to +y, which is down on screen: a quarter turn clockwise.
  EXPECT_NEAR(d[0].path.points.back().x, 0, 1e-12);
  EXPECT_NEAR(d[0].path.points.back().y, 10, 1e-12);
}

}  // namespace ink

namespace ink {

TEST(Projection, a_picture_point_goes_back_onto_the_plane_it_was_seen_on) {
  Camera cam;
  cam.position = {120, -40, -800};
  cam.orientation = {-20, 10, 5};
  cam.zoom = 1.5;
  const CameraView v = cameraView(cam);
  for (glm::dvec3 p : {glm::dvec3{0, 0, 0}, glm::dvec3{250, -90, 0}, glm::dvec3{-40, 60, 300}}) {
    const ProjectedPoint q = project(v, p);
    ASSERT_TRUE(q.inFront);
    const std::optional<Vec2> back = pictureToPlane(v, q.picture, p.z);
    ASSERT_TRUE(back.has_value());
    EXPECT_NEAR(back->x, p.x, 1e-6);
    EXPECT_NEAR(back->y, p.y, 1e-6);
  }
  // A plane behind the camera is not seen through the picture.
  EXPECT_FALSE(pictureToPlane(cameraView(Camera{}), {0, 0}, -2000).has_value());
}

}  // namespace ink
