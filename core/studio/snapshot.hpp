#pragma once
// What the panels show, as one revision-stamped value in three parts, each stamped with the
// revision at which it last changed, so the page redraws a panel only when its part moved
// (never by polling getters and comparing their text):
// - session: the tools, what the paper shows, the selection and picks, the sliders, the
//   playhead, the pen's settings (small; looked at after every call and pointer batch);
// - document: the models, the scene and timeline, the tips, the groups and the drawing order
//   of the extreme edited (looked at when the document or the drawing edited changes);
// - atFrame: the values the timeline and the pose panels show at the current frame.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/base/fields.hpp"
#include "core/doc/drawing_ref.hpp"
#include "core/studio/core_fields.hpp"
#include "core/studio/model_info.hpp"
#include "core/studio/playhead.hpp"
#include "core/studio/scene_info.hpp"
#include "core/studio/studio_info.hpp"

namespace ink {

class Studio;

struct SessionState {
  std::string tool;   // "pen", "eraser", "select", "group", "deform", "bone" or "pose"
  std::string shown;  // "sketch", "extreme", "inbetween" or "camera"
  bool canDraw = true, posing = false, cameraView = false, playing = false, loop = true;
  double frame = 0;
  OnionSettings onion;
  bool canUndo = false, canRedo = false;
  std::string undoLabel, redoLabel;
  int selectionCount = 0;
  View view;
  std::string selectedModel, currentPart;
  SliderState sliders;
  std::string pickShape;
  int pickedPointCount = 0;
  std::array<double, 2> pointPivot{};
  std::string restoredGroup, toolMessage;
  bool deformSourceReady = false;
  std::string selectedBone;
  bool showWeights = false;
  int ikChainLength = 1;
  std::string poseInstance, timelineInstance;
  BrushStyleInfo brush;
  std::string renderQuality;
  static constexpr auto fields() {
    using S = SessionState;
    return std::tuple{field("tool", &S::tool),
                      field("shown", &S::shown),
                      field("canDraw", &S::canDraw),
                      field("posing", &S::posing),
                      field("cameraView", &S::cameraView),
                      field("playing", &S::playing),
                      field("loop", &S::loop),
                      field("frame", &S::frame),
                      field("onion", &S::onion),
                      field("canUndo", &S::canUndo),
                      field("canRedo", &S::canRedo),
                      field("undoLabel", &S::undoLabel),
                      field("redoLabel", &S::redoLabel),
                      field("selectionCount", &S::selectionCount),
                      field("view", &S::view),
                      field("selectedModel", &S::selectedModel),
                      field("currentPart", &S::currentPart),
                      field("sliders", &S::sliders),
                      field("pickShape", &S::pickShape),
                      field("pickedPointCount", &S::pickedPointCount),
                      field("pointPivot", &S::pointPivot),
                      field("restoredGroup", &S::restoredGroup),
                      field("toolMessage", &S::toolMessage),
                      field("deformSourceReady", &S::deformSourceReady),
                      field("selectedBone", &S::selectedBone),
                      field("showWeights", &S::showWeights),
                      field("ikChainLength", &S::ikChainLength),
                      field("poseInstance", &S::poseInstance),
                      field("timelineInstance", &S::timelineInstance),
                      field("brush", &S::brush),
                      field("renderQuality", &S::renderQuality)};
  }
  bool operator==(const SessionState&) const = default;
};

struct DocumentState {
  std::string name;
  std::vector<ModelInfo> models;
  std::optional<SortingOrder> sortingOrder;  // of the extreme edited
  SceneInfo scene;
  TimelineInfo timeline;
  std::vector<TipInfo> tips;
  std::vector<PointGroup> groups;  // of the drawing edited
  DeformSettings deform;
  static constexpr auto fields() {
    using D = DocumentState;
    return std::tuple{field("name", &D::name),         field("models", &D::models),
                      field("sortingOrder", &D::sortingOrder), field("scene", &D::scene),
                      field("timeline", &D::timeline), field("tips", &D::tips),
                      field("groups", &D::groups),     field("deform", &D::deform)};
  }
};

struct PropertyValue {
  std::string object, property;
  double value = 0;
  static constexpr auto fields() {
    return std::tuple{field("object", &PropertyValue::object), field("property", &PropertyValue::property),
                      field("value", &PropertyValue::value)};
  }
  bool operator==(const PropertyValue&) const = default;
};

struct FrameState {
  double frame = 0;
  std::string instance;               // the timeline's
  std::vector<PropertyValue> values;  // its properties and the camera's, at the frame
  std::vector<BonePose> bonePoses;    // its bones' poses at the frame
  std::string hierarchyInstance;      // the selected model's instance the Pose panel turns
  std::vector<PropertyValue> hierarchy;  // that instance's group angles
  static constexpr auto fields() {
    using F = FrameState;
    return std::tuple{field("frame", &F::frame),         field("instance", &F::instance),
                      field("values", &F::values),       field("bonePoses", &F::bonePoses),
                      field("hierarchyInstance", &F::hierarchyInstance), field("hierarchy", &F::hierarchy)};
  }
  bool operator==(const FrameState&) const = default;
};

struct StudioSnapshot {
  std::uint64_t revision = 0;
  std::uint64_t sessionStamp = 0, documentStamp = 0, frameStamp = 0;
  SessionState session;
  DocumentState document;
  FrameState atFrame;
};

/// What each part was built from, so a part is built again only when that moved.
struct SnapshotCache {
  StudioSnapshot snapshot;
  bool built = false;
  std::uint64_t touched = 0, documentRevision = 0;
  DrawingRef target;
  std::string selectedModel;
  double frame = -1;
  std::string timelineInstance;
};

/// Brings the studio's snapshot up to date (Studio::snapshot calls it).
class SnapshotBuilder {
 public:
  static void update(Studio& studio, SnapshotCache& cache);
};

}  // namespace ink
