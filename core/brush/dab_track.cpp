#include "core/brush/dab_track.hpp"

#include <algorithm>
#include <cmath>

namespace ink::dab {

namespace {

// Speed |B'(t)| and diameter at t of one segment, from its control points (power form of B').
struct SegmentMeasure {
  Vec2 d0, d1, d2;      // B'(t) = d0 + d1 t + d2 t^2
  double w[4];
  double speed(double t) const { return glm::length(d0 + t * (d1 + t * d2)); }
  double diameter(double t) const {
    return std::max(bernstein3(w[0], w[1], w[2], w[3], t), kMinSpacingDiameter);
  }
};

SegmentMeasure measure(const StrokePath& path, std::size_t i) {
  const Vec2* p = &path.points[3 * i];
  SegmentMeasure m;
  Vec2 a = p[1] - p[0], b = p[2] - p[1], c = p[3] - p[2];
  m.d0 = 3.0 * a;
  m.d1 = 6.0 * (b - a);
  m.d2 = 3.0 * (a - 2.0 * b + c);
  for (int k = 0; k < 4; ++k) m.w[k] = path.widths[3 * i + k];
  return m;
}

}  // namespace

bool Track::build(const StrokePath& path, double spacing) {
  knots_.clear();
  cursor_ = 0;
  const std::size_t n = path.segmentCount();
  knots_.reserve(n * (kKnotsPerSegment + 1));
  const double h = 1.0 / kKnotsPerSegment;
  double u = 0, s = 0;
  for (std::size_t i = 0; i < n; ++i) {
    SegmentMeasure m = measure(path, i);
    double v0 = m.speed(0), g0 = v0 / (spacing * m.diameter(0));
    knots_.push_back({std::uint32_t(i), 0.0, u, s, g0, v0});
    for (int j = 1; j <= kKnotsPerSegment; ++j) {
      double t = j * h, tm = t - 0.5 * h;
      double vm = m.speed(tm), gm = vm / (spacing * m.diameter(tm));
      double v1 = m.speed(t), g1 = v1 / (spacing * m.diameter(t));
      // Simpson's rule on each piece: fixed knots keep the totals continuous in the curve.
      u += h / 6 * (g0 + 4 * gm + g1);
      s += h / 6 * (v0 + 4 * vm + v1);
      knots_.push_back({std::uint32_t(i), t, u, s, g1, v1});
      g0 = g1, v0 = v1;
    }
  }
  pieces_.resize(knots_.size());
  for (std::size_t k = 0; k + 1 < knots_.size(); ++k) pieces_[k] = piece(knots_[k], knots_[k + 1], &Knot::u, &Knot::du);
  return std::isfinite(u) && std::isfinite(s);
}

Track::Piece Track::piece(const Knot& a, const Knot& b, double Knot::*value, double Knot::*slope) {
  // In normalised units (y = t, x = value, both 0..1 over the piece) the value is the cubic
  // Hermite X(y) through the knots with their slopes, limited to stay monotone
  // (Fritsch-Carlson); the start of the search is the inverse Hermite y(x), limited alike.
  Piece p;
  double dt = b.t - a.t, dv = b.*value - a.*value;
  if (!(dv > 0)) return p;
  p.ma = a.*slope * dt / dv, p.mb = b.*slope * dt / dv;
  if (double r = p.ma * p.ma + p.mb * p.mb; r > 9) p.ma *= 3 / std::sqrt(r), p.mb *= 3 / std::sqrt(r);
  auto inverse = [](double m) { return m * 3 > 1 ? 1 / m : 3.0; };
  p.m0 = inverse(p.ma), p.m1 = inverse(p.mb);
  if (double r = p.m0 * p.m0 + p.m1 * p.m1; r > 9) p.m0 *= 3 / std::sqrt(r), p.m1 *= 3 / std::sqrt(r);
  return p;
}

double Track::solve(const Piece& p, double x) {
  double x2 = x * x, x3 = x2 * x;
  double y = std::clamp((x3 - 2 * x2 + x) * p.m0 + (3 * x2 - 2 * x3) + (x3 - x2) * p.m1, 0.0, 1.0);
  // Newton steps on X(y) = x: the inverse alone is poor where the pen's speed falls to zero
  // (a slope of infinity there).
  for (int i = 0; i < 3; ++i) {
    double y2 = y * y, y3 = y2 * y;
    double X = (y3 - 2 * y2 + y) * p.ma + (3 * y2 - 2 * y3) + (y3 - y2) * p.mb;
    if (std::abs(X - x) < 1e-4) break;  // within 1e-4 of the piece (~1e-3 px at most): converged
    double dX = (3 * y2 - 4 * y + 1) * p.ma + (6 * y - 6 * y2) + (3 * y2 - 2 * y) * p.mb;
    y = std::clamp(y - (X - x) / std::max(dX, 1e-6), 0.0, 1.0);
  }
  return y;
}

Place Track::find(double v, bool byU) {
  double Knot::*value = byU ? &Knot::u : &Knot::s;
  // Last knot at or below v (targets ascend, so resume from the cursor).
  if (cursor_ >= knots_.size() || knots_[cursor_].*value > v) cursor_ = 0;
  while (cursor_ + 2 < knots_.size() && knots_[cursor_ + 1].*value <= v) ++cursor_;
  const Knot& a = knots_[cursor_];
  const Knot& b = knots_[cursor_ + 1];
  if (a.segment != b.segment) return {b.segment, 0.0};  // a segment's end: the next one's start
  double dv = b.*value - a.*value;
  if (!(dv > 0)) return {a.segment, a.t};
  double x = std::clamp((v - a.*value) / dv, 0.0, 1.0);
  const Piece p = byU ? pieces_[cursor_] : piece(a, b, &Knot::s, &Knot::ds);
  return {a.segment, a.t + (b.t - a.t) * solve(p, x)};
}

}  // namespace ink::dab
