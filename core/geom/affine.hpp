#pragma once
// A 2D affine map: p' = [a b; c d] p + t. The editor builds it from the transform the user asked
// for (move, rotate, scale about a pivot); trees place their branch drawings with it.
#include <cmath>
#include <numbers>

#include "core/geom/vec2.hpp"

namespace ink {

struct Affine {
  double a = 1, b = 0, c = 0, d = 1;
  Vec2 t{0, 0};

  Vec2 operator()(Vec2 p) const { return {a * p.x + b * p.y + t.x, c * p.x + d * p.y + t.y}; }
  /// this after other: (this * other)(p) = this(other(p)).
  Affine operator*(const Affine& o) const {
    return {a * o.a + b * o.c, a * o.b + b * o.d, c * o.a + d * o.c, c * o.b + d * o.d,
            (*this)(o.t)};
  }
  double determinant() const { return a * d - b * c; }
  /// How much a width grows: the square root of the area scale.
  double widthScale() const { return std::sqrt(std::abs(determinant())); }

  static Affine translation(Vec2 v) { return {1, 0, 0, 1, v}; }
  static Affine rotation(double degrees) {
    double r = degrees * std::numbers::pi / 180.0, cs = std::cos(r), sn = std::sin(r);
    return {cs, -sn, sn, cs, {0, 0}};
  }
  static Affine scaling(double sx, double sy) { return {sx, 0, 0, sy, {0, 0}}; }
  /// Scale, then rotate, about `pivot`, then translate by `move`.
  static Affine aboutPivot(Vec2 pivot, Vec2 move, double degrees, double sx, double sy) {
    return translation(pivot + move) * rotation(degrees) * scaling(sx, sy) * translation(-pivot);
  }
};

}  // namespace ink
