// Mixed emotions on one part (dissertation fig. 6.2d gives no formula): the neutral at the same
// viewpoint plus each active channel's displacement from it. One channel active needs none of
// this (its blend is the drawing), so a single emotion is exactly today's linear blend.
#include <algorithm>

#include "core/face/expression_cache.hpp"

namespace ink {

namespace {

const Stroke* find(const std::vector<Stroke>& strokes, const std::string& id, std::size_t hint) {
  if (hint < strokes.size() && strokes[hint].id == id) return &strokes[hint];
  for (const Stroke& s : strokes)
    if (s.id == id) return &s;
  return nullptr;
}

float unit(double v) { return float(std::clamp(v, 0.0, 1.0)); }

void addColour(Rgba& mixed, const Rgba& version, const Rgba& neutral) {
  mixed.r = unit(double(mixed.r) + version.r - neutral.r);
  mixed.g = unit(double(mixed.g) + version.g - neutral.g);
  mixed.b = unit(double(mixed.b) + version.b - neutral.b);
  mixed.a = unit(double(mixed.a) + version.a - neutral.a);
}

void addShape(Stroke& mixed, const Stroke& version, const Stroke& neutral) {
  const std::size_t n = neutral.path.points.size();
  if (version.path.points.size() != n || mixed.path.points.size() != n) return;  // one cache: never
  for (std::size_t i = 0; i < n; ++i) mixed.path.points[i] += version.path.points[i] - neutral.path.points[i];
  for (std::size_t i = 0; i < n && i < mixed.path.widths.size(); ++i)
    mixed.path.widths[i] = std::max(0.0f, mixed.path.widths[i] + version.path.widths[i] - neutral.path.widths[i]);
  for (std::size_t i = 0; i < n && i < mixed.path.alphas.size(); ++i)
    mixed.path.alphas[i] = unit(double(mixed.path.alphas[i]) + version.path.alphas[i] - neutral.path.alphas[i]);
}

}  // namespace

void addEmotionDisplacement(const std::vector<Stroke>& neutral, const std::vector<Stroke>& version,
                            std::vector<Stroke>& mixed, bool asExtreme) {
  for (std::size_t k = 0; k < neutral.size(); ++k) {
    const Stroke& n = neutral[k];
    Stroke* m = const_cast<Stroke*>(find(mixed, n.id, k));
    if (!m) continue;
    const Stroke* v = find(version, n.id, k);
    if (!v) {  // the version does not show it: its opacity goes
      m->style.color.a = unit(double(m->style.color.a) - n.style.color.a);
      if (m->style.fill && n.style.fill) m->style.fill->a = unit(double(m->style.fill->a) - n.style.fill->a);
      continue;
    }
    addShape(*m, *v, n);
    addColour(m->style.color, v->style.color, n.style.color);
    if (m->style.fill && v->style.fill && n.style.fill) addColour(*m->style.fill, *v->style.fill, *n.style.fill);
    if (asExtreme && v->visible != n.visible) m->visible = v->visible;
  }
  for (std::size_t k = 0; k < version.size(); ++k)
    if (!find(neutral, version[k].id, k) && !find(mixed, version[k].id, k)) mixed.push_back(version[k]);
}

}  // namespace ink
