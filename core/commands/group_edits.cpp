#include "core/commands/group_edits.hpp"

#include <unordered_set>

#include "core/group/pick_ops.hpp"

namespace ink {

std::optional<std::size_t> groupIndex(const std::vector<PointGroup>& groups, const std::string& id) {
  for (std::size_t i = 0; i < groups.size(); ++i)
    if (groups[i].id == id) return i;
  return std::nullopt;
}

std::vector<std::string> descendantsOf(const std::vector<PointGroup>& groups, const std::string& id) {
  std::vector<std::string> out;
  std::unordered_set<std::string> seen{id};
  for (std::size_t k = 0; k <= out.size(); ++k) {
    const std::string& parent = k == 0 ? id : out[k - 1];
    for (const PointGroup& g : groups)
      if (g.parentId == parent && seen.insert(g.id).second) out.push_back(g.id);
  }
  return out;
}

bool wouldCycle(const std::vector<PointGroup>& groups, const std::string& childId, const std::string& parentId) {
  if (parentId.empty()) return false;
  if (parentId == childId) return true;
  for (const std::string& d : descendantsOf(groups, childId))
    if (d == parentId) return true;
  return false;
}

void removeGroup(std::vector<PointGroup>& groups, const std::string& id) {
  auto i = groupIndex(groups, id);
  if (!i) return;
  std::string grandparent = groups[*i].parentId;
  groups.erase(groups.begin() + std::ptrdiff_t(*i));
  for (PointGroup& g : groups)
    if (g.parentId == id) g.parentId = grandparent;
}

void takeOutPoints(std::vector<PointGroup>& groups, const std::vector<Stroke>& drawing, const PointPick& pick,
                   const std::string& keepId) {
  std::unordered_set<std::string> here;
  // Only visible curves are picked, so only their spans are measured again.
  for (const Stroke& s : drawing)
    if (s.visible) here.insert(s.id);
  for (PointGroup& g : groups) {
    if (g.id == keepId) continue;
    PointPick had = validPick(drawing, pickOf(drawing, g.spans));
    PointPick kept = pickMinus(had, pick);
    if (kept == had) continue;
    std::vector<GroupSpan> spans;
    for (const GroupSpan& s : g.spans)
      if (!here.count(s.curveId)) spans.push_back(s);
    for (GroupSpan& s : spansOf(drawing, kept)) spans.push_back(std::move(s));
    g.spans = std::move(spans);
  }
}

}  // namespace ink
