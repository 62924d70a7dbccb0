#pragma once
// What the panels show, as one revision-stamped value in parts, each stamped with the
// revision at which it last changed, so the page redraws a panel only when a part it shows
// moved (never by polling getters and comparing their text):
// - tools: the tool, what the paper shows, undo, the selection and picks, the pen's settings;
// - selection: the model selected, its sliders, the timeline's and the Pose tool's instances;
// - playhead: the frame, playback and onion skins (moves every frame while playing);
//   (these three are small; looked at after every call and pointer batch, kept when equal)
// - document: the models, the drawing order of the extreme edited, the scene and timeline,
//   the tips, the groups, each piece stamped on its own (looked at when the document or the
//   drawing edited changes);
// - atFrame: the values the timeline and the pose panels show at the current frame.
#include <algorithm>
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
#include "core/studio/brush_info.hpp"
#include "core/studio/frame_stats.hpp"
#include "core/studio/stroke_path_info.hpp"

namespace ink {

class Studio;

/// The tools and what they work on: changes with tools, pen settings, picks and selections.
struct ToolsState {
  std::string tool;   // "pen", "eraser", "select", "group", "deform", "bone", "pose" or "path"
  std::string shown;  // "sketch", "extreme", "inbetween" or "camera"
  bool canDraw = true, posing = false;
  bool canUndo = false, canRedo = false;
  std::string undoLabel, redoLabel;
  int selectionCount = 0;
  bool colourEverywhere = false;  // Studio::selectionOneColourEverywhere()
  View view;
  std::string pickShape;
  int pickedPointCount = 0;
  std::array<double, 2> pointPivot{};
  std::string restoredGroup, toolMessage;
  std::string note;   // Studio::note(): "New extreme 3 at Y 30°, X 0°"
  int noteCount = 0;
  bool deformSourceReady = false;
  std::string selectedBone;
  bool showWeights = false;
  int ikChainLength = 1;
  int groupChainLength = 0;
  BrushStyleInfo brush;
  std::string renderQuality;
  static constexpr auto fields() {
    using T = ToolsState;
    return std::tuple{field("tool", &T::tool),
                      field("shown", &T::shown),
                      field("canDraw", &T::canDraw),
                      field("posing", &T::posing),
                      field("canUndo", &T::canUndo),
                      field("canRedo", &T::canRedo),
                      field("undoLabel", &T::undoLabel),
                      field("redoLabel", &T::redoLabel),
                      field("selectionCount", &T::selectionCount),
                      field("colourEverywhere", &T::colourEverywhere),
                      field("view", &T::view),
                      field("pickShape", &T::pickShape),
                      field("pickedPointCount", &T::pickedPointCount),
                      field("pointPivot", &T::pointPivot),
                      field("restoredGroup", &T::restoredGroup),
                      field("toolMessage", &T::toolMessage),
                      field("note", &T::note),
                      field("noteCount", &T::noteCount),
                      field("deformSourceReady", &T::deformSourceReady),
                      field("selectedBone", &T::selectedBone),
                      field("showWeights", &T::showWeights),
                      field("ikChainLength", &T::ikChainLength),
                      field("groupChainLength", &T::groupChainLength),
                      field("brush", &T::brush),
                      field("renderQuality", &T::renderQuality)};
  }
  bool operator==(const ToolsState&) const = default;
};

/// Which model, part and instances the panels are about, and where the sliders stand.
struct SelectionState {
  std::string selectedModel, currentPart;
  SliderState sliders;
  std::string timelineInstance, poseInstance;
  static constexpr auto fields() {
    using S = SelectionState;
    return std::tuple{field("selectedModel", &S::selectedModel), field("currentPart", &S::currentPart),
                      field("sliders", &S::sliders), field("timelineInstance", &S::timelineInstance),
                      field("poseInstance", &S::poseInstance)};
  }
  bool operator==(const SelectionState&) const = default;
};

/// The playhead: changes every frame while playing.
struct PlayheadState {
  double frame = 0;
  bool playing = false, loop = true, cameraView = false;
  OnionSettings onion;
  static constexpr auto fields() {
    using P = PlayheadState;
    return std::tuple{field("frame", &P::frame), field("playing", &P::playing), field("loop", &P::loop),
                      field("cameraView", &P::cameraView), field("onion", &P::onion)};
  }
  bool operator==(const PlayheadState&) const = default;
};

/// The project's name, its scene and its timeline.
struct SceneState {
  std::string name;
  SceneInfo scene;
  TimelineInfo timeline;
  static constexpr auto fields() {
    return std::tuple{field("name", &SceneState::name), field("scene", &SceneState::scene),
                      field("timeline", &SceneState::timeline)};
  }
  bool operator==(const SceneState&) const = default;
};

/// The groups of the drawing edited and the deformation settings.
struct GroupsState {
  std::vector<PointGroup> groups;
  DeformSettings deform;
  static constexpr auto fields() {
    return std::tuple{field("groups", &GroupsState::groups), field("deform", &GroupsState::deform)};
  }
  bool operator==(const GroupsState&) const = default;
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

/// A part of the snapshot and the revision at which it last changed.
template <class T>
struct Stamped {
  T value;
  std::uint64_t stamp = 0;
};

/// What the document holds for the panels, each piece stamped on its own, so the panels of an
/// unchanged piece keep it as it was (the drawing order coming and going as the sliders cross
/// an extreme redraws the Sorting order panel alone).
struct DocumentParts {
  Stamped<std::vector<ModelInfo>> models;
  Stamped<std::optional<SortingOrder>> sortingOrder;  // of the extreme edited
  Stamped<SceneState> scene;
  Stamped<std::vector<TipInfo>> tips;
  Stamped<GroupsState> groups;
  /// The latest stamp of its pieces.
  std::uint64_t stamp() const {
    return std::max({models.stamp, sortingOrder.stamp, scene.stamp, tips.stamp, groups.stamp});
  }
};

struct StudioSnapshot {
  std::uint64_t revision = 0;
  Stamped<ToolsState> tools;
  Stamped<SelectionState> selection;
  Stamped<PlayheadState> playhead;
  DocumentParts document;
  Stamped<FrameState> atFrame;
};

/// What each part was built from, so a part is built again only when that moved.
struct SnapshotCache {
  StudioSnapshot snapshot;
  bool built = false;
  std::uint64_t touched = 0, documentRevision = 0;
  DrawingRef target;
  std::uint64_t inbetweenStamp = 0;  // Editor::inbetweenStamp: the in-between drawn on moved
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
