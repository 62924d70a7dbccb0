#include "core/group/group_turns.hpp"
// Forward kinematics of a group hierarchy. Each group's world transform is its parent's world
// transform after its own turn about its anchor (given in rest coordinates, so the anchor rides
// on the parent): W(g) = W(parent) o R(angle, anchor).
#include <cmath>
#include <unordered_map>

#include "core/group/point_selection.hpp"
#include "core/group/span_membership.hpp"

namespace ink {

namespace {

// A rigid motion x -> m x + t; `identity` is kept exact so an unturned group moves nothing
// (turning by 0 through sin/cos would still round the points).
struct Motion {
  double c = 1, s = 0;
  Vec2 t{0, 0};
  bool identity = true;
  Vec2 apply(Vec2 p) const { return identity ? p : Vec2{c * p.x - s * p.y, s * p.x + c * p.y} + t; }
};

Motion turnAbout(double degrees, Vec2 anchor) {
  Motion m;
  if (!std::isfinite(degrees) || std::fmod(degrees, 360.0) == 0) return m;
  const double r = degrees * (M_PI / 180.0);
  m.c = std::cos(r), m.s = std::sin(r), m.identity = false;
  m.t = anchor - Vec2{m.c * anchor.x - m.s * anchor.y, m.s * anchor.x + m.c * anchor.y};
  return m;
}

// a after b: x -> a(b(x)).
Motion compose(const Motion& a, const Motion& b) {
  if (a.identity) return b;
  if (b.identity) return a;
  Motion m;
  m.identity = false;
  m.c = a.c * b.c - a.s * b.s;
  m.s = a.s * b.c + a.c * b.s;
  m.t = a.apply(b.t);
  return m;
}

struct Node {
  int parent = -1;  // -1: a root (no parent, a missing one, or on a cycle)
  int depth = 0;
  Motion world;
};

// Parents by index, roots where the parent is missing or the chain comes back on itself.
std::vector<Node> hierarchy(const std::vector<PointGroup>& groups) {
  std::unordered_map<std::string_view, int> index;
  for (std::size_t i = 0; i < groups.size(); ++i) index.emplace(groups[i].id, int(i));
  const int n = int(groups.size());
  std::vector<Node> nodes(groups.size());
  for (int i = 0; i < n; ++i) {
    auto p = groups[i].parentId.empty() ? index.end() : index.find(groups[i].parentId);
    nodes[i].parent = p == index.end() ? -1 : p->second;
  }
  // A group on a cycle reaches itself within n steps up; it becomes a root, which breaks the
  // cycle for everything hanging below it.
  std::vector<bool> onCycle(groups.size(), false);
  for (int i = 0; i < n; ++i) {
    int up = nodes[i].parent;
    for (int steps = 0; up >= 0 && up != i && steps < n; ++steps) up = nodes[up].parent;
    onCycle[i] = up == i;
  }
  for (int i = 0; i < n; ++i)
    if (onCycle[i]) nodes[i].parent = -1;
  return nodes;
}

}  // namespace

void turnGroups(std::vector<Stroke>& drawing, const std::vector<PointGroup>& groups, const GroupAngles& angles) {
  turnGroups(std::span<Stroke>(drawing), groups, angles);
}

void turnGroups(std::span<Stroke> drawing, const std::vector<PointGroup>& groups, const GroupAngles& angles) {
  if (groups.empty() || angles.empty()) return;
  std::vector<Node> nodes = hierarchy(groups);
  std::vector<bool> done(nodes.size(), false);
  std::unordered_map<std::string_view, double> angleOf;
  for (const auto& [id, degrees] : angles) angleOf.emplace(id, degrees);
  bool anyTurn = false;
  // World motions root first: climb to the first finished ancestor, then come back down.
  std::vector<int> chain;
  for (std::size_t g = 0; g < nodes.size(); ++g) {
    chain.clear();
    for (int k = int(g); k >= 0 && !done[k]; k = nodes[k].parent) chain.push_back(k);
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
      Node& node = nodes[*it];
      const Node* parent = node.parent >= 0 ? &nodes[node.parent] : nullptr;
      auto a = angleOf.find(groups[*it].id);
      const Motion own = turnAbout(a == angleOf.end() ? 0.0 : a->second, groups[*it].anchor);
      node.world = parent ? compose(parent->world, own) : own;
      node.depth = parent ? parent->depth + 1 : 0;
      anyTurn = anyTurn || !node.world.identity;
      done[*it] = true;
    }
  }
  if (!anyTurn) return;
  // Each point moves with the deepest group holding it (the first listed among equals),
  // measured on the drawing as it was before any point moved (holders first, then moves).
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
        if (held[i] && (h[i] < 0 || nodes[h[i]].depth < nodes[g].depth)) h[i] = int(g);
    }
  }
  for (std::size_t c = 0; c < drawing.size(); ++c) {
    const std::vector<int>& h = holders[c];
    std::vector<Vec2>& points = drawing[c].path.points;
    for (std::size_t i = 0; i < h.size(); ++i)
      if (h[i] >= 0) points[i] = nodes[h[i]].world.apply(points[i]);
  }
}

bool turnsAGroup(const std::vector<PointGroup>& groups, const GroupAngles& angles) {
  if (groups.empty()) return false;
  for (const auto& [id, degrees] : angles)
    if (std::isfinite(degrees) && std::fmod(degrees, 360.0) != 0) return true;
  return false;
}

}  // namespace ink
