#pragma once
// A sketched stroke cut into N pieces of equal arc length: the corresponding segments of the
// source and deformation strokes of the two-stroke deformation.
#include <span>
#include <string>
#include <vector>

#include "core/geom/vec2.hpp"

namespace ink {

/// One piece of a stroke: its polyline from the cut at its start to the cut at its end.
struct ArcPiece {
  std::vector<Vec2> points;  // at least 2; front() and back() are the cuts
  double length = 0;         // arc length of this piece, scene px
  Vec2 start() const { return points.front(); }
  Vec2 end() const { return points.back(); }
};

/// Arc length of a polyline (scene px).
double polylineLength(std::span<const Vec2> polyline);

/// Why a polyline cannot be used as a stroke of the deformation ("" when it can): non-finite
/// coordinates, fewer than 2 distinct points, zero length. `what` names it in the message.
std::string strokeProblem(std::span<const Vec2> polyline, const std::string& what);

/// Cuts an acceptable polyline (strokeProblem empty) into `count` >= 1 pieces of equal arc
/// length. The first piece starts at the first point and the last ends at the last point.
std::vector<ArcPiece> cutIntoPieces(std::span<const Vec2> polyline, int count);

/// Distance from `p` to a piece's polyline (scene px).
double distanceToPiece(const ArcPiece& piece, Vec2 p);

}  // namespace ink
