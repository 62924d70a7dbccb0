// The eyedropper's query: the colour of the stroke under a canvas point in the drawing shown.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/editor/pointer_event.hpp"
#include "native_tests/studio/studio_script.hpp"

namespace ink {
namespace {

std::vector<Vec2> circle(Vec2 c, double r, int n = 48) {
  std::vector<Vec2> pts;
  for (int i = 0; i <= n; ++i) {
    const double a = 2 * std::numbers::pi * i / n;
    pts.push_back(c + r * Vec2(std::cos(a), std::sin(a)));
  }
  pts.back() = pts.front();  // the end comes back onto the start: the stroke closes
  return pts;
}

std::optional<PickedColour> pick(Studio& s, Vec2 css) {
  Result<std::optional<PickedColour>> r = s.strokeColourAt(css.x, css.y);
  EXPECT_TRUE(r.ok()) << r.error();
  return r.ok() ? r.value() : std::nullopt;
}

void expectColour(const std::optional<PickedColour>& c, double r, double g, double b, bool fill,
                  const char* where = "") {
  SCOPED_TRACE(where);
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(c->r, r, 1e-6);
  EXPECT_NEAR(c->g, g, 1e-6);
  EXPECT_NEAR(c->b, b, 1e-6);
  EXPECT_EQ(c->fill, fill);
}

}  // namespace

TEST(StudioColourPick, empty_paper_has_no_colour_and_a_point_that_is_no_number_is_refused) {
  Studio s;
  (void)s.resize(800, 600, 1);
  EXPECT_EQ(pick(s, {200, 200}), std::nullopt);
  EXPECT_FALSE(s.strokeColourAt(NAN, 10).ok());
  EXPECT_FALSE(s.strokeColourAt(10, INFINITY).ok());
  EXPECT_FALSE(s.strokeColourAt(1e300, 10).ok()) << "beyond the scene's reach";
}

TEST(StudioColourPick, a_stroke_gives_its_line_colour_on_its_line_and_nothing_beside_it) {
  Studio s;
  (void)s.resize(800, 600, 1);
  ASSERT_TRUE(s.setBrushColour(0.8, 0.1, 0.2, 1).ok());
  ASSERT_TRUE(test::drawLine(s, {100, 200}, {300, 200}).ok());
  expectColour(pick(s, {200, 200}), 0.8, 0.1, 0.2, false);
  expectColour(pick(s, {200, 205}), 0.8, 0.1, 0.2, false);  // within half the width + a tap's slack
  EXPECT_EQ(pick(s, {200, 230}), std::nullopt);
  EXPECT_EQ(pick(s, {200, 200})->strokeId, s.document().strokes[0].id);
}

TEST(StudioColourPick, where_strokes_cross_the_topmost_gives_its_colour_at_any_zoom) {
  Studio s;
  (void)s.resize(800, 600, 1);
  ASSERT_TRUE(s.setBrushColour(1, 0, 0, 1).ok());
  ASSERT_TRUE(test::drawLine(s, {100, 200}, {300, 200}).ok());
  ASSERT_TRUE(s.setBrushColour(0, 0, 1, 1).ok());
  ASSERT_TRUE(test::drawLine(s, {200, 100}, {200, 300}).ok());
  ASSERT_EQ(s.document().strokes.size(), 2u);
  expectColour(pick(s, {200, 200}), 0, 0, 1, false);
  expectColour(pick(s, {130, 200}), 1, 0, 0, false);
  // Zoomed in 4x about the origin: the crossing is at (800, 800) CSS px.
  ASSERT_TRUE(s.setView(0, 0, 4, 0).ok());
  expectColour(pick(s, {800, 800}), 0, 0, 1, false);
  expectColour(pick(s, {520, 800}), 1, 0, 0, false);
  EXPECT_EQ(pick(s, {760, 760}), std::nullopt) << "10 scene px off both lines is 40 CSS px at 4x";
}

TEST(StudioColourPick, inside_a_filled_closed_stroke_gives_the_fill_and_on_its_outline_the_line) {
  Studio s;
  (void)s.resize(800, 600, 1);
  ASSERT_TRUE(s.setBrushColour(0.1, 0.1, 0.1, 1).ok());
  ASSERT_TRUE(s.setFill(true, 0.9, 0.7, 0.2, 1).ok());
  ASSERT_TRUE(test::drawThrough(s, circle({400, 300}, 80)).ok());
  ASSERT_EQ(s.document().strokes.size(), 1u);
  ASSERT_TRUE(s.document().strokes[0].closed);
  expectColour(pick(s, {400, 300}), 0.9, 0.7, 0.2, true);
  expectColour(pick(s, {450, 300}), 0.9, 0.7, 0.2, true);
  expectColour(pick(s, {480, 300}), 0.1, 0.1, 0.1, false);
  EXPECT_EQ(pick(s, {500, 300}), std::nullopt);
}

TEST(StudioColourPick, a_hole_an_unfilled_closed_stroke_cuts_in_a_fill_shows_what_lies_under_it) {
  Studio s;
  (void)s.resize(800, 600, 1);
  ASSERT_TRUE(s.setBrushColour(0, 0.5, 0, 1).ok());
  ASSERT_TRUE(test::drawLine(s, {300, 300}, {500, 300}).ok());  // under everything
  ASSERT_TRUE(s.setBrushColour(0.1, 0.1, 0.1, 1).ok());
  ASSERT_TRUE(s.setFill(true, 0.9, 0.7, 0.2, 1).ok());
  ASSERT_TRUE(test::drawThrough(s, circle({400, 300}, 90)).ok());
  ASSERT_TRUE(s.setFill(false, 0, 0, 0, 1).ok());
  ASSERT_TRUE(s.setBrushColour(0.3, 0.3, 0.6, 1).ok());
  ASSERT_TRUE(test::drawThrough(s, circle({400, 300}, 30)).ok());
  ASSERT_EQ(s.document().strokes.size(), 3u);
  ASSERT_TRUE(s.document().strokes[2].closed);
  expectColour(pick(s, {400, 300}), 0, 0.5, 0, false, "through the hole, the line under the fill");
  EXPECT_EQ(pick(s, {400, 315}), std::nullopt) << "through the hole, the paper";
  expectColour(pick(s, {430, 300}), 0.3, 0.3, 0.6, false, "the hole's own line");
  expectColour(pick(s, {400, 250}), 0.9, 0.7, 0.2, true, "the fill around the hole");
  expectColour(pick(s, {460, 300}), 0.9, 0.7, 0.2, true, "the fill covers the line under it");
}

TEST(StudioColourPick, a_curve_hidden_in_the_extreme_edited_is_skipped) {
  Studio s;
  test::makeTwoExtremes(s);  // the yaw-90 extreme is edited: lines at y 100 and 200..260, moved right by 40
  s.frame();
  const Stroke* top = s.shownStroke(0);
  ASSERT_NE(top, nullptr);
  const Vec2 on = sceneToCss(top->path.points[0], s.view());
  ASSERT_TRUE(pick(s, on).has_value());
  EXPECT_EQ(pick(s, on)->strokeId, top->id);
  ASSERT_TRUE(s.setCurveVisible(top->id, false).ok());
  EXPECT_EQ(pick(s, on), std::nullopt) << "drawn faint to be found, but not a colour of the drawing";
}

TEST(StudioColourPick, the_camera_view_gives_the_frames_colours_never_an_onion_skins) {
  Studio s;
  test::makeTwoExtremes(s);
  const std::string inst = s.addInstance("").value();
  ASSERT_TRUE(s.setKey(inst, "yaw", 0, 0, "linear", 0, 0, 0).ok());
  ASSERT_TRUE(s.setKey(inst, "yaw", 10, 90, "linear", 0, 0, 0).ok());
  ASSERT_TRUE(s.setFrameCount(11).ok());
  s.setCameraView(true);
  s.goToFrame(10);
  s.setOnion(5, 0, 0.5);
  s.frame();
  const std::size_t n = s.shownStrokeCount();
  ASSERT_EQ(n, 2u * 6);
  const float frameAlpha = s.shownStroke(n - 1)->style.color.a;
  const Vec2 onFrame = sceneToCss(s.shownStroke(n - 1)->path.points[0], s.view());
  ASSERT_TRUE(pick(s, onFrame).has_value());
  EXPECT_FLOAT_EQ(float(pick(s, onFrame)->a), frameAlpha);
  int missed = 0;
  for (std::size_t i = 0; i + 2 < n; ++i) {
    ASSERT_LT(s.shownStroke(i)->style.color.a, frameAlpha);
    const auto c = pick(s, sceneToCss(s.shownStroke(i)->path.points[0], s.view()));
    if (!c) ++missed;
    else EXPECT_FLOAT_EQ(float(c->a), frameAlpha) << "onion stroke " << i << " gave its faint colour";
  }
  EXPECT_GT(missed, 0) << "an onion skin away from the frame's strokes is empty paper to the eyedropper";
}

}  // namespace ink
