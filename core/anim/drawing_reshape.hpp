#pragma once
// A change a higher level makes to an instance's drawing in the model's own px, before the
// drawing is placed on the screen: level 3 turns its group hierarchy so. Frame evaluation
// (level 1's placement, level 2's rigged parts) applies it to each drawing it writes without
// knowing what it is; no reshape at all (null) keeps the path that places as it blends.
#include <span>

#include "core/stroke/stroke.hpp"

namespace ink {

class DrawingReshape {
 public:
  virtual ~DrawingReshape() = default;
  /// Moves control points of `drawing` (model px, or a rigged part's bind space).
  virtual void apply(std::span<Stroke> drawing) const = 0;
};

}  // namespace ink
