#include "core/studio/playhead.hpp"

#include <algorithm>
#include <cmath>

namespace ink {

PlaybackFrame playbackFrameAt(double elapsedMs, double startFrame, int fps, int frameCount, bool loop) {
  const double last = std::max(0, frameCount - 1);
  const double advanced = std::floor(std::max(0.0, elapsedMs) * fps / 1000.0 + 1e-9);
  const double f = startFrame + advanced;
  if (!loop) return f >= last ? PlaybackFrame{last, true} : PlaybackFrame{f, false};
  const double n = std::max(1, frameCount);
  return {std::fmod(std::fmod(f, n) + n, n), false};
}

void Playhead::goTo(double frame, const Timeline& timeline) {
  if (!std::isfinite(frame)) return;
  const double last = std::max(0, timeline.frameCount - 1);
  frame_ = std::fmin(last, std::fmax(0.0, frame));
}

void Playhead::play(double nowMs, const Timeline& timeline) {
  if (playing_) return;
  startFrame_ = frame_ >= timeline.frameCount - 1 && !loop_ ? 0 : frame_;
  startedMs_ = std::isfinite(nowMs) ? nowMs : 0;
  playing_ = true;
  cameraView_ = true;
}

bool Playhead::tick(double nowMs, const Timeline& timeline) {
  if (!playing_ || !std::isfinite(nowMs)) return false;
  const PlaybackFrame p = playbackFrameAt(nowMs - startedMs_, startFrame_, timeline.fps, timeline.frameCount, loop_);
  if (p.ended) playing_ = false;
  if (p.frame == frame_) return false;
  frame_ = p.frame;
  return true;
}

void Playhead::setOnion(int before, int after, double opacity) {
  onion_.before = std::clamp(before, 0, OnionSettings::kMaxFrames);
  onion_.after = std::clamp(after, 0, OnionSettings::kMaxFrames);
  onion_.opacity = std::isfinite(opacity) ? std::fmin(1.0, std::fmax(0.0, opacity)) : OnionSettings{}.opacity;
}

void Playhead::reset() {
  frame_ = 0;
  cameraView_ = false;
  playing_ = false;
}

}  // namespace ink
