#pragma once
// The editor: turns batches of pointer samples into tool actions and undoable commands on the
// document. Knows nothing of the DOM, GL or Emscripten; the wasm app and the tests drive it the
// same way, with recorded input.
#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/anim/key.hpp"
#include "core/base/result.hpp"
#include "core/anim/scene.hpp"
#include "core/anim/track.hpp"
#include "core/commands/edit_plan.hpp"
#include "core/deform/deform_settings.hpp"
#include "core/doc/document.hpp"
#include "core/doc/drawing_ref.hpp"
#include "core/doc/edit.hpp"
#include "core/group/group_turns.hpp"
#include "core/group/point_group.hpp"
#include "core/group/point_selection.hpp"
#include "core/model/model.hpp"
#include "core/rig/bone.hpp"
#include "core/rig/bone_rotation.hpp"
#include "core/render/overlay.hpp"
#include "core/render/render_data.hpp"
#include "core/stroke/fit_settings.hpp"
#include "core/stroke/stroke_style.hpp"

namespace ink {

class History;

/// The longest chain the Pose tool solves by IK (bones from the dragged one towards the root).
inline constexpr std::size_t kMaxIkChainLength = 64;

/// Layout of one pointer record in a batch (doubles): what web/ sends once per animation frame.
namespace pointer_record {
inline constexpr std::size_t kSize = 9;
enum Field : std::size_t { Phase = 0, DeviceKind, Flags, X, Y, Pressure, TiltX, TiltY, TimeMs };
enum Phase : int { Down = 0, Move = 1, Up = 2, Cancel = 3, Predicted = 4 };
inline constexpr int kFlagEraserEnd = 1;  // pen used with its eraser end (or eraser button)
inline constexpr int kFlagPlainStroke = 2;  // Alt held at pen-down: a new stroke, no oversketch
}  // namespace pointer_record

/// Group: lasso or box pick of control points and their transform (level 3); Deform: the
/// two-stroke free-form deformation of the picked points (or of the whole drawing).
/// Bone: build the target model's rest skeleton on the canvas (level 2); Pose: turn the bones
/// of the posed instance in the camera view (FK by a bone's tail, IK by the chain's end).
/// Path: draw an instance's arc of motion in the camera view (motion_path_tool.hpp).
enum class Tool { Pen, Eraser, Select, Group, Deform, Bone, Pose, Path };
/// How a Group-tool drag on empty paper picks points: a free lasso or a box between its ends.
enum class PickShape { Lasso, Box };
enum class EraserMode { WholeStroke, Partial };

/// Settings for the next strokes drawn.
struct Brush {
  StrokeStyle style;
  FitSettings fit;
  bool fillClosed = false;  // closed strokes get style.fill (or the colour) when true
  bool oversketch = true;   // off: every stroke is a new one (core/editor/oversketch.hpp)
};

/// What the stroke being drawn would do to another at pen-up (the highlighted one).
struct OversketchPreview {
  std::string strokeId;  // "" while nothing would be oversketched
  std::string kind;      // "replace", "extend" or "" (none)
};

/// Every command returns a Result (core/base/result.hpp): done, or why it was refused (then
/// nothing changed). A command that creates something (a model, channel, part, extreme,
/// instance, group, brush tip, bone, order override) holds the new id as its value.
class Editor {
 public:
  Editor();
  ~Editor();

  const Document& document() const;
  /// Replaces the whole document (New, Open); clears the undo history and the selection.
  void replaceDocument(Document doc);
  /// Bumped on every change to the document: strokes of any drawing, models, extremes,
  /// channels, parts, sorting order, scene and timeline (for render caches and autosave).
  std::uint64_t documentRevision() const;
  /// The undo history, with its journal of what each revision did to the drawings' strokes.
  const History& history() const;
  /// `observer(edit)` after every edit the document takes through the undo history (History::observeSteps).
  void observeSteps(std::function<void(const Edit&)> observer);

  /// Feeds `count` records of pointer_record::kSize doubles; positions are canvas CSS px and
  /// are mapped into the scene through the current view.
  void pointer(const double* records, std::size_t count);

  void setTool(Tool tool);
  Tool tool() const;
  /// While on, the pen's finished strokes are not drawn: each is kept for takeCapturedStroke
  /// (the Object tool's outline, paint on 3D objects; chapter 5), no oversketch, no edit.
  void setCaptureStrokes(bool on);
  bool captureStrokes() const;
  /// The last stroke the pen finished while capturing (id empty), once.
  std::optional<Stroke> takeCapturedStroke();
  Brush& brush();
  const Brush& brush() const;
  void setEraser(EraserMode mode, double radiusCssPx);

  void setView(const View& view);
  const View& view() const;
  /// Pans and zooms so the whole drawing fits the canvas with a margin.
  void fitToDrawing();

  bool undo();
  bool redo();
  bool canUndo() const;
  bool canRedo() const;
  /// What undo / redo would take back or do again ("Draw", "Erase", ...; "" when nothing).
  std::string undoLabel() const;
  std::string redoLabel() const;
  /// Heap bytes the undo/redo steps hold (for memory figures).
  std::size_t undoMemoryBytes() const;

  // Document-level edits (undoable).
  void setPaper(Rgba paper);
  void rename(std::string name);

  EraserMode eraserMode() const;
  double eraserRadius() const;  // CSS px
  /// True while a gesture (stroke, erase, drag) is in progress.
  bool gestureActive() const;

  // Selection (ids of selected strokes) and what can be done with it.
  const std::vector<std::string>& selection() const;
  void select(std::vector<std::string> ids);
  void selectAll();
  void deleteSelection();
  void duplicateSelection();
  /// Recolours (or fills, or unfills) the selected strokes; in an extreme with `everyExtreme`,
  /// the same curves of the model's other extremes too, in the same undo step.
  void setSelectionColor(Rgba color, bool everyExtreme = false);
  void setSelectionFill(std::optional<Rgba> fill, bool everyExtreme = false);
  /// True when an extreme is edited and each selected curve has one colour and fill in every
  /// extreme of its model: a recolour is then meant for all of them by default.
  bool selectionOneColourEverywhere() const;
  void scaleSelectionWidth(double factor);
  /// Closes the selected open strokes (a gap left is bridged by a straight piece), or opens
  /// them all when every one is closed; one undoable edit ("Close" / "Open"). A closed stroke
  /// gets the brush's fill when the brush fills closed strokes; opening removes the fill.
  /// False (nothing changed) when no selected stroke can change (nothing selected, dots).
  bool toggleSelectionClosed();
  /// Numeric transform of the selection about the pivot (scene px, degrees).
  void transformSelection(double dx, double dy, double rotateDeg, double scaleX, double scaleY);
  Vec2 pivot() const;
  void setPivot(Vec2 scenePoint);

  // ---- Drawing target (2.5D models) ----
  // The tools edit one drawing at a time: the sketch layer (DrawingRef{}) or one extreme of one
  // model. Every tool (pen with oversketch, eraser, select and its commands) works on the
  // target. Curves hidden in the target extreme (visible == false) are neither hit nor
  // selected; hiddenCurves() lists them so the app can show them faintly.
  // Undo/redo of a drawing edit applies it to the drawing where it was made and makes that
  // drawing the target again (so the change is seen); structural edits (models, channels,
  // parts, extremes, scene, timeline) keep the target unless its drawing no longer exists, in
  // which case the target falls back to the sketch layer.

  /// Makes `ref` the drawing the tools edit; refused (false, target unchanged) if it does not
  /// exist. Ends any gesture and clears the selection.
  bool setTarget(const DrawingRef& ref);
  /// The tools work on the in-between of `modelId` at `coords` (one value per channel) as on an
  /// extreme (dissertation 3.4): the first edit of it, by any tool or selection command, makes
  /// the extreme there from the in-between's curves (planInbetweenExtreme) in the same undo step
  /// as the edit; a gesture or command that changes nothing makes none. The target is then
  /// {modelId, the id that extreme will have}. Where an extreme sits already, that extreme
  /// becomes the target. Refused (the target falls back to the sketch layer) for a model
  /// without extremes or coords it cannot take. Called again with the same values, nothing.
  Result<> targetInbetween(const std::string& modelId, std::vector<double> coords);
  /// Whether the target is an in-between not made an extreme yet.
  bool onInbetween() const;
  /// The extreme the last edit made of an in-between ("" when none), forgotten once taken.
  std::string takeMadeExtreme();
  /// Moves whenever the in-between drawn on is evaluated again (its curves changed).
  std::uint64_t inbetweenStamp() const;
  const DrawingRef& target() const;
  /// Every curve of the target drawing, back to front, hidden ones included.
  const std::vector<Stroke>& targetCurves() const;
  /// Ids of the target's hidden curves (empty for the sketch layer).
  std::vector<std::string> hiddenCurves() const;
  /// The part new curves drawn in an extreme join ("" = none). Ignored for the sketch layer.
  void setCurrentPart(std::string partId);
  const std::string& currentPart() const;

  // ---- Models (each call is one undoable edit; refusals change nothing) ----
  /// A new model named `name` with its first extreme at the default coords (yaw 0, pitch 0):
  /// holding the selected sketch-layer strokes (moved out of the sketch layer) when
  /// `fromSelection` and the target is the sketch layer, else empty. The target becomes that
  /// extreme. id = the model's id.
  Result<std::string> createModel(std::string name, bool fromSelection);
  Result<> renameModel(const std::string& modelId, std::string name);
  /// Removes the model, its instances and their tracks.
  Result<> deleteModel(const std::string& modelId);
  /// Commits an edit planned outside the editor's own commands (the trees' edits,
  /// core/commands/tree_edits.hpp) as they are: one undo step; the id of what it created.
  Result<std::string> commitEdit(EditPlan plan);
  Result<> setModelBlend(const std::string& modelId, BlendMode blend);

  // Channels. Yaw and pitch are built in and can't be removed. A custom channel can be removed
  // only while every extreme has the same value on it (else refused with a message: the
  // extremes would collapse onto each other); instance values and tracks of it go with it.
  Result<std::string> addChannel(const std::string& modelId, std::string name, double min, double max,
                        double defaultValue);
  Result<> renameChannel(const std::string& modelId, const std::string& channelId, std::string name);
  Result<> removeChannel(const std::string& modelId, const std::string& channelId);
  /// Facial emotion channels (editor_faces.cpp, core/commands/emotion_channel_ops.hpp): a new
  /// one for `partIds` (0..100 %, every extreme at 0), or the parts one covers; one undo step.
  Result<std::string> addEmotionChannel(const std::string& modelId, std::string name, std::vector<std::string> partIds);
  Result<> setEmotionChannelParts(const std::string& modelId, const std::string& channelId,
                                  std::vector<std::string> partIds);

  // Parts. Deleting a part leaves its curves part-less.
  Result<std::string> addPart(const std::string& modelId, std::string name);
  Result<> renamePart(const std::string& modelId, const std::string& partId, std::string name);
  Result<> deletePart(const std::string& modelId, const std::string& partId);
  /// Puts the selected curves of the target extreme into `partId` ("" = out of any part).
  Result<> assignSelectionToPart(const std::string& partId);

  // Extremes.
  /// A new extreme at `coords` (one per channel): a copy of the nearest existing extreme
  /// (fresh extreme id, same curve ids). Refused when an extreme already sits there. The target
  /// becomes the new extreme. id = the extreme's id.
  Result<std::string> createExtreme(const std::string& modelId, std::vector<double> coords);
  /// Refused when another extreme sits at `coords`.
  Result<> moveExtreme(const std::string& modelId, const std::string& extremeId,
                         std::vector<double> coords);
  /// Refused for the model's last extreme.
  Result<> deleteExtreme(const std::string& modelId, const std::string& extremeId);

  // Sorting order of one extreme (indices into its drawing order, back to front).
  /// Moves the part's curves as one block so its first curve lands at `position` (clamped).
  Result<> movePartInOrder(const DrawingRef& extreme, const std::string& partId, std::size_t position);
  /// Moves one curve to `position` (clamped).
  Result<> moveCurveInOrder(const DrawingRef& extreme, const std::string& curveId, std::size_t position);
  /// Shows or hides a curve in one extreme (the curve stays in the model either way).
  Result<> setCurveVisible(const DrawingRef& extreme, const std::string& curveId, bool visible);

  // ---- Scene and timeline ----
  /// id = the instance's id.
  Result<std::string> addInstance(const std::string& modelId, glm::dvec3 position, Orientation orientation);
  Result<> placeInstance(const std::string& instanceId, glm::dvec3 position, Orientation orientation);
  /// Removes the instance and its tracks.
  Result<> removeInstance(const std::string& instanceId);
  /// Inserts `key` in the target's track (creating the track), or replaces the key at key.frame.
  Result<> setKey(const TrackTarget& target, Key key);
  Result<> deleteKey(const TrackTarget& target, double frame);
  /// Retimes a key; refused if another key sits at `toFrame`.
  Result<> moveKey(const TrackTarget& target, double fromFrame, double toFrame);
  /// 12, 24, 25 or 30.
  Result<> setFps(int fps);
  /// 1 .. 100000 frames.
  Result<> setFrameCount(int frames);
  Result<> setCamera(const Camera& camera);


  // ---- Control-point groups and deformation (level 3; work on the target drawing) ----
  // The point pick: control points picked by the Group tool (lasso or box over every visible
  // curve of the target) or by restoreGroup. Only picked points move, so a curve crossing the
  // pick's edge stretches and stays joined. Cleared when the target changes.

  void setPickShape(PickShape shape);
  PickShape pickShape() const;
  /// The picked control points of the target drawing (curves in drawing order).
  const PointPick& pointPick() const;
  std::size_t pickedPointCount() const;
  /// Picks exactly `pick` (points that do not exist in the target are dropped); forgets any
  /// restored group.
  void setPointPick(PointPick pick);
  void clearPointPick();
  /// Moves the picked points (and, after restoreGroup, the points of its descendant groups)
  /// about the point pivot: scale, rotate (degrees), then translate (scene px). One undo step.
  Result<> transformPoints(double dx, double dy, double rotateDeg, double scaleX, double scaleY);
  /// The pivot of the point transform: set explicitly, a restored group's anchor, or the centre
  /// of the picked points' box.
  Vec2 pointPivot() const;
  void setPointPivot(Vec2 scenePoint);

  /// The groups of the target: the sketch layer's (Document::groups) or the target model's
  /// (DocumentModel::groups, the same in every extreme), in creation order.
  const std::vector<PointGroup>& groups() const;
  /// Saves the pick as a new group named `name` (anchor: the point pivot). `exclusive`: the
  /// picked points are taken out of every other group. id = the group's id.
  Result<std::string> saveGroup(std::string name, bool exclusive);
  /// Picks the group's points in the target drawing (any extreme of the model); the pivot
  /// becomes its anchor. Transforms then carry its descendant groups too.
  Result<std::string> restoreGroup(const std::string& groupId);
  /// The group restoreGroup last picked, while the pick is still that ("" otherwise).
  const std::string& restoredGroup() const;
  Result<> renameGroup(const std::string& groupId, std::string name);
  /// Deletes the group; its children hang from its parent instead.
  Result<> deleteGroup(const std::string& groupId);
  /// Hangs `childId` from `parentId` ("" = make it a root); refused if it would make a cycle.
  Result<> setGroupParent(const std::string& childId, const std::string& parentId);
  Result<> setGroupAnchor(const std::string& groupId, Vec2 anchor);
  /// The group's joint limits (group_limits.hpp groupLimitsProblem refuses bad ones), one undo step.
  Result<> setGroupLimits(const std::string& groupId, const GroupLimits& limits);
  /// Keys the instance's groups at `frame`, each within its limits, one undo step
  /// (group_pose.hpp planGroupKeys).
  Result<> keyGroupAngles(const std::string& instanceId, const GroupAngles& angles, double frame);
  /// Inverse kinematics on the canvas, as a Pose-tool drag does it in one step: the control
  /// point of the instance's hierarchy drawn nearest `from` (scene px, within 12 CSS px at the
  /// current zoom) reaches for `to` with its chain of `chainLength` groups (0: to the root);
  /// keyed at `frame`, one undo step. ok even when out of reach (as near as the limits allow).
  Result<> reachWithGroups(const std::string& instanceId, Vec2 from, Vec2 to, std::size_t chainLength, double frame);
  /// Pose tool: how many groups a drag on a group's point turns (0: up to the root, 1: the
  /// group alone); clamped to 0..kMaxIkChainLength.
  void setGroupChainLength(std::size_t groups);
  std::size_t groupChainLength() const;

  /// Lattice cells, segments N and reach D of the Deform tool (Document::deform). Undoable;
  /// values outside the ranges of deform_settings.hpp are refused.
  const DeformSettings& deformSettings() const;
  Result<> setDeformSettings(const DeformSettings& settings);
  /// Deform tool: true once the source stroke is drawn (the next stroke deforms).
  bool deformSourceReady() const;
  /// Forgets the source stroke (the next stroke is a new source).
  void clearDeformSource();
  /// Why the last Group or Deform action did nothing ("" after one that worked).
  const std::string& lastToolMessage() const;

  // ---- Brush tips (Document::tips; each call is one undoable edit; refusals change nothing) ----
  /// Adds a textured tip from a PNG file's bytes, checked and decoded by makeTip (refused with
  /// its message when not a PNG, corrupt, or past the limits of brush_tip.hpp), or refused when
  /// the project already holds kMaxTipsPerProject tips. id = the tip's id ("t<N>").
  Result<std::string> addBrushTip(std::string name, std::string png);
  Result<> renameBrushTip(const std::string& tipId, std::string name);
  /// Removes the tip; the strokes painted with it (sketch layer and every extreme) fall back to
  /// the round tip in the same edit, so undo gives them their texture back.
  Result<> removeBrushTip(const std::string& tipId);

  // ---- Skeleton (level 2; each call is one undoable edit; refusals change nothing) ----
  // The rest skeleton belongs to a model (DocumentModel::skeleton, in its header) and is built while
  // one of the model's extremes is the target. Bone tool on the canvas: a drag from empty
  // paper adds a root bone (head at the press, tail at the release); a drag starting on a
  // joint (a bone's head or tail, within 10 CSS px) adds a child bone there; a click on a bone
  // selects it; a drag of the selected bone's tail turns it in the drawing plane and sets its
  // length. The skeleton shows in the overlay while the Bone tool is on (selected bone
  // highlighted; with showWeights, bound control points coloured by their second bone's weight).

  /// The bone the panels and the Bone / Pose tools work on ("" = none); cleared when its model
  /// loses it.
  const std::string& selectedBone() const;
  void selectBone(std::string boneId);
  /// Adds a bone to `modelId`. parentId "": a root with its head at `head`; else a child whose
  /// head sits at the parent's tail (`head` ignored). The tail fixes length and direction in
  /// the drawing plane (model px). Refused for a length under 1 px or a missing parent. id =
  /// the bone's id; it becomes the selected bone.
  Result<std::string> addBone(const std::string& modelId, const std::string& parentId, Vec2 head, Vec2 tail,
                     std::string name);
  Result<> renameBone(const std::string& modelId, const std::string& boneId, std::string name);
  /// Deletes the bone: its children hang from its parent keeping their rest place; the parts
  /// and curves bound to it are unbound, a binding sharing points with it as its second bone
  /// becomes rigid on its first, and instances' poses and tracks of it go. Refused while a part
  /// bound to it has extremes drawn for it (they need the bone: delete them first).
  Result<> deleteBone(const std::string& modelId, const std::string& boneId);
  /// Re-parents keeping the bone's rest place in the model; parentId "" makes it a root.
  /// Refused when it would make a cycle.
  Result<> setBoneParent(const std::string& modelId, const std::string& boneId, const std::string& parentId);
  /// Length (px) and rest orientation relative to the parent, as yaw / pitch / roll.
  Result<> setBoneRest(const std::string& modelId, const std::string& boneId, double length, BoneAngles rest);
  Result<> setBoneLimits(const std::string& modelId, const std::string& boneId, const JointLimits& limits);
  /// Binds a part, or one curve (exactly one of partId / curveId non-empty), to a bone,
  /// replacing an earlier binding of it. Rigid: no second bone.
  Result<> bindToBone(const std::string& modelId, const std::string& partId, const std::string& curveId,
                        const std::string& boneId);
  /// Shares a binding's points with `secondBoneId` (the bone's parent or a child) by `weights`
  /// (checked: >= 0, summing to 1, ascending). secondBoneId "" makes it rigid again.
  Result<> setBindingWeights(const std::string& modelId, const std::string& partId, const std::string& curveId,
                               const std::string& secondBoneId, std::vector<WeightKnot> weights);
  Result<> unbind(const std::string& modelId, const std::string& partId, const std::string& curveId);
  /// Adds an override of the automatic drawing order (checked like the file's; id = "o<N>").
  Result<std::string> addOrderOverride(const std::string& modelId, OrderOverride override);
  Result<> removeOrderOverride(const std::string& modelId, const std::string& overrideId);
  /// Binds each curve of `curveIds` to the bone (rigidly, replacing earlier bindings of them)
  /// in one undoable edit; refused, nothing bound, when the list is empty or any would be.
  Result<> bindCurvesToBone(const std::string& modelId, const std::vector<std::string>& curveIds,
                              const std::string& boneId);
  void setShowWeights(bool on);
  bool showWeights() const;

  // ---- Posing (level 2): an instance's skeleton at a frame, always written as keys ----
  // A pose change at a frame sets keys ("bone:<id>.yaw/.pitch/.roll", with `interpolation`)
  // for the bones it changes, in one undoable edit; untouched bones keep their tracks.

  /// The instance the Pose tool works on, at `frame` (the app's camera view). "" = none.
  void setPoseContext(std::string instanceId, double frame);
  /// The instance the Path tool draws the arc of motion of, at `frame` (the camera view).
  void setPathContext(std::string instanceId, double frame);
  /// Takes the instance's drawn path away, one undoable edit (motion_path_edits.hpp).
  Result<> removeMotionPath(const std::string& instanceId);
  /// The bone's pose (relative to its rest) at `frame`: its tracks, else the instance's
  /// bonePoses, else rest. Nullopt for a missing instance or bone.
  std::optional<BoneAngles> bonePoseAt(const std::string& instanceId, const std::string& boneId, double frame) const;
  /// Keys the bone's pose at `frame` (clamped to its joint limits).
  Result<> poseBone(const std::string& instanceId, const std::string& boneId, BoneAngles pose, double frame,
                      KeyInterpolation interpolation = KeyInterpolation::Linear);
  /// Inverse kinematics: the chain of `chainLength` bones ending at `endBoneId` reaches for
  /// `target` (scene px in the camera view at `frame`; the chain's end keeps its depth): two
  /// bones analytically (bending as they bend now), longer chains iteratively; keys each bone
  /// of the chain. ok even when out of reach (the chain points at the target).
  Result<> reachFor(const std::string& instanceId, const std::string& endBoneId, std::size_t chainLength,
                      Vec2 target, double frame);
  /// The two-bone limb ending at `endBoneId` (the bone and its parent) bent the other way, its
  /// end kept where it is (pose_view.hpp flippedBendPose); keyed at `frame`, one undo step.
  Result<> flipBend(const std::string& instanceId, const std::string& endBoneId, double frame);
  /// Pose tool: the chain length a drag of a bone's tail uses: 1 = FK (the bone turns in the
  /// picture plane about its head), 2 or more = IK of that many bones.
  /// Clamped to 1..kMaxIkChainLength.
  void setIkChainLength(std::size_t bones);
  std::size_t ikChainLength() const;
  /// Every bone's pose at `frame` (for copy); empty for a missing instance.
  std::vector<BonePose> poseAt(const std::string& instanceId, double frame) const;
  /// Keys every bone of `pose` that the instance's skeleton has at `frame` (paste), one edit.
  Result<> pastePose(const std::string& instanceId, const std::vector<BonePose>& pose, double frame);
  /// A new extreme drawn for `partId` (a bound part) at the coords its bone gives it in the
  /// camera view of `instanceId` at `frame`: a copy of the part's nearest extreme (fresh id)
  /// with partCoords {partId: those coords}. Refused when the part already has an extreme
  /// there. The target becomes the new extreme (draw the part as the bone now sees it).
  Result<std::string> createPartExtreme(const std::string& instanceId, const std::string& partId, double frame);
  /// The timeline's pose key (a bone's diamond: its three tracks' keys at a frame) moved,
  /// deleted or re-eased as one undoable edit (pose_edits.hpp: planMoveBoneKey and the rest).
  /// Moving is refused when the bone already has a key at `toFrame` on any of its tracks.
  Result<> moveBoneKey(const std::string& instanceId, const std::string& boneId, double fromFrame, double toFrame);
  Result<> deleteBoneKey(const std::string& instanceId, const std::string& boneId, double frame);
  Result<> setBoneKeyInterpolation(const std::string& instanceId, const std::string& boneId, double frame,
                                     KeyInterpolation interpolation, double tension, double continuity, double bias);

  /// The stroke being drawn right now (committed segments + open tail + predicted tail), if any.
  const Stroke* liveStroke() const;
  /// What pen-up would do to another stroke now (the highlight's stroke), while drawing.
  OversketchPreview oversketchPreview() const;
  void setShowCurveStructure(bool on);
  bool showCurveStructure() const;
  /// Lasso, selection box and handles, eraser cursor, curve structure (scene px).
  const Overlay& overlay() const;

 private:
  struct State;
  void duplicateSelected();
  bool toggleSelected();
  /// Commits plan(model of `extreme`); on the in-between drawn on, making its extreme first.
  template <class Plan>
  Result<> onTargetOrExtreme(const DrawingRef& extreme, Plan plan);
  std::unique_ptr<State> s_;
};

}  // namespace ink
