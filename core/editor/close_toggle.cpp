#include "core/editor/close_toggle.hpp"

#include "core/brush/dab.hpp"
#include "core/editor/pen_tool.hpp"
#include "core/stroke/closing.hpp"

namespace ink {

std::optional<Stroke> closedStroke(const Stroke& s, const Brush& brush, double snapDistance) {
  if (s.closed || s.path.segmentCount() == 0) return std::nullopt;
  Stroke out = s;
  Vec2 a = out.path.points.back(), b = out.path.points.front();
  if (glm::distance(a, b) > snapDistance) {
    float w[4], al[4];
    for (int k = 0; k < 4; ++k) {
      float t = float(k) / 3.0f;
      w[k] = out.path.widths.back() + t * (out.path.widths.front() - out.path.widths.back());
      al[k] = out.path.alphas.back() + t * (out.path.alphas.front() - out.path.alphas.back());
    }
    out.path.append(Cubic{{a, glm::mix(a, b, 1.0 / 3), glm::mix(a, b, 2.0 / 3), b}}, w, al);
    if (!out.samples.empty()) {
      Sample back = out.samples.front();
      back.time = out.samples.back().time + 4.0;
      out.samples.push_back(back);
    }
  }
  closePath(out.path);
  out.closed = true;
  fillIfBrushFills(out, brush);
  out.flow = flowFromSamples(out);
  return out;
}

std::optional<Stroke> openedStroke(const Stroke& s) {
  if (!s.closed) return std::nullopt;
  Stroke out = s;
  out.closed = false;
  out.style.fill.reset();
  return out;
}

}  // namespace ink
