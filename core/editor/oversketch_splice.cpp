// The samples an oversketch match makes of the old stroke (rules in oversketch.hpp).
#include <algorithm>

#include "core/editor/oversketch.hpp"
#include "core/editor/polyline.hpp"

namespace ink {

namespace {

Vec2 pos(const Sample& s) { return {s.x, s.y}; }

std::vector<Sample> reversedSamples(std::vector<Sample> v) {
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

// S's samples whose arc length lies strictly between `from` and `to`.
std::vector<Sample> between(const std::vector<Sample>& s, const Polyline& line, double from, double to) {
  std::vector<Sample> out;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (line.arcAt(i) > from && line.arcAt(i) < to) out.push_back(s[i]);
  return out;
}

}  // namespace

std::vector<Sample> oversketchSamples(const Stroke& s, const OversketchMatch& m,
                                      const std::vector<Sample>& drawn) {
  const Polyline line(s.samples);
  const double all = line.length() + 1.0;
  double lenN = 0;
  for (std::size_t i = 1; i < drawn.size(); ++i) lenN += glm::distance(pos(drawn[i]), pos(drawn[i - 1]));
  const double ramp = std::min(3.0 * m.reach, lenN / 3.0);
  std::vector<Sample> out;
  if (m.kind == OversketchKind::Replace) {
    std::vector<Sample> middle = m.reversed ? reversedSamples(drawn) : drawn;
    blendEnds(middle, line, ramp, true, true);
    if (m.fromArc <= m.toArc) {
      appendTimed(out, between(s.samples, line, -1.0, m.fromArc));
      appendTimed(out, middle);
      appendTimed(out, between(s.samples, line, m.toArc, all));
    } else {  // across a closed stroke's seam: the loop starts where the correction ends
      appendTimed(out, between(s.samples, line, m.toArc, m.fromArc));
      appendTimed(out, middle);
    }
    return out;
  }
  if (m.kind == OversketchKind::ExtendEnd) {
    std::vector<Sample> ext = drawn;
    double from = line.project(pos(ext.front())).arc;
    blendEnds(ext, line, ramp, true, false);
    appendTimed(out, between(s.samples, line, -1.0, from));
    appendTimed(out, ext);
  } else {
    std::vector<Sample> ext = reversedSamples(drawn);
    double to = line.project(pos(ext.back())).arc;
    blendEnds(ext, line, ramp, false, true);
    appendTimed(out, ext);
    appendTimed(out, between(s.samples, line, to, all));
  }
  return out;
}

}  // namespace ink
