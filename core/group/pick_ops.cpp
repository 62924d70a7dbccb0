#include "core/group/pick_ops.hpp"

#include <algorithm>
#include <unordered_map>

namespace ink {

namespace {

/// Curve id -> its picked indices (unsorted, maybe repeated).
using PickMap = std::unordered_map<std::string, std::vector<std::uint32_t>>;

void addTo(PickMap& m, const PointPick& p) {
  for (const PickedPoints& c : p) {
    auto& v = m[c.curveId];
    v.insert(v.end(), c.indices.begin(), c.indices.end());
  }
}

PointPick inDrawingOrder(const std::vector<Stroke>& drawing, PickMap& m) {
  PointPick out;
  for (const Stroke& s : drawing) {
    auto it = m.find(s.id);
    if (it == m.end() || !s.visible) continue;
    std::vector<std::uint32_t>& v = it->second;
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
    while (!v.empty() && v.back() >= s.path.points.size()) v.pop_back();
    if (!v.empty()) out.push_back({s.id, std::move(v)});
    m.erase(it);
  }
  return out;
}

}  // namespace

PointPick validPick(const std::vector<Stroke>& drawing, PointPick pick) {
  if (pick.empty()) return pick;
  PickMap m;
  addTo(m, pick);
  return inDrawingOrder(drawing, m);
}

PointPick pickUnion(const std::vector<Stroke>& drawing, const PointPick& a, const PointPick& b) {
  PickMap m;
  addTo(m, a);
  addTo(m, b);
  return inDrawingOrder(drawing, m);
}

PointPick pickMinus(const PointPick& a, const PointPick& b) {
  PickMap taken;
  addTo(taken, b);
  PointPick out;
  for (const PickedPoints& c : a) {
    auto it = taken.find(c.curveId);
    if (it == taken.end()) {
      out.push_back(c);
      continue;
    }
    std::vector<std::uint32_t> t = it->second;
    std::sort(t.begin(), t.end());
    PickedPoints kept{c.curveId, {}};
    for (std::uint32_t i : c.indices)
      if (!std::binary_search(t.begin(), t.end(), i)) kept.indices.push_back(i);
    if (!kept.indices.empty()) out.push_back(std::move(kept));
  }
  return out;
}

PointPick wholePick(const std::vector<Stroke>& drawing) {
  PointPick out;
  for (const Stroke& s : drawing) {
    if (!s.visible || s.path.empty()) continue;
    PickedPoints p{s.id, std::vector<std::uint32_t>(s.path.points.size())};
    for (std::size_t i = 0; i < p.indices.size(); ++i) p.indices[i] = std::uint32_t(i);
    out.push_back(std::move(p));
  }
  return out;
}

Box pickBox(const std::vector<Stroke>& drawing, const PointPick& pick) {
  Box b;
  if (pick.empty()) return b;
  std::unordered_map<std::string, const Stroke*> byId;
  for (const Stroke& s : drawing) byId.emplace(s.id, &s);
  for (const PickedPoints& c : pick) {
    auto it = byId.find(c.curveId);
    if (it == byId.end()) continue;
    const std::vector<Vec2>& pts = it->second->path.points;
    for (std::uint32_t i : c.indices)
      if (i < pts.size()) b.add(pts[i]);
  }
  return b;
}

}  // namespace ink
