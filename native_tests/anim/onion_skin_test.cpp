#include "core/anim/onion_skin.hpp"

#include <gtest/gtest.h>

namespace ink {

TEST(OnionSkin, frames_around_the_current_one_ascending_without_it) {
  EXPECT_EQ(onionFrames(10, 2, 1), (std::vector<double>{8, 9, 11}));
  EXPECT_EQ(onionFrames(10, 2, 2, 2), (std::vector<double>{6, 8, 12, 14}));
  EXPECT_EQ(onionFrames(10, 0, 0), (std::vector<double>{}));
}

TEST(OnionSkin, frames_before_the_start_are_left_out) {
  EXPECT_EQ(onionFrames(1, 3, 1), (std::vector<double>{0, 2}));
  EXPECT_EQ(onionFrames(1, 3, 0, 0), (std::vector<double>{0}));  // step 0 counts as 1
}

TEST(OnionSkin, farther_frames_are_fainter) {
  OnionSkin skin;
  skin.opacity = 0.6f;
  EXPECT_FLOAT_EQ(onionOpacity(skin, 1, 3), 0.6f);
  EXPECT_FLOAT_EQ(onionOpacity(skin, 3, 3), 0.2f);
  EXPECT_GT(onionOpacity(skin, 2, 3), onionOpacity(skin, 3, 3));
  EXPECT_EQ(onionOpacity(skin, 4, 3), 0);
}

TEST(OnionSkin, tint_moves_colours_towards_the_tint_and_scales_opacity) {
  Stroke s;
  s.style.color = {0, 0, 0, 1};
  s.style.fill = Rgba{1, 1, 1, 0.5f};
  std::vector<Stroke> d = {s};
  tintDrawing(d, {1, 0, 0, 1}, 0.5f, 0.4f);
  EXPECT_FLOAT_EQ(d[0].style.color.r, 0.5f);
  EXPECT_FLOAT_EQ(d[0].style.color.g, 0);
  EXPECT_FLOAT_EQ(d[0].style.color.a, 0.4f);
  EXPECT_FLOAT_EQ(d[0].style.fill->r, 1);
  EXPECT_FLOAT_EQ(d[0].style.fill->g, 0.5f);
  EXPECT_FLOAT_EQ(d[0].style.fill->a, 0.2f);
}

}  // namespace ink

namespace ink {

TEST(OnionSkin, paint_on_objects_fades_by_its_dabs_opacity) {
  Stroke paint;
  paint.style.brush.kind = BrushKind::Paint;
  paint.paintDabs = {{0, 0, 2, 1, 0}, {5, 0, 2, 0.5f, 0}};
  std::vector<Stroke> d{paint};
  tintDrawing(d, {1, 0, 0, 1}, 0.5f, 0.4f);
  EXPECT_FLOAT_EQ(d[0].paintDabs[0].opacity, 0.4f);
  EXPECT_FLOAT_EQ(d[0].paintDabs[1].opacity, 0.2f);
  EXPECT_EQ(d[0].paintDabs[1].x, 5.0f) << "placed where the frame put it";
}

}  // namespace ink
