#pragma once
// Corner detection while samples arrive. The turn angle at a sample is measured between the
// chords to the points a few px of arc before and after it (cornerScale), so digitiser noise
// does not make corners; a corner is a sample whose turn exceeds the corner angle and is the
// largest within that scale on both sides. Whether sample i is a corner is known only once the
// line has gone on far enough past it: such samples are "settled", and their status never
// changes afterwards.
#include <cstddef>
#include <vector>

#include "core/stroke/fit/fit_points.hpp"

namespace ink::fit {

class CornerDetector {
 public:
  CornerDetector(double scale, double cornerAngleDegrees);

  /// Decides every sample that `pts` now settles; with `finished` every sample is settled (the
  /// ends see only the line that exists).
  void update(const FitPoints& pts, bool finished);
  /// Samples [0, settled()) have a decided corner status.
  std::size_t settled() const { return settled_; }
  bool isCorner(std::size_t i) const { return i < corner_.size() && corner_[i]; }
  /// Turn angle at i in degrees (measured samples only; for tests and diagnostics).
  double turn(std::size_t i) const { return i < turn_.size() ? turn_[i] : 0.0; }

 private:
  double turnAt(const FitPoints& pts, std::size_t i) const;
  bool isLocalMaximum(const FitPoints& pts, std::size_t i) const;

  double scale_;
  double cornerAngle_;
  std::vector<double> turn_;   // turn angle of every measured sample, degrees
  std::vector<char> corner_;   // decided corner status of every settled sample
  std::size_t settled_ = 0;
};

}  // namespace ink::fit
