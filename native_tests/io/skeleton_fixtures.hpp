#pragma once
// A rigged document for the format-4 tests: every skeleton field the file holds.
#include "core/doc/document.hpp"

namespace ink::test {

/// Format 4 in full: levelThreeDocument() with model m2 rigged. Three bones (spine b30 a root
/// with an out-of-plane rest, neck b31 with limits, jaw b32), listed parents first; a part bound
/// rigidly (p5 to b31), a part shared by two bones by weights (p6: b31 and its child b32), an
/// unparted curve s33 bound to b30; an extreme-order and two in-front overrides (one over a
/// wrapping yaw range, one over frames); an extreme e37 drawn for both bound parts; instance
/// i16's bone poses and three bone tracks. Rest rotations at full double precision, every other
/// number on the file grid.
Document riggedDocument();

/// Format 5 in full: riggedDocument() with a camera output that differs from the 4 -> 5 fill
/// in every field (1080x1080, transparent, safe areas hidden).
Document outputDocument();

/// Format 6 in full: outputDocument() with the paint stroke s21's tip turning and stretching
/// with the pen's tilt (a lean track of three knots) and a model curve's air brush turning only
/// (no lean: drawn upright). The air stroke s22's flow is read as ticks of time.
Document tiltDocument();
/// Format 7 in full: tiltDocument() with joint limits on the model's group g27 (on) and the
/// sketch layer's g25 (off, with a range kept).
Document groupLimitsDocument();

}  // namespace ink::test
