#include "core/model/common_segments.hpp"

#include <algorithm>
#include <cmath>

namespace ink {

namespace {

constexpr double kJointTolerance = 1e-9;  // in normalised arc length

// One segment with its width and opacity Bernstein coefficients, split together.
struct Piece {
  Cubic c;
  double w[4];
  double a[4];
};

void splitScalar(const double v[4], double t, double left[4], double right[4]) {
  double ab = v[0] + (v[1] - v[0]) * t, bc = v[1] + (v[2] - v[1]) * t, cd = v[2] + (v[3] - v[2]) * t;
  double abc = ab + (bc - ab) * t, bcd = bc + (cd - bc) * t;
  double m = abc + (bcd - abc) * t;
  left[0] = v[0], left[1] = ab, left[2] = abc, left[3] = m;
  right[0] = m, right[1] = bcd, right[2] = cd, right[3] = v[3];
}

std::pair<Piece, Piece> split(const Piece& p, double t) {
  auto [l, r] = p.c.split(t);
  Piece left{l, {}, {}}, right{r, {}, {}};
  splitScalar(p.w, t, left.w, right.w);
  splitScalar(p.a, t, left.a, right.a);
  return {left, right};
}

// The part of p between parameters t0 <= t1.
Piece subPiece(const Piece& p, double t0, double t1) {
  if (t0 <= 0 && t1 >= 1) return p;
  Piece head = t1 >= 1 ? p : split(p, t1).first;
  if (t0 <= 0 || t1 <= 0) return head;
  return split(head, t0 / t1).second;
}

StrokePath sanitised(const StrokePath& in) {
  StrokePath p = in;
  if (p.points.size() > 1) p.points.resize(1 + 3 * ((p.points.size() - 1) / 3));
  p.widths.resize(p.points.size(), p.widths.empty() ? 1.0f : p.widths.back());
  p.alphas.resize(p.points.size(), p.alphas.empty() ? 1.0f : p.alphas.back());
  return p;
}

Piece pieceOf(const StrokePath& p, std::size_t i) {
  Piece s{p.segment(i), {}, {}};
  for (int k = 0; k < 4; ++k) s.w[k] = p.widths[3 * i + k], s.a[k] = p.alphas[3 * i + k];
  return s;
}

// Parameter t at which the arc length from the segment's start reaches `target` (Newton,
// kept inside a bisection bracket).
double tAtLength(const Cubic& c, double total, double target) {
  if (total <= 0 || target <= 0) return 0;
  if (target >= total) return 1;
  double lo = 0, hi = 1, t = target / total;
  for (int it = 0; it < 30; ++it) {
    double f = (t > 0 ? c.split(t).first.length() : 0.0) - target;
    if (std::abs(f) <= 1e-12 * total) break;
    if (f > 0) hi = t;
    else lo = t;
    double speed = glm::length(c.derivative(t));
    double next = speed > 0 ? t - f / speed : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    t = next;
  }
  return t;
}

}  // namespace

std::vector<double> jointArcFractions(const StrokePath& path) {
  std::size_t n = path.segmentCount();
  std::vector<double> s(n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i) s[i + 1] = s[i] + path.segment(i).length();
  double total = s[n];
  for (std::size_t i = 0; i <= n; ++i) s[i] = total > 0 ? s[i] / total : (n ? double(i) / double(n) : 0.0);
  if (n) s[n] = 1.0;
  return s;
}

StrokePath refineAt(const StrokePath& input, const std::vector<double>& breakpoints) {
  StrokePath path = sanitised(input);
  StrokePath out;
  if (path.empty() || breakpoints.size() < 2) return path;
  std::size_t m = breakpoints.size() - 1, n = path.segmentCount();
  if (n == 0) {  // a dot: m zero-length segments at its point
    const float w[4] = {path.widths[0], path.widths[0], path.widths[0], path.widths[0]};
    const float a[4] = {path.alphas[0], path.alphas[0], path.alphas[0], path.alphas[0]};
    Vec2 q = path.points[0];
    for (std::size_t k = 0; k < m; ++k) out.append({{q, q, q, q}}, w, a);
    return out;
  }
  std::vector<double> s = jointArcFractions(path);
  std::vector<double> lengths(n);
  double total = 0;
  for (std::size_t i = 0; i < n; ++i) total += lengths[i] = path.segment(i).length();

  // Each breakpoint as a global parameter g = segment + t; near a joint, exactly that joint.
  std::vector<double> g(m + 1);
  std::size_t j = 0;
  for (std::size_t k = 0; k <= m; ++k) {
    double u = std::clamp(breakpoints[k], 0.0, 1.0);
    while (j + 1 < n && u > s[j + 1] + kJointTolerance) ++j;
    if (std::abs(u - s[j]) <= kJointTolerance) g[k] = double(j);
    else if (std::abs(u - s[j + 1]) <= kJointTolerance) g[k] = double(j + 1);
    else g[k] = double(j) + tAtLength(path.segment(j), lengths[j], (u - s[j]) * total);
  }
  g[0] = 0, g[m] = double(n);

  for (std::size_t k = 0; k < m; ++k) {
    double g0 = std::min(g[k], g[k + 1]), g1 = g[k + 1];
    std::size_t seg = std::min<std::size_t>(std::size_t(g0), n - 1);
    double t0 = g0 - double(seg), t1 = std::min(g1 - double(seg), 1.0);
    Piece p = subPiece(pieceOf(path, seg), t0, std::max(t0, t1));
    if (g1 - double(seg) > 1.0) {
      // A joint of this version fell between two breakpoints (only when two of its joints lie
      // within the tolerance): end the piece on the true point so the chain stays connected.
      std::size_t endSeg = std::min<std::size_t>(std::size_t(g1), n - 1);
      Piece e = subPiece(pieceOf(path, endSeg), 0, g1 - double(endSeg));
      p.c.p[3] = e.c.p[3], p.w[3] = e.w[3], p.a[3] = e.a[3];
    }
    if (k > 0) p.c.p[0] = out.points.back();  // the shared joint, bit for bit
    float w[4], a[4];
    for (int q = 0; q < 4; ++q) w[q] = float(p.w[q]), a[q] = float(p.a[q]);
    if (k > 0) w[0] = out.widths.back(), a[0] = out.alphas.back();
    out.append(p.c, w, a);
  }
  return out;
}

std::vector<StrokePath> commonSegments(const std::vector<const StrokePath*>& versions) {
  std::vector<StrokePath> out;
  out.reserve(versions.size());
  bool same = true;
  std::size_t count = 0;
  bool first = true;
  for (const StrokePath* v : versions) {
    if (!v || v->empty()) continue;
    if (first) count = v->segmentCount(), first = false;
    else if (v->segmentCount() != count) same = false;
  }
  if (same) {
    for (const StrokePath* v : versions) out.push_back(v ? sanitised(*v) : StrokePath{});
    return out;
  }
  std::vector<double> all;
  for (const StrokePath* v : versions)
    if (v && v->segmentCount() > 0) {
      std::vector<double> s = jointArcFractions(*v);
      all.insert(all.end(), s.begin(), s.end());
    }
  std::sort(all.begin(), all.end());
  std::vector<double> breakpoints;
  for (double u : all)
    if (breakpoints.empty() || u > breakpoints.back() + kJointTolerance) breakpoints.push_back(u);
  if (breakpoints.size() >= 2) breakpoints.back() = 1.0;
  for (const StrokePath* v : versions)
    out.push_back(v && !v->empty() ? refineAt(*v, breakpoints) : StrokePath{});
  return out;
}

}  // namespace ink
