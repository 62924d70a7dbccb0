#include "core/editor/pen_tool.hpp"

#include <cmath>

#include "core/brush/dab.hpp"
#include "core/brush/dab_hash.hpp"
#include "core/editor/oversketch_highlight.hpp"
#include "core/stroke/closing.hpp"
#include "core/stroke/pen_lean.hpp"

namespace ink {

namespace {

PressureCurve devicePressure(const PressureCurve& brush, Device device) {
  PressureCurve p = brush;
  if (device != Device::Pen) p.enabled = false;  // mouse and touch: constant width
  return p;
}

void makeDotIfEmpty(StrokePath& path, const std::vector<Sample>& raw, const PressureCurve& p) {
  if (!path.empty() || raw.empty()) return;
  path.points = {Vec2{raw[0].x, raw[0].y}};
  path.widths = {p.width(raw[0].pressure)};
  path.alphas = {p.opacity(raw[0].pressure)};
}

// The pen's lean, kept only for a brush that turns or stretches its tip with it.
std::vector<float> leanOf(const Stroke& s) {
  if (s.style.brush.kind == BrushKind::Solid || !usesTilt(s.style.brush)) return {};
  return leanFromSamples(s.samples);
}

void applyClosing(Stroke& s, double closeDistance) {
  if (s.path.segmentCount() == 0) {
    s.closed = false;
    return;
  }
  double ends = std::max(s.path.widths.front(), s.path.widths.back());
  s.closed = endsMeet(s.samples, std::max(closeDistance, ends));
  if (s.closed) closePath(s.path);
}

}  // namespace

bool hasTip(const Document& doc, const std::string& tipId) {
  for (const BrushTip& t : doc.tips)
    if (t.id == tipId) return true;
  return false;
}

Stroke finishedStroke(OnlineFitter& fitter, std::vector<Sample> raw, const Brush& brush,
                      Device device, double closeDistance) {
  fitter.finish();
  Stroke s;
  s.device = device;
  s.fit = fitter.settings();
  s.style = brush.style;
  s.style.pressure = devicePressure(brush.style.pressure, device);
  s.path = fitter.committed();
  s.samples = std::move(raw);
  makeDotIfEmpty(s.path, s.samples, s.style.pressure);
  applyClosing(s, closeDistance);
  if (!brush.fillClosed) s.style.fill.reset();
  fillIfBrushFills(s, brush);
  s.flow = flowFromSamples(s);
  s.lean = leanOf(s);
  return s;
}

void fillIfBrushFills(Stroke& s, const Brush& brush) {
  if (s.closed && brush.fillClosed && !s.style.fill) s.style.fill = brush.style.fill.value_or(s.style.color);
}

Stroke refitted(const Stroke& s, std::vector<Sample> samples, double closeDistance, bool keepClosed) {
  FitSettings fit = s.fit;
  fit.fitterVersion = kFitterVersion;
  OnlineFitter fitter(fit, s.style.pressure, s.device);
  for (const Sample& x : samples) fitter.add(x);
  fitter.finish();
  Stroke out = s;
  out.fit = fit;
  out.path = fitter.committed();
  out.samples = std::move(samples);
  makeDotIfEmpty(out.path, out.samples, s.style.pressure);
  if (keepClosed) {
    out.closed = s.closed && out.path.segmentCount() > 0;
    if (out.closed) closePath(out.path);
  } else {
    applyClosing(out, closeDistance);
  }
  out.flow = flowFromSamples(out);
  out.lean = leanOf(out);
  return out;
}

void PenTool::reset() {
  fitter_.reset();
  raw_.clear();
  predicted_.clear();
  live_ = Stroke{};
  refused_ = false;
  plain_ = false;
  previewedAt_ = 0;
  preview_.reset();
  search_.reset();
}

std::optional<OversketchMatch> PenTool::match(const EditContext& ctx) {
  if (plain_ || refused_ || raw_.size() < 2) return std::nullopt;
  if (!search_ || searchRevision_ != ctx.history.revision() || searchZoom_ != ctx.view.zoom) {
    search_.emplace(ctx.drawing(), ctx.extents(), Vec2{raw_[0].x, raw_[0].y}, live_.style, ctx.cssToScene(1.0));
    searchRevision_ = ctx.history.revision();
    searchZoom_ = ctx.view.zoom;
  }
  return search_->match(raw_);
}

void PenTool::down(EditContext& ctx, const PointerEvent& e) {
  reset();
  device_ = e.device;
  pressure_ = devicePressure(ctx.brush.style.pressure, device_);
  fitter_ = std::make_unique<OnlineFitter>(ctx.brush.fit, pressure_, device_);
  startTime_ = e.timeMs;
  ctx.extents();  // measured now if stale, so the pen-up frame (oversketch search) stays short
  lastTime_ = 0;
  live_.device = device_;
  live_.style = ctx.brush.style;
  // The seed a brush stroke gets at pen-up (from its id), so its jitter does not change then.
  // On an in-between the extreme it makes at pen-up takes the next id first.
  if (live_.style.brush.kind != BrushKind::Solid)
    live_.style.brush.seed =
        dab::seedOf("s" + std::to_string(ctx.doc.nextId + (ctx.onDraft() && !ctx.draft->inDocument ? 1 : 0)));
  live_.fit = ctx.brush.fit;
  plain_ = e.plainStroke || !ctx.brush.oversketch || ctx.captureStrokes;
  add(e);
}

void PenTool::add(const PointerEvent& e) {
  if (e.absurd) refused_ = true;
  if (!e.positionOk || refused_) return;
  Sample s;
  s.x = e.scene.x, s.y = e.scene.y;
  s.pressure = e.pressure;
  s.tiltX = e.tiltX, s.tiltY = e.tiltY;
  // Time from the stroke's start, never running backwards (a bad clock gets the last time).
  double t = e.timeOk ? e.timeMs - startTime_ : lastTime_;
  s.time = lastTime_ = std::isfinite(t) ? std::max(t, lastTime_) : lastTime_;
  if (fitter_->add(s)) raw_.push_back(s);
}

void PenTool::move(EditContext&, const PointerEvent& e) {
  if (fitter_) add(e);
}

void PenTool::predicted(EditContext&, const PointerEvent& e) {
  if (!fitter_ || !e.positionOk || refused_) return;
  Sample s;
  s.x = e.scene.x, s.y = e.scene.y;
  s.pressure = e.pressure;
  predicted_.push_back(s);
}

void PenTool::beginBatch(EditContext&) { predicted_.clear(); }

void PenTool::endBatch(EditContext& ctx) {
  if (!fitter_) return;
  if (raw_.size() != previewedAt_) {
    previewedAt_ = raw_.size();
    preview_ = match(ctx);
  }
  fitter_->current(live_.path);
  live_.samples.clear();  // the live stroke is for drawing; raw samples stay in the tool
  makeDotIfEmpty(live_.path, raw_, pressure_);
  // The predicted tail: straight pieces from the tip, at the tip's width, dropped next batch.
  if (live_.path.empty()) return;
  for (const Sample& p : predicted_) {
    Vec2 a = live_.path.points.back(), b{p.x, p.y};
    float w[4], al[4];
    for (int k = 0; k < 4; ++k) w[k] = live_.path.widths.back(), al[k] = live_.path.alphas.back();
    live_.path.append(Cubic{{a, glm::mix(a, b, 1.0 / 3), glm::mix(a, b, 2.0 / 3), b}}, w, al);
  }
  if (live_.style.brush.kind == BrushKind::Air) {
    StrokeStyle drawnWith = live_.style;
    drawnWith.pressure = pressure_;
    live_.flow = flowFromSamples(raw_, live_.path, drawnWith);
  }
  if (live_.style.brush.kind != BrushKind::Solid && usesTilt(live_.style.brush)) live_.lean = leanFromSamples(raw_);
}

void PenTool::up(EditContext& ctx, const PointerEvent& e) {
  if (!fitter_) return;
  add(e);
  if (refused_ || raw_.empty()) {
    reset();
    return;
  }
  double close = ctx.cssToScene(kCloseDistanceCss);
  // What the last frame highlighted is what happens; its place along S is taken again from
  // the final samples when they still name that stroke and kind. A stroke that never saw the
  // end of a batch with two samples in it (all of it in one or two) was never shown: the rules
  // decide.
  std::optional<OversketchMatch> o = previewedAt_ >= 2 ? preview_ : match(ctx);
  if (o && raw_.size() != previewedAt_)
    if (std::optional<OversketchMatch> now = match(ctx); now && now->strokeIndex == o->strokeIndex && now->kind == o->kind)
      o = now;
  Stroke drawn = finishedStroke(*fitter_, raw_, ctx.brush, device_, close);
  std::vector<Sample> raw = std::move(raw_);
  reset();
  if (ctx.captureStrokes) {  // an outline or paint for the 3D objects: the caller makes the edit
    ctx.captured = std::move(drawn);
    return;
  }
  ctx.realiseDraft();  // a stroke on an in-between makes its extreme first (same undo step)
  if (o) {
    const Stroke& old = ctx.drawing()[o->strokeIndex];
    bool correction = o->kind == OversketchKind::Replace;
    Stroke corrected = refitted(old, oversketchSamples(old, *o, raw), close, correction);
    if (!old.closed) fillIfBrushFills(corrected, ctx.brush);
    ctx.commit(replaceStrokesEdit(ctx.doc, ctx.target, {o->strokeIndex}, {std::move(corrected)}, "Oversketch"));
    return;
  }
  // A tip the project no longer has (its "Add brush tip" undone) would make the file refused:
  // the stroke and the brush go back to the round tip.
  if (const std::string& tip = drawn.style.brush.tipId; !tip.empty() && !hasTip(ctx.doc, tip)) {
    drawn.style.brush.tipId.clear();
    ctx.brush.style.brush.tipId.clear();
  }
  std::uint64_t before = ctx.doc.nextId;
  drawn.id = ctx.doc.newStrokeId();
  if (drawn.style.brush.kind != BrushKind::Solid) drawn.style.brush.seed = dab::seedOf(drawn.id);
  Edit edit = addStrokeEdit(ctx.doc, ctx.target, std::move(drawn), "Draw");
  edit.nextIdBefore = before;
  ctx.commit(std::move(edit));
}

void PenTool::cancel(EditContext&) { reset(); }

void PenTool::drawOverlay(const EditContext& ctx, Overlay& out) const {
  if (!fitter_ || !preview_ || preview_->strokeIndex >= ctx.drawing().size()) return;
  drawOversketchHighlight(ctx.drawing()[preview_->strokeIndex], *preview_, ctx.cssToScene(1.0), out);
}

}  // namespace ink
