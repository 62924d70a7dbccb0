#include "core/model/channel_axis.hpp"

#include <algorithm>
#include <cmath>

namespace ink {

namespace {
constexpr double kTurn = 360.0;

// fmod(fmod(y, 360) + 360, 360), bit for bit, without fmod within a turn either side of 0
// (where a tree's view angles always are): there fmod(y, 360) is y, t = y + 360 lies in
// [0, 720], and fmod(t, 360) is t below 360, t - 360 (exact: Sterbenz) below 720, 0 at 720.
double withinTurn(double y) {
  if (!(std::abs(y) < kTurn)) return std::fmod(std::fmod(y, kTurn) + kTurn, kTurn);
  const double t = y + kTurn;
  return t < kTurn ? t : t < 2 * kTurn ? t - kTurn : 0.0;
}
}

double ChannelAxis::normalised(double v) const {
  if (!periodic_) return v;
  double r = v >= 0 && v < kTurn ? v : std::fmod(v, kTurn);  // fmod gives v itself there: skip it
  if (r < 0) r += kTurn;
  if (r >= kTurn - kTolerance) r = 0;
  return r;
}

ChannelAxis ChannelAxis::make(const std::vector<double>& values, bool periodic) {
  ChannelAxis axis;
  axis.periodic_ = periodic;
  std::vector<double> v;
  for (double x : values) v.push_back(axis.normalised(x));
  std::sort(v.begin(), v.end());
  for (double x : v)
    if (axis.nodes_.empty() || x > axis.nodes_.back() + kTolerance) axis.nodes_.push_back(x);
  std::size_t n = axis.nodes_.size(), start = 0;
  if (periodic && n >= 2) {
    // Cut in the largest gap between neighbours (the one across 0/360 included).
    double largest = -1;
    for (std::size_t k = 0; k < n; ++k) {
      double gap = k + 1 < n ? axis.nodes_[k + 1] - axis.nodes_[k] : axis.nodes_[0] + kTurn - axis.nodes_[k];
      if (gap > largest + kTolerance) largest = gap, start = (k + 1) % n;
    }
    axis.wraps_ = largest <= 180.0 + kTolerance;
  }
  for (std::size_t k = 0; k < n; ++k) {
    std::size_t node = (start + k) % n;
    axis.order_.push_back(node);
    axis.unrolled_.push_back(axis.nodes_[node] + (node < start ? kTurn : 0.0));
  }
  return axis;
}

std::size_t ChannelAxis::nodeOf(double v) const {
  double x = normalised(v);
  for (std::size_t i = 0; i < nodes_.size(); ++i)
    if (distance(nodes_[i], x) <= kTolerance) return i;
  return nodes_.size();
}

double ChannelAxis::spread() const {
  if (nodes_.size() < 2) return 0;
  return wraps_ ? kTurn : unrolled_.back() - unrolled_.front();
}

double ChannelAxis::unroll(double q) const {
  if (!periodic_ || unrolled_.empty()) return q;
  double u0 = unrolled_.front(), last = unrolled_.back();
  double x = u0 + withinTurn(q - u0);
  if (x >= u0 + kTurn) x -= kTurn;
  if (!wraps_ && x > last && x - last > u0 + kTurn - x) x -= kTurn;  // nearer the first node
  return x;
}

double ChannelAxis::unrolledValue(std::size_t node) const {
  for (std::size_t k = 0; k < order_.size(); ++k)
    if (order_[k] == node) return unrolled_[k];
  return 0;
}

double ChannelAxis::distance(double a, double b) const {
  double d = std::abs(a - b);
  if (!periodic_) return d;
  if (!(d < kTurn)) d = std::fmod(d, kTurn);  // below a turn fmod gives d itself: skip it
  return std::min(d, kTurn - d);
}

ChannelAxis::Bracket ChannelAxis::bracket(double q) const {
  std::size_t n = unrolled_.size();
  if (n < 2) return {0, 0, 0};
  double x = unroll(q);
  if (x <= unrolled_.front()) return {0, 0, 0};
  if (x >= unrolled_.back()) {
    if (!wraps_) return {n - 1, n - 1, 0};
    double span = unrolled_.front() + kTurn - unrolled_.back();
    return {n - 1, 0, span > 0 ? (x - unrolled_.back()) / span : 0.0};
  }
  std::size_t k = std::size_t(std::upper_bound(unrolled_.begin(), unrolled_.end(), x) - unrolled_.begin()) - 1;
  return {k, k + 1, (x - unrolled_[k]) / (unrolled_[k + 1] - unrolled_[k])};
}

void ChannelAxis::linear(double q, NodeWeights& out) const {
  if (nodes_.empty()) return;
  Bracket b = bracket(q);
  if (b.k0 == b.k1 || b.t <= 0) return out.push_back({order_[b.k0], 1.0});
  if (b.t >= 1) return out.push_back({order_[b.k1], 1.0});
  out.push_back({order_[b.k0], 1.0 - b.t});
  out.push_back({order_[b.k1], b.t});
}

void ChannelAxis::smooth(double q, NodeWeights& out) const {
  if (nodes_.empty()) return;
  Bracket b = bracket(q);
  if (b.k0 == b.k1 || b.t <= 0 || b.t >= 1) return linear(q, out);
  std::size_t n = unrolled_.size();
  // Unrolled value of position k shifted by whole turns (positions outside 0..n-1 wrap).
  auto valueAt = [&](long k) {
    long m = long(n);
    long wrapped = ((k % m) + m) % m;
    return unrolled_[std::size_t(wrapped)] + kTurn * double((k - wrapped) / m);
  };
  std::vector<std::pair<std::size_t, double>> acc;  // (unrolled position, weight)
  auto add = [&](long k, double w) {
    long m = long(n);
    acc.push_back({std::size_t(((k % m) + m) % m), w});
  };
  long k0 = long(b.k0), k1 = b.k1 == 0 ? long(n) : long(b.k1);  // across the seam: k1 = n
  double h = valueAt(k1) - valueAt(k0), t = b.t, t2 = t * t, t3 = t2 * t;
  double h00 = 2 * t3 - 3 * t2 + 1, h10 = t3 - 2 * t2 + t, h01 = -2 * t3 + 3 * t2, h11 = t3 - t2;
  // Tangent at position k (per unit of channel) as weights on positions, scaled by s.
  auto tangent = [&](long k, double s) {
    long lo = k - 1, hi = k + 1;
    if (!wraps_) lo = std::max(lo, 0L), hi = std::min(hi, long(n) - 1);
    double d = valueAt(hi) - valueAt(lo);
    if (d <= 0) return;
    add(hi, s / d);
    add(lo, -s / d);
  };
  add(k0, h00);
  add(k1, h01);
  tangent(k0, h10 * h);
  tangent(k1, h11 * h);
  std::vector<double> byPosition(n, 0.0);
  for (auto [k, w] : acc) byPosition[k] += w;
  for (std::size_t k = 0; k < n; ++k)
    if (byPosition[k] != 0.0) out.push_back({order_[k], byPosition[k]});
}

}  // namespace ink
