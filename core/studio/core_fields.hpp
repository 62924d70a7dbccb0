#pragma once
// The fields of core value types the page reads as they are (core/base/fields.hpp), described
// here so the levels' own headers stay free of the page's concerns. Names are those of
// docs/automation.md.
#include "core/base/fields.hpp"
#include "core/deform/deform_settings.hpp"
#include "core/editor/editor.hpp"
#include "core/group/point_group.hpp"
#include "core/group/point_selection.hpp"
#include "core/render/render_data.hpp"
#include "core/rig/bone.hpp"
#include "core/rig/bone_rotation.hpp"

namespace ink {

constexpr auto fieldsOf(const View*) {
  return std::tuple{field("panX", &View::panX), field("panY", &View::panY), field("zoom", &View::zoom),
                    field("rotation", &View::rotation),
                    field("widthCss", &View::widthCss), field("heightCss", &View::heightCss),
                    field("devicePixelRatio", &View::devicePixelRatio)};
}

constexpr auto fieldsOf(const OversketchPreview*) {
  return std::tuple{field("strokeId", &OversketchPreview::strokeId), field("kind", &OversketchPreview::kind)};
}

constexpr auto fieldsOf(const DeformSettings*) {
  return std::tuple{field("cellsX", &DeformSettings::cellsX), field("cellsY", &DeformSettings::cellsY),
                    field("segments", &DeformSettings::segments), field("local", &DeformSettings::local),
                    field("reach", &DeformSettings::reach)};
}

constexpr auto fieldsOf(const GroupSpan*) {
  return std::tuple{field("curveId", &GroupSpan::curveId), field("from", &GroupSpan::from), field("to", &GroupSpan::to)};
}

constexpr auto fieldsOf(const GroupLimits*) {
  return std::tuple{field("on", &GroupLimits::on), field("min", &GroupLimits::min), field("max", &GroupLimits::max)};
}

constexpr auto fieldsOf(const PointGroup*) {
  return std::tuple{field("id", &PointGroup::id), field("name", &PointGroup::name),
                    field("parentId", &PointGroup::parentId), field("anchor", &PointGroup::anchor),
                    field("spans", &PointGroup::spans), field("limits", &PointGroup::limits)};
}

constexpr auto fieldsOf(const PickedPoints*) {
  return std::tuple{field("curveId", &PickedPoints::curveId), field("indices", &PickedPoints::indices)};
}

constexpr auto fieldsOf(const BoneAngles*) {
  return std::tuple{field("yaw", &BoneAngles::yaw), field("pitch", &BoneAngles::pitch), field("roll", &BoneAngles::roll)};
}

constexpr auto fieldsOf(const JointLimits*) {
  return std::tuple{field("on", &JointLimits::on),         field("minYaw", &JointLimits::minYaw),
                    field("maxYaw", &JointLimits::maxYaw),   field("minPitch", &JointLimits::minPitch),
                    field("maxPitch", &JointLimits::maxPitch), field("minRoll", &JointLimits::minRoll),
                    field("maxRoll", &JointLimits::maxRoll)};
}

constexpr auto fieldsOf(const BonePose*) {
  return std::tuple{field("boneId", &BonePose::boneId), field("yaw", &BonePose::yaw),
                    field("pitch", &BonePose::pitch), field("roll", &BonePose::roll)};
}

constexpr auto fieldsOf(const OrderOverride*) {
  return std::tuple{field("id", &OrderOverride::id),           field("kind", &OrderOverride::kind),
                    field("extremeId", &OrderOverride::extremeId), field("frontPart", &OrderOverride::frontPart),
                    field("backPart", &OrderOverride::backPart), field("rangeChannel", &OrderOverride::rangeChannel),
                    field("from", &OrderOverride::from),       field("to", &OrderOverride::to)};
}

}  // namespace ink
