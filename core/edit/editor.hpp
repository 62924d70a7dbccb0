#pragma once
// The editor: turns batches of pointer samples into tool actions and undoable commands on the
// document. Knows nothing of the DOM, GL or Emscripten; the wasm app and the tests drive it the
// same way, with recorded input.
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/anim/key.hpp"
#include "core/anim/scene.hpp"
#include "core/anim/track.hpp"
#include "core/deform/deform_settings.hpp"
#include "core/doc/document.hpp"
#include "core/doc/drawing_ref.hpp"
#include "core/group/point_group.hpp"
#include "core/group/point_selection.hpp"
#include "core/model/model.hpp"
#include "core/render/overlay.hpp"
#include "core/render/render_data.hpp"
#include "core/stroke/fit_settings.hpp"
#include "core/stroke/stroke_style.hpp"

namespace ink {

/// Layout of one pointer record in a batch (doubles): what web/ sends once per animation frame.
namespace pointer_record {
inline constexpr std::size_t kSize = 9;
enum Field : std::size_t { Phase = 0, DeviceKind, Flags, X, Y, Pressure, TiltX, TiltY, TimeMs };
enum Phase : int { Down = 0, Move = 1, Up = 2, Cancel = 3, Predicted = 4 };
inline constexpr int kFlagEraserEnd = 1;  // pen used with its eraser end (or eraser button)
}  // namespace pointer_record

/// Group: lasso or box pick of control points and their transform (level 3); Deform: the
/// two-stroke free-form deformation of the picked points (or of the whole drawing).
enum class Tool { Pen, Eraser, Select, Group, Deform };
/// How a Group-tool drag on empty paper picks points: a free lasso or a box between its ends.
enum class PickShape { Lasso, Box };
enum class EraserMode { WholeStroke, Partial };

/// Settings for the next strokes drawn.
/// What a model, scene or timeline operation did: ok, or why it was refused (nothing changed);
/// `id` names what it created (model, channel, part, extreme, instance) when it created one.
struct EditResult {
  bool ok = false;
  std::string error;
  std::string id;
};

struct Brush {
  StrokeStyle style;
  FitSettings fit;
  bool fillClosed = false;  // closed strokes get style.fill (or the colour) when true
};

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

  /// Feeds `count` records of pointer_record::kSize doubles; positions are canvas CSS px and
  /// are mapped into the scene through the current view.
  void pointer(const double* records, std::size_t count);

  void setTool(Tool tool);
  Tool tool() const;
  Brush& brush();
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
  void setSelectionColor(Rgba color);
  void setSelectionFill(std::optional<Rgba> fill);
  void scaleSelectionWidth(double factor);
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
  EditResult createModel(std::string name, bool fromSelection);
  EditResult renameModel(const std::string& modelId, std::string name);
  /// Removes the model, its instances and their tracks.
  EditResult deleteModel(const std::string& modelId);
  EditResult setModelBlend(const std::string& modelId, BlendMode blend);

  // Channels. Yaw and pitch are built in and can't be removed. A custom channel can be removed
  // only while every extreme has the same value on it (else refused with a message: the
  // extremes would collapse onto each other); instance values and tracks of it go with it.
  EditResult addChannel(const std::string& modelId, std::string name, double min, double max,
                        double defaultValue);
  EditResult renameChannel(const std::string& modelId, const std::string& channelId, std::string name);
  EditResult removeChannel(const std::string& modelId, const std::string& channelId);

  // Parts. Deleting a part leaves its curves part-less.
  EditResult addPart(const std::string& modelId, std::string name);
  EditResult renamePart(const std::string& modelId, const std::string& partId, std::string name);
  EditResult deletePart(const std::string& modelId, const std::string& partId);
  /// Puts the selected curves of the target extreme into `partId` ("" = out of any part).
  EditResult assignSelectionToPart(const std::string& partId);

  // Extremes.
  /// A new extreme at `coords` (one per channel): a copy of the nearest existing extreme
  /// (fresh extreme id, same curve ids). Refused when an extreme already sits there. The target
  /// becomes the new extreme. id = the extreme's id.
  EditResult createExtreme(const std::string& modelId, std::vector<double> coords);
  /// Refused when another extreme sits at `coords`.
  EditResult moveExtreme(const std::string& modelId, const std::string& extremeId,
                         std::vector<double> coords);
  /// Refused for the model's last extreme.
  EditResult deleteExtreme(const std::string& modelId, const std::string& extremeId);

  // Sorting order of one extreme (indices into its drawing order, back to front).
  /// Moves the part's curves as one block so its first curve lands at `position` (clamped).
  EditResult movePartInOrder(const DrawingRef& extreme, const std::string& partId, std::size_t position);
  /// Moves one curve to `position` (clamped).
  EditResult moveCurveInOrder(const DrawingRef& extreme, const std::string& curveId, std::size_t position);
  /// Shows or hides a curve in one extreme (the curve stays in the model either way).
  EditResult setCurveVisible(const DrawingRef& extreme, const std::string& curveId, bool visible);

  // ---- Scene and timeline ----
  /// id = the instance's id.
  EditResult addInstance(const std::string& modelId, glm::dvec3 position, Orientation orientation);
  EditResult placeInstance(const std::string& instanceId, glm::dvec3 position, Orientation orientation);
  /// Removes the instance and its tracks.
  EditResult removeInstance(const std::string& instanceId);
  /// Inserts `key` in the target's track (creating the track), or replaces the key at key.frame.
  EditResult setKey(const TrackTarget& target, Key key);
  EditResult deleteKey(const TrackTarget& target, double frame);
  /// Retimes a key; refused if another key sits at `toFrame`.
  EditResult moveKey(const TrackTarget& target, double fromFrame, double toFrame);
  /// 12, 24, 25 or 30.
  EditResult setFps(int fps);
  /// 1 .. 100000 frames.
  EditResult setFrameCount(int frames);
  EditResult setCamera(const Camera& camera);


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
  EditResult transformPoints(double dx, double dy, double rotateDeg, double scaleX, double scaleY);
  /// The pivot of the point transform: set explicitly, a restored group's anchor, or the centre
  /// of the picked points' box.
  Vec2 pointPivot() const;
  void setPointPivot(Vec2 scenePoint);

  /// The groups of the target: the sketch layer's (Document::groups) or the target model's
  /// (Model::groups, the same in every extreme), in creation order.
  const std::vector<PointGroup>& groups() const;
  /// Saves the pick as a new group named `name` (anchor: the point pivot). `exclusive`: the
  /// picked points are taken out of every other group. id = the group's id.
  EditResult saveGroup(std::string name, bool exclusive);
  /// Picks the group's points in the target drawing (any extreme of the model); the pivot
  /// becomes its anchor. Transforms then carry its descendant groups too.
  EditResult restoreGroup(const std::string& groupId);
  /// The group restoreGroup last picked, while the pick is still that ("" otherwise).
  const std::string& restoredGroup() const;
  EditResult renameGroup(const std::string& groupId, std::string name);
  /// Deletes the group; its children hang from its parent instead.
  EditResult deleteGroup(const std::string& groupId);
  /// Hangs `childId` from `parentId` ("" = make it a root); refused if it would make a cycle.
  EditResult setGroupParent(const std::string& childId, const std::string& parentId);
  EditResult setGroupAnchor(const std::string& groupId, Vec2 anchor);

  /// Lattice cells, segments N and reach D of the Deform tool (Document::deform). Undoable;
  /// values outside the ranges of deform_settings.hpp are refused.
  const DeformSettings& deformSettings() const;
  EditResult setDeformSettings(const DeformSettings& settings);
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
  EditResult addBrushTip(std::string name, std::string png);
  EditResult renameBrushTip(const std::string& tipId, std::string name);
  /// Removes the tip; the strokes painted with it (sketch layer and every extreme) fall back to
  /// the round tip in the same edit, so undo gives them their texture back.
  EditResult removeBrushTip(const std::string& tipId);

  /// The stroke being drawn right now (committed segments + open tail + predicted tail), if any.
  const Stroke* liveStroke() const;
  void setShowCurveStructure(bool on);
  bool showCurveStructure() const;
  /// Lasso, selection box and handles, eraser cursor, curve structure (scene px).
  const Overlay& overlay() const;

 private:
  struct State;
  std::unique_ptr<State> s_;
};

}  // namespace ink
