#pragma once
// Checks several studio areas make of what the page hands them, and their words.
#include <cmath>

namespace ink {

/// Where the paper shows an in-between or the camera's picture, nothing can be edited.
inline constexpr const char* kNoDrawingHere =
    "there is no drawing to edit here: pick an extreme (Pose) or leave the camera view";

/// A whole number below `limit` in size (counts, frame rates, lattice cells).
inline bool wholeNumber(double v, double limit = 1e9) {
  return std::isfinite(v) && v == std::floor(v) && std::abs(v) < limit;
}

}  // namespace ink
