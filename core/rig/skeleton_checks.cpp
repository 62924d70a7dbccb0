#include "core/rig/skeleton_checks.hpp"

#include <algorithm>
#include <cmath>
#include <string_view>
#include <unordered_map>

#include "core/rig/binding_checks.hpp"
#include "core/rig/bone_rotation.hpp"
#include "core/rig/check_wording.hpp"

namespace ink {

namespace {

using wording::bone;
using wording::number;

bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

std::optional<std::string> checkLimit(const Bone& b, const char* what, double lo, double hi) {
  if (!std::isfinite(lo) || !std::isfinite(hi))
    return "Bone " + bone(b) + " has a " + what + " limit that is not a number";
  if (lo > hi)
    return "Bone " + bone(b) + " has a " + what + " limit from " + number(lo) + " to " + number(hi) +
           " degrees: the minimum is above the maximum";
  return std::nullopt;
}

// What a bone is on its own: its id, head, length, rest rotation and limits.
using BoneIndex = std::unordered_map<std::string_view, std::size_t>;

std::optional<std::string> checkBoneValues(const Skeleton& s, std::size_t i, BoneIndex& index) {
  const Bone& b = s.bones[i];
  if (b.id.empty())
    return "Bone number " + std::to_string(i + 1) + (b.name.empty() ? "" : " (" + b.name + ")") + " has no id";
  if (auto [it, fresh] = index.emplace(b.id, i); !fresh) {
      const std::string& a = s.bones[it->second].name;
      return "Two bones have the id '" + b.id + "'" +
             (a.empty() && b.name.empty() ? "" : " (" + (a.empty() ? "unnamed" : a) + " and " + (b.name.empty() ? "unnamed" : b.name) + ")");
    }
  if (!finite(b.head)) return "Bone " + bone(b) + " has a head position that is not a number";
  if (!(b.length > 0) || !std::isfinite(b.length))
    return "Bone " + bone(b) + " has length " + number(b.length) + " px; a bone must be longer than 0";
  if (!isUnitRotation(b.rest)) return "The rest rotation of bone " + bone(b) + " is not a unit quaternion";
  const JointLimits& l = b.limits;
  if (auto e = checkLimit(b, "yaw", l.minYaw, l.maxYaw)) return e;
  if (auto e = checkLimit(b, "pitch", l.minPitch, l.maxPitch)) return e;
  return checkLimit(b, "roll", l.minRoll, l.maxRoll);
}

// The hierarchy: parents exist, no bone is its own ancestor, parents come first.
std::optional<std::string> checkHierarchy(const Skeleton& s, const BoneIndex& index) {
  const std::size_t n = s.bones.size();
  std::vector<std::size_t> parent(n, kNoBone);
  for (std::size_t i = 0; i < n; ++i) {
    const Bone& b = s.bones[i];
    if (b.parentId.empty()) continue;
    auto it = index.find(b.parentId);
    if (it == index.end()) return "Bone " + bone(b) + " hangs from bone '" + b.parentId + "', which does not exist";
    parent[i] = it->second;
  }
  // Each chain of parents is walked once: a walk stops at a bone known to reach a root, and
  // coming back to a bone of the walk itself is a loop. The first bone in order on any loop is
  // reported.
  enum : char { kUnknown, kWalking, kDone };
  std::vector<char> state(n, kUnknown);
  std::vector<std::size_t> walk;
  std::size_t looped = kNoBone;
  for (std::size_t i = 0; i < n; ++i) {
    walk.clear();
    std::size_t a = i;
    while (a != kNoBone && state[a] == kUnknown) state[a] = kWalking, walk.push_back(a), a = parent[a];
    if (a != kNoBone && state[a] == kWalking) {
      looped = std::min(looped, a);
      for (std::size_t b = parent[a]; b != a; b = parent[b]) looped = std::min(looped, b);
    }
    for (std::size_t w : walk) state[w] = kDone;
  }
  if (looped != kNoBone) return "Bone " + bone(s.bones[looped]) + " is its own ancestor";
  for (std::size_t i = 0; i < n; ++i)
    if (parent[i] != kNoBone && parent[i] > i)
      return "Bone " + bone(s.bones[i]) + " comes before its parent " + bone(s.bones[parent[i]]) +
             "; parents must come first";
  return std::nullopt;
}

}  // namespace

std::optional<std::string> checkSkeleton(const Skeleton& skeleton, const SkeletonContext& context) {
  BoneIndex index;
  index.reserve(skeleton.bones.size());
  for (std::size_t i = 0; i < skeleton.bones.size(); ++i)
    if (auto e = checkBoneValues(skeleton, i, index)) return e;
  if (auto e = checkHierarchy(skeleton, index)) return e;
  if (auto e = checkBindings(skeleton, context)) return e;
  return checkOverrides(skeleton, context);
}

bool sortParentsFirst(std::vector<Bone>& bones) {
  const std::size_t n = bones.size();
  std::vector<std::size_t> parent(n, kNoBone);
  for (std::size_t i = 0; i < n; ++i) {
    if (bones[i].parentId.empty()) continue;
    for (std::size_t j = 0; j < n && parent[i] == kNoBone; ++j)
      if (bones[j].id == bones[i].parentId) parent[i] = j;
    if (parent[i] == kNoBone) return false;
  }
  // Each time, the first bone (in the given order) whose parent is placed: the given order
  // wherever the hierarchy allows it.
  std::vector<char> placed(n, 0);
  std::vector<std::size_t> order;
  order.reserve(n);
  while (order.size() < n) {
    std::size_t next = kNoBone;
    for (std::size_t i = 0; i < n && next == kNoBone; ++i)
      if (!placed[i] && (parent[i] == kNoBone || placed[parent[i]])) next = i;
    if (next == kNoBone) return false;  // what is left hangs in a loop
    placed[next] = 1;
    order.push_back(next);
  }
  std::vector<Bone> sorted;
  sorted.reserve(n);
  for (std::size_t i : order) sorted.push_back(std::move(bones[i]));
  bones = std::move(sorted);
  return true;
}

}  // namespace ink
