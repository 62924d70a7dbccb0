#include "core/stroke/stabiliser.hpp"

#include <algorithm>
#include <cmath>

namespace ink {

Stabiliser::Stabiliser(double strength)
    : radius_(std::isfinite(strength) ? std::clamp(strength, 0.0, 1.0) * kMaxRadius : 0.0) {}

Vec2 Stabiliser::next(Vec2 pen) {
  if (!started_ || radius_ <= 0) {
    started_ = true;
    held_ = pen;
    return pen;
  }
  Vec2 pull = pen - held_;
  double d = glm::length(pull);
  if (d > radius_) held_ += pull * ((d - radius_) / d);
  return held_;
}

}  // namespace ink
