#include "core/studio/extreme_tiles.hpp"

#include <algorithm>
#include <cmath>

namespace ink {

namespace {

bool usable(double v) { return std::isfinite(v) && v > 0; }

constexpr Rgba kFrameColour{0.55f, 0.6f, 0.68f, 0.6f};
constexpr float kFrameWidth = 1;

}  // namespace

ExtremeTiles layoutExtremeTiles(std::span<const std::string> extremeIds, const Box& content, const Box& picture,
                                double gap) {
  ExtremeTiles out;
  const std::size_t n = extremeIds.size();
  if (n == 0 || picture.empty() || !std::isfinite(gap) || gap < 0) return out;
  const Vec2 area = picture.size();
  if (!usable(area.x) || !usable(area.y) || !std::isfinite(picture.min.x) || !std::isfinite(picture.min.y)) return out;
  const Box shown = content.empty() || !usable(content.size().x + content.size().y) ? picture : content;
  // A line or a dot of content still needs a size to fit.
  const Vec2 size = glm::max(shown.size(), Vec2(1.0));

  // The grid that shows the drawings largest (fewer rows on a tie: wide screens).
  int bestColumns = 0;
  double bestScale = 0, bestW = 0, bestH = 0;
  for (std::size_t columns = n; columns >= 1; --columns) {
    const std::size_t rows = (n + columns - 1) / columns;
    const double w = (area.x - gap * double(columns + 1)) / double(columns);
    const double h = (area.y - gap * double(rows + 1)) / double(rows);
    if (!usable(w) || !usable(h)) continue;
    const double scale = std::min(w / size.x, h / size.y);
    if (scale > bestScale * (1 + 1e-9)) bestScale = scale, bestColumns = int(columns), bestW = w, bestH = h;
  }
  if (bestColumns == 0) return out;
  out.columns = bestColumns;
  out.rows = int((n + std::size_t(bestColumns) - 1) / std::size_t(bestColumns));
  for (std::size_t i = 0; i < n; ++i) {
    const double col = double(i % std::size_t(bestColumns)), row = double(i / std::size_t(bestColumns));
    ExtremeTile t;
    t.extremeId = extremeIds[i];
    t.frame.min = picture.min + Vec2{gap + col * (bestW + gap), gap + row * (bestH + gap)};
    t.frame.max = t.frame.min + Vec2{bestW, bestH};
    t.scale = bestScale;
    t.offset = t.frame.centre() - bestScale * shown.centre();
    out.tiles.push_back(std::move(t));
  }
  return out;
}

Box drawingBounds(std::span<const Stroke> drawing) {
  Box box;
  for (const Stroke& s : drawing) {
    if (!s.visible) continue;
    for (std::size_t i = 0; i < s.path.points.size(); ++i) {
      const double r = i < s.path.widths.size() ? 0.5 * s.path.widths[i] : 0.0;
      box.add(Box{s.path.points[i] - Vec2(r), s.path.points[i] + Vec2(r)});
    }
    for (const PaintDab& d : s.paintDabs) box.add(Box{Vec2{d.x, d.y} - Vec2(d.radius), Vec2{d.x, d.y} + Vec2(d.radius)});
  }
  return box;
}

void placeInTile(std::span<const Stroke> drawing, const ExtremeTile& tile, std::vector<Stroke>& out) {
  const float scale = float(tile.scale);
  for (const Stroke& from : drawing) {
    Stroke& to = out.emplace_back();
    to.id = from.id + "@" + tile.extremeId;
    to.device = from.device;
    to.fit = from.fit;
    to.style = from.style;
    to.closed = from.closed;
    to.visible = from.visible;
    to.flow = from.flow;
    to.flowWeights = from.flowWeights;
    to.flowRuns = from.flowRuns;
    to.lean = from.lean;
    to.path.points.reserve(from.path.points.size());
    for (const Vec2& q : from.path.points) to.path.points.push_back(tile.toPicture(q));
    to.path.widths = from.path.widths;
    for (float& w : to.path.widths) w *= scale;
    to.path.alphas = from.path.alphas;
    to.paintDabs = from.paintDabs;
    for (PaintDab& d : to.paintDabs) {
      const Vec2 p = tile.toPicture(Vec2{d.x, d.y});
      d.x = float(p.x), d.y = float(p.y), d.radius *= scale;
    }
  }
}

Stroke tileFrame(const ExtremeTile& tile) {
  Stroke s;
  s.id = "tile@" + tile.extremeId;
  s.closed = true;
  s.style.color = kFrameColour;
  s.style.pressure.enabled = false;
  s.style.pressure.minWidth = s.style.pressure.maxWidth = kFrameWidth;
  const Vec2 corners[4] = {tile.frame.min, {tile.frame.max.x, tile.frame.min.y}, tile.frame.max,
                           {tile.frame.min.x, tile.frame.max.y}};
  // Four straight cubics: control points a third and two thirds along each side.
  for (int k = 0; k < 4; ++k) {
    const Vec2 a = corners[k], b = corners[(k + 1) % 4];
    s.path.points.push_back(a);
    s.path.points.push_back(a + (b - a) / 3.0);
    s.path.points.push_back(a + 2.0 * (b - a) / 3.0);
  }
  s.path.points.push_back(corners[0]);
  s.path.widths.assign(s.path.points.size(), kFrameWidth);
  s.path.alphas.assign(s.path.points.size(), 1.0f);
  return s;
}

std::optional<TileHit> tileAt(const ExtremeTiles& tiles, Vec2 picture) {
  if (!std::isfinite(picture.x) || !std::isfinite(picture.y)) return std::nullopt;
  for (std::size_t i = 0; i < tiles.tiles.size(); ++i) {
    const ExtremeTile& t = tiles.tiles[i];
    if (t.frame.contains(picture)) return TileHit{i, t.toModel(picture)};
  }
  return std::nullopt;
}

}  // namespace ink
