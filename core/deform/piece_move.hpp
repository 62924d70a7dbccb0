#pragma once
// The move of one piece of the two-stroke deformation: the similarity (rotation, uniform scale,
// translation) taking the source piece's ends onto the deformation piece's ends.
#include <cmath>

#include "core/geom/vec2.hpp"

namespace ink {

/// x -> to + z (x - from), z = scale * (cos angle, sin angle) as a complex number.
struct PieceMove {
  Vec2 from{0, 0}, to{0, 0};
  double zr = 1, zi = 0;

  /// How far x moves. Written as an offset so an identity move (z = 1, to = from) moves
  /// nothing at all, not even by rounding.
  Vec2 offset(Vec2 x) const {
    Vec2 w = x - from;
    return (to - from) + Vec2{(zr - 1) * w.x - zi * w.y, (zr - 1) * w.y + zi * w.x};
  }
  Vec2 apply(Vec2 x) const { return x + offset(x); }
};

/// The similarity taking segment (a0, a1) onto (b0, b1). When the source piece's ends (nearly)
/// meet, as in a small loop, no rotation or scale is defined and the move is the translation
/// a0 -> b0. `sourceLength` is the source piece's arc length, which sets "nearly".
inline PieceMove pieceMove(Vec2 a0, Vec2 a1, Vec2 b0, Vec2 b1, double sourceLength) {
  PieceMove m{a0, b0, 1, 0};
  Vec2 d = a1 - a0, e = b1 - b0;
  double d2 = glm::dot(d, d);
  if (!(std::sqrt(d2) > 1e-9 * sourceLength)) return m;
  m.zr = glm::dot(d, e) / d2;  // e / d as complex numbers: exactly 1 when e == d
  m.zi = cross(d, e) / d2;
  return m;
}

}  // namespace ink
