#pragma once
// How a stroke's outline is walked along its flattened centre line: whether it is a loop (a
// closed stroke whose ends meet: joined at the seam, not capped), the chords' directions, and
// where the walk starts and how many points it visits. Shared by the renderer's strip
// (stroke_mesh.cpp) and the exported outline (core/export/stroke_outline.cpp), so both trace
// the same shape.
#include <cstddef>
#include <vector>

#include "core/render/flatten.hpp"

namespace ink {

struct OutlineWalk {
  bool loop = false;
  bool loopCorner = false;  // a loop that starts at a corner (else it wraps onto its first section)
  std::size_t m = 0;        // points walked (a loop's repeated end point dropped)
  std::size_t start = 0;    // the first point visited
  std::size_t count = 0;    // points visited: open strokes end to end, loops round (once more to close)
};

/// Plans the walk over `pts` (at least 2 points; a loop's repeated end point is removed from
/// it). Open strokes run end to end; loops start at a corner, a turn sharper than
/// kCornerTurnDeg, so every run begins and ends at one, or with none wrap onto their first
/// section.
OutlineWalk planOutlineWalk(std::vector<FlatPoint>& pts, bool closed, double toleranceScene);

/// The direction of chord i, from point i to i + 1 (wrapping for a loop); flattening merged
/// coincident points, so chords have a length ((1, 0) if one does not).
Vec2 chordDirection(const std::vector<FlatPoint>& pts, std::size_t m, std::size_t i);

}  // namespace ink
