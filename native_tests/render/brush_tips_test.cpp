// Textured tips as the GPU samples them: coverage images, made once per tip revision.
#include <gtest/gtest.h>

#include "core/render/brush_tips.hpp"
#include "core/render/frame_builder.hpp"
#include "native_tests/render/render_fixtures.hpp"
#include "native_tests/support/drawing_of.hpp"

namespace ink {
namespace {

BrushTip tipOf(std::string id, std::vector<std::uint8_t> rgba, int w, int h, std::string png = "png-bytes") {
  BrushTip t;
  t.id = std::move(id);
  t.png = std::move(png);
  t.width = w;
  t.height = h;
  t.rgba = std::move(rgba);
  return t;
}

TEST(BrushTips, a_tip_with_transparency_paints_through_its_alpha) {
  BrushTip t = tipOf("t1", {255, 255, 255, 0, 0, 0, 0, 128, 10, 20, 30, 255}, 3, 1);
  EXPECT_EQ(tipCoverage(t), (std::vector<std::uint8_t>{0, 128, 255}));
}

TEST(BrushTips, an_opaque_tip_paints_with_its_darkness) {
  BrushTip t = tipOf("t1", {255, 255, 255, 255, 0, 0, 0, 255, 128, 128, 128, 255}, 3, 1);
  EXPECT_EQ(tipCoverage(t), (std::vector<std::uint8_t>{0, 255, 127}));
}

TEST(BrushTips, a_tip_without_pixels_has_no_coverage) {
  EXPECT_TRUE(tipCoverage(tipOf("t1", {1, 2, 3}, 2, 2)).empty());
}

TEST(BrushTips, tips_are_made_again_only_when_they_change) {
  std::vector<BrushTip> tips = {tipOf("t1", std::vector<std::uint8_t>(16, 255), 2, 2),
                                tipOf("t2", std::vector<std::uint8_t>(16, 0), 2, 2)};
  TipImages images;
  std::vector<TipImage> out;
  EXPECT_TRUE(images.update(tips, out));
  ASSERT_EQ(out.size(), 2u);
  const std::uint64_t first = out[0].generation, second = out[1].generation;
  EXPECT_FALSE(images.update(tips, out));
  tips[1] = tipOf("t2", std::vector<std::uint8_t>(16, 9), 2, 2, "other-png");
  EXPECT_TRUE(images.update(tips, out));
  EXPECT_EQ(out[0].generation, first);
  EXPECT_NE(out[1].generation, second);
  EXPECT_EQ(images.indexOf("t2"), 1);
  EXPECT_EQ(images.indexOf(""), -1);
  EXPECT_EQ(images.indexOf("t9"), -1);
}

TEST(BrushTips, a_brush_stroke_refers_to_its_tip_in_the_frame) {
  Document d;
  d.tips.push_back(tipOf("t4", std::vector<std::uint8_t>(4 * 4 * 4, 255), 4, 4));
  Stroke s = test::strokeOf(test::linePath({0, 0}, {50, 0}, 8, 8));
  s.style.brush.kind = BrushKind::Paint;
  s.style.brush.tipId = "t4";
  d.strokes.push_back(s);
  s.style.brush.tipId = "";
  d.strokes.push_back(s);
  FrameBuilder fb;
  const RenderFrame& f = fb.build(drawingOf(d, 1), nullptr, Overlay{}, View{});
  ASSERT_EQ(f.tips.size(), 1u);
  EXPECT_EQ(f.tips[0].width, 4);
  ASSERT_EQ(f.brushes.size(), 2u);
  EXPECT_EQ(f.brushes[0].tip, 0);
  EXPECT_EQ(f.brushes[1].tip, -1);
}

}  // namespace
}  // namespace ink
