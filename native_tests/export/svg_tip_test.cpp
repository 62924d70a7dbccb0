// A brush stroke with a textured tip: its dabs as copies of the tip's coverage, embedded once.
#include <gtest/gtest.h>

#include "core/brush/brush_tip.hpp"
#include "core/brush/dab.hpp"
#include "core/export/coverage_png.hpp"
#include "core/export/svg_writer.hpp"
#include "core/io/base64.hpp"
#include "core/render/brush_tips.hpp"
#include "native_tests/export/export_fixtures.hpp"
#include "native_tests/render/render_fixtures.hpp"

namespace ink {

namespace {

// A 4 x 2 tip whose coverage is a ramp.
BrushTip rampTip() {
  const std::vector<std::uint8_t> coverage{0, 40, 80, 120, 160, 200, 240, 255};
  return makeTip("t1", "ramp", coveragePng(4, 2, coverage, {0, 0, 0, 1})).value();
}

}  // namespace

TEST(CoveragePng, decodes_to_the_coverage_in_one_colour) {
  const std::vector<std::uint8_t> coverage{0, 40, 80, 120, 160, 200, 240, 255};
  const Result<BrushTip> tip = makeTip("t1", "ramp", coveragePng(4, 2, coverage, {1, 0.5f, 0, 1}));
  ASSERT_TRUE(tip.ok()) << tip.error();
  EXPECT_EQ(tip.value().width, 4);
  EXPECT_EQ(tip.value().height, 2);
  EXPECT_EQ(tipCoverage(tip.value()), coverage) << "a tip with transparency paints through its alpha";
  EXPECT_EQ(tip.value().rgba[0], 255);
  EXPECT_EQ(tip.value().rgba[1], 128);
  EXPECT_EQ(tip.value().rgba[2], 0);
}

TEST(CoveragePng, a_tip_larger_than_one_stored_block_survives) {
  std::vector<std::uint8_t> coverage(300 * 300);
  for (std::size_t k = 0; k < coverage.size(); ++k) coverage[k] = std::uint8_t(k * 7);
  const Result<BrushTip> tip = makeTip("t1", "big", coveragePng(300, 300, coverage, {0, 0, 0, 1}));
  ASSERT_TRUE(tip.ok()) << tip.error();
  EXPECT_EQ(tipCoverage(tip.value()), coverage);
}

TEST(SvgWriter, textured_dabs_use_the_tips_coverage_embedded_once_in_the_strokes_colour) {
  const std::vector<BrushTip> tips{rampTip()};
  Stroke s = test::strokeOf(test::linePath({400, 300}, {700, 300}, 12, 12), {1, 0, 0, 1});
  s.style.brush.kind = BrushKind::Paint;
  s.style.brush.spacing = 0.5f;
  s.style.brush.tipId = "t1";
  const std::vector<Stroke> strokes{s};
  std::vector<Dab> dabs;
  appendDabs(s, dabs);
  const std::string svg = frameSvg(test::viewOf(strokes, tips), {1280, 720});
  const std::vector<std::string> images = test::elements(svg, "image");
  ASSERT_EQ(images.size(), 1u);
  EXPECT_EQ(test::attribute(images[0], "width"), "4");
  EXPECT_EQ(test::attribute(images[0], "x"), "-2") << "centred on the dab";
  const std::string href = test::attribute(images[0], "href");
  const std::string prefix = "data:image/png;base64,";
  ASSERT_EQ(href.substr(0, prefix.size()), prefix);
  const Result<std::string> png = io::fromBase64(href.substr(prefix.size()));
  ASSERT_TRUE(png.ok()) << png.error();
  const Result<BrushTip> embedded = makeTip("x", "x", png.value());
  ASSERT_TRUE(embedded.ok()) << embedded.error();
  EXPECT_EQ(tipCoverage(embedded.value()), tipCoverage(tips[0]));
  EXPECT_EQ(embedded.value().rgba[0], 255) << "in the stroke's red, not the tip's black";
  const std::vector<std::string> uses = test::elements(svg, "use");
  ASSERT_EQ(uses.size(), dabs.size());
  EXPECT_NE(test::attribute(uses[0], "transform").find("scale(" ), std::string::npos);
  // The longer side (4 tip px) spans the diameter (12 px): scale 3.
  EXPECT_NE(test::attribute(uses[0], "transform").find("scale(3)"), std::string::npos) << uses[0];
  EXPECT_TRUE(test::elements(svg, "circle").empty());
}

TEST(SvgWriter, a_tip_the_drawing_lacks_paints_round) {
  Stroke s = test::strokeOf(test::linePath({400, 300}, {700, 300}, 12, 12));
  s.style.brush.kind = BrushKind::Air;
  s.style.brush.tipId = "t9";
  const std::vector<Stroke> strokes{s};
  const std::string svg = frameSvg(test::viewOf(strokes), {1280, 720});
  EXPECT_TRUE(test::elements(svg, "image").empty());
  EXPECT_FALSE(test::elements(svg, "circle").empty());
}

}  // namespace ink
