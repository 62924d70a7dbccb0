#include "core/editor/motion_path_tool.hpp"

#include "core/anim/anchor_placement.hpp"
#include "core/anim/projection.hpp"
#include "core/anim/scene_at_frame.hpp"
#include "core/commands/motion_path_edits.hpp"
#include "core/editor/commit_plan.hpp"
#include "core/editor/oversketch.hpp"

namespace ink {

namespace {

// The path as a stroke, so the oversketch rules judge a correction of it as of any line. The
// ink is the same for the old path and the new stroke; 2 scene px wide.
StrokeStyle pathInk() {
  StrokeStyle s;
  s.pressure.minWidth = s.pressure.maxWidth = 2;
  s.pressure.enabled = false;
  return s;
}

std::vector<Sample> samplesOf(const std::vector<Vec2>& points) {
  std::vector<Sample> out;
  out.reserve(points.size());
  double ms = 0;
  for (Vec2 p : points) {
    Sample s;
    s.x = p.x, s.y = p.y, s.time = ms;
    ms += 8;
    out.push_back(s);
  }
  return out;
}

Stroke pathStroke(const MotionPath& path) {
  Stroke s;
  s.id = "path";
  s.style = pathInk();
  s.samples = samplesOf(path.drawn);
  s.path.points = path.curve;
  s.path.widths.assign(path.curve.size(), 2.0f);
  s.path.alphas.assign(path.curve.size(), 1.0f);
  return s;
}

}  // namespace

void MotionPathTool::down(EditContext& ctx, const PointerEvent& e) {
  picture_.clear();
  drawing_ = false;
  bool found = false;
  for (const Instance& i : ctx.doc.scene.instances) found = found || i.id == path_.instance;
  if (!found) {
    ctx.toolMessage = "pick an instance in the timeline to draw its path (+ Instance adds one)";
    return;
  }
  ctx.toolMessage.clear();
  drawing_ = true;
  plain_ = e.plainStroke;
  picture_.push_back(e.scene);
}

void MotionPathTool::move(EditContext&, const PointerEvent& e) {
  if (drawing_ && e.positionOk && picture_.size() < kMaxMotionPathPoints) picture_.push_back(e.scene);
}

void MotionPathTool::up(EditContext& ctx, const PointerEvent& e) {
  if (!drawing_) return;
  move(ctx, e);
  commit(ctx);
  drawing_ = false;
  picture_.clear();
}

void MotionPathTool::cancel(EditContext&) {
  drawing_ = false;
  picture_.clear();
}

void MotionPathTool::commit(EditContext& ctx) {
  const Scene now = sceneAtFrame(ctx.doc.scene, ctx.doc.timeline, path_.frame);
  const Instance* inst = nullptr;
  for (const Instance& i : now.instances)
    if (i.id == path_.instance) inst = &i;
  if (!inst) return;
  const CameraView view = cameraView(now.camera);
  const ProjectedPoint origin = project(view, inst->position);
  if (!origin.inFront) {
    ctx.toolMessage = "the instance is behind the camera here: its path cannot be drawn at this frame";
    return;
  }
  // Picture points onto the plane of the instance's depth, as the camera sees it at this frame.
  // The pen follows the drawing's anchor; the path kept is the origin's travel.
  const Vec2 anchor = pathAnchor(ctx.doc, path_.instance);
  std::vector<Vec2> drawn;
  drawn.reserve(picture_.size());
  for (Vec2 p : picture_)
    if (auto at = originForAnchor(view, now.camera, *inst, anchor, p)) drawn.push_back(*at);
  if (drawn.size() < 2) {
    ctx.toolMessage = "a path is a line: draw it, not a dot";
    return;
  }
  const double scenePerCss = ctx.cssToScene(1.0) / origin.scale;
  const char* label = "Draw path";
  const MotionPath* old = motionPathOf(ctx.doc.timeline.motionPaths, path_.instance);
  if (old && !old->drawn.empty() && !plain_ && ctx.brush.oversketch) {
    const std::vector<Stroke> strokes{pathStroke(*old)};
    const std::vector<StrokeExtent> extents{extentOf(strokes[0])};
    const std::vector<Sample> samples = samplesOf(drawn);
    const StrokeStyle ink = pathInk();
    if (auto m = findOversketch(strokes, extents, {samples, ink, scenePerCss})) {
      drawn.clear();
      for (const Sample& s : oversketchSamples(strokes[0], *m, samples)) drawn.push_back({s.x, s.y});
      label = "Oversketch path";
    }
  }
  Result<std::string> r =
      commitPlanned(ctx, planSetMotionPath(ctx.doc, path_.instance, std::move(drawn), scenePerCss, label));
  ctx.toolMessage = r ? "" : r.error();
}

void MotionPathTool::drawOverlay(const EditContext&, Overlay& out) const {
  if (!drawing_ || picture_.size() < 2) return;
  out.lines.push_back({picture_, false, 2.0f, {1.0f, 0.45f, 0.0f, 1.0f}, false});
}

}  // namespace ink
