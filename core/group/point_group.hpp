#pragma once
// Named groups of control points (level 3): "this part bends, that part turns". A group is
// stored by curve id and place along the curve, not by point index, so it survives re-fitting
// and oversketching, and restores in every extreme of a model (curves keep their ids there).
#include <string>
#include <vector>

#include "core/geom/vec2.hpp"

namespace ink {

/// The control points of one curve whose place along it lies in [from, to]: fractions of the
/// curve's arc length, 0..1. A control point's place: an anchor's is its own; the handles of
/// segment i sit at its parameters 1/3 and 2/3.
struct GroupSpan {
  std::string curveId;
  double from = 0, to = 1;
  bool operator==(const GroupSpan&) const = default;
};

/// How far a group may turn relative to its parent, degrees (its own angle: the parent's turn
/// is already carried). Off: any angle. On: min <= max, both within +-kMaxGroupLimitDegrees.
struct GroupLimits {
  bool on = false;
  double min = -180, max = 180;
  bool operator==(const GroupLimits&) const = default;
};

/// The widest joint limit a group may have, degrees either way (beyond a turn either side a
/// range means nothing more; the file refuses wider).
inline constexpr double kMaxGroupLimitDegrees = 360;

struct PointGroup {
  std::string id;     // "g<N>"
  std::string name;
  std::vector<GroupSpan> spans;  // at most a few per curve, ascending, not overlapping
  /// Hierarchy: "" for a root; else the group this one hangs from (upper arm -> forearm).
  std::string parentId;
  /// The pivot: a child rotates about it, and it is attached to the parent (it moves with the
  /// parent's transform). Drawing coordinates, scene px.
  Vec2 anchor{0, 0};
  /// Joint limits, applied when the hierarchy is turned (keys, sliders, inverse kinematics).
  GroupLimits limits;
  bool operator==(const PointGroup&) const = default;
};

}  // namespace ink
