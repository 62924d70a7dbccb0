// Kochanek-Bartels tangents stay numbers when the keys leave no spacing to scale by.
#include <gtest/gtest.h>

#include <cmath>

#include "core/anim/key_interpolation.hpp"

namespace ink {

namespace {
Key tcb(double frame, double value) {
  Key k;
  k.frame = frame;
  k.value = value;
  k.interpolation = KeyInterpolation::KochanekBartels;
  return k;
}
}  // namespace

TEST(KeyTangents, keys_on_one_frame_give_the_unscaled_tangent) {
  const std::vector<Key> keys{tcb(5, 0), tcb(5, 10), tcb(5, 30)};
  TcbTangents t = kochanekBartelsTangents(keys, 1);
  ASSERT_TRUE(std::isfinite(t.incoming) && std::isfinite(t.outgoing));
  EXPECT_DOUBLE_EQ(t.incoming, (10.0 + 20.0) / 2);  // tension, continuity, bias 0: the mean
  EXPECT_DOUBLE_EQ(t.outgoing, (10.0 + 20.0) / 2);
  EXPECT_TRUE(std::isfinite(interpolateSegment(keys, 0, 5)));
}

TEST(KeyTangents, keys_out_of_order_give_the_unscaled_tangent) {
  std::vector<Key> keys{tcb(8, 0), tcb(4, 10), tcb(2, 30)};
  keys[1].tension = 0.5;
  TcbTangents t = kochanekBartelsTangents(keys, 1);
  EXPECT_DOUBLE_EQ(t.incoming, 0.5 * (10.0 + 20.0) / 2);
  EXPECT_DOUBLE_EQ(t.outgoing, 0.5 * (10.0 + 20.0) / 2);
}

TEST(KeyTangents, uneven_spacing_still_rescales) {
  const std::vector<Key> keys{tcb(0, 0), tcb(1, 10), tcb(4, 40)};
  TcbTangents t = kochanekBartelsTangents(keys, 1);
  EXPECT_DOUBLE_EQ(t.incoming, 20.0 * 2 * 1 / 4);  // gaps of 1 and 3 frames
  EXPECT_DOUBLE_EQ(t.outgoing, 20.0 * 2 * 3 / 4);
}

}  // namespace ink
