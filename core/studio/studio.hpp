#pragma once
// The studio: what the page talks to, and all it talks to. It owns the document (through the
// editor and its undo history), decides what the paper shows, keeps the channel sliders, the
// playhead, playback and onion skins, the posing state and the pen's settings, builds each
// frame's render data, and sums the state the panels show up in a revision-stamped snapshot.
// Headless: the same calls drive it from the page (wasm/ binds them), from GoogleTest and from
// command-line tools. Every call that can be refused returns a Result and changes nothing when
// refused. Ids are the document's ("m3", "e5", "i2", ...); angles in degrees; frames as numbers
// (0 = first); scene px unless a name says otherwise.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/rig/rigged_model.hpp"
#include "core/base/result.hpp"
#include "core/doc/document.hpp"
#include "core/editor/editor.hpp"
#include "core/export/lottie_writer.hpp"
#include "core/frame/frame_evaluator.hpp"
#include "core/model/surrounding.hpp"
#include "core/render/frame_builder.hpp"
#include "core/studio/autosave_changes.hpp"
#include "core/studio/brush_settings.hpp"
#include "core/studio/channel_sliders.hpp"
#include "core/studio/colour_pick.hpp"
#include "core/studio/model_info.hpp"
#include "core/studio/playhead.hpp"
#include "core/studio/record_journal.hpp"
#include "core/studio/scene_info.hpp"
#include "core/studio/shown_drawing.hpp"
#include "core/studio/skeleton_info.hpp"
#include "core/studio/snapshot.hpp"
#include "core/studio/brush_info.hpp"
#include "core/studio/frame_stats.hpp"
#include "core/studio/stroke_path_info.hpp"
#include "core/studio/tree_info.hpp"
#include "core/studio/gas_info.hpp"
#include "core/studio/approx_info.hpp"
#include "core/studio/approx_extreme_view.hpp"
#include "core/studio/approx_gizmo.hpp"
#include "core/studio/tiles_shown.hpp"
#include "core/commands/tree_edits.hpp"
#include "core/commands/expression_edits.hpp"

namespace ink {

class Studio {
 public:
  Studio();
  ~Studio();
  Studio(const Studio&) = delete;
  Studio& operator=(const Studio&) = delete;

  // ---- Input and frames (studio.cpp) ----
  /// `count` pointer records of pointer_record::kSize doubles (canvas CSS px). Refused, with
  /// what the animator should do instead, when the paper shows no drawing the tool can work on
  /// (an in-between, or the camera's picture outside the Pose tool).
  Result<> pointer(const double* records, std::size_t count);
  /// Builds the render data of what the paper shows now (the GL backend draws it).
  const RenderFrame& frame();
  /// What the last frame() cost and drew.
  const FrameStats& stats() const { return stats_; }
  /// The canvas's size in CSS px and its device pixel ratio; refused unless all are numbers above 0.
  Result<> resize(double cssWidth, double cssHeight, double devicePixelRatio);
  /// The paper's pan (CSS px), zoom and rotation (degrees, clockwise on screen).
  Result<> setView(double panX, double panY, double zoom, double rotationDegrees);
  const View& view() const { return editor_.view(); }
  void fitToDrawing();

  Shown shown() const;
  /// Whether the tools have a drawing to work on: the sketch layer, an extreme, or the in-between
  /// at the sliders, which the first edit makes an extreme there (one undo step with the edit;
  /// dissertation 3.4). Not the camera's picture, nor an in-between of a model without extremes.
  bool canDraw() const {
    const Shown s = shown();
    return drawable(s) && (s != Shown::Inbetween || editor_.onInbetween());
  }
  /// What the paper last said about an edit ("New extreme 3 at Y 30°, X 0°" when one made an
  /// extreme of the in-between; "" again after undo or redo), and how many such notes there
  /// were (the page shows a new one).
  const std::string& note() const { return note_; }
  int noteCount() const { return noteCount_; }
  /// The Pose tool in the camera view: the canvas poses the pose instance's bones.
  bool posing() const;
  /// The Path tool in the camera view: the pen draws the timeline instance's arc of motion.
  bool drawingPath() const;
  /// What the paper shows now, brought up to date (frame() draws it): stroke i of it (onion
  /// skins first in the camera view). Valid until the next call that changes the studio.
  const Stroke* shownStroke(std::size_t i);
  std::size_t shownStrokeCount();

  // ---- Tools, pen and history (studio.cpp, studio_brushes.cpp) ----
  Result<> setTool(std::string_view name);
  Tool tool() const { return editor_.tool(); }
  Result<> setBrushColour(double r, double g, double b, double a);
  Result<> setWidthRange(double minWidth, double maxWidth);
  Result<> setPressure(bool enabled, double gamma);
  Result<> setPressureOpacity(bool on, double minOpacity);
  Result<> setStabiliser(double amount);
  Result<> setTolerance(double scenePx);
  Result<> setFill(bool fillClosed, double r, double g, double b, double a);
  /// mode "whole" or "partial"; radius in CSS px, 0.5 .. 500.
  Result<> setEraser(std::string_view mode, double radiusCssPx);
  void setShowCurveStructure(bool on) { editor_.setShowCurveStructure(on); touch(); }
  /// Off: every stroke drawn is a new one (no replacing, no extending; core/editor/oversketch.hpp).
  void setOversketch(bool on) { editor_.brush().oversketch = on; touch(); }
  /// While a stroke is drawn: the stroke pen-up would replace part of or extend (highlighted).
  OversketchPreview oversketchPreview() const { return editor_.oversketchPreview(); }
  Result<> undo();
  Result<> redo();
  bool canUndo() const { return editor_.canUndo(); }
  bool canRedo() const { return editor_.canRedo(); }
  /// What undo / redo would take back or do again ("Draw", "Erase", ...; "" when nothing).
  std::string undoLabel() const { return editor_.undoLabel(); }
  std::string redoLabel() const { return editor_.redoLabel(); }

  // ---- Selection of strokes (studio.cpp) ----
  std::size_t selectionCount() const { return editor_.selection().size(); }
  const std::vector<std::string>& selectedIds() const { return editor_.selection(); }
  Result<> selectAll();
  void clearSelection();
  Result<> deleteSelection();
  Result<> duplicateSelection();
  /// Recolours the selection; in an extreme with `everyExtreme`, the same curves in every extreme
  /// of the model too (one undo step). The page's default for `everyExtreme` is
  /// selectionOneColourEverywhere().
  Result<> setSelectionColour(double r, double g, double b, double a, bool everyExtreme = false);
  /// Fills the selection with the colour (`filled` false: takes the fill away), likewise.
  Result<> setSelectionFill(bool filled, double r, double g, double b, double a, bool everyExtreme = false);
  bool selectionOneColourEverywhere() const { return editor_.selectionOneColourEverywhere(); }
  Result<> scaleSelectionWidth(double factor);
  /// Closes the selected open strokes, or opens them when all are closed (Editor::
  /// toggleSelectionClosed); one undoable edit. Refused when nothing selected can change.
  Result<> toggleClosed();
  /// Moves (scene px), rotates (degrees) and scales the selection about the pivot, one edit.
  Result<> transformSelection(double dx, double dy, double rotateDeg, double scaleX, double scaleY);
  /// Stroke i of the sketch layer, in drawing order.
  std::optional<StrokePathInfo> strokePath(std::size_t i) const;

  // ---- Files (studio.cpp) ----
  std::string saveProject() const;
  /// Opens a project; on failure the open project stays exactly as it was. An animation
  /// without a sketch (instances but no loose strokes) opens on the camera's picture.
  Result<> openProject(std::string_view text);
  void newProject();
  /// Whether the project holds nothing a new one lacks: New or Open over it loses no work.
  bool projectIsBlank() const { return isBlank(document()); }
  std::uint64_t documentRevision() const { return editor_.documentRevision(); }
  const Document& document() const { return editor_.document(); }

  // ---- Models, parts, channels, extremes, drawing order (studio_models.cpp) ----
  std::vector<ModelSummary> models() const { return modelList(document()); }
  std::optional<ModelInfo> modelInfo(const std::string& modelId) const;
  /// A new model from the selected sketch strokes (they become its first extreme), or empty;
  /// it is selected and its first extreme edited. The new model's id.
  Result<std::string> createModel(const std::string& name, bool fromSelection);
  Result<> renameModel(const std::string& modelId, const std::string& name);
  Result<> deleteModel(const std::string& modelId);
  Result<std::string> addPart(const std::string& modelId, const std::string& name);
  Result<> renamePart(const std::string& modelId, const std::string& partId, const std::string& name);
  Result<> deletePart(const std::string& modelId, const std::string& partId);
  Result<> assignSelectionToPart(const std::string& partId);
  /// The part new curves join ("" = none).
  void setCurrentPart(const std::string& partId);
  const std::string& currentPart() const { return editor_.currentPart(); }
  Result<std::string> addChannel(const std::string& modelId, const std::string& name, double min, double max,
                                 double defaultValue);
  Result<> removeChannel(const std::string& modelId, const std::string& channelId);
  Result<> renameChannel(const std::string& modelId, const std::string& channelId, const std::string& name);
  /// "linear", or "smooth" (Catmull-Rom through the neighbouring extremes); one undoable edit.
  Result<> setModelBlend(const std::string& modelId, std::string_view blend);

  /// "" selects none (the sketch layer is edited). Else the model's extreme at its sliders'
  /// values is edited, or its in-between shown. Leaves the camera view.
  Result<> selectModel(const std::string& modelId);
  const std::string& selectedModel() const { return selected_; }
  /// Moves a slider of the selected model (clamped, yaw wrapped): onto an extreme's values that
  /// extreme is edited, elsewhere the in-between is shown. Leaves the camera view.
  Result<> setChannel(const std::string& channelId, double value);
  SliderState sliders() const;
  /// At the sliders' values: a copy of the nearest extreme, which becomes the one edited.
  Result<std::string> createExtreme();
  /// Edits that extreme (selecting its model, the sliders moving onto it).
  Result<> editExtreme(const std::string& extremeId);
  Result<> deleteExtreme(const std::string& extremeId);
  /// The drawing order of the extreme being edited (none when no extreme is edited).
  std::optional<SortingOrder> sortingOrder() const;
  Result<> moveCurve(const std::string& curveId, double position);
  Result<> movePart(const std::string& partId, double position);
  Result<> setCurveVisible(const std::string& curveId, bool visible);

  // ---- Faces: blend (studio_faces_blend.cpp; docs/faces.md) ----
  /// A facial emotion channel of these parts (0..100 %, every extreme its neutral at 0); its id.
  Result<std::string> addEmotionChannel(const std::string& modelId, const std::string& name,
                                        const std::vector<std::string>& partIds);
  Result<> setEmotionChannelParts(const std::string& modelId, const std::string& channelId,
                                  const std::vector<std::string>& partIds);

  // ---- Scene, timeline and playback (studio_timeline.cpp) ----
  SceneInfo scene() const { return infoOf(document().scene); }
  TimelineInfo timeline() const { return infoOf(document().timeline); }
  /// An instance of `modelId` ("" = the selected model, else the first) at the scene origin;
  /// it becomes the timeline's instance.
  Result<std::string> addInstance(const std::string& modelId);
  Result<> deleteInstance(const std::string& instanceId);
  /// The instance the timeline shows ("" = the first).
  Result<> setTimelineInstance(const std::string& instanceId);
  /// The chosen instance if it still exists, else the first ("" = none).
  std::string timelineInstance() const;
  /// The value in the scene (not animated); a custom channel or group angle always gets a key
  /// at the current frame.
  Result<> setProperty(const std::string& object, const std::string& property, double value);
  /// As typing in the timeline's value field: a key at the current frame when the property is
  /// animated (or `key`), else its value in the scene.
  Result<> setValue(const std::string& object, const std::string& property, double value, bool key);
  /// At the current frame: the track's value if it has keys, else the scene's.
  Result<double> propertyValue(const std::string& object, const std::string& property) const;
  /// interpolation "hold", "linear", "ease" or "tcb".
  Result<> setKey(const std::string& object, const std::string& property, double frame, double value,
                  std::string_view interpolation, double tension, double continuity, double bias);
  Result<> deleteKey(const std::string& object, const std::string& property, double frame);
  Result<> moveKey(const std::string& object, const std::string& property, double from, double to);
  Result<> setFps(double fps);
  Result<> setFrameCount(double frames);
  /// Moves the playhead to `frame` (clamped to the timeline; fractional frames are kept); the
  /// page shows the camera view itself when its transport moves.
  double goToFrame(double frame);
  double currentFrame() const { return playhead_.frame(); }
  /// Pauses and moves to the previous (-1) or next (+1) key of any track; stays put if none.
  double goToKey(int direction);
  void setCameraView(bool on);
  bool cameraView() const { return playhead_.cameraView(); }
  /// Takes the instance's drawn arc of motion away (one undo step); its keys stay.
  Result<> removeMotionPath(const std::string& instanceId);
  /// Whether the instance has a drawn arc of motion.
  bool hasMotionPath(const std::string& instanceId) const;
  /// Scene x, y of the instance at `frame` (what the camera view shows there), or why not.
  Result<Vec2> instancePositionAt(const std::string& instanceId, double frame) const;

  // ---- The camera's output (studio_output.cpp) ----
  /// Sets the output, one undo step: width and height whole px 16..8192, background "paper"
  /// or "transparent", whether camera view shows the safe areas.
  Result<> setOutput(double width, double height, std::string_view background, bool safeArea);
  const CameraOutput& output() const { return document().scene.camera.output; }
  /// Fits the output's field to the canvas in camera view (F there); it stays fitted as the
  /// canvas resizes until the view is panned or zoomed. Outside camera view, nothing.
  void fitCameraFrame();
  /// Frame `frame` as the output shows it: width x height px with the field filling them, over
  /// the paper or transparent, without onion skins or guides, evaluated afresh (no drawing
  /// orders carried from other frames), so any frame range renders the same pictures. Refused
  /// when there is nothing to render (no scene and no sketch) or the frame is not on the
  /// timeline. A project without a scene hands in its sketch layer as a still
  /// (core/studio/output_subject.hpp). The frame is valid until the next call.
  Result<const RenderFrame*> outputFrame(double frame);
  /// before/after frames (0..10; 0 = off) at `opacity` for the nearest.
  void setOnion(double before, double after, double opacity);
  const OnionSettings& onion() const { return playhead_.onion(); }
  /// Real-time playback at the project fps, in the camera view; `nowMs` is the page's clock.
  void play(double nowMs);
  void pause();
  void setLoop(bool on);
  bool playing() const { return playhead_.playing(); }
  bool looping() const { return playhead_.looping(); }
  /// Advances playback to `nowMs` (once per animation frame); whether it is still playing.
  bool tick(double nowMs);

  // ---- Brushes and brush tips (studio_brushes.cpp) ----
  Result<> setBrushStyle(const BrushStyleSetting& style);
  Result<> setBrushOpacity(double opacity);
  BrushStyleInfo brushStyle() const;
  /// "high", "balanced" or "fast" (docs/rendering.md).
  Result<> setRenderQuality(std::string_view level);
  const std::string& renderQuality() const { return quality_; }
  /// Dabs of stroke i of the drawing shown: x, y, radius, opacity, angle, stretch per dab (scene px);
  /// empty for a solid stroke.
  std::vector<float> shownDabs(std::size_t i);
  /// The eyedropper: the colour of the topmost visible stroke at the canvas point (CSS px) in the
  /// drawing shown (the sketch layer, the extreme edited, the in-between, or the camera's frame
  /// without its onion skins): its line, or its fill inside a filled closed stroke
  /// (core/studio/colour_pick.hpp). None on empty paper; refused for a point that is no number.
  Result<std::optional<PickedColour>> strokeColourAt(double cssX, double cssY);
  /// Embeds a PNG file's bytes as a tip; the tip's id.
  Result<std::string> addBrushTip(const std::string& name, std::string png);
  Result<> renameBrushTip(const std::string& tipId, const std::string& name);
  /// The brush goes back to the round tip if it painted with this one.
  Result<> removeBrushTip(const std::string& tipId);
  std::vector<TipInfo> brushTips() const;
  /// The tip's PNG file (for the picker's thumbnail).
  Result<std::span<const std::uint8_t>> brushTipPng(const std::string& tipId) const;

  // ---- Control-point groups and deformation (studio_groups.cpp) ----
  Result<> setPickShape(std::string_view shape);
  PickShape pickShape() const { return editor_.pickShape(); }
  std::size_t pickedPointCount() const { return editor_.pickedPointCount(); }
  const PointPick& pointPick() const { return editor_.pointPick(); }
  void clearPointPick();
  Result<> transformPoints(double dx, double dy, double rotateDeg, double scaleX, double scaleY);
  Vec2 pointPivot() const { return editor_.pointPivot(); }
  Result<> setPointPivot(double x, double y);
  /// The groups of the drawing edited (the sketch layer's or its model's).
  const std::vector<PointGroup>& groups() const { return editor_.groups(); }
  /// Of model `modelId` ("" = the sketch layer).
  Result<std::vector<PointGroup>> modelGroups(const std::string& modelId) const;
  Result<std::string> saveGroup(const std::string& name, bool exclusive);
  Result<> restoreGroup(const std::string& groupId);
  const std::string& restoredGroup() const { return editor_.restoredGroup(); }
  Result<> renameGroup(const std::string& groupId, const std::string& name);
  Result<> deleteGroup(const std::string& groupId);
  Result<> setGroupParent(const std::string& childId, const std::string& parentId);
  Result<> setGroupAnchor(const std::string& groupId, double x, double y);
  /// The group's joint limits: off, or on with min <= max degrees relative to its parent, each
  /// within +-360. One undo step.
  Result<> setGroupLimits(const std::string& groupId, bool on, double minDegrees, double maxDegrees);
  /// Inverse kinematics on the canvas, as a Pose-tool drag ends: the group point drawn nearest
  /// (fromX, fromY) (scene px, the camera view at the current frame) reaches for (toX, toY) with
  /// the chain length chosen (groupChainLength); keyed at the current frame, one undo step.
  Result<> reachWithGroups(const std::string& instanceId, double fromX, double fromY, double toX, double toY);
  /// How many groups a Pose-tool drag on a group's point turns: 0 = up to the root, 1 = the
  /// group alone, up to kMaxIkChainLength.
  Result<> setGroupChainLength(double groups);
  std::size_t groupChainLength() const { return editor_.groupChainLength(); }
  /// Turns a group of an instance's hierarchy at the current frame (a key on group:<id>, within
  /// its joint limits) and shows the camera's picture there.
  Result<> setGroupAngle(const std::string& instanceId, const std::string& groupId, double degrees);
  /// The instance whose hierarchy the Pose panel turns for `modelId`: the timeline's if it is
  /// of that model, else the model's first ("" = none).
  std::string hierarchyInstance(const std::string& modelId) const;
  const DeformSettings& deformSettings() const { return editor_.deformSettings(); }
  /// Counts are whole numbers; ranges are deform_settings.hpp's.
  Result<> setDeformSettings(double cellsX, double cellsY, double segments, bool local, double reach);
  bool deformSourceReady() const { return editor_.deformSourceReady(); }
  void clearDeformSource();
  /// Why the last Group or Deform gesture did nothing ("" after one that worked).
  const std::string& toolMessage() const { return editor_.lastToolMessage(); }

  // ---- Skeletons and posing (studio_skeleton.cpp); poses are read and keyed at the current frame ----
  Result<SkeletonInfo> skeleton(const std::string& modelId) const;
  const std::string& selectedBone() const { return editor_.selectedBone(); }
  void selectBone(const std::string& boneId);
  /// A child's head sits at its parent's tail (head ignored); the bone's id.
  Result<std::string> addBone(const std::string& modelId, const std::string& parentId, double hx, double hy,
                              double tx, double ty, const std::string& name);
  Result<> renameBone(const std::string& modelId, const std::string& boneId, const std::string& name);
  Result<> deleteBone(const std::string& modelId, const std::string& boneId);
  Result<> setBoneParent(const std::string& modelId, const std::string& boneId, const std::string& parentId);
  Result<> setBoneRest(const std::string& modelId, const std::string& boneId, double length, double yaw,
                       double pitch, double roll);
  Result<> setBoneLimits(const std::string& modelId, const std::string& boneId, const JointLimits& limits);
  Result<> bindPart(const std::string& modelId, const std::string& partId, const std::string& boneId);
  Result<> bindCurve(const std::string& modelId, const std::string& curveId, const std::string& boneId);
  /// Binds each curve to the bone, one undo step; refused (none bound) if any cannot be.
  Result<> bindCurves(const std::string& modelId, const std::vector<std::string>& curveIds, const std::string& boneId);
  /// `flat` = at, first, second per knot; secondBoneId "" makes the binding rigid.
  Result<> setBindingWeights(const std::string& modelId, const std::string& partId, const std::string& curveId,
                             const std::string& secondBoneId, const std::vector<double>& flat);
  Result<> unbind(const std::string& modelId, const std::string& partId, const std::string& curveId);
  /// kind "extremeOrder" or "inFront"; the override's id.
  Result<std::string> addOrderOverride(const std::string& modelId, std::string_view kind, const std::string& extremeId,
                                       const std::string& frontPart, const std::string& backPart,
                                       const std::string& rangeChannel, double from, double to);
  Result<> removeOrderOverride(const std::string& modelId, const std::string& overrideId);
  void setShowWeights(bool on);
  bool showWeights() const { return editor_.showWeights(); }
  /// The instance the Pose tool poses ("" = the timeline's, if rigged, else the first rigged one).
  Result<> setPoseInstance(const std::string& instanceId);
  std::string poseInstance() const;
  Result<BoneAngles> bonePose(const std::string& instanceId, const std::string& boneId) const;
  Result<> poseBone(const std::string& instanceId, const std::string& boneId, double yaw, double pitch, double roll);
  /// IK: the chain ending at `endBoneId` reaches for (x, y) in the camera view, keyed.
  Result<> reachFor(const std::string& instanceId, const std::string& endBoneId, double chainLength, double x,
                    double y);
  /// The limb ending at the bone bent the other way at the current frame, its end kept.
  Result<> flipBend(const std::string& instanceId, const std::string& endBoneId);
  /// The Pose tool's chain: whole numbers 1 (FK) .. kMaxIkChainLength.
  Result<> setIkChainLength(double bones);
  std::size_t ikChainLength() const { return editor_.ikChainLength(); }
  std::vector<BonePose> copyPose(const std::string& instanceId) const;
  Result<> pastePose(const std::string& instanceId, const std::vector<BonePose>& pose);
  /// A new extreme of a bound part as its bone sees it now; it becomes the drawing edited.
  Result<std::string> createPartExtreme(const std::string& instanceId, const std::string& partId);
  /// The instance's parts back to front at the current frame ("" = unbound curves; empty when
  /// it is not in front of the camera).
  Result<std::vector<std::string>> partOrder(const std::string& instanceId);
  /// The instance's bones on the screen at the current frame.
  Result<std::vector<ScreenBone>> screenBones(const std::string& instanceId);
  Result<> moveBoneKey(const std::string& instanceId, const std::string& boneId, double from, double to);
  Result<> deleteBoneKey(const std::string& instanceId, const std::string& boneId, double frame);
  Result<> setBoneKeyInterpolation(const std::string& instanceId, const std::string& boneId, double frame,
                                   std::string_view interpolation, double tension, double continuity, double bias);

  // ---- Trees (studio_trees.cpp, docs/trees.md "In the project") ----
  // A tree is a model grown from rules (no extremes), placed by ordinary instances; the tree
  // repository is every model with a tree role, shared by all trees. Each edit is one undo step
  // and keeps every tree's saved assignment of the repository's drawings current.
  std::vector<TreePresetInfo> treePresets() const;
  /// A tree model "Tree N" from the preset and an instance standing in the camera's field (its
  /// foot a third up from the bottom, the whole tree inside); the model's id.
  Result<std::string> addTree(const std::string& presetId);
  Result<TreeInfo> treeInfo(const std::string& modelId) const;
  /// Refused, the tree keeping its last good rules, when the text does not read (with its line
  /// and column) or does not grow within the module limit.
  TreeRulesOutcome setTreeRules(const std::string& modelId, const std::string& text);
  /// Any subset of the settings, each checked; refused whole with the first problem.
  Result<> setTreeSettings(const std::string& modelId, const TreeSettingsChange& change);
  /// A new seed (1 .. 999,999, drawn from the old one), as decimal text.
  Result<std::string> newTreeSeed(const std::string& modelId);
  /// "none", "branch" or "foliage"; refused on a tree model.
  Result<> setTreeRole(const std::string& modelId, std::string_view role);
  /// The model's role ("none" for a model that has none, or no such model).
  std::string treeRole(const std::string& modelId) const;

  // ---- Gaseous phenomena (studio_gas.cpp, docs/gas.md "In the studio") ----
  // A phenomenon is a model whose extremes hold its animation path (parts Boundary A, Boundary B
  // and Acceleration, drawn with the ordinary pen), placed by ordinary instances; its settings
  // cross as the file's "gas" object. Each edit is one undo step.
  /// A phenomenon "Phenomenon N" (path parts, channel "age" 0..100, an extreme at rest) and an
  /// instance at the middle of the camera's field; it is selected, its rest extreme edited,
  /// Boundary A the current part and its origin at the paper's centre, ready for the pen. Its id.
  Result<std::string> newPhenomenon();
  /// What the Gas panel shows of one phenomenon, with its particle count at the playhead.
  Result<GasInfo> gasInfo(const std::string& modelId) const;
  /// The accepted range of every number of the settings.
  std::vector<GasRuleInfo> gasRules() const;
  /// Any of the "gas" object's fields as JSON text ({"rate": 30, "physics": {"bounce": 0.5}}),
  /// over the phenomenon's current settings; refused whole, with the field's path, when one is
  /// out of range or names a part or model it may not.
  Result<> setGasSettings(const std::string& modelId, std::string_view settings);
  /// Selects the phenomenon, edits the extreme at its sliders and makes the part of `role`
  /// ("boundaryA", "boundaryB", "acceleration") the current part: the pen draws into it.
  Result<> drawGasPart(const std::string& modelId, std::string_view role);
  /// Takes every curve of that part out of every extreme, to draw it again.
  Result<> clearGasPart(const std::string& modelId, std::string_view role);

  // ---- Faces: expressions for new viewpoints (studio_faces_generate.cpp, docs/faces.md) ----
  /// Generates every missing emotional version of the model at every neutral hint's viewpoint
  /// (method "robust", the default, or "ratio"), one undo step; regenerating replaces the
  /// generator's own versions, keeps those the animator edited and never touches drawn ones.
  /// The report names each; refused, with why channel by channel, when nothing can be generated.
  Result<ExpressionReport> generateExpressions(const std::string& modelId, std::string_view method);

  // ---- Vector export of the camera's frames (studio_export_vector.cpp, docs/export.md) ----
  // The camera's picture at the output size, as the player shows it but without onion skins or
  // overlays, from evaluators of the export's own (the paper's caches and drawing orders are
  // left alone). Refused when the scene has no instances or a frame is outside the timeline.
  /// SVG of frame `frame` (0 .. frame count - 1; fractional frames are in-betweened).
  Result<std::string> svgOfFrame(double frame);
  /// Lottie in slices: beginLottie(), addLottieFrames(n) until every frame of the timeline is
  /// in (each call returns how many are), then finishLottie(). Refused mid-way if the project
  /// changed since beginLottie() (the file would mix two versions); begin again then.
  Result<> beginLottie();
  Result<int> addLottieFrames(int count);
  Result<std::string> finishLottie();
  void cancelLottie();
  // ---- Autosave: the project in records, written as they change (studio_autosave.cpp) ----
  /// The records changed after stamp `since` (what a previous call returned, once stored; 0 when
  /// nothing is stored): every edit through the undo history (commit, undo, redo) marks the
  /// records it changes, New and Open mark all. A live preview (a drag not yet let go) marks
  /// nothing until it is committed.
  AutosaveChanges autosaveChanges(std::uint64_t since) const;
  /// The stamp of the latest change of a record.
  std::uint64_t autosaveStamp() const { return journal_.stamp(); }
  /// The project text of a stored record set (exactly saveProject's of the document it came
  /// from), to open with openProject; refused when a record it needs is missing.
  static Result<std::string> assembleAutosave(const std::vector<io::ProjectRecord>& records);

  // ---- Faces: groups (studio_faces_groups.cpp, docs/faces.md "Emotion groups") ----
  // Named sets of emotion-channel degrees of a model (an often used expression), each edit one
  // undo step. The instance a face is read from or keyed on is named by id ("" = the timeline's).
  Result<std::vector<EmotionGroup>> emotionGroups(const std::string& modelId) const;
  /// A group `name` of the instance's model from its emotion values at the playhead (each
  /// channel above 0 %); the group's id. Refused, saying so, when none is above 0 %.
  Result<std::string> newEmotionGroup(const std::string& instanceId, const std::string& name);
  Result<> renameEmotionGroup(const std::string& modelId, const std::string& groupId, const std::string& name);
  Result<> deleteEmotionGroup(const std::string& modelId, const std::string& groupId);
  /// Keys every member on the instance at the playhead at its degree x amount / 100 (0 .. 100 %)
  /// and shows the camera's picture there.
  Result<> applyEmotionGroup(const std::string& instanceId, const std::string& groupId, double amountPercent);

  // ---- Approximate 3D models (studio_approx.cpp, docs/approximate-3d.md "In the studio") ----
  // Rounded 3D objects built from closed strokes, posed per extreme, shown only as silhouettes,
  // inked from them and painted on (chapter 5). Every edit is one undo step on the model whose
  // extreme is edited; transforms apply to that extreme. Transforms cross as nine numbers:
  // translate x, y, z (model px), rotate yaw, pitch, roll (degrees), scale x, y, z.
  /// The pen's 3D mode: "draw" (curves, as ever), "object" (the next closed stroke in an extreme
  /// becomes an object of its model, or redraws the selected object's outline), "paint" (each
  /// stroke paints on the objects with the current brush), "transform" (the canvas shows the
  /// gizmo of the selected object, or the whole model: core/studio/approx_gizmo.hpp).
  Result<> setApproxMode(std::string_view mode);
  const std::string& approxMode() const { return approxMode_; }
  /// The object transforms and outline redrawing apply to ("" = the whole model).
  Result<> selectApproxObject(const std::string& objectId);
  const std::string& selectedApproxObject() const { return approxObject_; }
  /// The curve new paint is drawn right after ("" = on top of the model).
  Result<> setPaintPrimitive(const std::string& curveId);
  void setShowSilhouettes(bool on);
  bool showSilhouettes() const { return showSilhouettes_; }
  /// What the 3D section shows of a model ("" = the selected one).
  Result<ApproxInfo> approxInfo(const std::string& modelId) const;
  Result<> setApproxObjectName(const std::string& objectId, const std::string& name);
  /// "auto", "ellipsoid" or "inflated".
  Result<> setApproxObjectShape(const std::string& objectId, std::string_view shape);
  Result<> setApproxObjectDepth(const std::string& objectId, double depth);
  /// The object's transform (objectId "" = the whole model's) in the extreme edited.
  Result<> setApproxTransform(const std::string& objectId, const std::vector<double>& nine);
  Result<> deleteApproxObject(const std::string& objectId);
  /// The posed objects' silhouettes in the extreme edited become curves of the model.
  Result<> copySilhouettes();
  /// At the sliders' values: a copy of the extreme edited with its pose, which becomes the one
  /// edited (silhouette copy and re-edit). Its id.
  Result<std::string> newExtremeFromPose();
  Result<> deletePaintStroke(const std::string& paintId);

 private:
  /// A stroke the pen finished in the object or paint mode: the object, outline or paint it makes.
  Result<> finishApproxStroke(Stroke stroke);
  /// The model whose extreme is edited, and that extreme, or why there is none.
  Result<std::pair<const DocumentModel*, std::string>> approxTarget() const;
  /// The transform mode's pointer records: a drag of the gizmo, committed at pen-up.
  Result<> gizmoPointer(const double* records, std::size_t count);
  /// The gizmo of the selected object (or the whole model) in the extreme edited, if any.
  std::optional<ApproxGizmo> gizmo() const;
  struct GizmoDrag {
    GizmoPart part = GizmoPart::None;
    Vec2 from{0, 0}, to{0, 0};
    ApproxGizmo at;
    Transform3 start;
    glm::dmat3 viewOfTranslate{1.0};
    std::string objectId;
  };
  std::optional<GizmoDrag> gizmoDrag_;
  std::string approxMode_ = "draw";
  std::string approxObject_;    // selected object ("" = the whole model)
  std::string paintPrimitive_;  // "" = on top
  bool showSilhouettes_ = true;
  mutable ApproxExtremeView approxView_;  // the extreme's paint, guides and the object meshes

 public:
  // ---- All extremes side by side (studio_extreme_tiles.cpp; approx-examples, dissertation 5.3.3) ----
  /// On: the paper shows every extreme of the selected model in tiles (core/studio/extreme_tiles.hpp),
  /// each drawn from the document; a pen stroke that starts in tile k edits extreme k (which
  /// becomes the one edited), its points mapped from the tile to the extreme's model px. Refused
  /// when no model is selected or it has no extremes. Camera view shows the camera's picture
  /// over it; the mode holds until turned off.
  Result<> setExtremeTiles(bool on);
  bool extremeTilesOn() const { return tiles_.on; }
  /// The tiles as laid out over the canvas now (none while the mode is not shown).
  const ExtremeTiles& extremeTiles();
  /// The same in canvas CSS px, for the page.
  std::vector<ExtremeTileInfo> extremeTileInfo();

  // ---- What the panels show (snapshot.cpp) ----
  /// The snapshot's revision: moves with every change a panel shows (document, selection, tool,
  /// sliders, playhead, settings); brings the snapshot up to date to know.
  std::uint64_t snapshotRevision();
  /// The panels' state, its parts rebuilt only when what they show changed.
  const StudioSnapshot& snapshot();

 private:
  friend class SnapshotBuilder;
  /// Has the history tell the journal which records each edit changes (studio_autosave.cpp).
  void journalEdits();
  /// Marks the panels' state as changed.
  void touch() {
    ++touched_;
    noteMadeExtreme();
    followCameraView();
  }
  /// After an edit that made an extreme of the in-between: the note says where, and the
  /// paper shows that extreme (the sliders on it).
  void noteMadeExtreme();
  /// Entering camera view keeps the paper's view and fits the field; leaving it puts the
  /// paper's view back (the canvas's size as it is now).
  void followCameraView();
  void applyCameraFit();
  /// What is drawn over the drawing: the editor's overlay where the pen can draw; in camera
  /// view the field's guides, with the Pose tool's bones over them.
  const Overlay& overlayShown();
  /// Keeps the selected model, its sliders and the target consistent after undo, redo or a
  /// refusal (the editor may re-target a drawing).
  void sync();
  /// After New / Open: no model selected, frame 0, not in camera view.
  void resetView();
  /// An edit's outcome, passed on: the selection and sliders follow it.
  template <class T>
  Result<T> done(Result<T> r) {
    sync();
    touch();
    return r;
  }
  const DocumentModel* model(const std::string& modelId) const { return findModel(document(), modelId); }
  /// Edits the extreme at the sliders' values, if one sits there; else nothing is edited.
  void editExtremeAt(const DocumentModel& m);
  /// The Pose tool's instance and frame handed to the editor when they change.
  void syncPoseContext();
  /// The camera view's arcs of motion, as spacing charts (studio_motion_paths.cpp).
  void addMotionCharts(Overlay& out) const;
  /// Why the pen cannot draw on what the paper shows now.
  std::string cannotDrawHere() const;
  /// The drawing on the paper as the studio stands now (evaluated again only when it changed).
  const DrawingView& drawingShown();

  // All extremes side by side (studio_extreme_tiles.cpp; approx-examples).
  bool tilesActive() const;
  const DrawingView* tilesShown();
  void tileDrawingOf(const DocumentModel& m, const Extreme& e, std::vector<Stroke>& out);
  const Stroke* tilesLive(const Stroke* live);
  Result<> pointerInTiles(const double* records, std::size_t count);
  TilesShown tiles_;

  Editor editor_;
  FrameBuilder frames_;
  ShownDrawing paper_;
  ChannelSliders sliders_;
  Playhead playhead_;
  FrameStats stats_;
  double pendingCoreMs_ = 0;
  std::string selected_;       // the selected model ("" = none)
  std::string quality_ = "high";
  std::string timelineInstance_;   // chosen in the timeline ("" = the first)
  std::string poseInstance_;       // chosen for the Pose tool ("" = see poseInstance())
  std::string poseContext_ = "-";  // what the editor was last told: instance and frame
  // The selected model's surroundings for the sliders' nearest extreme (asked for every
  // snapshot): built again only when the model or the document changes.
  mutable Surroundings nearestOf_;
  mutable std::string nearestModel_;
  mutable std::uint64_t nearestRevision_ = 0;
  // partOrder outside the camera view: an evaluator of its own, so asking never moves the
  // drawing orders the paper's frames carry.
  FrameEvaluator orders_;
  std::uint64_t ordersRevision_ = 0;
  bool ordersReady_ = false;
  RiggedModel rig_;  // screenBones: the last model asked about, rebuilt on edits
  // gasInfo's path in-between: the last phenomenon asked about, rebuilt on edits.
  mutable InbetweenCache gasPath_;
  mutable std::string gasPathModel_;
  mutable std::uint64_t gasPathRevision_ = 0;
  std::string rigModel_;
  std::uint64_t rigRevision_ = 0;
  std::uint64_t touched_ = 1;
  std::string note_;
  int noteCount_ = 0;
  View paperView_;             // the paper's view while camera view shows the field
  bool framedCamera_ = false;  // camera view was shown at the last followCameraView
  bool cameraFitted_ = false;  // the field is fitted: keep it so as the canvas resizes
  Overlay guides_;             // camera view's overlay: field guides (and the Pose tool's bones)
  ShownDrawing outputPaper_;   // the output's frames, evaluated apart from the paper's
  FrameBuilder outputFrames_;
  std::uint64_t outputSketchViews_ = std::uint64_t(1) << 62;  // revisions apart from the paper's
  SnapshotCache snapshot_;
  // Vector export: one evaluator for single frames, one walking the Lottie's frames in order
  // (so a rigged model's drawing order has the hysteresis of playback there).
  FrameEvaluator svgFrames_, lottieFrames_;
  std::uint64_t svgRevision_ = 0, lottieRevision_ = 0;
  bool svgReady_ = false;
  LottieWriter lottie_;
  RecordJournal journal_;                 // when each record last changed, for the autosave
  std::vector<std::string> touchedKeys_;  // scratch of journalEdits
};

}  // namespace ink
