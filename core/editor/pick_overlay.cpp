#include "core/editor/pick_overlay.hpp"

#include <unordered_map>

namespace ink {

namespace {

constexpr int kSamplesPerSegment = 12;

void flush(OverlayLine& run, Overlay& out) {
  if (run.points.size() >= 2) out.lines.push_back(run);
  run.points.clear();
}

void highlight(const Stroke& s, const std::vector<std::uint32_t>& picked, Overlay& out) {
  std::size_t n = s.path.segmentCount();
  if (n == 0) {
    out.handles.push_back({s.path.points.front(), 8.0f, HandleShape::Circle, kPickColour});
    return;
  }
  std::vector<bool> shaped(n, false);  // segment i is shaped by points 3i..3i+3
  for (std::uint32_t p : picked) {
    std::size_t i = p / 3;
    if (i < n) shaped[i] = true;
    if (p % 3 == 0 && i > 0) shaped[i - 1] = true;
  }
  OverlayLine run;
  run.widthPx = 3.0f;
  run.color = kPickColour;
  for (std::size_t i = 0; i < n; ++i) {
    if (!shaped[i]) {
      flush(run, out);
      continue;
    }
    Cubic c = s.path.segment(i);
    for (int k = run.points.empty() ? 0 : 1; k <= kSamplesPerSegment; ++k)
      run.points.push_back(c.at(double(k) / kSamplesPerSegment));
  }
  flush(run, out);
}

}  // namespace

void drawPick(const std::vector<Stroke>& drawing, const PointPick& pick, bool showPoints, Overlay& out) {
  if (pick.empty()) return;
  std::unordered_map<std::string, const Stroke*> byId;
  for (const Stroke& s : drawing) byId.emplace(s.id, &s);
  for (const PickedPoints& p : pick) {
    auto it = byId.find(p.curveId);
    if (it == byId.end() || it->second->path.empty()) continue;
    highlight(*it->second, p.indices, out);
    if (!showPoints) continue;
    for (std::uint32_t i : p.indices)
      if (i < it->second->path.points.size())
        out.handles.push_back({it->second->path.points[i], 6.0f, HandleShape::Diamond, kPickColour});
  }
}

}  // namespace ink
