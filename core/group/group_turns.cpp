#include "core/group/group_turns.hpp"
// Forward kinematics of a group hierarchy. Each group's world transform is its parent's world
// transform after its own turn about its anchor (given in rest coordinates, so the anchor rides
// on the parent): W(g) = W(parent) o R(angle, anchor).
#include <cmath>
#include <unordered_map>

#include "core/group/group_limits.hpp"
#include "core/group/point_selection.hpp"
#include "core/group/span_membership.hpp"

namespace ink {

namespace {

// The angle each group turns by at `angles`, by index, within its limits.
std::vector<double> anglesByIndex(const std::vector<PointGroup>& groups, const GroupAngles& angles) {
  std::unordered_map<std::string_view, double> angleOf;
  for (const auto& [id, degrees] : angles) angleOf.emplace(id, degrees);
  std::vector<double> out(groups.size(), 0.0);
  for (std::size_t g = 0; g < groups.size(); ++g) {
    auto a = angleOf.find(groups[g].id);
    out[g] = limitedAngle(groups[g].limits, a == angleOf.end() ? 0.0 : a->second);
  }
  return out;
}

bool anyLimitTurns(const std::vector<PointGroup>& groups) {
  for (const PointGroup& g : groups)
    if (g.limits.on && !turnAbout(limitedAngle(g.limits, 0), g.anchor).identity) return true;
  return false;
}

std::vector<int> depths(const std::vector<int>& parents) {
  std::vector<int> depth(parents.size(), -1);
  for (std::size_t g = 0; g < parents.size(); ++g) {
    int d = 0;
    for (int k = parents[g]; k >= 0; k = parents[k]) ++d;  // parents has no cycles
    depth[g] = d;
  }
  return depth;
}

}  // namespace

std::vector<int> groupParents(const std::vector<PointGroup>& groups) {
  std::unordered_map<std::string_view, int> index;
  for (std::size_t i = 0; i < groups.size(); ++i) index.emplace(groups[i].id, int(i));
  const int n = int(groups.size());
  std::vector<int> parent(groups.size(), -1);
  for (int i = 0; i < n; ++i) {
    auto p = groups[i].parentId.empty() ? index.end() : index.find(groups[i].parentId);
    parent[i] = p == index.end() ? -1 : p->second;
  }
  // A group on a cycle reaches itself within n steps up; it becomes a root, which breaks the
  // cycle for everything hanging below it.
  std::vector<bool> onCycle(groups.size(), false);
  for (int i = 0; i < n; ++i) {
    int up = parent[i];
    for (int steps = 0; up >= 0 && up != i && steps < n; ++steps) up = parent[up];
    onCycle[i] = up == i;
  }
  for (int i = 0; i < n; ++i)
    if (onCycle[i]) parent[i] = -1;
  return parent;
}

std::vector<GroupMotion> groupMotions(const std::vector<PointGroup>& groups, const GroupAngles& angles) {
  const std::vector<int> parent = groupParents(groups);
  const std::vector<double> angle = anglesByIndex(groups, angles);
  std::vector<GroupMotion> world(groups.size());
  std::vector<bool> done(groups.size(), false);
  // Root first: climb to the first finished ancestor, then come back down.
  std::vector<int> chain;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    chain.clear();
    for (int k = int(g); k >= 0 && !done[k]; k = parent[k]) chain.push_back(k);
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
      const GroupMotion own = turnAbout(angle[*it], groups[*it].anchor);
      world[*it] = parent[*it] >= 0 ? compose(world[parent[*it]], own) : own;
      done[*it] = true;
    }
  }
  return world;
}

std::vector<std::vector<int>> pointHolders(std::span<const Stroke> drawing, const std::vector<PointGroup>& groups) {
  const std::vector<int> depth = depths(groupParents(groups));
  std::vector<std::vector<int>> holders(drawing.size());
  std::vector<double> places;
  std::vector<bool> held;
  for (std::size_t c = 0; c < drawing.size(); ++c) {
    const Stroke& curve = drawing[c];
    bool measured = false;
    for (std::size_t g = 0; g < groups.size(); ++g) {
      if (curve.path.empty() || !namesCurve(curve.id, groups[g].spans)) continue;
      if (!measured) places = placesAlong(curve.path), measured = true, holders[c].assign(places.size(), -1);
      markHeld(curve.id, places, groups[g].spans, held);
      std::vector<int>& h = holders[c];
      for (std::size_t i = 0; i < h.size(); ++i)
        if (held[i] && (h[i] < 0 || depth[h[i]] < depth[g])) h[i] = int(g);
    }
  }
  return holders;
}

void turnGroups(std::vector<Stroke>& drawing, const std::vector<PointGroup>& groups, const GroupAngles& angles) {
  turnGroups(std::span<Stroke>(drawing), groups, angles);
}

void turnGroups(std::span<Stroke> drawing, const std::vector<PointGroup>& groups, const GroupAngles& angles) {
  if (!turnsAGroup(groups, angles)) return;
  const std::vector<GroupMotion> world = groupMotions(groups, angles);
  // Holders are measured on the drawing as it was before any point moved.
  const std::vector<std::vector<int>> holders = pointHolders(drawing, groups);
  for (std::size_t c = 0; c < drawing.size(); ++c) {
    const std::vector<int>& h = holders[c];
    std::vector<Vec2>& points = drawing[c].path.points;
    for (std::size_t i = 0; i < h.size(); ++i)
      if (h[i] >= 0) points[i] = world[h[i]].apply(points[i]);
  }
}

bool turnsAGroup(const std::vector<PointGroup>& groups, const GroupAngles& angles) {
  if (groups.empty()) return false;
  if (anyLimitTurns(groups)) return true;
  std::unordered_map<std::string_view, const PointGroup*> byId;
  for (const PointGroup& g : groups) byId.emplace(g.id, &g);
  for (const auto& [id, degrees] : angles) {
    auto g = byId.find(id);
    const double a = g == byId.end() ? degrees : limitedAngle(g->second->limits, degrees);
    if (std::isfinite(a) && std::fmod(a, 360.0) != 0) return true;
  }
  return false;
}

}  // namespace ink
