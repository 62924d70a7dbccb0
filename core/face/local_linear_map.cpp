#include "core/face/local_linear_map.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ink {

namespace {

constexpr double kRadiusOfSize = 1.0 / 3;  // neighbourhood radius, of the part's bounding diagonal
constexpr double kRidge = 0.05;            // pull toward the wider map, of the neighbourhood's variance
constexpr double kMaxGain = 8;             // a map stretches a displacement at most this much

// Solves A (ff + lambda I) = tf + lambda * prior for A; ff = [xx xy; xy yy], tf = [tf0 tf1].
Linear2 ridgeFit(double xx, double xy, double yy, Vec2 tf0, Vec2 tf1, const Linear2& prior, double lambda) {
  const double a = xx + lambda, b = xy, d = yy + lambda;
  const double det = a * d - b * b;
  const Vec2 r0 = tf0 + lambda * prior.c0, r1 = tf1 + lambda * prior.c1;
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

constexpr double kLimit = kMaxGain * 1.4142135623730951;  // Frobenius norm of kMaxGain times a rotation

}  // namespace

Neighbourhoods::Neighbourhoods(std::span<const Vec2> from) : from_(from.begin(), from.end()) {
  const std::size_t n = from_.size();
  if (n == 0) return;
  Vec2 lo = from_[0], hi = from_[0];
  for (Vec2 p : from_) lo = glm::min(lo, p), hi = glm::max(hi, p);
  size_ = glm::length(hi - lo);
  auto spread = [&](Around& a, auto&& each) {
    each([&](std::size_t j, double w) { a.weight += w, a.mean += w * from_[j]; });
    if (!(a.weight > 0)) return;
    a.mean /= a.weight;
    each([&](std::size_t j, double w) {
      const Vec2 f = from_[j] - a.mean;
      a.xx += w * f.x * f.x, a.xy += w * f.x * f.y, a.yy += w * f.y * f.y;
    });
  };
  spread(whole_, [&](auto&& f) {
    for (std::size_t j = 0; j < n; ++j) f(j, 1.0);
  });
  if (!(size_ > 0) || !std::isfinite(size_)) return;
  const double r2 = (kRadiusOfSize * size_) * (kRadiusOfSize * size_);
  around_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    Around& a = around_[i];
    a.first = std::uint32_t(neighbours_.size());
    for (std::size_t j = 0; j < n; ++j) {
      const double q = lengthSquared(from_[j] - from_[i]) / r2;
      if (q < 1) neighbours_.push_back({std::uint32_t(j), (1 - q) * (1 - q)});  // compact, smooth, 1 at the centre
    }
    a.count = std::uint32_t(neighbours_.size()) - a.first;
    spread(a, [&](auto&& f) {
      for (std::uint32_t k = a.first; k < a.first + a.count; ++k) f(neighbours_[k].index, neighbours_[k].weight);
    });
  }
}

std::vector<Linear2> Neighbourhoods::maps(std::span<const Vec2> to) const {
  const std::size_t n = std::min(from_.size(), to.size());
  std::vector<Linear2> out(from_.size());
  if (n < from_.size() || n == 0) return out;
  // The part's own map, pulled toward its uniform scale (the ratio of the spreads).
  Vec2 meanTo{0}, tf0{0}, tf1{0};
  for (std::size_t j = 0; j < n; ++j) meanTo += to[j];
  meanTo /= double(n);
  double tt = 0;
  for (std::size_t j = 0; j < n; ++j) {
    const Vec2 f = from_[j] - whole_.mean, t = to[j] - meanTo;
    tf0 += t * f.x, tf1 += t * f.y, tt += lengthSquared(t);
  }
  const double ff = whole_.xx + whole_.yy;
  const double s = ff > 0 && std::isfinite(tt) ? std::min(std::sqrt(tt / ff), kMaxGain) : 1.0;
  const Linear2 partMap =
      bounded(ridgeFit(whole_.xx, whole_.xy, whole_.yy, tf0, tf1, Linear2{{s, 0}, {0, s}}, kRidge * ff * 0.5 + 1e-12), kLimit);
  if (around_.empty()) {
    std::fill(out.begin(), out.end(), partMap);
    return out;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Around& a = around_[i];
    // sum w (to - meanTo)(from - mean)^T = sum w (to - to_i)(from - mean)^T, as sum w (from -
    // mean) = 0: one pass, and no large coordinates to cancel.
    Vec2 c0{0}, c1{0};
    for (std::uint32_t k = a.first; k < a.first + a.count; ++k) {
      const Neighbour& nb = neighbours_[k];
      const Vec2 f = from_[nb.index] - a.mean, t = nb.weight * (to[nb.index] - to[i]);
      c0 += t * f.x, c1 += t * f.y;
    }
    const double lambda = kRidge * (a.xx + a.yy) * 0.5 + 1e-9 * size_ * size_ * a.weight;
    out[i] = bounded(ridgeFit(a.xx, a.xy, a.yy, c0, c1, partMap, lambda), kLimit);
  }
  return out;
}

std::vector<Linear2> localLinearMaps(std::span<const Vec2> from, std::span<const Vec2> to) {
  return Neighbourhoods(from).maps(to);
}

}  // namespace ink
