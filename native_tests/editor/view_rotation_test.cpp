// A turned view (core/render/view_transform.hpp) through the editor: pointer records decoded
// into the scene, the pen's tilt turned with the view, strokes drawn on a turned view landing
// under the pen, the selection frame and the Group tool's box grabbed where they are drawn, and
// fit to drawing framing what the turned view shows.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/editor/editor.hpp"
#include "core/editor/pen_tilt.hpp"
#include "core/editor/pointer_event.hpp"
#include "core/editor/selection_frame.hpp"
#include "core/editor/view_fit.hpp"
#include "native_tests/editor/group_script.hpp"

namespace ink {

using namespace ink::test;

namespace {

View viewOf(double panX, double panY, double zoom, double degrees) {
  View v;
  v.panX = panX;
  v.panY = panY;
  v.zoom = zoom;
  v.rotation = degrees;
  return v;
}

PointerEvent decodeAt(Vec2 css, const View& v, double tiltX = 0, double tiltY = 0) {
  double r[pointer_record::kSize] = {0, 1, 0, css.x, css.y, 0.5, tiltX, tiltY, 0};
  return decodePointer(r, v);
}

Vec2 turned(Vec2 p, double degrees) {
  const double a = degrees * std::numbers::pi / 180;
  return {std::cos(a) * p.x - std::sin(a) * p.y, std::sin(a) * p.x + std::cos(a) * p.y};
}

// The pen's lean as a horizontal vector per unit height: (tan tiltX, tan tiltY).
Vec2 leanOf(double tiltX, double tiltY) {
  return {std::tan(tiltX * std::numbers::pi / 180), std::tan(tiltY * std::numbers::pi / 180)};
}

}  // namespace

TEST(ViewRotation, decoding_inverts_the_view_at_every_angle_and_zoom) {
  for (double degrees : {0.0, 30.0, 45.0, 90.0, -90.0, 180.0, 250.0, -15.0}) {
    for (double zoom : {0.1, 1.0, 2.5, 40.0}) {
      const View v = viewOf(310, -75, zoom, degrees);
      for (Vec2 scene : {Vec2{0, 0}, Vec2{123.25, -40.5}, Vec2{-800, 600}}) {
        const PointerEvent e = decodeAt(sceneToScreen(scene, v), v);
        ASSERT_TRUE(e.positionOk);
        EXPECT_NEAR(e.scene.x, scene.x, 1e-9 * std::max(1.0, 1 / zoom)) << degrees << " deg, zoom " << zoom;
        EXPECT_NEAR(e.scene.y, scene.y, 1e-9 * std::max(1.0, 1 / zoom)) << degrees << " deg, zoom " << zoom;
      }
      // CSS px lengths are scene lengths times the zoom, whatever the rotation.
      const Vec2 a = decodeAt({100, 100}, v).scene, b = decodeAt({130, 140}, v).scene;
      EXPECT_NEAR(glm::distance(a, b) * zoom, 50, 1e-9);
    }
  }
}

TEST(ViewRotation, the_rotation_is_kept_in_degrees_within_a_half_turn_either_way) {
  Editor ed;
  ed.setView(viewOf(0, 0, 1, 370));
  EXPECT_NEAR(ed.view().rotation, 10, 1e-12);
  ed.setView(viewOf(0, 0, 1, -190));
  EXPECT_NEAR(ed.view().rotation, 170, 1e-12);
  ed.setView(viewOf(0, 0, 1, 180));
  EXPECT_EQ(ed.view().rotation, -180);
  ed.setView(viewOf(0, 0, 1, std::nan("")));
  EXPECT_EQ(ed.view().rotation, 0);
}

TEST(ViewRotation, a_pen_leaning_right_on_a_quarter_turned_view_leans_up_the_scene) {
  // Turned 90 degrees clockwise: the screen's right is the scene's -y.
  const PointerEvent e = decodeAt({50, 50}, viewOf(0, 0, 1, 90), 30, 0);
  EXPECT_NEAR(e.tiltX, 0, 1e-4);
  EXPECT_NEAR(e.tiltY, -30, 1e-4);
  // Unturned: as reported.
  const PointerEvent same = decodeAt({50, 50}, viewOf(0, 0, 1, 0), 30, -12);
  EXPECT_FLOAT_EQ(same.tiltX, 30);
  EXPECT_FLOAT_EQ(same.tiltY, -12);
}

TEST(ViewRotation, the_tilts_direction_turns_back_with_the_view_and_its_altitude_stays) {
  for (double degrees : {30.0, 45.0, -60.0, 135.0}) {
    for (Vec2 tilt : {Vec2{30, 0}, Vec2{20, 40}, Vec2{-55, 10}, Vec2{0, -70}}) {
      const PointerEvent e = decodeAt({0, 0}, viewOf(0, 0, 1, degrees), tilt.x, tilt.y);
      const Vec2 screenLean = leanOf(tilt.x, tilt.y), sceneLean = leanOf(e.tiltX, e.tiltY);
      // Turning the scene's lean by the view gives the screen's lean back: the same pen.
      const Vec2 back = turned(sceneLean, degrees);
      EXPECT_NEAR(back.x, screenLean.x, 1e-5) << degrees;
      EXPECT_NEAR(back.y, screenLean.y, 1e-5) << degrees;
    }
  }
}

TEST(ViewRotation, a_flat_pen_stays_flat_and_points_along_the_turned_axis) {
  // tiltX 90: lying flat towards the screen's right; on a view turned 90, that is scene -y.
  const Tilt t = tiltInScene({90, 0}, turnOf(90));
  EXPECT_NEAR(t.x, 0, 1e-4);
  EXPECT_NEAR(t.y, -90, 1e-4);
  const Tilt diagonal = tiltInScene({90, 0}, turnOf(45));
  EXPECT_NEAR(diagonal.x, 90, 1e-4);
  EXPECT_NEAR(diagonal.y, -90, 1e-4);
}

TEST(ViewRotation, a_stroke_drawn_on_a_turned_view_lands_under_the_pen_in_scene_px) {
  for (double degrees : {30.0, 90.0}) {
    Editor ed;
    const View v = viewOf(400, 300, 1.5, degrees);
    ed.setView(v);
    const std::vector<Sample> path = line({300, 250}, {520, 330}, 3.0);
    draw(ed, path);
    ASSERT_EQ(ed.document().strokes.size(), 1u);
    const Stroke& s = ed.document().strokes[0];
    ASSERT_EQ(s.samples.size(), path.size());
    for (std::size_t i = 0; i < path.size(); ++i) {
      const Vec2 want = screenToScene({path[i].x, path[i].y}, v);
      EXPECT_NEAR(s.samples[i].x, want.x, 1e-9);
      EXPECT_NEAR(s.samples[i].y, want.y, 1e-9);
    }
    // The fitted curve's ends are where the pen went down and came up, on screen.
    EXPECT_LT(glm::distance(sceneToScreen(s.path.points.front(), v), Vec2(300, 250)), 0.5);
    EXPECT_LT(glm::distance(sceneToScreen(s.path.points.back(), v), Vec2(520, 330)), 0.5);
  }
}

TEST(ViewRotation, fit_to_drawing_keeps_the_rotation_and_fits_what_the_turned_view_shows) {
  Editor ed;
  draw(ed, line({0, 0}, {600, 0}, 4.0));  // a long horizontal line
  for (double degrees : {0.0, 30.0, 90.0}) {
    View v = viewOf(0, 0, 1, degrees);
    v.widthCss = 800;
    v.heightCss = 400;
    ed.setView(v);
    ed.fitToDrawing();
    const View f = ed.view();
    EXPECT_EQ(f.rotation, degrees);
    // Inside the canvas less its margin, touching the margin along the tighter side.
    double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
    for (Vec2 p : ed.document().strokes[0].path.points) {
      const Vec2 q = sceneToScreen(p, f);
      x0 = std::min(x0, q.x), x1 = std::max(x1, q.x), y0 = std::min(y0, q.y), y1 = std::max(y1, q.y);
    }
    EXPECT_GE(x0, kFitMarginCss - 1e-6) << degrees;
    EXPECT_LE(x1, 800 - kFitMarginCss + 1e-6) << degrees;
    EXPECT_GE(y0, kFitMarginCss - 1e-6) << degrees;
    EXPECT_LE(y1, 400 - kFitMarginCss + 1e-6) << degrees;
    EXPECT_NEAR(0.5 * (x0 + x1), 400, 1) << degrees;
    EXPECT_NEAR(0.5 * (y0 + y1), 200, 1) << degrees;
    // Upright the line fills the width; on its side only the height: a smaller zoom.
    if (degrees == 0) EXPECT_GT(x1 - x0, 700);
    if (degrees == 90) EXPECT_GT(y1 - y0, 340);
  }
}

TEST(ViewRotation, the_selection_frames_handles_are_grabbed_where_a_turned_view_draws_them) {
  for (double degrees : {45.0, 90.0}) {
    Editor ed;
    draw(ed, line({100, 100}, {300, 160}, 3.0));
    const View v = viewOf(350, 80, 1.25, degrees);
    ed.setView(v);
    ed.setTool(Tool::Select);
    ed.selectAll();
    const Document before = ed.document();
    const auto frame = selectionFrame(before.strokes, {0}, std::nullopt, 1 / v.zoom);
    ASSERT_TRUE(frame);
    // The bottom-right corner handle (clockwise from the top-left: index 4), dragged on screen
    // to twice its distance from the pivot: the stroke doubles about the pivot.
    const Vec2 corner = frame->handles[4], pivot = frame->pivot;
    drag(ed, sceneToScreen(corner, v), sceneToScreen(pivot + 2.0 * (corner - pivot), v));
    const Stroke& scaled = ed.document().strokes[0];
    ASSERT_EQ(scaled.path.points.size(), before.strokes[0].path.points.size());
    for (std::size_t i = 0; i < scaled.path.points.size(); ++i) {
      const Vec2 want = pivot + 2.0 * (before.strokes[0].path.points[i] - pivot);
      EXPECT_NEAR(scaled.path.points[i].x, want.x, 1e-6) << degrees;
      EXPECT_NEAR(scaled.path.points[i].y, want.y, 1e-6) << degrees;
    }
    // The rotation handle, dragged a quarter turn about the pivot on screen: a quarter turn.
    const Document was = ed.document();
    const auto f2 = selectionFrame(was.strokes, {0}, std::nullopt, 1 / v.zoom);
    ASSERT_TRUE(f2);
    const Vec2 to = f2->pivot + turned(f2->rotateHandle - f2->pivot, 90);
    drag(ed, sceneToScreen(f2->rotateHandle, v), sceneToScreen(to, v));
    const Stroke& rotated = ed.document().strokes[0];
    for (std::size_t i = 0; i < rotated.path.points.size(); ++i) {
      const Vec2 want = f2->pivot + turned(was.strokes[0].path.points[i] - f2->pivot, 90);
      EXPECT_NEAR(rotated.path.points[i].x, want.x, 1e-6) << degrees;
      EXPECT_NEAR(rotated.path.points[i].y, want.y, 1e-6) << degrees;
    }
  }
}

TEST(ViewRotation, the_group_tools_box_is_the_box_on_screen) {
  Editor ed;
  draw(ed, line({100, 100}, {500, 100}));
  draw(ed, line({100, 300}, {200, 300}));
  const Document before = ed.document();
  const View v = viewOf(400, 0, 1, 45);
  ed.setView(v);
  ed.setTool(Tool::Group);
  ed.setPickShape(PickShape::Box);
  const Vec2 a{250, 250}, b{420, 420};  // on screen
  drag(ed, a, b);
  ASSERT_TRUE(ed.lastToolMessage().empty()) << ed.lastToolMessage();
  std::size_t picked = 0;
  for (const Stroke& s : before.strokes) {
    const std::vector<std::uint32_t> got = pickedOf(ed, s.id);
    for (std::size_t i = 0; i < s.path.points.size(); ++i) {
      const bool onScreenInside = inside(sceneToScreen(s.path.points[i], v), a, b);
      EXPECT_EQ(isPicked(got, i), onScreenInside) << s.id << " point " << i;
      picked += onScreenInside ? 1 : 0;
    }
  }
  EXPECT_GT(picked, 0u);  // the box is not empty, and not everything
  EXPECT_LT(picked, before.strokes[0].path.points.size() + before.strokes[1].path.points.size());
}

}  // namespace ink
