#pragma once
// Optional smoothing of the pen position for shaky hands (FitSettings::stabiliser), applied
// before fitting. A "pulled string": the smoothed point stays put while the pen moves within a
// radius of it, and is dragged along behind the pen when it goes further, so jitter smaller
// than the radius disappears and the line lags the pen by at most the radius. The radius grows
// with the strength: 0 is off (identity), 1 is kMaxRadius.
//
// Only the smoothed positions reach the fitter; the caller still stores the raw samples with
// the stroke, so a stroke can always be refitted from what the pen really did.
#include "core/geom/vec2.hpp"

namespace ink {

class Stabiliser {
 public:
  static constexpr double kMaxRadius = 12.0;  // scene px at strength 1

  explicit Stabiliser(double strength);
  /// The smoothed position for the next pen position.
  Vec2 next(Vec2 pen);
  double radius() const { return radius_; }
  bool active() const { return radius_ > 0; }

 private:
  double radius_;
  bool started_ = false;
  Vec2 held_{0, 0};
};

}  // namespace ink
