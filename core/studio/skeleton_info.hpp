#pragma once
// A model's skeleton as the Skeleton panel shows it: bones with their rest as yaw / pitch / roll
// (the model keeps quaternions), bindings with their weight knots as [at, first, second].
#include <array>
#include <string>
#include <vector>

#include "core/rig/rigged_model.hpp"
#include "core/studio/core_fields.hpp"

namespace ink {

struct BoneInfo {
  std::string id, name, parentId;
  double length = 0;
  std::array<double, 3> head{};
  BoneAngles rest;
  JointLimits limits;
  static constexpr auto fields() {
    return std::tuple{field("id", &BoneInfo::id),         field("name", &BoneInfo::name),
                      field("parentId", &BoneInfo::parentId), field("length", &BoneInfo::length),
                      field("head", &BoneInfo::head),     field("rest", &BoneInfo::rest),
                      field("limits", &BoneInfo::limits)};
  }
  bool operator==(const BoneInfo& o) const {
    return id == o.id && name == o.name && parentId == o.parentId && length == o.length && head == o.head &&
           rest.yaw == o.rest.yaw && rest.pitch == o.rest.pitch && rest.roll == o.rest.roll && limits == o.limits;
  }
};

struct BindingInfo {
  std::string partId, curveId, boneId, secondBoneId;
  std::vector<std::array<double, 3>> weights;  // per knot: at, first, second
  static constexpr auto fields() {
    return std::tuple{field("partId", &BindingInfo::partId), field("curveId", &BindingInfo::curveId),
                      field("boneId", &BindingInfo::boneId), field("secondBoneId", &BindingInfo::secondBoneId),
                      field("weights", &BindingInfo::weights)};
  }
  bool operator==(const BindingInfo&) const = default;
};

struct SkeletonInfo {
  std::vector<BoneInfo> bones;
  std::vector<BindingInfo> bindings;
  std::vector<OrderOverride> overrides;
  static constexpr auto fields() {
    return std::tuple{field("bones", &SkeletonInfo::bones), field("bindings", &SkeletonInfo::bindings),
                      field("overrides", &SkeletonInfo::overrides)};
  }
  bool operator==(const SkeletonInfo&) const = default;
};

constexpr auto fieldsOf(const ScreenBone*) {
  return std::tuple{field("boneId", &ScreenBone::boneId), field("head", &ScreenBone::head),
                    field("tail", &ScreenBone::tail), field("depth", &ScreenBone::depth),
                    field("inFront", &ScreenBone::inFront)};
}

SkeletonInfo infoOf(const Skeleton& s);

}  // namespace ink
