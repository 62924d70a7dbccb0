#pragma once
// A stroke's path measured for dabs: its fitted path measured in "dab index" u(s) = integral of
// ds / (spacing x diameter(s)) and in arc length s, tabulated at fixed parameters of every
// segment so both are continuous functions of the control points. Dab k sits where u = k;
// an airbrush flow dab sits at a fraction of s. Lookups interpolate the parameter between the
// tabulated knots (monotone cubic Hermite on the known slopes), so they are continuous too.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/stroke/stroke_path.hpp"

namespace ink::dab {

/// Tabulated pieces per segment: with Simpson's rule on each and the Hermite lookup refined
/// by Newton steps, dabs sit within a hundredth of a spacing of exact arc-length steps.
inline constexpr int kKnotsPerSegment = 4;
/// Diameters below this (scene px) count as this for spacing: a zero-width point must not
/// ask for infinitely many dabs.
inline constexpr double kMinSpacingDiameter = 0.1;

struct Knot {
  std::uint32_t segment = 0;
  double t = 0;        // parameter in the segment
  double u = 0, s = 0; // dab index and arc length from the stroke's start
  double du = 0, ds = 0;  // their derivatives with respect to t
};

/// Where along the path: segment and parameter.
struct Place {
  std::uint32_t segment = 0;
  double t = 0;
};

class PathMeasure {
 public:
  /// Measures `path` (at least one segment, sizes and values already checked finite) for dabs
  /// every `spacing` diameters. False if a total is not finite (absurd coordinates).
  bool build(const StrokePath& path, double spacing);
  double totalU() const { return knots_.empty() ? 0 : knots_.back().u; }
  double totalS() const { return knots_.empty() ? 0 : knots_.back().s; }

  /// Lookups for ascending targets: each resumes from the last knot it used.
  Place atU(double u) { return find<true>(u); }
  Place atS(double s) { return find<false>(s); }
  void rewind() { cursor_ = 0; }
  /// Arc length at dab index u and dab index at arc length s, linear between the knots (u and s
  /// rise together smoothly between knots): for placing the lean and the airbrush's flow.
  double sAtU(double u) const { return across(u, &Knot::u, &Knot::s); }
  double uAtS(double s) const { return across(s, &Knot::s, &Knot::u); }

 private:
  struct Piece {  // the Hermite lookup between two knots, in power form (path_measure.cpp)
    double x1 = 0, x2 = 3, x3 = -2;  // X(y) = y (x1 + y (x2 + y x3)), the value at y
    double y1 = 0, y2 = 3, y3 = -2;  // the inverse guess y(x), alike
    double perValue = 0;  // 1 / the value's rise over the piece: x from a value without a division
  };
  static Piece piece(const Knot& a, const Knot& b, double Knot::*value, double Knot::*slope);
  static double solve(const Piece& p, double x);
  template <bool byU>
  Place find(double v);
  double across(double v, double Knot::*from, double Knot::*to) const;
  std::vector<Knot> knots_;
  std::vector<Piece> pieces_;  // by dab index u, from each knot to the next
  std::size_t cursor_ = 0;
};

}  // namespace ink::dab
