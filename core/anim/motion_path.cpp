#include "core/anim/motion_path.hpp"

#include <algorithm>
#include <cmath>

#include "core/anim/key_interpolation.hpp"
#include "core/anim/track.hpp"
#include "core/geom/cubic.hpp"

namespace ink {

std::string motionCurveProblem(const std::vector<Vec2>& curve) {
  if (curve.size() < 4 || (curve.size() - 1) % 3 != 0)
    return "a path is at least one curve segment (4 points, then 3 per segment), got " +
           std::to_string(curve.size()) + " points";
  if (curve.size() > kMaxMotionPathPoints)
    return "a path has at most " + std::to_string(kMaxMotionPathPoints) + " points, got " +
           std::to_string(curve.size());
  for (Vec2 p : curve)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || std::abs(p.x) > kMaxMotionPathExtent ||
        std::abs(p.y) > kMaxMotionPathExtent)
      return "a path's points are finite numbers within ±1000000 scene px";
  for (Vec2 p : curve)
    if (p != curve.front()) return "";
  return "a path needs more than one place (all its points are at one spot)";
}

namespace {

Cubic segmentOf(const std::vector<Vec2>& curve, std::size_t i) {
  return {{curve[3 * i], curve[3 * i + 1], curve[3 * i + 2], curve[3 * i + 3]}};
}

// Arc length of c between parameters a and b: 5-point Gauss-Legendre on the speed (the pieces
// are short, 1/32 of a segment, so this is exact to far below a pixel's thousandth).
double lengthBetween(const Cubic& c, double a, double b) {
  static constexpr double x[5] = {0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640, 0.9061798459386640};
  static constexpr double w[5] = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665, 0.2369268850561891,
                                  0.2369268850561891};
  const double h = (b - a) / 2, m = (a + b) / 2;
  double sum = 0;
  for (int k = 0; k < 5; ++k) sum += w[k] * glm::length(c.derivative(m + h * x[k]));
  return sum * h;
}

}  // namespace

ArcLength::ArcLength(const std::vector<Vec2>& curve) : curve_(curve) {
  const std::size_t segments = curve.size() >= 4 ? (curve.size() - 1) / 3 : 0;
  if (segments == 0) {
    if (!curve.empty()) points_ = {curve.front()}, lengths_ = {0};
    return;
  }
  points_.reserve(segments * kStepsPerSegment + 1);
  lengths_.reserve(segments * kStepsPerSegment + 1);
  points_.push_back(curve.front());
  lengths_.push_back(0);
  for (std::size_t i = 0; i < segments; ++i) {
    const Cubic c = segmentOf(curve, i);
    for (int k = 1; k <= kStepsPerSegment; ++k) {
      const double t0 = double(k - 1) / kStepsPerSegment, t1 = double(k) / kStepsPerSegment;
      lengths_.push_back(lengths_.back() + lengthBetween(c, t0, t1));
      points_.push_back(c.at(t1));
    }
  }
}

std::pair<std::size_t, double> ArcLength::locate(double s) const {
  const std::size_t last = lengths_.size() - 1;
  s = std::clamp(s, 0.0, length());
  std::size_t j = std::size_t(std::upper_bound(lengths_.begin(), lengths_.end(), s) - lengths_.begin());
  j = std::clamp<std::size_t>(j, 1, last);  // sample piece j-1 .. j
  const double piece = lengths_[j] - lengths_[j - 1];
  const double f = piece > 0 ? (s - lengths_[j - 1]) / piece : 0;
  const std::size_t segment = (j - 1) / kStepsPerSegment;
  const double t0 = double((j - 1) % kStepsPerSegment) / kStepsPerSegment, t1 = t0 + 1.0 / kStepsPerSegment;
  double t = t0 + f / kStepsPerSegment;
  // Newton on the piece's arc length: the parameter runs unevenly along a curve.
  const Cubic c = segmentOf(curve_, segment);
  const double want = s - lengths_[j - 1];
  for (int it = 0; it < 4; ++it) {
    const double speed = glm::length(c.derivative(t));
    if (speed < 1e-12) break;
    t = std::clamp(t - (lengthBetween(c, t0, t) - want) / speed, t0, t1);
  }
  return {segment, t};
}

Vec2 ArcLength::pointAt(double s) const {
  if (points_.size() < 2) return points_.empty() ? Vec2{0, 0} : points_.front();
  const auto [i, t] = locate(s);
  return segmentOf(curve_, i).at(t);
}

Vec2 ArcLength::directionAt(double s) const {
  if (points_.size() < 2) return {1, 0};
  const auto [i, t] = locate(s);
  Vec2 d = segmentOf(curve_, i).derivative(t);
  if (lengthSquared(d) < 1e-18) {  // a cusp or coincident handles: the chord of its sample piece
    const std::size_t j = std::min(i * kStepsPerSegment + std::size_t(t * kStepsPerSegment) + 1, points_.size() - 1);
    d = points_[j] - points_[j - 1];
  }
  const double n = glm::length(d);
  return n > 0 ? d / n : Vec2{1, 0};
}

double ArcLength::nearest(Vec2 p, double from) const {
  if (points_.size() < 2) return 0;
  from = std::clamp(from, 0.0, length());
  double best = from, bestD = lengthSquared(pointAt(from) - p);
  std::size_t j = std::size_t(std::upper_bound(lengths_.begin(), lengths_.end(), from) - lengths_.begin());
  j = std::max<std::size_t>(j, 1);
  for (; j < points_.size(); ++j) {
    Vec2 a = points_[j - 1], b = points_[j];
    double a0 = lengths_[j - 1];
    if (a0 < from) {  // the piece `from` lies in starts at `from`
      a = pointAt(from);
      a0 = from;
    }
    const Vec2 ab = b - a;
    const double len2 = lengthSquared(ab);
    const double f = len2 > 0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0;
    const double d = lengthSquared(a + ab * f - p);
    if (d < bestD) bestD = d, best = a0 + (lengths_[j] - a0) * f;
  }
  return best;
}

namespace {

const Key* keyAt(const Track* t, double frame) {
  if (!t) return nullptr;
  for (const Key& k : t->keys)
    if (k.frame == frame) return &k;
  return nullptr;
}

}  // namespace

std::vector<PathPlace> pathPlaces(const ArcLength& path, const Track* x, const Track* y, Vec2 rest) {
  std::vector<double> frames;
  for (const Track* t : {x, y})
    if (t)
      for (const Key& k : t->keys) frames.push_back(k.frame);
  std::sort(frames.begin(), frames.end());
  frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
  std::vector<PathPlace> places;
  places.reserve(frames.size());
  double from = 0;
  for (double f : frames) {
    const Vec2 at{x && x->animates() ? x->valueAt(f) : rest.x, y && y->animates() ? y->valueAt(f) : rest.y};
    PathPlace place;
    place.frame = f;
    place.arc = path.nearest(at, from);
    from = place.arc;
    const Key* k = keyAt(x, f);
    if (!k) k = keyAt(y, f);
    if (k) place.easing = *k;
    place.easing.frame = f;
    place.easing.value = place.arc;
    places.push_back(place);
  }
  return places;
}

double arcAtFrame(const ArcLength& path, const std::vector<PathPlace>& places, double frame) {
  if (places.empty()) return 0;
  double s;
  if (frame <= places.front().frame) {
    s = places.front().arc;
  } else if (frame >= places.back().frame) {
    s = places.back().arc;
  } else {
    std::vector<Key> keys;
    keys.reserve(places.size());
    for (const PathPlace& p : places) keys.push_back(p.easing);
    auto after = std::upper_bound(places.begin(), places.end(), frame,
                                  [](double f, const PathPlace& p) { return f < p.frame; });
    s = interpolateSegment(keys, std::size_t(after - places.begin()) - 1, frame);
  }
  return std::clamp(s, 0.0, path.length());
}

std::optional<Vec2> positionOnPath(const ArcLength& path, const std::vector<PathPlace>& places, double frame) {
  if (places.empty()) return std::nullopt;
  return path.pointAt(arcAtFrame(path, places, frame));
}

const MotionPath* motionPathOf(const std::vector<MotionPath>& paths, const std::string& instance) {
  for (const MotionPath& p : paths)
    if (p.instance == instance) return &p;
  return nullptr;
}

}  // namespace ink
