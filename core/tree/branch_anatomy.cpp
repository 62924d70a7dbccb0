#include "core/tree/branch_anatomy.hpp"

#include <algorithm>
#include <cmath>

namespace ink {

namespace {

double verticalExtent(const Stroke& s) {
  double lo = 1e300, hi = -1e300;
  for (const Vec2& p : s.path.points) lo = std::min(lo, p.y), hi = std::max(hi, p.y);
  return hi > lo && std::isfinite(hi - lo) ? hi - lo : 0;
}

double meanX(const Stroke& s) {
  double sum = 0;
  for (const Vec2& p : s.path.points) sum += p.x;
  return s.path.points.empty() ? 0 : sum / double(s.path.points.size());
}

bool isSide(const Stroke& s) { return !s.closed && s.path.points.size() >= 4; }

}  // namespace

BranchAnatomy readBranchAnatomy(std::span<const Stroke> drawing) {
  BranchAnatomy a;
  int first = -1, second = -1;
  double firstExtent = 0, secondExtent = 0;
  for (std::size_t i = 0; i < drawing.size(); ++i) {
    const Stroke& s = drawing[i];
    if (s.closed && s.style.fill && a.body.empty()) a.body = s.id;
    if (!isSide(s)) continue;
    const double e = verticalExtent(s);
    if (!(e > 0)) continue;
    if (e > firstExtent) {
      second = first, secondExtent = firstExtent;
      first = int(i), firstExtent = e;
    } else if (e > secondExtent) {
      second = int(i), secondExtent = e;
    }
  }
  if (first >= 0 && second >= 0) {
    a.sideA = drawing[std::size_t(first)].id;
    a.sideB = drawing[std::size_t(second)].id;
  }
  return a;
}

AnatomyInDrawing findAnatomy(const BranchAnatomy& anatomy, std::span<const Stroke> drawing) {
  AnatomyInDrawing at;
  int a = -1, b = -1;
  for (std::size_t i = 0; i < drawing.size(); ++i) {
    const std::string& id = drawing[i].id;
    if (anatomy.hasSides() && id == anatomy.sideA && isSide(drawing[i])) a = int(i);
    else if (anatomy.hasSides() && id == anatomy.sideB && isSide(drawing[i])) b = int(i);
    else if (!anatomy.body.empty() && id == anatomy.body && drawing[i].closed) at.body = int(i);
  }
  if (a < 0 || b < 0) return at;
  const bool aLeft = meanX(drawing[std::size_t(a)]) <= meanX(drawing[std::size_t(b)]);
  at.left = aLeft ? a : b;
  at.right = aLeft ? b : a;
  // A side drawn from the top down has its foot (the lower end: +y is down) last.
  const auto fromTop = [&](int k) {
    const auto& p = drawing[std::size_t(k)].path.points;
    return p.front().y < p.back().y;
  };
  at.leftFromTop = fromTop(at.left);
  at.rightFromTop = fromTop(at.right);
  return at;
}

}  // namespace ink
