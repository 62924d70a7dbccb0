#pragma once
// A group's rigid motion in the drawing's plane (a turn about a point, or several composed):
// x -> m x + t. The identity is kept exact, so an unturned group moves nothing (turning by 0
// through sin and cos would still round the points).
#include <cmath>

#include "core/geom/vec2.hpp"

namespace ink {

struct GroupMotion {
  double c = 1, s = 0;
  Vec2 t{0, 0};
  bool identity = true;
  Vec2 apply(Vec2 p) const { return identity ? p : Vec2{c * p.x - s * p.y, s * p.x + c * p.y} + t; }
  /// The point p goes to under the inverse motion.
  Vec2 unapply(Vec2 p) const {
    if (identity) return p;
    const Vec2 q = p - t;
    return {c * q.x + s * q.y, -s * q.x + c * q.y};
  }
};

/// A turn by `degrees` (clockwise on screen, +y down) about `anchor`; the identity at 0, at a
/// whole number of turns and for a non-finite angle.
inline GroupMotion turnAbout(double degrees, Vec2 anchor) {
  GroupMotion m;
  if (!std::isfinite(degrees) || std::fmod(degrees, 360.0) == 0) return m;
  const double r = degrees * (M_PI / 180.0);
  m.c = std::cos(r), m.s = std::sin(r), m.identity = false;
  m.t = anchor - Vec2{m.c * anchor.x - m.s * anchor.y, m.s * anchor.x + m.c * anchor.y};
  return m;
}

/// a after b: x -> a(b(x)).
inline GroupMotion compose(const GroupMotion& a, const GroupMotion& b) {
  if (a.identity) return b;
  if (b.identity) return a;
  GroupMotion m;
  m.identity = false;
  m.c = a.c * b.c - a.s * b.s;
  m.s = a.s * b.c + a.c * b.s;
  m.t = a.apply(b.t);
  return m;
}

}  // namespace ink
