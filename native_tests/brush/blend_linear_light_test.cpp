#include <gtest/gtest.h>

#include <cmath>

#include "core/brush/colour_blend.hpp"

namespace ink {
namespace {

int byte(float c) { return int(std::lround(c * 255.0f)); }

TEST(BlendLinearLight, cyan_over_red_at_half_opacity_is_light_grey_not_muddy) {
  Rgba cyan{0, 1, 1, 1}, red{1, 0, 0, 1};
  Rgba mixed = compositeOver(cyan, 0.5f, red);
  EXPECT_NEAR(byte(mixed.r), 188, 1);
  EXPECT_NEAR(byte(mixed.g), 188, 1);
  EXPECT_NEAR(byte(mixed.b), 188, 1);
  EXPECT_EQ(mixed.a, 1.0f);
  // Plain alpha on the sRGB numbers would give 128: the linear-light result is well above it.
  EXPECT_GT(byte(mixed.r), 128 + 50);
}

TEST(BlendLinearLight, srgb_transfer_round_trips_every_8_bit_value) {
  for (int v = 0; v < 256; ++v) {
    float c = float(v) / 255.0f;
    EXPECT_EQ(byte(linearToSrgb(srgbToLinear(c))), v) << v;
  }
}

TEST(BlendLinearLight, srgb_transfer_matches_the_standard_at_known_points) {
  EXPECT_EQ(srgbToLinear(0.0f), 0.0f);
  EXPECT_NEAR(srgbToLinear(1.0f), 1.0f, 1e-6);
  EXPECT_NEAR(srgbToLinear(0.5f), 0.21404f, 1e-4);     // mid grey is ~21% of the light
  EXPECT_NEAR(srgbToLinear(0.04045f), 0.04045f / 12.92f, 1e-6);  // the linear toe
  EXPECT_NEAR(linearToSrgb(0.5f), 0.73536f, 1e-4);
  EXPECT_LT(srgbToLinear(0.3f), 0.3f);  // darker in light than in code values
}

TEST(BlendLinearLight, over_lays_an_opaque_colour_exactly_and_a_clear_one_not_at_all) {
  Rgba paint{0.2f, 0.6f, 0.9f, 1}, paper{0.95f, 0.9f, 0.8f, 1};
  Rgba full = compositeOver(paint, 1.0f, paper);
  EXPECT_NEAR(full.r, paint.r, 1e-5);
  EXPECT_NEAR(full.g, paint.g, 1e-5);
  EXPECT_NEAR(full.b, paint.b, 1e-5);
  Rgba none = compositeOver(paint, 0.0f, paper);
  EXPECT_NEAR(none.r, paper.r, 1e-5);
  EXPECT_NEAR(none.g, paper.g, 1e-5);
  EXPECT_NEAR(none.b, paper.b, 1e-5);
}

TEST(BlendLinearLight, colour_alpha_and_opacity_multiply) {
  Rgba red{1, 0, 0, 0.5f}, white{1, 1, 1, 1};
  Rgba a = compositeOver(red, 0.5f, white);
  Rgba b = compositeOver(Rgba{1, 0, 0, 1}, 0.25f, white);
  EXPECT_NEAR(a.g, b.g, 1e-6);
  EXPECT_NEAR(a.g, linearToSrgb(0.75f), 1e-5);
}

TEST(BlendLinearLight, over_is_associative_on_premultiplied_colours) {
  LinearPremul a = toLinearPremul({0.9f, 0.1f, 0.3f, 0.6f}), b = toLinearPremul({0.1f, 0.8f, 0.2f, 0.4f});
  LinearPremul c = toLinearPremul({0.3f, 0.3f, 0.9f, 0.7f});
  LinearPremul left = over(over(a, b), c), right = over(a, over(b, c));
  EXPECT_NEAR(left.r, right.r, 1e-6);
  EXPECT_NEAR(left.g, right.g, 1e-6);
  EXPECT_NEAR(left.b, right.b, 1e-6);
  EXPECT_NEAR(left.a, right.a, 1e-6);
}

TEST(BlendLinearLight, translucent_paint_over_clear_keeps_its_straight_colour) {
  Rgba paint{0.2f, 0.6f, 0.9f, 1};
  Rgba out = compositeOver(paint, 0.3f, Rgba{0, 0, 0, 0});
  EXPECT_NEAR(out.a, 0.3f, 1e-6);
  EXPECT_NEAR(out.r, paint.r, 1e-5);
  EXPECT_NEAR(out.b, paint.b, 1e-5);
  Rgba clear = toStraightSrgb({});
  EXPECT_EQ(clear.a, 0.0f);
}

TEST(BlendLinearLight, out_of_range_and_nan_channels_are_clamped_not_spread) {
  EXPECT_EQ(srgbToLinear(NAN), 0.0f);
  EXPECT_NEAR(srgbToLinear(2.0f), 1.0f, 1e-6);
  Rgba out = compositeOver(Rgba{NAN, 1, 1, 1}, NAN, Rgba{1, 0, 0, 1});
  EXPECT_TRUE(std::isfinite(out.r) && std::isfinite(out.g) && std::isfinite(out.b));
  EXPECT_NEAR(out.r, 1.0f, 1e-5);  // a NaN opacity lays nothing
}

}  // namespace
}  // namespace ink
