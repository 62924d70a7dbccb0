#pragma once
// When only some control points of a stroke move, its raw samples follow the curve: each sample
// moves as the point of the curve at its place does, so a later refit (oversketch, eraser)
// starts from the drawing as it now looks, not as it was first drawn.
#include "core/stroke/stroke.hpp"

namespace ink {

/// `s` with its path replaced by `moved` (the same number of control points) and its samples
/// carried along: a sample at arc fraction f of the samples sits at parameter t of the segment
/// holding arc fraction f of the old path, and moves by the Bernstein blend of that segment's
/// control-point moves.
Stroke withMovedPath(const Stroke& s, StrokePath moved);

}  // namespace ink
