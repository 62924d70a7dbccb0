#pragma once
// Changes of a list of point groups (the sketch layer's or a model's), as plain functions the
// Editor's group commands commit: the hierarchy (descendants, cycles, deleting a link) and
// exclusive membership.
#include <optional>
#include <string>
#include <vector>

#include "core/group/point_selection.hpp"

namespace ink {

std::optional<std::size_t> groupIndex(const std::vector<PointGroup>& groups, const std::string& id);
/// Every group hanging below `id` (children, their children, ...), each once, parents first.
/// Missing parents and cycles in a loaded file end the walk instead of looping.
std::vector<std::string> descendantsOf(const std::vector<PointGroup>& groups, const std::string& id);
/// True when hanging `childId` from `parentId` would close a loop.
bool wouldCycle(const std::vector<PointGroup>& groups, const std::string& childId, const std::string& parentId);
/// Removes the group; its children hang from its parent instead.
void removeGroup(std::vector<PointGroup>& groups, const std::string& id);
/// Takes the points of `pick` out of every group except `keepId`, measured in `drawing`;
/// spans on curves `drawing` does not hold or hides are kept as they are.
void takeOutPoints(std::vector<PointGroup>& groups, const std::vector<Stroke>& drawing, const PointPick& pick,
                   const std::string& keepId);

}  // namespace ink
