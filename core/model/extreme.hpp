#pragma once
// An extreme frame: the model drawn as it looks at one point of channel space.
#include <string>
#include <vector>

#include "core/stroke/stroke.hpp"

namespace ink {

struct Extreme {
  std::string id;
  std::vector<double> coords;  // one value per channel of the model, in the model's channel order
  /// Every curve of the model, exactly once (matched across extremes by Stroke::id, never by
  /// position), in this extreme's drawing order (back to front). A curve the animator does not
  /// want in this view has visible == false. The curves of a part need not be contiguous, but
  /// the sorting-order tools keep them so.
  std::vector<Stroke> curves;
  bool operator==(const Extreme&) const = default;
};

}  // namespace ink
