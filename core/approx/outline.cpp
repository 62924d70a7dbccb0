#include "core/approx/outline.hpp"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace ink {

namespace {

bool finite(glm::dvec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); }

double cross2(glm::dvec2 a, glm::dvec2 b) { return a.x * b.y - a.y * b.x; }

// Proper crossing of segments ab and cd (touching at an end does not count).
bool segmentsCross(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c, glm::dvec2 d) {
  const double d1 = cross2(b - a, c - a), d2 = cross2(b - a, d - a);
  const double d3 = cross2(d - c, a - c), d4 = cross2(d - c, b - c);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

double segmentDistance(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b) {
  const glm::dvec2 ab = b - a;
  const double len2 = glm::dot(ab, ab);
  const double t = len2 > 0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return glm::length(p - (a + t * ab));
}

// The drawn line, traced: each cubic at a few points (up to 16 a segment, about 1,200 in all:
// a fitted stroke's segments are gentle, so their sag between points stays small beside the
// meshing's spacing, and the checks and the ellipse fit stay cheap).
std::vector<glm::dvec2> traced(const Stroke& s) {
  std::vector<glm::dvec2> out;
  if (s.path.segmentCount() > 0) {
    const int perSegment = int(std::clamp<std::size_t>(1200 / s.path.segmentCount(), 2, 16));
    for (std::size_t i = 0; i < s.path.segmentCount(); ++i) {
      const Cubic c = s.path.segment(i);
      for (int k = 0; k < perSegment; ++k) out.push_back(c.at(double(k) / perSegment));
    }
    out.push_back(s.path.points.back());
  } else if (!s.path.points.empty()) {
    out.assign(s.path.points.begin(), s.path.points.end());
  } else {
    for (const Sample& q : s.samples) out.push_back({q.x, q.y});
  }
  return out;
}

}  // namespace

double signedArea(const std::vector<glm::dvec2>& poly) {
  double a = 0;
  for (std::size_t i = 0, n = poly.size(); i < n; ++i) a += cross2(poly[i], poly[(i + 1) % n]);
  return a / 2;
}

double perimeter(const std::vector<glm::dvec2>& poly) {
  double l = 0;
  for (std::size_t i = 0, n = poly.size(); i < n; ++i) l += glm::length(poly[(i + 1) % n] - poly[i]);
  return l;
}

std::vector<glm::dvec2> evenlySpaced(const std::vector<glm::dvec2>& poly, std::size_t count) {
  std::vector<glm::dvec2> out;
  const std::size_t n = poly.size();
  const double total = perimeter(poly);
  if (n == 0 || count == 0 || !(total > 0)) return out;
  const double step = total / double(count);
  std::size_t edge = 0;
  double edgeStart = 0;  // arc length at poly[edge]
  for (std::size_t k = 0; k < count; ++k) {
    const double s = k * step;
    double len = glm::length(poly[(edge + 1) % n] - poly[edge]);
    while (edgeStart + len < s && edge + 1 < n) {
      edgeStart += len;
      ++edge;
      len = glm::length(poly[(edge + 1) % n] - poly[edge]);
    }
    const double t = len > 0 ? std::clamp((s - edgeStart) / len, 0.0, 1.0) : 0.0;
    out.push_back(poly[edge] + t * (poly[(edge + 1) % n] - poly[edge]));
  }
  return out;
}

bool crossesItself(const std::vector<glm::dvec2>& poly) {
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // the closing edge is adjacent to the first
      if (segmentsCross(poly[i], poly[(i + 1) % n], poly[j], poly[(j + 1) % n])) return true;
    }
  return false;
}

bool insideOutline(const std::vector<glm::dvec2>& poly, glm::dvec2 p) {
  bool in = false;
  for (std::size_t i = 0, n = poly.size(), j = n - 1; i < n; j = i++) {
    const glm::dvec2 a = poly[i], b = poly[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) in = !in;
  }
  return in;
}

double distanceToOutline(const std::vector<glm::dvec2>& poly, glm::dvec2 p) {
  double d = INFINITY;
  for (std::size_t i = 0, n = poly.size(); i < n; ++i) d = std::min(d, segmentDistance(p, poly[i], poly[(i + 1) % n]));
  return d;
}

glm::dvec2 nearestOnOutline(const std::vector<glm::dvec2>& poly, glm::dvec2 p) {
  glm::dvec2 best = poly.empty() ? p : poly[0];
  double bestDistance = INFINITY;
  for (std::size_t i = 0, n = poly.size(); i < n; ++i) {
    const glm::dvec2 a = poly[i], ab = poly[(i + 1) % n] - a;
    const double len2 = glm::dot(ab, ab);
    const glm::dvec2 q = a + (len2 > 0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0) * ab;
    const double d = glm::length(p - q);
    if (d < bestDistance) {
      bestDistance = d;
      best = q;
    }
  }
  return best;
}

Result<std::vector<glm::dvec2>> outlineOf(const Stroke& source) {
  if (!source.closed) return refuse("an object's outline must be closed: draw the form back to where it began");
  std::vector<glm::dvec2> raw = traced(source);
  for (glm::dvec2 p : raw)
    if (!finite(p)) return refuse("the outline holds a point that is not a number");
  glm::dvec2 lo{INFINITY, INFINITY}, hi{-INFINITY, -INFINITY};
  for (glm::dvec2 p : raw) {
    if (std::abs(p.x) > kOutlineLimit || std::abs(p.y) > kOutlineLimit)
      return refuse("the outline lies too far away (beyond 1,000,000 px)");
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  const double size = std::max(hi.x - lo.x, hi.y - lo.y);
  if (size > kOutlineLimit) return refuse("the outline is too large (beyond 1,000,000 px)");
  // Drop repeats (and the closing point, which repeats the first) relative to the form's size.
  const double same = std::max(size, 1e-300) * 1e-9;
  std::vector<glm::dvec2> poly;
  for (glm::dvec2 p : raw)
    if (poly.empty() || glm::length(p - poly.back()) > same) poly.push_back(p);
  while (poly.size() > 1 && glm::length(poly.back() - poly.front()) <= same) poly.pop_back();
  if (poly.size() < 3) return refuse("an object's outline needs at least 3 distinct points: draw a rounded form");
  double area = signedArea(poly);
  if (!(std::abs(area) > 1e-4 * size * size) || !(size > 1e-3))
    return refuse("the outline encloses no area: draw a rounded form");
  if (area < 0) std::reverse(poly.begin(), poly.end());
  // Crossing is judged on the outline evenly spaced (cheap, and blind to sub-pixel wiggles).
  const std::size_t check = std::clamp<std::size_t>(poly.size(), 16, 400);
  if (crossesItself(evenlySpaced(poly, check)))
    return refuse("the outline crosses itself: draw one rounded form whose line does not cross");
  return poly;
}

}  // namespace ink
