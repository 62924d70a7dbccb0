#pragma once
// The 2.5D models as the Models, Pose and Sorting order panels show them: plain values built
// from the document (the page never holds core objects).
#include <optional>
#include <string>
#include <vector>

#include "core/base/fields.hpp"
#include "core/doc/document.hpp"
#include "core/commands/skeleton_edits.hpp"  // findModel
#include "core/studio/core_fields.hpp"
#include "core/studio/emotion_group_fields.hpp"
#include "core/studio/skeleton_info.hpp"

namespace ink {

struct ModelSummary {
  std::string id, name;
  bool tree = false;              // a tree model (grown from rules, docs/trees.md)
  std::string treeRole = "none";  // "none", or "branch" / "foliage": an element of the tree repository
  bool gas = false;               // a gaseous phenomenon (its extremes are its path, docs/gas.md)
  static constexpr auto fields() {
    return std::tuple{field("id", &ModelSummary::id), field("name", &ModelSummary::name),
                      field("tree", &ModelSummary::tree), field("treeRole", &ModelSummary::treeRole),
                      field("gas", &ModelSummary::gas)};
  }
  bool operator==(const ModelSummary&) const = default;
};

struct ChannelInfo {
  std::string id, name, kind;  // kind: "yaw", "pitch" or "custom"
  double min = 0, max = 0, defaultValue = 0;
  std::vector<std::string> parts;  // an emotion channel's parts (chapter 6); empty: the whole model's
  static constexpr auto fields() {
    return std::tuple{field("id", &ChannelInfo::id),   field("name", &ChannelInfo::name),
                      field("kind", &ChannelInfo::kind), field("min", &ChannelInfo::min),
                      field("max", &ChannelInfo::max), field("defaultValue", &ChannelInfo::defaultValue),
                      field("parts", &ChannelInfo::parts)};
  }
  bool operator==(const ChannelInfo&) const = default;
};

struct PartInfo {
  std::string id, name;
  std::vector<std::string> curveIds;
  static constexpr auto fields() {
    return std::tuple{field("id", &PartInfo::id), field("name", &PartInfo::name), field("curveIds", &PartInfo::curveIds)};
  }
  bool operator==(const PartInfo&) const = default;
};

struct ExtremeInfo {
  std::string id;
  std::vector<double> coords;  // one per channel
  int curves = 0;
  std::string generated;  // the emotion channel whose version the generator made it ("" = drawn)
  bool edited = false;    // generated, and its parts' curves changed since (regenerating keeps it)
  static constexpr auto fields() {
    return std::tuple{field("id", &ExtremeInfo::id), field("coords", &ExtremeInfo::coords),
                      field("curves", &ExtremeInfo::curves), field("generated", &ExtremeInfo::generated),
                      field("edited", &ExtremeInfo::edited)};
  }
  bool operator==(const ExtremeInfo&) const = default;
};

struct ModelInfo {
  std::string id, name, blend;  // blend: "linear" or "smooth"
  std::vector<ChannelInfo> channels;
  std::vector<PartInfo> parts;
  std::vector<ExtremeInfo> extremes;
  std::vector<PointGroup> groups;  // its hierarchy of control-point groups
  SkeletonInfo skeleton;           // its bones (none: not rigged)
  bool tree = false;               // a tree model: its look is treeInfo's (core/studio/tree_info.hpp)
  std::string treeRole = "none";   // "none", "branch" or "foliage" (the tree repository)
  std::vector<EmotionGroup> emotionGroups;  // named sets of emotion degrees (docs/faces.md)
  static constexpr auto fields() {
    return std::tuple{field("id", &ModelInfo::id),         field("name", &ModelInfo::name),
                      field("blend", &ModelInfo::blend),   field("channels", &ModelInfo::channels),
                      field("parts", &ModelInfo::parts),   field("extremes", &ModelInfo::extremes),
                      field("groups", &ModelInfo::groups), field("skeleton", &ModelInfo::skeleton),
                      field("tree", &ModelInfo::tree),     field("treeRole", &ModelInfo::treeRole),
                      field("emotionGroups", &ModelInfo::emotionGroups)};
  }
  bool operator==(const ModelInfo&) const = default;
};

/// Where the selected model's channel sliders stand and what that shows.
struct SliderState {
  std::string model;            // "" = no model selected
  std::vector<double> coords;   // one per channel
  std::string editing;          // the extreme edited ("" = viewing an in-between)
  std::string nearest;          // the extreme whose drawing order the in-between uses
  static constexpr auto fields() {
    return std::tuple{field("model", &SliderState::model), field("coords", &SliderState::coords),
                      field("editing", &SliderState::editing), field("nearest", &SliderState::nearest)};
  }
  bool operator==(const SliderState&) const = default;
};

/// A curve in the sorting order. `name` is what the animator reads: its part's name and its
/// place among the part's curves ("eyes 2"), or "curve n" for one in no part (n counting such
/// curves by when they were drawn); `color` its line colour as #rrggbb, for a swatch.
struct OrderedCurve {
  std::string id, partId;
  bool visible = true;
  std::string name, color;
  static constexpr auto fields() {
    return std::tuple{field("id", &OrderedCurve::id), field("partId", &OrderedCurve::partId),
                      field("visible", &OrderedCurve::visible), field("name", &OrderedCurve::name),
                      field("color", &OrderedCurve::color)};
  }
  bool operator==(const OrderedCurve&) const = default;
};

struct PartName {
  std::string id, name;
  static constexpr auto fields() { return std::tuple{field("id", &PartName::id), field("name", &PartName::name)}; }
  bool operator==(const PartName&) const = default;
};

/// The drawing order of the extreme being edited, back to front.
struct SortingOrder {
  std::string extreme;
  std::vector<PartName> parts;
  std::vector<OrderedCurve> curves;
  static constexpr auto fields() {
    return std::tuple{field("extreme", &SortingOrder::extreme), field("parts", &SortingOrder::parts),
                      field("curves", &SortingOrder::curves)};
  }
  bool operator==(const SortingOrder&) const = default;
};

std::vector<ModelSummary> modelList(const Document& doc);
ModelInfo infoOf(const DocumentModel& m);
/// The extreme of `extremeId` and its model, if any model has it.
const DocumentModel* modelOfExtreme(const Document& doc, const std::string& extremeId);

}  // namespace ink
