#include "core/group/group_reach.hpp"

#include <algorithm>
#include <cmath>

#include "core/group/group_limits.hpp"

namespace ink {

namespace {

constexpr double kTiny = 1e-9;  // px: a lever shorter than this cannot aim

bool finite(Vec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); }

double degreesBetween(Vec2 from, Vec2 to) {  // signed, clockwise on screen (+y down) positive
  return std::atan2(cross(from, to), glm::dot(from, to)) * (180.0 / M_PI);
}

// The chain's joints as the solver turns them: the motion the chain hangs from, and each
// joint's angle (within its limits) and anchor.
class Chain {
 public:
  Chain(const std::vector<PointGroup>& groups, const GroupAngles& angles, const std::vector<std::size_t>& chain,
        Vec2 point)
      : groups_(groups), chain_(chain), point_(point) {
    const std::vector<GroupMotion> world = groupMotions(groups, angles);
    const int parent = groupParents(groups)[chain.front()];
    base_ = parent >= 0 ? world[std::size_t(parent)] : GroupMotion{};
    for (std::size_t g : chain) {
      double a = 0;
      for (const auto& [id, degrees] : angles)
        if (id == groups[g].id) a = degrees;
      angle_.push_back(limitedAngle(groups[g].limits, std::isfinite(a) ? a : 0.0));
    }
  }
  std::size_t size() const { return chain_.size(); }
  double angle(std::size_t k) const { return angle_[k]; }
  void turn(std::size_t k, double by) { angle_[k] = limitedAngle(groups_[chain_[k]].limits, angle_[k] + by); }
  /// The motion of joint k's parent side (what carries its anchor), or of the end for k == size().
  GroupMotion motionBefore(std::size_t k) const {
    GroupMotion m = base_;
    for (std::size_t j = 0; j < k; ++j) m = compose(m, turnAbout(angle_[j], groups_[chain_[j]].anchor));
    return m;
  }
  Vec2 pivot(std::size_t k) const { return motionBefore(k).apply(groups_[chain_[k]].anchor); }
  Vec2 end() const { return motionBefore(size()).apply(point_); }
  void writeTo(GroupAngles& angles) const {
    for (std::size_t k = 0; k < size(); ++k) {
      const std::string& id = groups_[chain_[k]].id;
      auto a = std::find_if(angles.begin(), angles.end(), [&](const auto& e) { return e.first == id; });
      if (a == angles.end()) angles.emplace_back(id, angle_[k]);
      else a->second = angle_[k];
    }
  }

 private:
  const std::vector<PointGroup>& groups_;
  const std::vector<std::size_t>& chain_;
  Vec2 point_;
  GroupMotion base_;
  std::vector<double> angle_;
};

// Joint k turns so that the end points at the target from its pivot.
void aim(Chain& c, std::size_t k, Vec2 target) {
  const Vec2 pivot = c.pivot(k), lever = c.end() - pivot, want = target - pivot;
  if (glm::length(lever) < kTiny || glm::length(want) < kTiny) return;
  c.turn(k, degreesBetween(lever, want));
}

// Joints k and k + 1 as a limb, the joints after them held as they are: the bend at joint k + 1
// that puts the end at the target's distance from joint k (law of cosines, on `side`), then
// joint k aims.
void bend(Chain& c, std::size_t k, Vec2 target, double side) {
  const Vec2 root = c.pivot(k), joint = c.pivot(k + 1), end = c.end();
  const double upper = glm::length(joint - root), lower = glm::length(end - joint);
  if (upper < kTiny || lower < kTiny) return aim(c, k, target);
  const double reach = std::clamp(glm::length(target - root), std::abs(upper - lower), upper + lower);
  // The angle between the upper segment's direction and the lower one's, now and wanted.
  const double now = degreesBetween(joint - root, end - joint);
  const double cosBend = (reach * reach - upper * upper - lower * lower) / (2 * upper * lower);
  const double wanted = std::acos(std::clamp(cosBend, -1.0, 1.0)) * (180.0 / M_PI);
  c.turn(k + 1, side * wanted - now);
  aim(c, k, target);
}

}  // namespace

std::vector<std::size_t> groupChainEndingAt(const std::vector<PointGroup>& groups, std::size_t end, std::size_t count) {
  std::vector<std::size_t> chain;
  if (end >= groups.size()) return chain;
  const std::vector<int> parent = groupParents(groups);
  for (int g = int(end); g >= 0 && (count == 0 || chain.size() < count); g = parent[std::size_t(g)])
    chain.push_back(std::size_t(g));
  std::reverse(chain.begin(), chain.end());
  return chain;
}

Result<GroupReach> reachWithGroups(const std::vector<PointGroup>& groups, GroupAngles& angles,
                                   const std::vector<std::size_t>& chain, Vec2 point, Vec2 target, int maxSweeps,
                                   double tolerance) {
  if (chain.empty() || !finite(point) || !finite(target))
    return refuse("the chain is empty, or the point or the target is not a point");
  const std::vector<int> parent = groupParents(groups);
  for (std::size_t k = 0; k < chain.size(); ++k) {
    if (chain[k] >= groups.size() || (k > 0 && parent[chain[k]] != int(chain[k - 1])))
      return refuse("the chain is not a run of groups from parent to child");
  }
  Chain c(groups, angles, chain, point);
  const auto miss = [&] { return glm::length(target - c.end()); };
  // Each sweep bends the last two as a limb (exact once the target is within their reach, where
  // descent alone crawls: a nearly straight chain), then descends from the end to the root.
  // Each joint bends to the side it bends to now (a straight one: clockwise), kept for the whole
  // solve: a nearly straight limb flipping sides between sweeps would not settle.
  const std::size_t m = c.size();
  std::vector<double> side(m, 1.0);
  for (std::size_t k = 1; k < m; ++k) {
    const Vec2 next = k + 1 < m ? c.pivot(k + 1) : c.end();
    if (degreesBetween(c.pivot(k) - c.pivot(k - 1), next - c.pivot(k)) < 0) side[k] = -1.0;
  }
  int sweeps = 0;
  for (; sweeps < maxSweeps && miss() > tolerance; ++sweeps) {
    // Each pair from the end towards the root bends as a limb (the root pair, with the rest of
    // the chain as its second segment, is exact wherever that reaches), then descent.
    for (std::size_t k = m - 1; k-- > 0 && miss() > tolerance;) bend(c, k, target, side[k + 1]);
    for (std::size_t k = c.size(); k-- > 0 && miss() > tolerance;) aim(c, k, target);
  }
  c.writeTo(angles);
  const double distance = miss();
  return GroupReach{distance <= tolerance, distance, sweeps};
}

}  // namespace ink
