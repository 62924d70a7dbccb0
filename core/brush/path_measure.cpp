#include "core/brush/path_measure.hpp"

#include <algorithm>
#include <cmath>

namespace ink::dab {

namespace {

constexpr int kSamples = 2 * kKnotsPerSegment + 1;  // knots and the midpoints between them

// The fixed parameters Simpson's rule samples every segment at, with their Bernstein weights
// (the same arithmetic as bernstein3), computed once instead of per segment.
struct SampleTable {
  double t[kSamples];
  double b[4][kSamples];
};

constexpr SampleTable makeTable() {
  SampleTable m{};
  for (int j = 0; j < kSamples; ++j) {
    double t = j * (0.5 / kKnotsPerSegment), s = 1.0 - t;
    m.t[j] = t;
    m.b[0][j] = s * s * s, m.b[1][j] = 3.0 * s * s * t, m.b[2][j] = 3.0 * s * t * t, m.b[3][j] = t * t * t;
  }
  return m;
}

constexpr SampleTable kTable = makeTable();

// Speed |B'(t)| and dab index rate 1 / (spacing x diameter) x speed of segment i at the table's
// parameters (power form of B'; the loops are plain arrays so they vectorise).
void sampleSegment(const StrokePath& path, std::size_t i, double spacing, double* speed, double* rate) {
  const Vec2* p = &path.points[3 * i];
  const float* w = &path.widths[3 * i];
  Vec2 a = p[1] - p[0], b = p[2] - p[1], c = p[3] - p[2];
  Vec2 d0 = 3.0 * a, d1 = 6.0 * (b - a), d2 = 3.0 * (a - 2.0 * b + c);
  const double w0 = w[0], w1 = w[1], w2 = w[2], w3 = w[3];
  for (int j = 0; j < kSamples; ++j) {
    double t = kTable.t[j];
    double dx = d0.x + t * (d1.x + t * d2.x), dy = d0.y + t * (d1.y + t * d2.y);
    double diameter = kTable.b[0][j] * w0 + kTable.b[1][j] * w1 + kTable.b[2][j] * w2 + kTable.b[3][j] * w3;
    speed[j] = std::sqrt(dx * dx + dy * dy);
    rate[j] = speed[j] / (spacing * std::max(diameter, kMinSpacingDiameter));
  }
}

}  // namespace

bool PathMeasure::build(const StrokePath& path, double spacing) {
  knots_.clear();
  cursor_ = 0;
  const std::size_t n = path.segmentCount();
  knots_.resize(n * (kKnotsPerSegment + 1));
  const double h = 1.0 / kKnotsPerSegment;
  double u = 0, s = 0;
  double v[kSamples], g[kSamples];
  Knot* knot = knots_.data();
  for (std::size_t i = 0; i < n; ++i) {
    sampleSegment(path, i, spacing, v, g);
    const auto segment = std::uint32_t(i);
    *knot++ = {segment, 0.0, u, s, g[0], v[0]};
    for (int j = 1; j <= kKnotsPerSegment; ++j) {
      // Simpson's rule on each piece: fixed knots keep the totals continuous in the curve.
      u += h / 6 * (g[2 * j - 2] + 4 * g[2 * j - 1] + g[2 * j]);
      s += h / 6 * (v[2 * j - 2] + 4 * v[2 * j - 1] + v[2 * j]);
      *knot++ = {segment, kTable.t[2 * j], u, s, g[2 * j], v[2 * j]};
    }
  }
  pieces_.resize(knots_.size());
  for (std::size_t k = 0; k + 1 < knots_.size(); ++k) pieces_[k] = piece(knots_[k], knots_[k + 1], &Knot::u, &Knot::du);
  return std::isfinite(u) && std::isfinite(s);
}

PathMeasure::Piece PathMeasure::piece(const Knot& a, const Knot& b, double Knot::*value, double Knot::*slope) {
  // In normalised units (y = t, x = value, both 0..1 over the piece) the value is the cubic
  // Hermite X(y) through the knots with their slopes, limited to stay monotone
  // (Fritsch-Carlson); the start of the search is the inverse Hermite y(x), limited alike.
  // Both are kept in power form, so each evaluation is three multiply-adds.
  Piece p;
  double dt = b.t - a.t, dv = b.*value - a.*value;
  if (!(dv > 0)) return p;
  p.perValue = 1 / dv;
  double ma = a.*slope * dt / dv, mb = b.*slope * dt / dv;
  if (double r = ma * ma + mb * mb; r > 9) ma *= 3 / std::sqrt(r), mb *= 3 / std::sqrt(r);
  auto inverse = [](double m) { return m * 3 > 1 ? 1 / m : 3.0; };
  double m0 = inverse(ma), m1 = inverse(mb);
  if (double r = m0 * m0 + m1 * m1; r > 9) m0 *= 3 / std::sqrt(r), m1 *= 3 / std::sqrt(r);
  p.x1 = ma, p.x2 = 3 - 2 * ma - mb, p.x3 = ma + mb - 2;
  p.y1 = m0, p.y2 = 3 - 2 * m0 - m1, p.y3 = m0 + m1 - 2;
  return p;
}

double PathMeasure::solve(const Piece& p, double x) {
  double y = std::clamp(x * (p.y1 + x * (p.y2 + x * p.y3)), 0.0, 1.0);
  // Newton steps on X(y) = x: the inverse alone is poor where the pen's speed falls to zero
  // (a slope of infinity there).
  for (int i = 0; i < 3; ++i) {
    double X = y * (p.x1 + y * (p.x2 + y * p.x3));
    if (std::abs(X - x) < 1e-4) break;  // within 1e-4 of the piece (~1e-3 px at most): converged
    double dX = p.x1 + y * (2 * p.x2 + 3 * y * p.x3);
    y = std::clamp(y - (X - x) / std::max(dX, 1e-6), 0.0, 1.0);
  }
  return y;
}

template <bool byU>
Place PathMeasure::find(double v) {
  constexpr double Knot::*value = byU ? &Knot::u : &Knot::s;
  // Last knot at or below v (targets ascend, so resume from the cursor).
  if (cursor_ >= knots_.size() || knots_[cursor_].*value > v) cursor_ = 0;
  while (cursor_ + 2 < knots_.size() && knots_[cursor_ + 1].*value <= v) ++cursor_;
  const Knot& a = knots_[cursor_];
  const Knot& b = knots_[cursor_ + 1];
  if (a.segment != b.segment) return {b.segment, 0.0};  // a segment's end: the next one's start
  double dv = b.*value - a.*value;
  if (!(dv > 0)) return {a.segment, a.t};
  const Piece p = byU ? pieces_[cursor_] : piece(a, b, &Knot::s, &Knot::ds);
  double x = std::clamp((v - a.*value) * p.perValue, 0.0, 1.0);
  return {a.segment, a.t + (b.t - a.t) * solve(p, x)};
}

double PathMeasure::across(double v, double Knot::*from, double Knot::*to) const {
  if (knots_.empty()) return 0;
  auto it = std::upper_bound(knots_.begin(), knots_.end(), v, [&](double x, const Knot& k) { return x < k.*from; });
  if (it == knots_.begin()) return knots_.front().*to;
  if (it == knots_.end()) return knots_.back().*to;
  const Knot &a = *(it - 1), &b = *it;
  const double rise = b.*from - a.*from;
  return rise > 0 ? a.*to + (b.*to - a.*to) * (v - a.*from) / rise : a.*to;
}

template Place PathMeasure::find<true>(double);
template Place PathMeasure::find<false>(double);

}  // namespace ink::dab
