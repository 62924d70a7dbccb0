#include "core/editor/oversketch.hpp"

#include <algorithm>
#include <cmath>

#include "core/editor/polyline.hpp"
#include "core/editor/stroke_geometry.hpp"

namespace ink {

namespace {

constexpr double kAlongFraction = 0.8;

Vec2 pos(const Sample& s) { return {s.x, s.y}; }

double polyLength(const std::vector<Sample>& v) {
  double len = 0;
  for (std::size_t i = 1; i < v.size(); ++i) len += glm::distance(pos(v[i]), pos(v[i - 1]));
  return len;
}

std::vector<Sample> reversed(std::vector<Sample> v) {
  std::reverse(v.begin(), v.end());
  double end = v.empty() ? 0 : v.front().time;
  for (Sample& s : v) s.time = end - s.time;  // times increase again
  return v;
}

// Pulls the drawn samples near a joined end onto S, so the splice meets S without a step.
void blendEnds(std::vector<Sample>& drawn, const Polyline& s, double ramp, bool atStart, bool atEnd) {
  if (drawn.size() < 2 || ramp <= 0) return;
  auto pull = [&](Sample& x, double u) {
    if (u >= ramp) return false;
    double k = 1.0 - u / ramp, w = k * k * (3.0 - 2.0 * k);
    Polyline::Projection p = s.project(pos(x));
    x.x += w * (p.point.x - x.x);
    x.y += w * (p.point.y - x.y);
    x.pressure = float(x.pressure + w * (p.pressure - x.pressure));
    return true;
  };
  std::vector<Sample> original = drawn;
  if (atStart) {
    double u = 0;
    for (std::size_t i = 0; i < drawn.size(); ++i) {
      if (i > 0) u += glm::distance(pos(original[i]), pos(original[i - 1]));
      if (!pull(drawn[i], u)) break;
    }
  }
  if (atEnd) {
    double u = 0;
    for (std::size_t i = drawn.size(); i-- > 0;) {
      if (i + 1 < drawn.size()) u += glm::distance(pos(original[i]), pos(original[i + 1]));
      if (!pull(drawn[i], u)) break;
    }
  }
}

// Appends `part` after `out`, keeping times increasing.
void appendTimed(std::vector<Sample>& out, const std::vector<Sample>& part) {
  if (part.empty()) return;
  double shift = out.empty() ? -part.front().time : out.back().time + 4.0 - part.front().time;
  for (Sample s : part) {
    s.time += shift;
    out.push_back(s);
  }
}

std::vector<Sample> before(const std::vector<Sample>& s, const Polyline& line, double arc) {
  std::vector<Sample> out;
  for (std::size_t i = 0; i < s.size() && line.arcAt(i) < arc; ++i) out.push_back(s[i]);
  return out;
}

std::vector<Sample> after(const std::vector<Sample>& s, const Polyline& line, double arc) {
  std::vector<Sample> out;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (line.arcAt(i) > arc) out.push_back(s[i]);
  return out;
}

// Whether at least kAlongFraction of the drawn samples lie within `reach` of S (stops as soon
// as too many are off it: most candidates fail fast).
bool runsAlong(const Polyline& s, const std::vector<Sample>& drawn, double reach) {
  std::size_t allowedOff = std::size_t((1.0 - kAlongFraction) * double(drawn.size())), off = 0;
  for (const Sample& x : drawn)
    if (s.project(pos(x)).distance > reach && ++off > allowedOff) return false;
  return true;
}

std::optional<Oversketch> tryStroke(const Stroke& old, std::size_t index,
                                    const std::vector<Sample>& drawn, double drawnLength,
                                    double nearScenePx) {
  const double D = std::max(nearScenePx, maxWidth(old.path));
  const Polyline line(old.samples);
  Vec2 first = pos(drawn.front()), last = pos(drawn.back());
  Polyline::Projection pa = line.project(first), pb = line.project(last);
  bool nearA = pa.distance <= D, nearB = pb.distance <= D;
  double ramp = std::min(3.0 * D, drawnLength / 3.0);

  double span = std::abs(pb.arc - pa.arc);
  if (nearA && nearB && span >= 0.5 * drawnLength && span > D && runsAlong(line, drawn, 3.0 * D)) {
    bool forward = pa.arc <= pb.arc;
    std::vector<Sample> middle = forward ? drawn : reversed(drawn);
    double s0 = std::min(pa.arc, pb.arc), s1 = std::max(pa.arc, pb.arc);
    blendEnds(middle, line, ramp, true, true);
    Oversketch o{index, OversketchKind::Replace, {}};
    appendTimed(o.samples, before(old.samples, line, s0));
    appendTimed(o.samples, middle);
    appendTimed(o.samples, after(old.samples, line, s1));
    return o;
  }

  Vec2 startS = pos(old.samples.front()), endS = pos(old.samples.back());
  auto near = [&](Vec2 a, Vec2 b) { return glm::distance(a, b) <= D; };
  // Which end of the drawn stroke joins which end of S, with the other end free (or closing).
  std::vector<Sample> extension;
  OversketchKind kind{};
  if (near(first, endS) && (!nearB || near(last, startS))) {
    extension = drawn, kind = OversketchKind::ExtendEnd;
  } else if (near(last, endS) && (!nearA || near(first, startS))) {
    extension = reversed(drawn), kind = OversketchKind::ExtendEnd;
  } else if (near(last, startS) && !nearA) {
    extension = drawn, kind = OversketchKind::ExtendStart;
  } else if (near(first, startS) && !nearB) {
    extension = reversed(drawn), kind = OversketchKind::ExtendStart;
  } else {
    return std::nullopt;
  }
  Oversketch o{index, kind, {}};
  if (kind == OversketchKind::ExtendEnd) {
    double s0 = line.project(pos(extension.front())).arc;
    blendEnds(extension, line, ramp, true, false);
    appendTimed(o.samples, before(old.samples, line, s0));
    appendTimed(o.samples, extension);
  } else {
    double s1 = line.project(pos(extension.back())).arc;
    blendEnds(extension, line, ramp, false, true);
    appendTimed(o.samples, extension);
    appendTimed(o.samples, after(old.samples, line, s1));
  }
  return o;
}

}  // namespace

std::optional<Oversketch> findOversketch(const std::vector<Stroke>& strokes,
                                         const std::vector<StrokeExtent>& extents,
                                         const std::vector<Sample>& drawn, double nearScenePx) {
  if (drawn.size() < 2) return std::nullopt;
  double drawnLength = polyLength(drawn);
  if (drawnLength <= 0) return std::nullopt;
  Vec2 first = pos(drawn.front()), last = pos(drawn.back());
  for (std::size_t i = std::min(strokes.size(), extents.size()); i-- > 0;) {
    const StrokeExtent& x = extents[i];
    Box near = x.box.grown(std::max(nearScenePx, x.maxWidth));
    if (!near.contains(first) && !near.contains(last)) continue;
    const Stroke& s = strokes[i];
    if (!s.visible || s.samples.size() < 2) continue;
    if (auto o = tryStroke(s, i, drawn, drawnLength, nearScenePx)) return o;
  }
  return std::nullopt;
}

}  // namespace ink
