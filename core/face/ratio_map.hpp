#pragma once
// The dissertation's per-control-point matrices (6.3.3, eqs. 6.1-6.6), in the ratio form: each
// is diagonal in the part-local frame (part_frame.hpp), one scale per paper axis. A pure ratio
// to/from is singular where a neutral coordinate is 0, so each axis map carries a shift as well
// (a weighted matrix in homogeneous coordinates): it sends its source exactly onto its target
// always (6.1 and 6.2 hold exactly), and its scale is the pure ratio wherever the source is at
// least "near zero" away from the origin, so there 6.3, 6.5 and 6.6 agree as the dissertation
// says. Nearer the origin the scale blends into the part's own scale, so it stays bounded.
#include "core/face/part_frame.hpp"

namespace ink {

/// x -> scale * x + shift, one local coordinate.
struct AxisMap {
  double scale = 1, shift = 0;
  double operator()(double x) const { return scale * x + shift; }
};

/// One control point's matrix: an AxisMap per paper axis of the part-local frame.
struct DiagonalMap {
  AxisMap x, y;
  Vec2 operator()(Vec2 p) const { return {x(p.x), y(p.y)}; }
};

/// `outer` after `inner` (the product of the two matrices: diagonal maps commute in their
/// scales, and do exactly when both shifts are 0).
DiagonalMap compose(const DiagonalMap& outer, const DiagonalMap& inner);

/// The map sending local coordinate `from` onto `to`: scale to / from where |from| >= nearZero,
/// else from * to / nearZero^2 + (1 - (from / nearZero)^2) * fallbackScale (continuous there,
/// fallbackScale at 0); the shift makes it exact.
AxisMap ratioAxisMap(double from, double to, double nearZero, double fallbackScale);

/// The matrix of one control point from `from` to `to` (local coordinates, eqs. 6.1 / 6.2).
DiagonalMap ratioMap(Vec2 from, Vec2 to, Vec2 nearZero, Vec2 fallbackScale);

}  // namespace ink
