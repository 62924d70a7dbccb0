// Format 4 rules of one model's skeleton that no single field shows, checked in the file's own
// order so each message names the file's path: bone ids distinct, parents present and without
// loops, bindings naming the model's parts, curves and bones (a second bone next to the first,
// weight knots ascending), overrides naming its extremes, parts and channels. rig's
// checkSkeleton (the rules the edits share) then judges the skeleton as the model will hold it.
#include <string_view>
#include <unordered_map>
#include <unordered_set>

#include "core/io/project_reader.hpp"
#include "core/rig/skeleton_checks.hpp"

namespace ink::io {

namespace {
std::string quoted(const std::string& id) { return "\"" + shown(id) + "\""; }
std::string at(std::size_t i) { return "[" + std::to_string(i) + "]"; }
using Index = std::unordered_map<std::string_view, std::size_t>;

Index boneIndex(const std::vector<Bone>& bones) {
  Index out;
  for (std::size_t b = 0; b < bones.size(); ++b) out.emplace(bones[b].id, b);
  return out;
}
}  // namespace

bool sortBonesParentsFirst(std::vector<Bone>& bones) {
  // Each bone goes in as soon as its parent is in, ancestors first: a list already parents-first
  // stays exactly as it is.
  const Index index = boneIndex(bones);
  std::vector<char> placed(bones.size(), 0);
  std::vector<std::size_t> order, chain;
  order.reserve(bones.size());
  for (std::size_t b = 0; b < bones.size(); ++b) {
    chain.clear();
    for (std::size_t c = b; !placed[c];) {
      chain.push_back(c);
      if (chain.size() > bones.size()) return false;  // a loop
      if (bones[c].parentId.empty()) break;
      auto p = index.find(bones[c].parentId);
      if (p == index.end()) return false;
      c = p->second;
    }
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
      if (placed[*it]) continue;
      placed[*it] = 1;
      order.push_back(*it);
    }
  }
  std::vector<Bone> sorted;
  sorted.reserve(bones.size());
  for (std::size_t b : order) sorted.push_back(std::move(bones[b]));
  bones = std::move(sorted);
  return true;
}

bool ProjectReader::checkModelSkeleton(const DocumentModel& m) {
  const Skeleton& s = m.skeleton;
  if (s.bones.empty() && s.bindings.empty() && s.overrides.empty()) return true;
  Scope field(*this, "skeleton");
  if (!checkBones(s.bones) || !checkBindings(m) || !checkOverrides(m)) return false;
  Skeleton held = s;
  sortBonesParentsFirst(held.bones);
  SkeletonContext context;
  for (const Part& p : m.parts) context.partIds.push_back(p.id);
  if (!m.extremes.empty())
    for (const Stroke& c : m.extremes[0].curves) context.curveIds.push_back(c.id);
  for (const Extreme& e : m.extremes) context.extremeIds.push_back(e.id);
  for (const Channel& c : m.channels) context.channelIds.push_back(c.id);
  if (std::optional<std::string> problem = checkSkeleton(held, context)) return fail(*problem);
  return true;
}

bool ProjectReader::checkBones(const std::vector<Bone>& bones) {
  Scope list(*this, "bones");
  Index index;
  for (std::size_t b = 0; b < bones.size(); ++b) {
    if (auto [it, fresh] = index.emplace(bones[b].id, b); !fresh) {
      Scope a(*this, b), c(*this, "id");
      return fail("duplicate bone id " + quoted(bones[b].id) + " (also bones" + at(it->second) + ".id)");
    }
  }
  for (std::size_t b = 0; b < bones.size(); ++b) {
    const std::string& parent = bones[b].parentId;
    if (parent.empty() || index.count(parent)) continue;
    Scope a(*this, b), c(*this, "parent");
    return fail("no bone " + quoted(parent) + " in this skeleton");
  }
  // Loops: walk each chain of parents, stopping at a bone known to reach a root (linear time).
  enum : char { kUnknown, kWalking, kRooted };
  std::vector<char> state(bones.size(), kUnknown);
  std::vector<std::size_t> chain;
  for (std::size_t start = 0; start < bones.size(); ++start) {
    chain.clear();
    std::size_t b = start;
    while (state[b] == kUnknown) {
      state[b] = kWalking;
      chain.push_back(b);
      if (bones[b].parentId.empty()) break;
      b = index.at(bones[b].parentId);
    }
    // Stopped at a bone of this very chain that has a parent: the chain closed on itself.
    if (state[b] == kWalking && !bones[b].parentId.empty()) {
      std::string names;
      bool inLoop = false;
      for (std::size_t c : chain) {
        inLoop = inLoop || c == b;
        if (inLoop) names += bones[c].id + " -> ";
      }
      names += bones[b].id;
      Scope a(*this, b), c(*this, "parent");
      return fail("the parents make a loop (" + names + ")");
    }
    for (std::size_t c : chain) state[c] = kRooted;
  }
  return true;
}

bool ProjectReader::checkBindings(const DocumentModel& m) {
  const Skeleton& s = m.skeleton;
  const Index bones = boneIndex(s.bones);
  std::unordered_set<std::string_view> parts, curves;
  for (const Part& p : m.parts) parts.insert(p.id);
  if (!m.extremes.empty())
    for (const Stroke& c : m.extremes[0].curves) curves.insert(c.id);
  Index boundParts, boundCurves;  // id -> binding index
  Scope list(*this, "bindings");
  for (std::size_t i = 0; i < s.bindings.size(); ++i) {
    const BoneBinding& b = s.bindings[i];
    Scope here(*this, i);
    const bool part = !b.partId.empty();
    const std::string& held = part ? b.partId : b.curveId;
    {
      Scope f(*this, part ? "part" : "curve");
      if (part ? !parts.count(held) : !curves.count(held))
        return fail(part ? "no part " + quoted(held) + " in this model" : "no curve " + quoted(held) + " in this model's extremes");
      if (auto [it, fresh] = (part ? boundParts : boundCurves).emplace(held, i); !fresh)
        return fail(std::string(part ? "part " : "curve ") + quoted(held) + " is already bound (bindings" + at(it->second) + ")");
    }
    auto bone = bones.find(b.boneId);
    if (bone == bones.end()) {
      Scope f(*this, "bone");
      return fail("no bone " + quoted(b.boneId) + " in this skeleton");
    }
    if (!b.secondBoneId.empty()) {
      Scope f(*this, "secondBone");
      auto second = bones.find(b.secondBoneId);
      if (second == bones.end()) return fail("no bone " + quoted(b.secondBoneId) + " in this skeleton");
      const Bone& first = s.bones[bone->second];
      const Bone& other = s.bones[second->second];
      if (first.parentId != other.id && other.parentId != first.id)
        return fail("bone " + quoted(other.id) + " is neither the parent nor a child of " + quoted(first.id) +
                    " (two bones share a point only at their joint)");
    }
    for (std::size_t k = 1; k < b.weights.size(); ++k) {
      if (b.weights[k].at >= b.weights[k - 1].at) continue;
      Scope a(*this, "weights"), c(*this, k), d(*this, std::size_t(0));
      return fail("weight knots go from head to tail: " + shownNumber(b.weights[k].at) + " comes after " +
                  shownNumber(b.weights[k - 1].at));
    }
  }
  return true;
}

bool ProjectReader::checkOverrides(const DocumentModel& m) {
  std::unordered_set<std::string_view> parts, extremes;
  for (const Part& p : m.parts) parts.insert(p.id);
  for (const Extreme& e : m.extremes) extremes.insert(e.id);
  Index ids;
  Scope list(*this, "overrides");
  for (std::size_t i = 0; i < m.skeleton.overrides.size(); ++i) {
    const OrderOverride& o = m.skeleton.overrides[i];
    Scope here(*this, i);
    if (auto [it, fresh] = ids.emplace(o.id, i); !fresh) {
      Scope f(*this, "id");
      return fail("duplicate override id " + quoted(o.id) + " (also overrides" + at(it->second) + ".id)");
    }
    if (o.kind == OrderOverrideKind::ExtremeOrder) {
      if (extremes.count(o.extremeId)) continue;
      Scope f(*this, "extreme");
      return fail("no extreme " + quoted(o.extremeId) + " in this model");
    }
    for (auto [name, part] : {std::pair{"front", &o.frontPart}, std::pair{"back", &o.backPart}}) {
      if (parts.count(*part)) continue;
      Scope f(*this, name);
      return fail("no part " + quoted(*part) + " in this model");
    }
    if (o.frontPart == o.backPart) {
      Scope f(*this, "back");
      return fail("part " + quoted(o.backPart) + " cannot be drawn in front of itself");
    }
    Scope range(*this, "range");
    const std::optional<std::size_t> channel = o.rangeChannel.empty() ? std::nullopt : m.channelIndex(o.rangeChannel);
    if (!o.rangeChannel.empty() && !channel) {
      Scope f(*this, "channel");
      return fail("no channel " + quoted(o.rangeChannel) + " in this model");
    }
    // A yaw range may wrap through 360 (from > to); a range of frames or another channel may not.
    if (o.from > o.to && !rangeMayWrap(m.channels, o.rangeChannel))
      return fail("the range starts at " + shownNumber(o.from) + ", after its end " + shownNumber(o.to));
  }
  return true;
}

}  // namespace ink::io
