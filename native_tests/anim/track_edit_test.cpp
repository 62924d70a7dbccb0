#include "core/anim/track_edit.hpp"

#include <gtest/gtest.h>

namespace ink {

namespace {

Key key(double frame, double value) {
  Key k;
  k.frame = frame;
  k.value = value;
  return k;
}

std::vector<double> framesOf(const Track& t) {
  std::vector<double> f;
  for (const Key& k : t.keys) f.push_back(k.frame);
  return f;
}

}  // namespace

TEST(TrackEdit, set_key_inserts_in_frame_order_and_replaces_at_the_same_frame) {
  Track t;
  setKey(t, key(10, 1));
  setKey(t, key(0, 2));
  EXPECT_EQ(setKey(t, key(5, 3)), 1u);
  EXPECT_EQ(framesOf(t), (std::vector<double>{0, 5, 10}));
  EXPECT_EQ(setKey(t, key(5, 9)), 1u);
  ASSERT_EQ(t.keys.size(), 3u);
  EXPECT_EQ(t.keys[1].value, 9);
}

TEST(TrackEdit, remove_key_needs_a_key_at_that_frame) {
  Track t;
  setKey(t, key(0, 1));
  setKey(t, key(4, 2));
  EXPECT_FALSE(removeKey(t, 3));
  EXPECT_TRUE(removeKey(t, 4));
  EXPECT_EQ(framesOf(t), (std::vector<double>{0}));
}

TEST(TrackEdit, moving_a_key_past_its_neighbours_re_sorts_and_retimes_the_motion) {
  Track t;
  setKey(t, key(0, 0));
  setKey(t, key(10, 100));
  setKey(t, key(20, 0));
  EXPECT_DOUBLE_EQ(t.valueAt(5), 50);
  ASSERT_TRUE(moveKey(t, 10, 30));
  EXPECT_EQ(framesOf(t), (std::vector<double>{0, 20, 30}));
  EXPECT_EQ(t.keys[2].value, 100);
  EXPECT_DOUBLE_EQ(t.valueAt(5), 0);
  EXPECT_DOUBLE_EQ(t.valueAt(25), 50);
}

TEST(TrackEdit, a_key_cannot_move_onto_another_key) {
  Track t;
  setKey(t, key(0, 0));
  setKey(t, key(10, 1));
  const Track before = t;
  EXPECT_FALSE(moveKey(t, 10, 0));
  EXPECT_FALSE(moveKey(t, 7, 3));
  EXPECT_EQ(t, before);
  EXPECT_TRUE(moveKey(t, 10, 2.5));
  EXPECT_EQ(framesOf(t), (std::vector<double>{0, 2.5}));
}

TEST(TrackEdit, keys_in_range_includes_both_ends) {
  Track t;
  for (double f : {0.0, 4.0, 8.0, 12.0}) setKey(t, key(f, f));
  EXPECT_EQ(keysInRange(t, 4, 8), (std::vector<std::size_t>{1, 2}));
  EXPECT_EQ(keysInRange(t, 4.5, 7), (std::vector<std::size_t>{}));
  EXPECT_EQ(keysInRange(t, -10, 100).size(), 4u);
}

}  // namespace ink
