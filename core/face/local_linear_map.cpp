#include "core/face/local_linear_map.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ink {

namespace {

constexpr double kRadiusOfSize = 1.0 / 3;  // neighbourhood radius, of the part's bounding diagonal
constexpr double kRidge = 0.05;            // pull toward the wider map, of the neighbourhood's variance
constexpr double kMaxGain = 8;             // a map stretches a displacement at most this much

struct Sym2 {  // symmetric 2x2: [xx xy; xy yy]
  double xx = 0, xy = 0, yy = 0;
};

// Weighted sums of one neighbourhood: weights, means, covariances of from, and of to against from.
struct Moments {
  double w = 0;
  Vec2 meanFrom{0}, meanTo{0};
  Sym2 ff;
  Vec2 tf0{0}, tf1{0};  // columns of sum w (to - meanTo)(from - meanFrom)^T
};

// Solves A (ff + lambda I) = tf + lambda * prior for A.
Linear2 ridgeFit(const Moments& m, const Linear2& prior, double lambda) {
  const double a = m.ff.xx + lambda, b = m.ff.xy, d = m.ff.yy + lambda;
  const double det = a * d - b * b;
  const Vec2 r0 = m.tf0 + lambda * prior.c0, r1 = m.tf1 + lambda * prior.c1;
  if (!(det > 0) || !std::isfinite(det)) return prior;
  // Right-multiplying by the inverse [d -b; -b a] / det.
  Linear2 out{(r0 * d - r1 * b) / det, (r1 * a - r0 * b) / det};
  if (!std::isfinite(out.c0.x + out.c0.y + out.c1.x + out.c1.y)) return prior;
  return out;
}

// The largest stretch of A, bounded: a Frobenius norm above the limit scales the map down.
Linear2 bounded(Linear2 A, double limit) {
  const double f = std::sqrt(lengthSquared(A.c0) + lengthSquared(A.c1));
  if (f > limit) A.c0 *= limit / f, A.c1 *= limit / f;
  return A;
}

// Weight of a point at squared distance q2 from the centre, radius^2 r2: compact and smooth, 1
// at the centre; every point alike for an infinite radius.
double weight(double q2, double r2) {
  if (!std::isfinite(r2)) return 1;
  const double q = q2 / r2;
  return q < 1 ? (1 - q) * (1 - q) : 0;
}

Moments momentsOf(std::span<const Vec2> from, std::span<const Vec2> to, Vec2 centre, double radius) {
  Moments m;
  const double r2 = radius * radius;
  for (std::size_t j = 0; j < from.size(); ++j) {
    const double w = weight(lengthSquared(from[j] - centre), r2);
    m.w += w, m.meanFrom += w * from[j], m.meanTo += w * to[j];
  }
  if (!(m.w > 0)) return m;
  m.meanFrom /= m.w, m.meanTo /= m.w;
  for (std::size_t j = 0; j < from.size(); ++j) {
    const double w = weight(lengthSquared(from[j] - centre), r2);
    if (w == 0) continue;
    const Vec2 f = from[j] - m.meanFrom, t = to[j] - m.meanTo;
    m.ff.xx += w * f.x * f.x, m.ff.xy += w * f.x * f.y, m.ff.yy += w * f.y * f.y;
    m.tf0 += w * t * f.x, m.tf1 += w * t * f.y;
  }
  return m;
}

// The uniform scale of the whole part from `from` to `to`: the ratio of their spreads.
double uniformScale(std::span<const Vec2> to, const Moments& whole) {
  double tt = 0;
  for (Vec2 t : to) tt += lengthSquared(t - whole.meanTo);
  const double ff = whole.ff.xx + whole.ff.yy;
  if (!(ff > 0) || !std::isfinite(tt)) return 1;
  return std::min(std::sqrt(tt / ff), kMaxGain);
}

}  // namespace

std::vector<Linear2> localLinearMaps(std::span<const Vec2> from, std::span<const Vec2> to) {
  const std::size_t n = std::min(from.size(), to.size());
  from = from.first(n), to = to.first(n);
  std::vector<Linear2> out(n);
  if (n == 0) return out;
  Vec2 lo = from[0], hi = from[0];
  for (Vec2 p : from) lo = glm::min(lo, p), hi = glm::max(hi, p);
  const double size = glm::length(hi - lo);
  const double limit = kMaxGain * std::sqrt(2.0);  // Frobenius norm of kMaxGain times a rotation

  // The part's own map, pulled toward its uniform scale.
  const Moments whole = momentsOf(from, to, from[0], std::numeric_limits<double>::infinity());
  const double s = uniformScale(to, whole);
  const double wholeRidge = kRidge * (whole.ff.xx + whole.ff.yy) * 0.5 + 1e-12;
  const Linear2 partMap = bounded(ridgeFit(whole, Linear2{{s, 0}, {0, s}}, wholeRidge), limit);
  if (!(size > 0) || !std::isfinite(size)) {
    std::fill(out.begin(), out.end(), partMap);
    return out;
  }
  const double radius = kRadiusOfSize * size;
  for (std::size_t i = 0; i < n; ++i) {
    const Moments m = momentsOf(from, to, from[i], radius);
    const double lambda = kRidge * (m.ff.xx + m.ff.yy) * 0.5 + 1e-9 * size * size * m.w;
    out[i] = bounded(ridgeFit(m, partMap, lambda), limit);
  }
  return out;
}

}  // namespace ink
