#pragma once
// Onion skin: neighbouring frames drawn faintly behind the current one, tinted so the animator
// tells the past (before) from the future (after) at a glance.
#include <vector>

#include "core/stroke/stroke.hpp"

namespace ink {

struct OnionSkin {
  int before = 2, after = 2;  // how many frames each way
  int step = 1;               // every step-th frame (2 on twos)
  float opacity = 0.35f;      // of the nearest onion frame; farther ones fade linearly
  Rgba beforeTint{0.85f, 0.2f, 0.2f, 1};  // red for the past
  Rgba afterTint{0.2f, 0.6f, 0.25f, 1};   // green for the future
  float tintAmount = 0.8f;    // 0 keeps the drawing's colours, 1 replaces them by the tint
};

/// The onion frames around `frame`, ascending, without `frame` itself: frame - before·step ..
/// frame + after·step in steps of `step` (a step below 1 counts as 1). Frames before 0 are
/// left out; callers drop those past the end of their timeline.
std::vector<double> onionFrames(double frame, int before, int after, int step = 1);

/// Opacity of the onion frame `distance` steps away (1 = nearest) out of `count` on that side:
/// `opacity` for the nearest, fading linearly to opacity / count for the farthest.
float onionOpacity(const OnionSkin& skin, int distance, int count);

/// Tints a drawing for an onion frame: colours (stroke and fill) move towards `tint` by
/// `amount` (0..1), opacities are multiplied by `opacity`.
void tintDrawing(std::vector<Stroke>& drawing, Rgba tint, float amount, float opacity);

}  // namespace ink
