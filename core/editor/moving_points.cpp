#include "core/editor/moving_points.hpp"

#include <utility>

#include "core/commands/group_edits.hpp"
#include "core/group/pick_ops.hpp"

namespace ink {

const std::vector<PointGroup>* groupsOf(const Document& doc, const DrawingRef& ref) {
  if (ref.isSketch()) return &doc.groups;
  for (const DocumentModel& m : doc.models)
    if (m.id == ref.modelId) return &m.groups;
  return nullptr;
}

std::vector<PointGroup>* groupsOf(Document& doc, const DrawingRef& ref) {
  return const_cast<std::vector<PointGroup>*>(groupsOf(std::as_const(doc), ref));
}

PointPick movingPick(const EditContext& ctx) {
  const PointPick& pick = ctx.pick();
  const std::vector<PointGroup>* groups = groupsOf(ctx.doc, ctx.target);
  if (pick.empty() || ctx.restoredGroup.empty() || !groups) return pick;
  PointPick all = pick;
  for (const std::string& id : descendantsOf(*groups, ctx.restoredGroup))
    if (auto i = groupIndex(*groups, id))
      all = pickUnion(ctx.drawing(), all, pickOf(ctx.drawing(), (*groups)[*i].spans));
  return all;
}

std::optional<std::vector<PointGroup>> carriedAnchors(const EditContext& ctx, const Affine& m) {
  if (!ctx.target.isSketch() || ctx.restoredGroup.empty() || ctx.pick().empty()) return std::nullopt;
  std::vector<PointGroup> groups = ctx.doc.groups;
  auto root = groupIndex(groups, ctx.restoredGroup);
  if (!root) return std::nullopt;
  groups[*root].anchor = m(groups[*root].anchor);
  for (const std::string& id : descendantsOf(groups, ctx.restoredGroup))
    if (auto i = groupIndex(groups, id)) groups[*i].anchor = m(groups[*i].anchor);
  if (groups == ctx.doc.groups) return std::nullopt;
  return groups;
}

}  // namespace ink
