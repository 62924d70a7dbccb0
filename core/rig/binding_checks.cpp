#include "core/rig/binding_checks.hpp"

#include <algorithm>
#include <cmath>
#include <string_view>
#include <unordered_map>
#include <unordered_set>

#include "core/rig/check_wording.hpp"

namespace ink {

namespace {

using wording::bone;
using wording::bound;
using wording::number;

// Knots closer than this along the bone are one place to the file (which keeps 1e-6) only when
// they coincide; 1e-4 apart survives a write and a read with room to spare.
constexpr double kMinKnotGap = 1e-4;

using IdSet = std::unordered_set<std::string_view>;

IdSet setOf(const std::vector<std::string>& ids) { return IdSet(ids.begin(), ids.end()); }

bool known(const IdSet& ids, const std::string& id) { return !id.empty() && ids.count(id); }

/// Bone index by id, built once per check (the skeleton's own boneIndex is a linear scan).
using BoneIndex = std::unordered_map<std::string_view, std::size_t>;
BoneIndex indexOf(const Skeleton& s) {
  BoneIndex out;
  out.reserve(s.bones.size());
  for (std::size_t i = 0; i < s.bones.size(); ++i) out.emplace(s.bones[i].id, i);
  return out;
}
std::size_t find(const BoneIndex& index, const std::string& id) {
  auto it = index.find(id);
  return it == index.end() ? kNoBone : it->second;
}

std::optional<std::string> checkWeights(const BoneBinding& b) {
  const std::string of = "The weights of the binding of " + bound(b);
  if (b.secondBoneId.empty()) {
    if (!b.weights.empty()) return of + " are given without a second bone to share them";
    return std::nullopt;
  }
  for (std::size_t k = 0; k < b.weights.size(); ++k) {
    const WeightKnot& w = b.weights[k];
    const std::string at = " at " + number(w.at);
    if (!std::isfinite(w.at) || !std::isfinite(w.first) || !std::isfinite(w.second))
      return of + " are not numbers at knot " + std::to_string(k + 1);
    if (w.first < 0 || w.second < 0)
      return of + " are negative" + at + " (" + number(w.first) + " and " + number(w.second) + ")";
    if (w.at < 0 || w.at > 1)
      return of + " have a knot at " + number(w.at) + " along the bone; knots lie from 0 (head) to 1 (tail)";
    if (std::abs(w.first + w.second - 1) > 1e-6)
      return of + " sum to " + number(w.first + w.second) + at + ", not 1";
    if (k > 0 && !(w.at > b.weights[k - 1].at))
      return of + " are not in ascending order along the bone (" + number(w.at) + " comes after " +
             number(b.weights[k - 1].at) + ")";
    if (k > 0 && w.at - b.weights[k - 1].at < kMinKnotGap * (1 - 1e-9))
      return of + " have knots at " + number(b.weights[k - 1].at) + " and " + number(w.at) +
             ", closer than 0.0001 along the bone";
  }
  return std::nullopt;
}

struct Known {
  IdSet parts, curves, extremes, channels;
  BoneIndex bones;
  IdSet boundParts, boundCurves;
  std::unordered_set<std::string_view> overrideIds;
};

std::optional<std::string> checkBinding(const Skeleton& s, Known& c, std::size_t k) {
  const BoneBinding& b = s.bindings[k];
  if (!b.partId.empty() && !b.curveId.empty())
    return "A binding names both part '" + b.partId + "' and curve '" + b.curveId + "'; it must name one";
  if (b.partId.empty() && b.curveId.empty())
    return "A binding to bone '" + b.boneId + "' names neither a part nor a curve";
  if (!b.partId.empty() && !known(c.parts, b.partId))
    return "Part '" + b.partId + "' is bound to a bone but the model has no such part";
  if (!b.curveId.empty() && !known(c.curves, b.curveId))
    return "Curve '" + b.curveId + "' is bound to a bone but the model has no such curve";
  if ((!b.partId.empty() && !c.boundParts.insert(b.partId).second) ||
      (!b.curveId.empty() && !c.boundCurves.insert(b.curveId).second))
    return "The " + bound(b) + " is bound twice; it can follow one bone";
  const std::size_t i = find(c.bones, b.boneId);
  if (i == kNoBone) return "The " + bound(b) + " is bound to bone '" + b.boneId + "', which does not exist";
  if (!b.secondBoneId.empty()) {
    const std::size_t j = find(c.bones, b.secondBoneId);
    if (j == kNoBone)
      return "The second bone '" + b.secondBoneId + "' of the binding of " + bound(b) + " does not exist";
    const Bone &first = s.bones[i], &second = s.bones[j];
    if (i == j || (first.parentId != second.id && second.parentId != first.id))
      return "The second bone " + bone(second) + " of the binding of " + bound(b) +
             " is neither the parent nor a child of bone " + bone(first);
  }
  return checkWeights(b);
}

std::optional<std::string> checkOverride(const Skeleton& s, Known& c, std::size_t k) {
  const OrderOverride& o = s.overrides[k];
  if (o.id.empty()) return "Order override number " + std::to_string(k + 1) + " has no id";
  if (!c.overrideIds.insert(o.id).second) return "Two order overrides have the id '" + o.id + "'";
  const std::string name = "Order override '" + o.id + "'";
  if (o.kind == OrderOverrideKind::ExtremeOrder) {
    if (!known(c.extremes, o.extremeId))
      return name + " keeps the order of extreme '" + o.extremeId + "', which the model does not have";
  } else {
    for (const std::string* part : {&o.frontPart, &o.backPart})
      if (!known(c.parts, *part))
        return name + " puts part '" + o.frontPart + "' in front of part '" + o.backPart + "', but the model has no part '" +
               *part + "'";
  }
  if (!o.rangeChannel.empty() && !known(c.channels, o.rangeChannel))
    return name + " applies over channel '" + o.rangeChannel + "', which the model does not have";
  if (!std::isfinite(o.from) || !std::isfinite(o.to)) return name + " has a range that is not a number";
  return std::nullopt;
}

}  // namespace

std::optional<std::string> checkBindings(const Skeleton& skeleton, const SkeletonContext& context) {
  Known c;
  c.parts = setOf(context.partIds);
  c.curves = setOf(context.curveIds);
  c.bones = indexOf(skeleton);
  for (std::size_t k = 0; k < skeleton.bindings.size(); ++k)
    if (auto e = checkBinding(skeleton, c, k)) return e;
  return std::nullopt;
}

std::optional<std::string> checkOverrides(const Skeleton& skeleton, const SkeletonContext& context) {
  Known c;
  c.parts = setOf(context.partIds);
  c.extremes = setOf(context.extremeIds);
  c.channels = setOf(context.channelIds);
  for (std::size_t k = 0; k < skeleton.overrides.size(); ++k)
    if (auto e = checkOverride(skeleton, c, k)) return e;
  return std::nullopt;
}

}  // namespace ink
