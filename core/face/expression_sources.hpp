#pragma once
// What the expression generator works from, per emotion channel (dissertation 6.3.2): the
// viewpoint vp0 its versions are drawn at, the neutral there, the drawn versions (one per
// degree), and the neutral "hints" the animator made at other viewpoints (other yaw or pitch,
// the model-wide custom channels as at vp0). Generated versions never count as drawn.
#include <cstddef>
#include <string>
#include <vector>

#include "core/base/result.hpp"
#include "core/model/model.hpp"

namespace ink {

struct DrawnVersion {
  double degree = 0;        // 0 < degree <= 100
  std::size_t extreme = 0;  // index in Model::extremes
};

struct EmotionSources {
  std::size_t channel = 0;           // index in Model::channels: an emotion channel
  std::size_t neutral = 0;           // the neutral at vp0 (every emotion channel at 0)
  std::vector<DrawnVersion> drawn;   // at vp0, degrees ascending
  std::vector<std::size_t> hints;    // neutrals at the other viewpoints, in extreme order
};

/// Each emotion channel of the model, in channel order: its sources, or why nothing can be
/// generated for it ("smile: no hint at another viewpoint ..."). vp0 is where most of the
/// channel's versions are drawn beside a neutral (the one nearest the front on a tie).
std::vector<Result<EmotionSources>> emotionSources(const Model& m);

/// "Y 90°, X 0°": an extreme's viewpoint as messages name it.
std::string viewpointText(const Model& m, const Extreme& e);

}  // namespace ink
