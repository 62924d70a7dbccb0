#include "core/editor/polyline.hpp"

#include <algorithm>
#include <cmath>

namespace ink {

Polyline::Polyline(const std::vector<Sample>& samples) : samples_(samples) { extend(); }

void Polyline::extend() {
  // Reserved once: the stroke being drawn extends its polyline every batch, and reserving the
  // exact size then moved the whole array each time (in wasm a call out to JavaScript's copy).
  if (arc_.empty()) arc_.reserve(samples_.size());
  double acc = arc_.empty() ? 0.0 : arc_.back();
  for (std::size_t i = arc_.size(); i < samples_.size(); ++i) {
    if (i > 0)
      acc += glm::distance(Vec2{samples_[i].x, samples_[i].y}, Vec2{samples_[i - 1].x, samples_[i - 1].y});
    arc_.push_back(acc);
  }
}

Polyline::Projection Polyline::project(Vec2 q) const {
  Projection best;
  best.distance = INFINITY;
  if (samples_.empty()) return best;
  if (samples_.size() == 1) {
    Vec2 p{samples_[0].x, samples_[0].y};
    return {0, glm::distance(p, q), p, samples_[0].pressure};
  }
  for (std::size_t i = 0; i + 1 < samples_.size(); ++i) {
    Projection p = projectOnto(q, i);
    if (p.distance < best.distance) best = p;
  }
  return best;
}

Polyline::Projection Polyline::projectOnto(Vec2 q, std::size_t i) const {
  Vec2 a{samples_[i].x, samples_[i].y}, b{samples_[i + 1].x, samples_[i + 1].y};
  Vec2 ab = b - a;
  double l2 = lengthSquared(ab);
  double t = l2 > 0 ? std::clamp(glm::dot(q - a, ab) / l2, 0.0, 1.0) : 0.0;
  Vec2 p = a + t * ab;
  float pr = float((1 - t) * samples_[i].pressure + t * samples_[i + 1].pressure);
  return {arc_[i] + t * (arc_[i + 1] - arc_[i]), glm::distance(p, q), p, pr};
}

Vec2 Polyline::pointAt(double arc) const {
  if (samples_.empty()) return Vec2(0);
  auto pos = [&](std::size_t i) { return Vec2{samples_[i].x, samples_[i].y}; };
  if (arc <= 0 || samples_.size() == 1) return pos(0);
  if (arc >= arc_.back()) return pos(samples_.size() - 1);
  std::size_t i = std::size_t(std::upper_bound(arc_.begin(), arc_.end(), arc) - arc_.begin());
  double span = arc_[i] - arc_[i - 1];
  return glm::mix(pos(i - 1), pos(i), span > 0 ? (arc - arc_[i - 1]) / span : 0.0);
}

bool Polyline::encloses(Vec2 q) const {
  bool inside = false;
  for (std::size_t i = 0, j = samples_.size() - 1; i < samples_.size(); j = i++) {
    const Sample& a = samples_[i];
    const Sample& b = samples_[j];
    if ((a.y > q.y) != (b.y > q.y) && q.x < (b.x - a.x) * (q.y - a.y) / (b.y - a.y) + a.x)
      inside = !inside;
  }
  return inside;
}

}  // namespace ink
