#include "core/stroke/closing.hpp"

#include <algorithm>
#include <cmath>

namespace ink {

namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<Vec2> finitePoints(const std::vector<Sample>& samples) {
  std::vector<Vec2> out;
  out.reserve(samples.size());
  for (const Sample& s : samples)
    if (std::isfinite(s.x) && std::isfinite(s.y)) out.push_back({s.x, s.y});
  return out;
}

// Points every `step` of arc length along the polyline (its first point, then one per step).
std::vector<Vec2> resampled(const std::vector<Vec2>& p, double step) {
  std::vector<Vec2> out;
  if (p.empty()) return out;
  out.push_back(p.front());
  double carried = 0;  // arc walked since the last point put out
  for (std::size_t i = 1; i < p.size(); ++i) {
    Vec2 a = p[i - 1], b = p[i];
    double len = glm::distance(a, b), at = 0;
    while (len - at >= step - carried) {
      at += step - carried;
      carried = 0;
      out.push_back(glm::mix(a, b, at / len));
    }
    carried += len - at;
  }
  if (carried > 0.25 * step) out.push_back(p.back());
  return out;
}

}  // namespace

double turningDegrees(const std::vector<Sample>& samples, double step) {
  if (!(step > 0) || !std::isfinite(step)) return 0;
  std::vector<Vec2> q = resampled(finitePoints(samples), step);
  if (q.size() < 4) return 0;
  double total = 0;
  Vec2 prev = q[1] - q[0];
  for (std::size_t i = 2; i < q.size(); ++i) {
    Vec2 d = q[i] - q[i - 1];
    total += std::atan2(prev.x * d.y - prev.y * d.x, glm::dot(prev, d));
    prev = d;
  }
  return total * 180.0 / kPi;
}

bool endsMeet(const std::vector<Sample>& samples, double closeDistance) {
  if (!(closeDistance > 0) || !std::isfinite(closeDistance)) return false;
  std::vector<Vec2> p = finitePoints(samples);
  if (p.size() < 3) return false;
  double arc = 0;
  for (std::size_t i = 1; i < p.size(); ++i) arc += glm::distance(p[i], p[i - 1]);
  if (glm::distance(p.back(), p.front()) > closeDistance || arc <= 4.0 * closeDistance) return false;
  // Chords of a few px (at most 64 along the stroke) see its turns, not its tremor.
  double step = std::max(arc / 64.0, 0.5 * closeDistance);
  return std::abs(turningDegrees(samples, step)) >= kLoopTurningDegrees;
}

void closePath(StrokePath& path) {
  if (path.segmentCount() == 0) return;
  Vec2 shift = path.points.front() - path.points.back();
  path.points.back() += shift;
  path.points[path.points.size() - 2] += shift;
  path.points.back() = path.points.front();
}

}  // namespace ink
