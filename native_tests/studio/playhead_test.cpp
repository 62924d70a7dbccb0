#include "core/studio/playhead.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ink {
namespace {

Timeline timelineOf(int fps, int frames) {
  Timeline t;
  t.fps = fps;
  t.frameCount = frames;
  return t;
}

}  // namespace

TEST(PlaybackFrameAt, advances_one_frame_per_frame_time) {
  EXPECT_EQ(playbackFrameAt(0, 3, 24, 48, false).frame, 3);
  EXPECT_EQ(playbackFrameAt(1000.0 / 24 - 0.01, 3, 24, 48, false).frame, 3);
  EXPECT_EQ(playbackFrameAt(1000.0 / 24, 3, 24, 48, false).frame, 4) << "exactly one frame time later";
  EXPECT_EQ(playbackFrameAt(1000, 0, 12, 48, false).frame, 12);
  EXPECT_EQ(playbackFrameAt(-50, 5, 24, 48, false).frame, 5) << "a clock going back holds the frame";
}

TEST(PlaybackFrameAt, stops_on_the_last_frame_or_wraps_with_loop) {
  PlaybackFrame end = playbackFrameAt(10000, 0, 24, 48, false);
  EXPECT_EQ(end.frame, 47);
  EXPECT_TRUE(end.ended);
  PlaybackFrame wrapped = playbackFrameAt(2000, 0, 24, 30, true);  // 48 frames in: 48 mod 30
  EXPECT_EQ(wrapped.frame, 18);
  EXPECT_FALSE(wrapped.ended);
}

TEST(Playhead, goes_to_frames_within_the_timeline_and_ignores_nan) {
  Playhead p;
  const Timeline t = timelineOf(24, 10);
  p.goTo(4.5, t);
  EXPECT_EQ(p.frame(), 4.5);
  p.goTo(99, t);
  EXPECT_EQ(p.frame(), 9);
  p.goTo(-3, t);
  EXPECT_EQ(p.frame(), 0);
  p.goTo(NAN, t);
  EXPECT_EQ(p.frame(), 0);
  p.goTo(9, t);
  p.fit(timelineOf(24, 5));
  EXPECT_EQ(p.frame(), 4);
}

TEST(Playhead, plays_from_the_frame_on_the_clock_given_and_shows_the_camera) {
  Playhead p;
  const Timeline t = timelineOf(10, 20);
  p.goTo(5, t);
  p.play(1000, t);
  EXPECT_TRUE(p.playing());
  EXPECT_TRUE(p.cameraView());
  EXPECT_FALSE(p.tick(1050, t)) << "half a frame: still frame 5";
  EXPECT_TRUE(p.tick(1300, t));
  EXPECT_EQ(p.frame(), 8);
  p.pause();
  EXPECT_FALSE(p.tick(5000, t));
  EXPECT_EQ(p.frame(), 8);
}

TEST(Playhead, without_loop_it_stops_at_the_end_and_starts_again_from_zero) {
  Playhead p;
  const Timeline t = timelineOf(10, 20);
  p.setLoop(false);
  p.goTo(15, t);
  p.play(0, t);
  p.tick(10000, t);
  EXPECT_EQ(p.frame(), 19);
  EXPECT_FALSE(p.playing());
  p.play(20000, t);
  p.tick(20100, t);
  EXPECT_EQ(p.frame(), 1) << "a play at the end starts from frame 0";
}

TEST(Playhead, onion_settings_are_clamped) {
  Playhead p;
  p.setOnion(-2, 40, 3);
  EXPECT_EQ(p.onion().before, 0);
  EXPECT_EQ(p.onion().after, OnionSettings::kMaxFrames);
  EXPECT_EQ(p.onion().opacity, 1);
  p.setOnion(2, 2, NAN);
  EXPECT_EQ(p.onion().opacity, OnionSettings{}.opacity);
}

}  // namespace ink
