#pragma once
// Scene px -> clip space for a target of w x h device px showing `v`: device = (scene * zoom +
// pan) * dpr, clip = device / size * 2 - 1 (y flipped). One place, used by every pass.
#include "core/render/render_data.hpp"

namespace ink {

struct ClipTransform {
  float scale[2], offset[2];
  double devicePxPerScenePx;
};

inline ClipTransform clipTransform(const View& v, int w, int h) {
  const double dpr = v.devicePixelRatio > 0 ? v.devicePixelRatio : 1.0;
  const double zoom = v.zoom > 0 ? v.zoom : 1.0;
  return {{float(2.0 * zoom * dpr / w), float(-2.0 * zoom * dpr / h)},
          {float(2.0 * v.panX * dpr / w - 1.0), float(1.0 - 2.0 * v.panY * dpr / h)},
          zoom * dpr};
}

}  // namespace ink
