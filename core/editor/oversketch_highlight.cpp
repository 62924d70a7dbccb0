#include "core/editor/oversketch_highlight.hpp"

#include <algorithm>

#include "core/editor/polyline.hpp"

namespace ink {

namespace {

constexpr double kEndBandCss = 24;  // how much of the end an extension highlights

// The polyline's points with arc in [from, to], its exact ends included.
void addPart(const Polyline& line, const std::vector<Sample>& s, double from, double to,
             std::vector<Vec2>& out) {
  out.push_back(line.pointAt(from));
  for (std::size_t i = 0; i < s.size(); ++i)
    if (line.arcAt(i) > from && line.arcAt(i) < to) out.push_back({s[i].x, s[i].y});
  out.push_back(line.pointAt(to));
}

}  // namespace

void drawOversketchHighlight(const Stroke& s, const OversketchMatch& m, double scenePerCss, Overlay& out) {
  if (s.samples.size() < 2 || !(scenePerCss > 0)) return;
  const Polyline line(s.samples);
  const double L = line.length();
  double widest = 0;
  for (float w : s.path.widths) widest = std::max(widest, double(w));
  OverlayLine band;
  band.color = kOversketchHighlight;
  band.widthPx = float(widest / scenePerCss + 6.0);
  if (m.kind == OversketchKind::Replace) {
    if (m.fromArc <= m.toArc) {
      addPart(line, s.samples, m.fromArc, m.toArc, band.points);
    } else {
      addPart(line, s.samples, m.fromArc, L, band.points);
      addPart(line, s.samples, 0, m.toArc, band.points);
    }
    out.lines.push_back(std::move(band));
    return;
  }
  const double stretch = std::min(L, kEndBandCss * scenePerCss);
  bool atEnd = m.kind == OversketchKind::ExtendEnd;
  addPart(line, s.samples, atEnd ? L - stretch : 0.0, atEnd ? L : stretch, band.points);
  out.lines.push_back(std::move(band));
  OverlayHandle end;
  end.at = line.pointAt(atEnd ? L : 0.0);
  end.shape = HandleShape::Circle;
  end.sizePx = 11.0f;
  end.color = Rgba{1.0f, 0.5f, 0.05f, 1.0f};
  out.handles.push_back(end);
}

}  // namespace ink
