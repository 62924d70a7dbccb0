#include "core/stroke/fit/corners.hpp"

#include <cmath>

#include "core/stroke/fit/scales.hpp"
#include "core/stroke/fit/tangents.hpp"

namespace ink::fit {

CornerDetector::CornerDetector(double scale, double cornerAngleDegrees)
    : scale_(scale), cornerAngle_(cornerAngleDegrees) {}

double CornerDetector::turnAt(const FitPoints& pts, std::size_t i) const {
  if (i == 0 || i >= pts.last()) return 0.0;
  Vec2 in = pts.p[i] - pointAtArc(pts, i, pts.arc[i] - scale_);
  Vec2 out = pointAtArc(pts, i, pts.arc[i] + scale_) - pts.p[i];
  // Near the ends of the line there is too little of it to speak of a turn.
  double minArm = 0.5 * scale_;
  if (glm::length(in) < minArm || glm::length(out) < minArm) return 0.0;
  double angle = std::atan2(std::abs(cross(in, out)), glm::dot(in, out));
  return angle * 180.0 / 3.14159265358979323846;
}

bool CornerDetector::isLocalMaximum(const FitPoints& pts, std::size_t i) const {
  double a = turn_[i];
  for (std::size_t k = 1; k <= kWindowPoints && k <= i; ++k) {
    if (pts.arc[i] - pts.arc[i - k] > scale_) break;
    if (turn_[i - k] >= a) return false;  // ties go to the earlier sample
  }
  for (std::size_t k = 1; k <= kWindowPoints && i + k < turn_.size(); ++k) {
    if (pts.arc[i + k] - pts.arc[i] > scale_) break;
    if (turn_[i + k] > a) return false;
  }
  return true;
}

void CornerDetector::update(const FitPoints& pts, bool finished) {
  std::size_t n = pts.size();
  if (n == 0) return;
  double reach = pts.arc.back();
  // A turn is final once the arc (or the window of samples) ahead of it is complete.
  auto measured = [&](std::size_t i) {
    return finished || reach >= pts.arc[i] + scale_ || n - 1 >= i + kWindowPoints;
  };
  while (turn_.size() < n && measured(turn_.size())) turn_.push_back(turnAt(pts, turn_.size()));
  // A status is final once every turn in its window is (twice the reach).
  auto decided = [&](std::size_t i) {
    return finished || reach >= pts.arc[i] + 2.0 * scale_ || n - 1 >= i + 2 * kWindowPoints;
  };
  while (settled_ < n && decided(settled_)) {
    std::size_t i = settled_;
    corner_.push_back(turn_[i] > cornerAngle_ && isLocalMaximum(pts, i) ? 1 : 0);
    ++settled_;
  }
}

}  // namespace ink::fit
