#pragma once
// How a track moves from one key to the next: the easing curves and the Kochanek-Bartels
// (TCB) tangents. Formulas in docs/animation.md.
#include <cstddef>
#include <vector>

#include "core/anim/key.hpp"

namespace ink {

/// Smoothstep ease 3s² - 2s³ of s in 0..1: zero slope at both ends.
double easeInOut(double s);

/// Cubic Hermite between p0 and p1 at s in 0..1, with tangents m0, m1 in value per segment.
double hermite(double p0, double m0, double p1, double m1, double s);

/// Kochanek-Bartels tangents at key i of `keys` (sorted, distinct frames), in value per
/// segment: `incoming` for the segment that ends at key i, `outgoing` for the one that starts
/// there, each scaled for uneven key spacing. At the first and last key the missing neighbour
/// is replaced by the one-sided difference (scaled by 1 - tension).
struct TcbTangents {
  double incoming = 0, outgoing = 0;
};
TcbTangents kochanekBartelsTangents(const std::vector<Key>& keys, std::size_t i);

/// Value at `frame` on the segment from keys[i] to keys[i + 1] (keys[i].frame <= frame <=
/// keys[i + 1].frame), shaped by keys[i].interpolation.
double interpolateSegment(const std::vector<Key>& keys, std::size_t i, double frame);

}  // namespace ink
