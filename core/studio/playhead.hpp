#pragma once
// The playhead: the frame the timeline stands on, whether the paper shows the animation there
// through the camera (camera view), real-time playback at the project's frame rate, and the
// onion skins drawn around the frame. Playback is arithmetic on the page's clock (ms), so tests
// drive it with made-up times.
#include "core/anim/timeline.hpp"
#include "core/base/fields.hpp"

namespace ink {

/// Onion skins as the timeline sets them: frames each way (0 = off) and the nearest one's opacity.
struct OnionSettings {
  int before = 0, after = 0;
  double opacity = 0.35;
  static constexpr int kMaxFrames = 10;
  static constexpr auto fields() {
    return std::tuple{field("before", &OnionSettings::before), field("after", &OnionSettings::after),
                      field("opacity", &OnionSettings::opacity)};
  }
  bool operator==(const OnionSettings&) const = default;
};

/// The frame shown `elapsedMs` after playback started at `startFrame` on a timeline of
/// `frameCount` frames at `fps`: without loop it stops on the last frame (ended), with loop it
/// wraps to frame 0.
struct PlaybackFrame {
  double frame = 0;
  bool ended = false;
};
PlaybackFrame playbackFrameAt(double elapsedMs, double startFrame, int fps, int frameCount, bool loop);

class Playhead {
 public:
  double frame() const { return frame_; }
  /// Moves to `frame`, kept within the timeline (0 .. frameCount - 1); NaN is ignored.
  void goTo(double frame, const Timeline& timeline);
  /// Keeps the frame within a timeline that got shorter.
  void fit(const Timeline& timeline) { goTo(frame_, timeline); }

  bool cameraView() const { return cameraView_; }
  void setCameraView(bool on) { cameraView_ = on; }

  /// Starts playing from the current frame at `nowMs` (a stopped-at-the-end animation
  /// without loop starts again from 0); shows the camera view.
  void play(double nowMs, const Timeline& timeline);
  void pause() { playing_ = false; }
  void setLoop(bool on) { loop_ = on; }
  bool playing() const { return playing_; }
  bool looping() const { return loop_; }
  /// The frame playback shows at `nowMs`; stops by itself at the end without loop. Whether the
  /// frame moved.
  bool tick(double nowMs, const Timeline& timeline);

  const OnionSettings& onion() const { return onion_; }
  /// Counts are clamped to 0..kMaxFrames, the opacity to 0..1 (NaN keeps the default).
  void setOnion(int before, int after, double opacity);

  /// Back to frame 0, out of the camera view, stopped (New, Open); onion and loop stay.
  void reset();

 private:
  double frame_ = 0;
  bool cameraView_ = false;
  bool playing_ = false, loop_ = true;
  double startedMs_ = 0, startFrame_ = 0;
  OnionSettings onion_;
};

}  // namespace ink
