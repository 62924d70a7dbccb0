// Paint on approximate 3D objects in the exported files: SVG and Lottie go through the same
// dabs as the paper (appendDabs), so a stroke with no path and placed dabs exports them.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/export/lottie_writer.hpp"
#include "core/export/svg_writer.hpp"
#include "native_tests/export/export_fixtures.hpp"

namespace ink {
namespace {

constexpr CameraOutput kOutput{1080, 1080, OutputBackground::Paper, true};

Stroke placedPaint(BrushKind kind) {
  Stroke s;
  s.id = "paint-1";
  s.style.brush.kind = kind;
  s.style.color = {0.2f, 0.4f, 0.6f, 1};
  s.paintDabs = {{500, 400, 6, 1, 0}, {520, 410, 6, 0.5f, 0}, {540, 400, 6, 1, 0}};
  return s;
}

}  // namespace

TEST(PaintDabsExport, svg_draws_a_placed_dab_as_a_circle_each_with_its_opacity) {
  const std::vector<Stroke> strokes{placedPaint(BrushKind::Air)};
  const std::string svg = frameSvg(test::viewOf(strokes), kOutput);
  const std::vector<std::string> circles = test::elements(svg, "circle");
  ASSERT_EQ(circles.size(), 3u);
  const Vec2 second = test::outputPx(kOutput, {520, 410});
  EXPECT_NEAR(test::number(circles[1], "cx"), second.x, 0.006);
  EXPECT_NEAR(test::number(circles[1], "cy"), second.y, 0.006);
  EXPECT_NEAR(test::number(circles[1], "r"), 6 * 1.5, 0.006);
  EXPECT_EQ(test::attribute(circles[1], "fill-opacity"), "0.5") << "a particle half faded";
  EXPECT_TRUE(test::elements(svg, "path").empty()) << "no outline for a stroke without a path";
}

TEST(PaintDabsExport, lottie_draws_placed_paint_dabs_as_circles) {
  const std::vector<Stroke> strokes{placedPaint(BrushKind::Paint)};
  LottieWriter w;
  ASSERT_TRUE(w.begin({1280, 720}, {1, 1, 1, 1}, 12, 1).ok());
  ASSERT_TRUE(w.addFrame(test::viewOf(strokes)).ok());
  const nlohmann::json j = nlohmann::json::parse(w.finish().value());
  const nlohmann::json& dabs = j["layers"][0]["shapes"][0]["it"][0];
  EXPECT_EQ(dabs["nm"], "dabs");
  std::size_t circles = 0;
  for (const nlohmann::json& item : dabs["it"]) circles += item["ty"] == "el" ? 1 : 0;
  EXPECT_EQ(circles, 3u);
}

}  // namespace ink
