#pragma once
// Lottie (bodymovin JSON) of an animation, written frame by frame so a long export runs in
// slices with progress (docs/export.md).
#include <string>
#include <vector>

#include "core/anim/camera_output.hpp"
#include "core/base/result.hpp"
#include "core/render/drawing_view.hpp"

namespace ink {

/// Usage: begin(), then addFrame() for frames 0 .. frameCount-1 in order, then finish().
///
/// The file: "v", "fr" = fps, "ip" 0, "op" = frameCount, "w"/"h" the output size, no assets
/// (no precomps), and one shape layer per frame k shown from k to k+1. Strokes appear, vanish
/// and change their number of outline points from frame to frame, and Lottie interpolates a
/// path only between keyframes of equal vertex count: one layer a frame with static paths is the
/// simplest form every Lottie player draws exactly as written (hold keyframes would need a
/// layer per stroke with its points padded to one count). Each layer holds one group per
/// visible stroke (top-most first, as Lottie lists shapes): its line over its fill, each an
/// "sh" path per ring (polygons: zero tangents) and an "fl" fill (colour 0..1, opacity
/// 0..100, rule 1 nonzero for outlines, 2 even-odd for fills with holes); brush dabs as "el"
/// circles, a soft tip's with a radial gradient fill ("gf"), a textured tip's round (Lottie
/// has no image in a shape layer). The paper is a solid layer under them, unless the
/// background is transparent.
class LottieWriter {
 public:
  /// Starts a file; refused unless 1 <= fps <= 1000 and 1 <= frameCount <= kMaxFrameCount.
  Result<> begin(const CameraOutput& output, const Rgba& paper, int fps, int frameCount);
  /// Adds the next frame: `drawing` in picture px, back to front. Refused before begin() or
  /// after the last frame.
  Result<> addFrame(const DrawingView& drawing);
  /// The file, once every frame was added (refused before); the writer is empty again.
  Result<std::string> finish();
  /// Forgets a file under way.
  void cancel();

  bool begun() const { return begun_; }
  int framesAdded() const { return int(layers_.size()); }
  int frameCount() const { return frameCount_; }

 private:
  CameraOutput output_;
  Rgba paper_;
  int fps_ = 24, frameCount_ = 0;
  bool begun_ = false;
  std::vector<std::string> layers_;  // one per frame added, as JSON objects
};

}  // namespace ink
