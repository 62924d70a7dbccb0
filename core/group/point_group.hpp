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

struct PointGroup {
  std::string id;     // "g<N>"
  std::string name;
  std::vector<GroupSpan> spans;  // at most a few per curve, ascending, not overlapping
  /// Hierarchy: "" for a root; else the group this one hangs from (upper arm -> forearm).
  std::string parentId;
  /// The pivot: a child rotates about it, and it is attached to the parent (it moves with the
  /// parent's transform). Drawing coordinates, scene px.
  Vec2 anchor{0, 0};
  bool operator==(const PointGroup&) const = default;
};

}  // namespace ink
