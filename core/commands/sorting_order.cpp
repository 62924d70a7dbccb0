#include "core/commands/sorting_order.hpp"

#include <algorithm>
#include <unordered_set>

namespace ink {

std::vector<ModelStep> reorderSteps(const DocumentModel& m, const Extreme& e, const std::vector<std::string>& order) {
  std::vector<std::string> now;
  for (const Stroke& s : e.curves) now.push_back(s.id);
  std::vector<ModelStep> steps;
  // Position by position: bring the wanted curve forward; earlier positions are settled.
  for (std::size_t t = 0; t < order.size() && t < now.size(); ++t) {
    auto it = std::find(now.begin() + std::ptrdiff_t(t), now.end(), order[t]);
    if (it == now.end()) continue;
    std::size_t f = std::size_t(it - now.begin());
    if (f == t) continue;
    std::string id = std::move(now[f]);
    now.erase(now.begin() + std::ptrdiff_t(f));
    now.insert(now.begin() + std::ptrdiff_t(t), std::move(id));
    steps.push_back(step::MoveCurve{m.id, e.id, f, t});
  }
  return steps;
}

namespace {
const Extreme* extremeOf(const DocumentModel& m, const std::string& id) {
  auto i = m.extremeIndex(id);
  return i ? &m.extremes[*i] : nullptr;
}

/// The order with `block` (ids, in their present order) taken out and put back at `position`.
std::vector<std::string> withBlockAt(const Extreme& e, const std::unordered_set<std::string>& block,
                                     std::size_t position) {
  std::vector<std::string> rest, moved;
  for (const Stroke& s : e.curves) (block.count(s.id) ? moved : rest).push_back(s.id);
  position = std::min(position, rest.size());
  rest.insert(rest.begin() + std::ptrdiff_t(position), moved.begin(), moved.end());
  return rest;
}
}  // namespace

StepsPlan planMovePart(const DocumentModel& m, const std::string& extremeId, const std::string& partId, std::size_t position) {
  const Extreme* e = extremeOf(m, extremeId);
  if (!e) return refuse("no extreme " + extremeId);
  const Part* part = nullptr;
  for (const Part& p : m.parts)
    if (p.id == partId) part = &p;
  if (!part) return refuse("no part " + partId);
  std::unordered_set<std::string> block(part->curveIds.begin(), part->curveIds.end());
  return reorderSteps(m, *e, withBlockAt(*e, block, position));
}

StepsPlan planMoveCurve(const DocumentModel& m, const std::string& extremeId, const std::string& curveId, std::size_t position) {
  const Extreme* e = extremeOf(m, extremeId);
  if (!e) return refuse("no extreme " + extremeId);
  if (!curveIndex(*e, curveId)) return refuse("no curve " + curveId);
  return reorderSteps(m, *e, withBlockAt(*e, {curveId}, position));
}

StepsPlan planSetVisible(const DocumentModel& m, const std::string& extremeId, const std::string& curveId, bool visible) {
  const Extreme* e = extremeOf(m, extremeId);
  if (!e) return refuse("no extreme " + extremeId);
  auto i = curveIndex(*e, curveId);
  if (!i) return refuse("no curve " + curveId);
  if (e->curves[*i].visible == visible) return ModelSteps{};
  return ModelSteps{step::SetVisible{m.id, extremeId, *i, e->curves[*i].visible, visible}};
}

}  // namespace ink
