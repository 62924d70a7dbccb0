// SVG of one frame: what the paper shows as vector paths, at the camera's output size.
#include <gtest/gtest.h>

#include <regex>

#include "core/brush/dab.hpp"
#include "core/export/svg_writer.hpp"
#include "native_tests/export/export_fixtures.hpp"
#include "native_tests/render/render_fixtures.hpp"

namespace ink {
namespace {

// A 1080 x 1080 output frames picture x 280 .. 1000 at 1.5 output px per picture px.
constexpr CameraOutput kSquare{1080, 1080, OutputBackground::Paper, true};

Stroke brushLine(BrushKind kind, float softness = 0) {
  Stroke s = test::strokeOf(test::linePath({400, 300}, {700, 300}, 12, 12), {0.2f, 0.4f, 0.6f, 0.5f});
  s.style.brush.kind = kind;
  s.style.brush.softness = softness;
  s.style.brush.spacing = 0.5f;
  return s;
}

}  // namespace

TEST(SvgWriter, is_a_document_of_the_output_size) {
  const std::string svg = frameSvg(test::viewOf({}), {1920, 1080});
  ASSERT_EQ(test::elements(svg, "svg").size(), 1u);
  const std::string root = test::elements(svg, "svg")[0];
  EXPECT_EQ(test::attribute(root, "width"), "1920");
  EXPECT_EQ(test::attribute(root, "height"), "1080");
  EXPECT_EQ(test::attribute(root, "viewBox"), "0 0 1920 1080");
  EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
}

TEST(SvgWriter, a_filled_closed_square_is_an_evenodd_path_of_its_bounds_and_colour_then_its_outline) {
  std::vector<Stroke> strokes{test::filledSquare({300, 100}, 200, {0.2f, 0.4f, 0.6f, 0.5f})};
  strokes[0].style.color = {1, 0, 0, 1};
  const std::string svg = frameSvg(test::viewOf(strokes), kSquare);
  const std::vector<std::string> paths = test::elements(svg, "path");
  ASSERT_EQ(paths.size(), 2u) << svg;
  // The fill: the centre line, picture (300, 100) .. (500, 300) at output ((300 - 280) x 1.5, 150) ..
  const std::string& fill = paths[0];
  EXPECT_EQ(test::attribute(fill, "fill-rule"), "evenodd");
  EXPECT_EQ(test::attribute(fill, "fill"), "#336699");
  EXPECT_EQ(test::attribute(fill, "fill-opacity"), "0.5");
  const Box f = test::boundsOf(test::pathPoints(test::attribute(fill, "d")));
  EXPECT_NEAR(f.min.x, 30, 0.006);
  EXPECT_NEAR(f.min.y, 150, 0.006);
  EXPECT_NEAR(f.max.x, 330, 0.006);
  EXPECT_NEAR(f.max.y, 450, 0.006);
  // The line over it: 2 picture px wide = 3 output px, so 1.5 beyond the centre line each way.
  const std::string& line = paths[1];
  EXPECT_EQ(test::attribute(line, "fill"), "#ff0000");
  EXPECT_EQ(test::attribute(line, "fill-rule"), "") << "outlines fill nonzero";
  EXPECT_EQ(test::attribute(line, "fill-opacity"), "") << "opaque: no attribute";
  const Box l = test::boundsOf(test::pathPoints(test::attribute(line, "d")));
  EXPECT_NEAR(l.min.x, 28.5, 0.006);
  EXPECT_NEAR(l.max.x, 331.5, 0.006);
  EXPECT_NEAR(l.min.y, 148.5, 0.006);
  EXPECT_NEAR(l.max.y, 451.5, 0.006);
}

TEST(SvgWriter, a_stroke_of_width_w_has_an_outline_w_times_the_scale_wide) {
  std::vector<Stroke> strokes{test::strokeOf(test::linePath({100, 300}, {500, 300}, 8, 8))};
  for (const CameraOutput& o : {CameraOutput{1280, 720}, CameraOutput{1920, 1080}}) {
    const double k = outputScale(o);
    const std::vector<std::string> paths = test::elements(frameSvg(test::viewOf(strokes), o), "path");
    ASSERT_EQ(paths.size(), 1u);
    const Box b = test::boundsOf(test::pathPoints(test::attribute(paths[0], "d")));
    EXPECT_NEAR(b.max.y - b.min.y, 8 * k, 0.011) << o.width;
    EXPECT_NEAR(b.min.y, (300 - 4) * k, 0.006);
    EXPECT_NEAR(b.max.x - b.min.x, (400 + 8) * k, 0.011) << "round caps";
  }
}

TEST(SvgWriter, the_paper_is_a_rect_unless_the_background_is_transparent) {
  DrawingView v = test::viewOf({});
  v.paper = {1, 0.9f, 0.8f, 1};
  const std::vector<std::string> rects = test::elements(frameSvg(v, kSquare), "rect");
  ASSERT_EQ(rects.size(), 1u);
  EXPECT_EQ(test::attribute(rects[0], "fill"), "#ffe6cc");
  EXPECT_EQ(test::attribute(rects[0], "width"), "1080");
  CameraOutput clear = kSquare;
  clear.background = OutputBackground::Transparent;
  EXPECT_TRUE(test::elements(frameSvg(v, clear), "rect").empty());
}

TEST(SvgWriter, hidden_strokes_are_left_out) {
  std::vector<Stroke> strokes{test::strokeOf(test::linePath({100, 100}, {200, 100}, 4, 4), {1, 0, 0, 1}),
                              test::strokeOf(test::linePath({100, 200}, {200, 200}, 4, 4), {0, 0, 1, 1})};
  strokes[0].visible = false;
  DrawingView v = test::viewOf(strokes);
  v.hiddenOpacity = 0.3f;  // the editor's hint for hidden curves is not the picture
  const std::vector<std::string> paths = test::elements(frameSvg(v, {1280, 720}), "path");
  ASSERT_EQ(paths.size(), 1u);
  EXPECT_EQ(test::attribute(paths[0], "fill"), "#0000ff");
}

TEST(SvgWriter, an_unfilled_closed_stroke_inside_a_fill_cuts_a_hole_and_a_filled_one_does_not) {
  std::vector<Stroke> strokes{test::filledSquare({100, 100}, 300, {0, 1, 0, 1}),
                              test::strokeOf(test::polygonPath({{200, 200}, {300, 200}, {300, 300}, {200, 300}}, 2))};
  strokes[1].closed = true;
  auto fillPath = [](const std::string& svg) { return test::elements(svg, "path").at(0); };
  const std::string d = test::attribute(fillPath(frameSvg(test::viewOf(strokes), {1280, 720})), "d");
  EXPECT_EQ(std::count(d.begin(), d.end(), 'M'), 2) << "the square and its hole, one even-odd path";
  strokes[1].style.fill = Rgba{0, 0, 1, 1};
  const std::string d2 = test::attribute(fillPath(frameSvg(test::viewOf(strokes), {1280, 720})), "d");
  EXPECT_EQ(std::count(d2.begin(), d2.end(), 'M'), 1);
}

TEST(SvgWriter, path_opacity_multiplies_the_colours_alpha) {
  std::vector<Stroke> strokes{test::strokeOf(test::linePath({100, 100}, {300, 100}, 4, 4, 0.5f, 0.5f), {0, 0, 0, 0.8f})};
  const std::vector<std::string> paths = test::elements(frameSvg(test::viewOf(strokes), {1280, 720}), "path");
  ASSERT_EQ(paths.size(), 1u);
  EXPECT_EQ(test::attribute(paths[0], "fill-opacity"), "0.4");
}

TEST(SvgWriter, a_paint_brush_stroke_is_its_dabs_as_circles_under_its_opacity) {
  std::vector<Stroke> strokes{brushLine(BrushKind::Paint)};
  std::vector<Dab> dabs;
  appendDabs(strokes[0], dabs);
  ASSERT_GT(dabs.size(), 10u);
  const std::string svg = frameSvg(test::viewOf(strokes), kSquare);
  EXPECT_TRUE(test::elements(svg, "path").empty()) << "a brush stroke has no outline";
  const std::vector<std::string> circles = test::elements(svg, "circle");
  ASSERT_EQ(circles.size(), dabs.size());
  const Vec2 first = test::outputPx(kSquare, {dabs[0].x, dabs[0].y});
  EXPECT_NEAR(test::number(circles[0], "cx"), first.x, 0.006);
  EXPECT_NEAR(test::number(circles[0], "cy"), first.y, 0.006);
  EXPECT_NEAR(test::number(circles[0], "r"), dabs[0].radius * 1.5, 0.006);
  const std::vector<std::string> groups = test::elements(svg, "g");
  ASSERT_EQ(groups.size(), 1u);
  EXPECT_EQ(test::attribute(groups[0], "fill"), "#336699");
  EXPECT_EQ(test::attribute(groups[0], "opacity"), "0.5") << "paint covers at most its opacity";
}

TEST(SvgWriter, air_dabs_carry_their_own_opacity_and_soft_tips_a_gradient) {
  std::vector<Stroke> strokes{brushLine(BrushKind::Air, 0.5f)};
  const std::string svg = frameSvg(test::viewOf(strokes), kSquare);
  const std::vector<std::string> circles = test::elements(svg, "circle");
  ASSERT_FALSE(circles.empty());
  EXPECT_EQ(test::attribute(circles[1], "fill-opacity"), "0.5");
  const std::vector<std::string> gradients = test::elements(svg, "radialGradient");
  ASSERT_EQ(gradients.size(), 1u);
  EXPECT_EQ(test::attribute(test::elements(svg, "g").at(0), "fill"), "url(#s0)");
  const std::vector<std::string> stops = test::elements(svg, "stop");
  ASSERT_EQ(stops.size(), 5u);
  EXPECT_EQ(test::attribute(stops[0], "offset"), "0.5") << "fully covered to half the radius";
  EXPECT_EQ(test::attribute(stops[0], "stop-opacity"), "1");
  EXPECT_EQ(test::attribute(stops[4], "stop-opacity"), "0");
}

TEST(SvgWriter, numbers_are_fixed_and_the_same_frame_gives_the_same_bytes) {
  std::vector<Stroke> strokes{test::strokeOf(test::curvePath({100, 200}, 5.5f)), test::filledSquare({400, 100}, 123.456, {1, 0, 0, 1}),
                              brushLine(BrushKind::Air, 0.3f)};
  const std::string a = frameSvg(test::viewOf(strokes), {1920, 1080});
  const std::string b = frameSvg(test::viewOf(strokes), {1920, 1080});
  EXPECT_EQ(a, b);
  EXPECT_FALSE(std::regex_search(a, std::regex("[0-9]\\.[0-9]{5,}"))) << "at most 4 decimals anywhere";
  for (const std::string& p : test::elements(a, "path"))
    EXPECT_FALSE(std::regex_search(test::attribute(p, "d"), std::regex("\\.[0-9]{3}|\\.[0-9]*0[ LZ]|-0[ LZ]")))
        << "coordinates: 2 decimals, no trailing zeros, no -0";
}

}  // namespace ink
