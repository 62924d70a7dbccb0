#include "core/commands/part_ops.hpp"

#include <algorithm>
#include <unordered_set>

namespace ink {

namespace {
std::optional<std::size_t> partIndex(const DocumentModel& m, const std::string& id) {
  for (std::size_t i = 0; i < m.parts.size(); ++i)
    if (m.parts[i].id == id) return i;
  return std::nullopt;
}
}  // namespace

StepsPlan planAddPart(const DocumentModel& m, std::string id, std::string name) {
  if (name.empty()) return refuse("a part needs a name");
  if (partIndex(m, id)) return refuse("part id already used: " + id);
  ModelHeader before = headerOf(m), after = before;
  after.parts.push_back({id, std::move(name), {}});
  return ModelSteps{step::SetHeader{m.id, std::move(before), std::move(after)}};
}

StepsPlan planRenamePart(const DocumentModel& m, const std::string& partId, std::string name) {
  auto i = partIndex(m, partId);
  if (!i) return refuse("no part " + partId);
  if (name.empty()) return refuse("a part needs a name");
  ModelHeader before = headerOf(m), after = before;
  after.parts[*i].name = std::move(name);
  return ModelSteps{step::SetHeader{m.id, std::move(before), std::move(after)}};
}

StepsPlan planDeletePart(const DocumentModel& m, const std::string& partId) {
  auto i = partIndex(m, partId);
  if (!i) return refuse("no part " + partId);
  if (m.gas.isGas && (partId == m.gas.boundaryA || partId == m.gas.boundaryB || partId == m.gas.acceleration))
    return refuse("the part " + m.parts[*i].name + " holds the phenomenon's path: clear its curves to draw it again");
  ModelHeader before = headerOf(m), after = before;
  after.parts.erase(after.parts.begin() + std::ptrdiff_t(*i));
  return ModelSteps{step::SetHeader{m.id, std::move(before), std::move(after)}};
}

StepsPlan planAssignToPart(const DocumentModel& m, const std::vector<std::string>& curveIds, const std::string& partId) {
  std::optional<std::size_t> target;
  if (!partId.empty() && !(target = partIndex(m, partId))) return refuse("no part " + partId);
  if (curveIds.empty()) return refuse("no curves to assign");
  std::unordered_set<std::string> ids(curveIds.begin(), curveIds.end());
  if (!m.extremes.empty())
    for (const std::string& id : ids)
      if (!curveIndex(m.extremes.front(), id)) return refuse("no curve " + id + " in the model");
  ModelHeader before = headerOf(m), after = before;
  for (Part& p : after.parts)
    std::erase_if(p.curveIds, [&](const std::string& c) { return ids.count(c) > 0; });
  if (target)
    for (const std::string& id : curveIds)
      if (std::find(after.parts[*target].curveIds.begin(), after.parts[*target].curveIds.end(), id) ==
          after.parts[*target].curveIds.end())
        after.parts[*target].curveIds.push_back(id);
  if (before == after) return ModelSteps{};
  return ModelSteps{step::SetHeader{m.id, std::move(before), std::move(after)}};
}

}  // namespace ink
