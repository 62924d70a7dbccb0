#include "core/studio/brush_settings.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ink {

TEST(BrushSettings, a_refusal_names_the_range_it_checks) {
  Brush b;
  EXPECT_EQ(setBrushStyle(b, {"paint", 0, 20, 20, 0, ""}, {}).error(), "spacing is between 0.005 and 10 of the diameter");
  EXPECT_EQ(setBrushStyle(b, {"paint", 2, 0.25, 20, 0, ""}, {}).error(), "softness is between 0 and 1");
  EXPECT_EQ(setBrushStyle(b, {"air", 0, 0.25, 2000, 0, ""}, {}).error(),
            "flow rate is between 0 and 1000 dabs per second");
  EXPECT_EQ(setBrushStyle(b, {"paint", 0, 0.25, 20, -1, ""}, {}).error(), "jitter is between 0 and 1 of the radius");
  EXPECT_EQ(checkRange(NAN, kSpacingRange.lo, kSpacingRange.hi, "spacing").error(), "spacing is between 0.005 and 10");
}

TEST(BrushSettings, the_ends_of_each_range_are_accepted_and_applied) {
  Brush b;
  ASSERT_TRUE(setBrushStyle(b, {"air", 1, kSpacingRange.lo, kFlowRateRange.hi, 1, ""}, {}).ok());
  EXPECT_EQ(b.style.brush.kind, BrushKind::Air);
  EXPECT_FLOAT_EQ(b.style.brush.spacing, float(kSpacingRange.lo));
  EXPECT_EQ(brushStyleOf(b).kind, "air");
  ASSERT_TRUE(setWidthRange(b, 0, 10000).ok());
  ASSERT_TRUE(setPressure(b, false, 0.1).ok());
  EXPECT_FALSE(b.style.pressure.enabled);
  ASSERT_TRUE(setTolerance(b, 0.001).ok());
  ASSERT_TRUE(setBrushOpacity(b, 0).ok());
  EXPECT_EQ(b.style.color.a, 0);
}

TEST(BrushSettings, a_refused_setting_leaves_the_brush_as_it_was) {
  Brush b;
  const Brush before = b;
  EXPECT_FALSE(setWidthRange(b, 3, NAN).ok());
  EXPECT_FALSE(setWidthRange(b, 0, 0).ok());
  EXPECT_FALSE(setFill(b, true, Rgba{1, 1, 2, 1}).ok());
  EXPECT_FALSE(setPressureOpacity(b, true, -0.1).ok());
  EXPECT_FALSE(setBrushStyle(b, {"paint", 0, 0.25, 20, 0, "t1"}, {}).ok());
  EXPECT_EQ(b.style, before.style);
  EXPECT_EQ(b.fit, before.fit);
  EXPECT_EQ(b.fillClosed, before.fillClosed);
}

TEST(BrushSettings, a_tip_of_the_project_can_be_chosen) {
  Brush b;
  BrushTip tip;
  tip.id = "t3";
  const BrushTip tips[] = {tip};
  ASSERT_TRUE(setBrushStyle(b, {"paint", 0.5, 0.25, 20, 0, "t3"}, tips).ok());
  EXPECT_EQ(b.style.brush.tipId, "t3");
}

TEST(RenderQualityNames, name_the_three_levels_and_refuse_others) {
  EXPECT_EQ(renderQualityNamed("high").value().maskScale, 1.0f);
  EXPECT_EQ(renderQualityNamed("balanced").value().maskScale, 0.5f);
  EXPECT_FALSE(renderQualityNamed("fast").value().smoothTips);
  EXPECT_FALSE(renderQualityNamed("best").ok());
}

}  // namespace ink
