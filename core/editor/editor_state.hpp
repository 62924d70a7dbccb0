#pragma once
// The editor's private state, shared by the files that implement Editor.
#include "core/commands/edit_plan.hpp"
#include "core/editor/bone_tool.hpp"
#include "core/editor/commit_plan.hpp"
#include "core/editor/deform_tool.hpp"
#include "core/editor/edit_context.hpp"
#include "core/editor/editor.hpp"
#include "core/editor/eraser_tool.hpp"
#include "core/editor/moving_points.hpp"
#include "core/editor/motion_path_tool.hpp"
#include "core/editor/pen_tool.hpp"
#include "core/editor/group_tool.hpp"
#include "core/editor/pose_tool.hpp"
#include "core/editor/select_tool.hpp"

namespace ink {

/// Offset of a duplicate from its original, CSS px.
inline constexpr double kDuplicateOffsetCss = 12.0;

struct Editor::State {
  EditContext ctx;
  Tool tool = Tool::Pen;
  PenTool pen;
  EraserTool eraser;
  SelectTool select;
  GroupTool group;
  DeformTool deform;
  SkeletonState skel;  // level 2: selected bone, weights display, pose context
  BoneTool bone{skel};
  PoseTool pose{skel};
  PathContext pathContext;  // level 1: the instance whose arc of motion the Path tool draws
  MotionPathTool path{pathContext};
  ToolState* gesture = nullptr;  // the tool running the current gesture, if any
  std::uint64_t inbetweenStamp = 0;  // Editor::inbetweenStamp
  mutable Overlay overlay;

  ToolState& toolFor(Tool t) {
    switch (t) {
      case Tool::Eraser: return eraser;
      case Tool::Select: return select;
      case Tool::Group: return group;
      case Tool::Deform: return deform;
      case Tool::Bone: return bone;
      case Tool::Pose: return pose;
      case Tool::Path: return path;
      default: return pen;
    }
  }
  const ToolState& toolFor(Tool t) const { return const_cast<State*>(this)->toolFor(t); }
  /// Ends the gesture; an in-between it put in as an extreme without editing it goes again.
  void cancelGesture() {
    if (!gesture) return;
    gesture->cancel(ctx);
    gesture = nullptr;
    ctx.settleDraft();
  }
  /// Runs a command that edits the target drawing: an in-between drawn on is put in as its
  /// extreme first (the command's edit takes it along, one undo step), and taken out again when
  /// the command changed nothing.
  template <class F>
  auto onDrawing(F f) {
    cancelGesture();
    ctx.realiseDraft();
    struct Settle {
      EditContext& c;
      ~Settle() { c.settleDraft(); }
    } settle{ctx};
    return f();
  }
  /// Replaces each selected stroke by f(stroke), as one undoable edit.
  template <class F>
  void editSelection(const char* label, F f) {
    onDrawing([&] {
      std::vector<std::size_t> idx = ctx.selectedIndices();
      if (idx.empty()) return;
      std::vector<Stroke> changed;
      for (std::size_t i : idx) changed.push_back(f(ctx.drawing()[i]));
      ctx.commit(replaceStrokesEdit(ctx.doc, ctx.target, idx, std::move(changed), label));
    });
  }
  /// After undo/redo of `e`: a drawing edit brings its drawing back as the target.
  void afterHistoryStep(const Edit* e) {
    ctx.draft.reset();  // the studio evaluates the in-between again if it is still shown
    if (e && e->drawsOnTarget() && drawingOf(ctx.doc, e->target)) ctx.target = e->target;
    ctx.validateTarget();
    ctx.setSelection(ctx.selection);
    resetPointPivot();
  }
  /// The point pivot back at the restored group's anchor, or the pick's centre (after undo or
  /// redo of a transform it would sit off the points).
  void resetPointPivot() {
    ctx.pick();
    ctx.pointPivot.reset();
    const std::vector<PointGroup>* groups = groupsOf(ctx.doc, ctx.target);
    if (groups && !ctx.restoredGroup.empty())
      for (const PointGroup& g : *groups)
        if (g.id == ctx.restoredGroup) ctx.pointPivot = g.anchor;
  }
  /// Commits a planned model/scene/timeline edit; the result says what happened.
  Result<std::string> commitPlan(EditPlan plan) {
    cancelGesture();
    return commitPlanned(ctx, std::move(plan));
  }
};

}  // namespace ink
