#include "core/editor/point_transform.hpp"

#include <unordered_map>

#include "core/editor/follow_samples.hpp"
#include "core/group/pick_ops.hpp"

namespace ink {

std::vector<PickedCurve> capturePick(const std::vector<Stroke>& drawing, const PointPick& pick) {
  PointPick valid = validPick(drawing, pick);
  std::unordered_map<std::string, const PickedPoints*> byId;
  for (const PickedPoints& p : valid) byId.emplace(p.curveId, &p);
  std::vector<PickedCurve> out;
  for (std::size_t i = 0; i < drawing.size() && out.size() < valid.size(); ++i) {
    auto it = byId.find(drawing[i].id);
    if (it != byId.end()) out.push_back({i, drawing[i], it->second->indices});
  }
  return out;
}

StrokePath movedPath(const PickedCurve& c, const Affine& m) {
  StrokePath path = c.original.path;
  float k = float(m.widthScale());
  for (std::uint32_t i : c.points) {
    path.points[i] = m(path.points[i]);
    if (i < path.widths.size()) path.widths[i] *= k;
  }
  return path;
}

StrokePath placedPath(const PickedCurve& c, std::span<const Vec2> to) {
  StrokePath path = c.original.path;
  for (std::size_t k = 0; k < c.points.size() && k < to.size(); ++k) path.points[c.points[k]] = to[k];
  return path;
}

Stroke movedPoints(const PickedCurve& c, const Affine& m) { return withMovedPath(c.original, movedPath(c, m)); }

void showPath(EditContext& ctx, PendingEdit& pending, const PickedCurve& c, StrokePath moved, bool final) {
  std::vector<Stroke>& d = ctx.drawing();
  if (c.index >= d.size()) return;
  if (pending.original(c.original.id) && d[c.index].id == c.original.id) {
    if (final) d[c.index] = withMovedPath(c.original, std::move(moved));
    else d[c.index].path = std::move(moved);
    return;
  }
  Stroke s = final ? withMovedPath(c.original, std::move(moved)) : c.original;
  if (!final) s.path = std::move(moved);
  pending.replace(ctx.doc, c.index, {std::move(s)});
}

SelectionFrame pointFrame(const Box& box, std::optional<Vec2> pivot, double cssToScene) {
  SelectionFrame f;
  f.box = box;
  double least = 2 * kHandleReachCss * cssToScene;
  Vec2 c = box.centre(), half = 0.5 * box.size();
  half = glm::max(half, Vec2(0.5 * least));
  Vec2 a = c - half, b = c + half;
  f.box = Box{a, b};
  f.handles = {Vec2{a.x, a.y}, Vec2{c.x, a.y}, Vec2{b.x, a.y}, Vec2{b.x, c.y},
               Vec2{b.x, b.y}, Vec2{c.x, b.y}, Vec2{a.x, b.y}, Vec2{a.x, c.y}};
  f.rotateHandle = Vec2{c.x, a.y - kRotateHandleCss * cssToScene};
  f.pivot = pivot.value_or(c);
  return f;
}

}  // namespace ink
