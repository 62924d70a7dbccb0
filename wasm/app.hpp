#pragma once
// The app module: one Editor, its FrameBuilder, the WebGL2 backend and the project file, behind
// the small surface the embind bindings expose to the page (wasm/bindings.cpp). Composition
// only: every algorithm lives in core/.
//
// What the paper shows: the sketch layer; or, with a model selected, the extreme being edited
// (the editor's target) or the in-between at the channel sliders' values (view only); or, in
// camera view, the animation frame through the camera (view only), with onion skins. Drawings
// other than the sketch layer are copied into a scratch Document the FrameBuilder renders.
// Model, scene and timeline calls live in app_model.cpp and app_timeline.cpp.
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/frame/frame_evaluator.hpp"
#include "core/rig/rigged_model.hpp"
#include "core/editor/editor.hpp"
#include "core/model/inbetween_cache.hpp"
#include "core/model/surrounding.hpp"
#include "core/render/frame_builder.hpp"

namespace ink {

class GlBackend;

struct AppLoadResult {
  bool ok = false;
  std::string error;  // empty when ok
};

struct AppStats {
  int strokes = 0;
  int drawCalls = 0;       // draw commands of the last frame
  double coreFrameMs = 0;  // core work of the last frame: pointer batches since the frame
                           // before, evaluating the drawing shown, building its render data
                           // (not the GL calls)
  double evaluateMs = 0;   // of which: the in-between or animation frame (with onion skins)
  int shownStrokes = 0;    // strokes in the drawing shown
  int dabs = 0;            // dab instances of the brush strokes drawn
  int brushStrokes = 0;    // paint and air brush strokes drawn
  int gpuDrawCalls = 0;    // GL draw calls of the last frame (0 without a canvas)
};

/// Where the channel sliders of the selected model stand and what that means.
struct PoseState {
  std::string modelId;
  std::vector<double> coords;  // one per channel
  std::string editing;         // extreme being edited ("" = viewing an in-between)
  std::string nearest;         // nearest extreme (drawing order of the in-between)
};

/// One entry of the edited extreme's drawing order.
struct OrderEntry {
  std::string curveId, partId;
  bool visible = true;
};

class App {
 public:
  App();
  ~App();

  /// Creates the WebGL2 context on the canvas (CSS selector). Without it (node tests) frames
  /// are still built, just not drawn.
  bool init(const std::string& canvasSelector);
  /// `records` points at `count` pointer records of pointer_record::kSize doubles in wasm memory.
  void pointer(std::uintptr_t records, int count);
  /// Builds this frame's render data and draws it.
  void frame();
  void resize(double cssWidth, double cssHeight, double devicePixelRatio);

  void setView(double panX, double panY, double zoom);
  const View& view() const;
  void fitToDrawing();

  void setTool(Tool tool);
  Tool tool() const;
  Brush& brush();
  void setEraser(EraserMode mode, double radiusCssPx);
  void setShowCurveStructure(bool on);

  bool undo();
  bool redo();
  bool canUndo() const;
  bool canRedo() const;

  int selectionCount() const;
  void selectAll();
  void clearSelection();
  void deleteSelection();
  void duplicateSelection();
  void setSelectionColor(Rgba color);
  void scaleSelectionWidth(double factor);
  /// Moves, rotates (degrees) and scales the selection about the pivot (scene px).
  void transformSelection(double dx, double dy, double rotateDeg, double scaleX, double scaleY);

  std::string saveProject() const;
  /// On failure nothing changes.
  AppLoadResult loadProject(const std::string& text);
  void newProject();
  std::uint64_t documentRevision() const;
  const Document& document() const;

  AppStats stats() const;
  /// Whether pen, eraser and select have a drawing to work on (not an in-between or the camera).
  bool canDraw() const;
  /// The Pose tool in the camera view: the canvas poses the pose instance's bones.
  bool posing() const;
  /// Path of stroke i of the drawing shown now (after the last frame()), or null.
  const Stroke* shownStroke(int i) const;
  /// The last refusal's message ("" after a success).
  const std::string& lastError() const { return lastError_; }
  /// A call refused before it reaches the App (an unknown name in a binding): sets
  /// lastError() to `message` and returns false, as the App's own refusals do.
  bool refuse(std::string message) {
    lastError_ = std::move(message);
    return false;
  }

  // ---- Models (app_model.cpp). Ids are returned on success, "" on refusal. ----
  std::string createModel(const std::string& name, bool fromSelection);
  bool renameModel(const std::string& modelId, const std::string& name);
  bool deleteModel(const std::string& modelId);
  std::string addPart(const std::string& modelId, const std::string& name);
  bool renamePart(const std::string& modelId, const std::string& partId, const std::string& name);
  bool deletePart(const std::string& modelId, const std::string& partId);
  bool assignSelectionToPart(const std::string& partId);
  void setCurrentPart(const std::string& partId);
  const std::string& currentPart() const;
  std::string addChannel(const std::string& modelId, const std::string& name, double min,
                         double max, double defaultValue);
  bool removeChannel(const std::string& modelId, const std::string& channelId);
  bool renameChannel(const std::string& modelId, const std::string& channelId, const std::string& name);
  /// How in-betweens blend the extremes: "linear", or "smooth" (Catmull-Rom through the
  /// neighbouring extremes along an axis). One undoable edit, saved in the file.
  bool setModelBlend(const std::string& modelId, const std::string& blend);

  /// "" = none (the sketch layer is edited). The model's extreme at its slider values (or its
  /// first) becomes the drawing edited.
  bool selectModel(const std::string& modelId);
  const std::string& selectedModel() const { return selected_; }
  const DocumentModel* model(const std::string& modelId) const;
  /// Moves one slider of the selected model (clamped to the channel's range, yaw wrapped):
  /// onto an extreme's values that extreme is edited, elsewhere the in-between is shown.
  bool setChannel(const std::string& channelId, double value);
  PoseState poseState() const;
  /// At the sliders' values: a copy of the nearest extreme, which becomes the one edited.
  std::string createExtreme();
  bool editExtreme(const std::string& extremeId);
  bool deleteExtreme(const std::string& extremeId);
  /// Drawing order of the extreme being edited, back to front (empty when none).
  std::vector<OrderEntry> sortingOrder() const;
  bool moveCurve(const std::string& curveId, int position);
  bool movePart(const std::string& partId, int position);
  bool setCurveVisible(const std::string& curveId, bool visible);

  // ---- Scene and timeline (app_timeline.cpp) ----
  std::string addInstance(const std::string& modelId);
  bool deleteInstance(const std::string& instanceId);
  /// Value in the scene (not animated); an instance's custom channel gets a key at this frame.
  bool setProperty(const std::string& object, const std::string& property, double value);
  /// Value at the current frame: the track's if it has keys, else the scene's.
  double propertyValue(const std::string& object, const std::string& property) const;
  bool setKey(const std::string& object, const std::string& property, double frame, Key key);
  bool deleteKey(const std::string& object, const std::string& property, double frame);
  bool moveKey(const std::string& object, const std::string& property, double from, double to);
  bool setFps(int fps);
  bool setFrameCount(int frames);
  void goToFrame(double frame);
  double currentFrame() const { return frame_; }
  /// On: the paper shows the animation at the current frame through the camera.
  void setCameraView(bool on);
  bool cameraView() const { return cameraView_; }
  /// Onion skin: `before`/`after` frames tinted at `opacity` (0 frames = off).
  void setOnion(int before, int after, double opacity);

  // ---- Brushes (app_brush.cpp) ----
  /// How the pen paints its next strokes: kind "solid" | "paint" | "air", softness 0..1,
  /// spacing 0.002..5 (of the diameter), flowRate 0..1000 dabs/s, jitter 0..1 (of the radius),
  /// tipId "" (round) or a tip of the project. Refused (false, lastError) with nothing changed
  /// when a value is out of range or the tip is unknown. Diameter and opacity stay the width
  /// range and the colour's alpha (setWidthRange, setBrushColor, setBrushOpacity).
  bool setBrushStyle(const std::string& kind, double softness, double spacing, double flowRate,
                     double jitter, const std::string& tipId);
  /// The colour's alpha, 0..1: one paint stroke never covers more than this.
  bool setBrushOpacity(double opacity);
  /// "high" (masks at full resolution, smooth tips), "balanced" (masks at half resolution) or
  /// "fast" (quarter resolution, tips sampled nearest).
  bool setRenderQuality(const std::string& level);
  const std::string& renderQuality() const { return quality_; }
  /// Dabs of stroke i of the drawing shown by the last frame (x, y, radius, opacity, angle per
  /// dab, scene px), for inspection and tests; empty for a solid stroke.
  std::vector<float> shownDabs(int i) const;

  // ---- Brush tips (app_tips.cpp): the Editor checks the PNG and makes the undoable edit ----
  /// Embeds the PNG `png` (the file's bytes) as a tip named `name`; its id, or "" when refused
  /// (lastError() says why: not a PNG, too large, corrupt, too many tips).
  std::string addBrushTip(const std::string& name, const std::string& png);
  bool renameBrushTip(const std::string& tipId, const std::string& name);
  /// Removing the tip the brush paints with puts the brush back on the round tip.
  bool removeBrushTip(const std::string& tipId);
  const BrushTip* brushTip(const std::string& tipId) const;

  // ---- Groups and deformation (app_groups.cpp): the Editor makes every edit ----
  /// How a Group-tool drag on empty paper picks: "lasso" or "box".
  bool setPickShape(const std::string& shape);
  std::string pickShape() const;
  int pickedPointCount() const;
  const PointPick& pointPick() const;
  void clearPointPick();
  /// Moves the picked points (and a restored group's descendants) about the point pivot.
  bool transformPoints(double dx, double dy, double rotateDeg, double scaleX, double scaleY);
  Vec2 pointPivot() const;
  /// Refused when nothing is picked (there is no pivot to move).
  bool setPointPivot(double x, double y);
  /// The groups of the drawing edited (the sketch layer's or its model's).
  const std::vector<PointGroup>& groups() const;
  /// The groups of model `modelId` ("" = the sketch layer), or null for no such model.
  const std::vector<PointGroup>* modelGroups(const std::string& modelId) const;
  /// The group's id, or "" when refused.
  std::string saveGroup(const std::string& name, bool exclusive);
  bool restoreGroup(const std::string& groupId);
  const std::string& restoredGroup() const;
  bool renameGroup(const std::string& groupId, const std::string& name);
  bool deleteGroup(const std::string& groupId);
  bool setGroupParent(const std::string& childId, const std::string& parentId);
  bool setGroupAnchor(const std::string& groupId, double x, double y);
  const DeformSettings& deformSettings() const;
  /// Counts must be whole numbers; ranges are deformSettingsProblem's.
  bool setDeformSettings(double cellsX, double cellsY, double segments, bool local, double reach);
  bool deformSourceReady() const;
  void clearDeformSource();
  /// Why the last Group or Deform gesture did nothing ("" after one that worked).
  const std::string& toolMessage() const;

  // ---- Skeletons and posing (app_skeleton.cpp): the Editor makes every edit ----
  // Poses are read and keyed at the current frame; scene px are the camera view's.
  /// The model's skeleton, or null for no such model.
  const Skeleton* skeleton(const std::string& modelId) const;
  const std::string& selectedBone() const;
  void selectBone(const std::string& boneId);
  /// The bone's id, or "" when refused. A child's head sits at its parent's tail.
  std::string addBone(const std::string& modelId, const std::string& parentId, double hx, double hy, double tx,
                      double ty, const std::string& name);
  bool renameBone(const std::string& modelId, const std::string& boneId, const std::string& name);
  bool deleteBone(const std::string& modelId, const std::string& boneId);
  bool setBoneParent(const std::string& modelId, const std::string& boneId, const std::string& parentId);
  bool setBoneRest(const std::string& modelId, const std::string& boneId, double length, double yaw, double pitch,
                   double roll);
  bool setBoneLimits(const std::string& modelId, const std::string& boneId, const JointLimits& limits);
  bool bindPart(const std::string& modelId, const std::string& partId, const std::string& boneId);
  bool bindCurve(const std::string& modelId, const std::string& curveId, const std::string& boneId);
  /// `flat` = at, first, second per knot.
  bool setBindingWeights(const std::string& modelId, const std::string& partId, const std::string& curveId,
                         const std::string& secondBoneId, const std::vector<double>& flat);
  bool unbind(const std::string& modelId, const std::string& partId, const std::string& curveId);
  /// kind "extremeOrder" | "inFront"; the override's id, or "" when refused.
  std::string addOrderOverride(const std::string& modelId, const std::string& kind, const std::string& extremeId,
                               const std::string& frontPart, const std::string& backPart,
                               const std::string& rangeChannel, double from, double to);
  bool removeOrderOverride(const std::string& modelId, const std::string& overrideId);
  void setShowWeights(bool on);
  bool showWeights() const;
  /// The instance the Pose tool poses on the canvas in the camera view ("" = the first
  /// instance of a rigged model). Refused for an instance the scene lacks.
  bool setPoseInstance(const std::string& instanceId);
  /// The instance the Pose tool works on now ("" = none).
  std::string poseInstance() const;
  std::optional<BoneAngles> bonePose(const std::string& instanceId, const std::string& boneId) const;
  bool poseBone(const std::string& instanceId, const std::string& boneId, double yaw, double pitch, double roll);
  bool reachFor(const std::string& instanceId, const std::string& endBoneId, double chainLength, double x,
                double y);
  /// The limb ending at the bone bent the other way at the current frame (Editor::flipBend).
  bool flipBend(const std::string& instanceId, const std::string& endBoneId);
  /// Whole numbers from 1 (FK) up.
  bool setIkChainLength(double bones);
  int ikChainLength() const;
  std::vector<BonePose> copyPose(const std::string& instanceId) const;
  bool pastePose(const std::string& instanceId, const std::vector<BonePose>& pose);
  /// The extreme's id ("" when refused); it becomes the drawing edited (the camera view ends).
  std::string createPartExtreme(const std::string& instanceId, const std::string& partId);
  /// The instance's parts back to front at the current frame ("" = unbound curves), or null
  /// for an instance the scene lacks (empty when it is not in front of the camera).
  std::optional<std::vector<std::string>> partOrder(const std::string& instanceId);
  /// The instance's bones on the screen at the current frame, or null for no such instance.
  std::optional<std::vector<ScreenBone>> screenBones(const std::string& instanceId);
  /// A bone's pose key on the timeline (its three tracks' keys at a frame), each one undo step.
  bool moveBoneKey(const std::string& instanceId, const std::string& boneId, double from, double to);
  bool deleteBoneKey(const std::string& instanceId, const std::string& boneId, double frame);
  bool setBoneKeyInterpolation(const std::string& instanceId, const std::string& boneId, double frame,
                               KeyInterpolation interpolation, double tension, double continuity, double bias);
  /// The ids of the selected curves (the Editor's selection), in selection order.
  const std::vector<std::string>& selectedIds() const;
  /// Binds each curve to the bone, one undo step; refused (none bound) if any cannot be.
  bool bindCurves(const std::string& modelId, const std::vector<std::string>& curveIds, const std::string& boneId);

 private:
  /// Keeps the selection, sliders and target consistent after undo/redo or a refusal.
  void sync();
  /// After New / Open: no model selected, frame 0, not in camera view.
  void resetView();
  bool done(const Result<>& r);
  /// The same for a command that created something (its id is the value).
  bool done(const Result<std::string>& r) { return done(r.withoutValue()); }
  /// Brings the scratch drawing up to date; returns the document to render and its revision.
  const Document& shownDocument(std::uint64_t& revision);
  void showInbetween(const Model& m);
  void showAnimation();
  void editExtremeAt(const Model& m);
  /// The Pose tool's instance and frame handed to the Editor when they change (camera view only).
  void syncPoseContext();
  /// The evaluator with the document's current models.
  FrameEvaluator& animationEvaluator();

  Editor editor_;
  FrameBuilder frames_;
  std::unique_ptr<GlBackend> gl_;
  double pendingCoreMs_ = 0;
  double evaluateMs_ = 0;
  AppStats last_;
  std::string lastError_;

  std::string selected_;                              // selected model ("" = none)
  std::map<std::string, std::vector<double>> coords_;  // slider values per model
  bool cameraView_ = false;
  double frame_ = 0;
  int onionBefore_ = 0, onionAfter_ = 0;
  double onionOpacity_ = 0.35;
  std::string quality_ = "high";

  // What the paper shows and the state it was made from.
  struct Shown {
    int mode = -1;  // 0 sketch, 1 extreme, 2 in-between, 3 camera
    std::uint64_t revision = 0;
    std::string model;
    DrawingRef target;
    std::vector<double> coords;
    double frame = 0;
    int onionBefore = 0, onionAfter = 0;
    double onionOpacity = 0;
    bool operator==(const Shown&) const = default;
  };
  Shown shown_;
  Document scratch_;
  std::uint64_t renderRevision_ = 1;
  InbetweenCache inbetweens_;
  std::string cachedModel_;
  std::uint64_t cachedRevision_ = 0;
  // The selected model's surroundings for poseState's nearest extreme (asked by the panels
  // every frame): built again only when the model or the document changes.
  mutable Surroundings nearestOf_;
  mutable std::string nearestModel_;
  mutable std::uint64_t nearestRevision_ = 0;
  const Document* shownDoc_ = nullptr;
  FrameEvaluator evaluator_;  // camera view: rebuilt when the document revision changes
  std::uint64_t evaluatorRevision_ = 0;
  bool evaluatorReady_ = false;
  std::string poseInstance_;      // chosen for the Pose tool ("" = the first rigged instance)
  std::string poseContext_ = "-";  // what the Editor was last told: instance and frame
  RiggedModel rig_;               // screenBones: the last model asked about, rebuilt on edits
  std::string rigModel_;
  std::uint64_t rigRevision_ = 0;
};

}  // namespace ink
