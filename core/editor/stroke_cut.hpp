#pragma once
// Partial erasing: cutting out of a stroke the parts of its centre line within an eraser's
// reach (a capsule: the eraser circle swept from one pointer position to the next).
#include <functional>
#include <vector>

#include "core/stroke/stroke.hpp"

namespace ink {

struct EraserSweep {
  Vec2 from, to;  // scene px
  double radius;  // scene px
  bool reaches(Vec2 p) const;
};

/// The pieces of `s` left after cutting out what `sweep` reaches, in order along the stroke.
/// Pieces keep the style and the raw samples that fall in them (times from the piece's
/// start); ids are left empty for the caller. Pieces shorter than `minLength` vanish. Returns
/// exactly {s} when nothing is reached (so callers can tell untouched strokes apart).
std::vector<Stroke> cutStroke(const Stroke& s, const EraserSweep& sweep, double minLength = 1.0);

}  // namespace ink
