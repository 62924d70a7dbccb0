#pragma once
// Key frames: a value at a frame, and how the animation leaves it towards the next key.
namespace ink {

enum class KeyInterpolation {
  Hold,             // keeps this key's value until the next key
  Linear,
  EaseInOut,        // smooth start and stop (cubic ease)
  KochanekBartels,  // TCB spline through the neighbouring keys
};

struct Key {
  double frame = 0;  // frame number (may be fractional after retiming)
  double value = 0;  // in the unit of the animated property (degrees, scene px, channel units)
  KeyInterpolation interpolation = KeyInterpolation::Linear;
  double tension = 0, continuity = 0, bias = 0;  // -1..1, for KochanekBartels
  bool operator==(const Key&) const = default;
};

}  // namespace ink
