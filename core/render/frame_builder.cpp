#include "core/render/frame_builder.hpp"

#include <algorithm>
#include <cmath>

#include "core/render/brush_frame.hpp"
#include "core/render/brush_tips.hpp"
#include "core/render/document_mesh.hpp"
#include "core/render/overlay_mesh.hpp"
#include "core/render/stroke_key.hpp"
#include "core/render/stroke_render.hpp"
#include "core/render/stroke_rewrite.hpp"

namespace ink {

namespace {

/// Committed strokes are re-tessellated only when the zoom has moved this far (either way)
/// since they were tessellated; panning never re-tessellates.
constexpr double kZoomBucket = 1.5;

bool sameOverlay(const Overlay& a, const Overlay& b) {
  if (a.lines.size() != b.lines.size() || a.handles.size() != b.handles.size() || a.shades.size() != b.shades.size())
    return false;
  for (std::size_t i = 0; i < a.shades.size(); ++i)
    if (a.shades[i].rings != b.shades[i].rings || !(a.shades[i].color == b.shades[i].color)) return false;
  for (std::size_t i = 0; i < a.lines.size(); ++i) {
    const OverlayLine &x = a.lines[i], &y = b.lines[i];
    if (x.points != y.points || x.closed != y.closed || x.widthPx != y.widthPx || !(x.color == y.color) ||
        x.dashed != y.dashed)
      return false;
  }
  for (std::size_t i = 0; i < a.handles.size(); ++i) {
    const OverlayHandle &x = a.handles[i], &y = b.handles[i];
    if (x.at != y.at || x.sizePx != y.sizePx || x.shape != y.shape || !(x.color == y.color)) return false;
  }
  return true;
}

/// Whether `steps` only laid strokes on top of a drawing of `before` strokes, giving `after`.
bool laidOnTop(std::span<const DrawingStep> steps, std::size_t before, std::size_t after) {
  std::size_t next = before;
  for (const DrawingStep& s : steps) {
    if (!s.removed.empty()) return false;
    for (std::uint32_t i : s.added)
      if (i != next++) return false;
  }
  return next == after && after > before;
}

double deviceScale(const View& v) {
  double s = v.zoom * v.devicePixelRatio;
  return std::isfinite(s) && s > 0 ? s : 1.0;
}

/// `s` as the view draws it: itself, faded (a hidden curve shown to be found), or not at all.
const Stroke* shownAs(const Stroke& s, float hiddenOpacity, std::vector<Stroke>& faded) {
  if (s.visible) return &s;
  if (!(hiddenOpacity > 0)) return nullptr;
  Stroke& f = faded.emplace_back(s);
  f.visible = true;
  f.style.color.a *= hiddenOpacity;
  if (f.style.fill) f.style.fill->a *= hiddenOpacity;
  return &f;
}

}  // namespace

struct FrameBuilder::Cache {
  RenderFrame frame;
  DocumentMesh document;
  bool haveDocument = false;
  std::uint64_t revision = 0;
  const DrawingChanges* changes = nullptr;  // the maker of the last view built (revisions are its own)
  std::vector<const Stroke*> shown;  // the view's strokes as drawn (null: not drawn)
  std::vector<Stroke> faded;         // faded copies of its hidden curves
  double tessScale = 0;  // device px per scene px the document was tessellated at
  std::uint64_t liveKey = 0;
  double liveScale = 0;
  bool haveOverlay = false;
  Overlay overlay;
  double overlayZoom = 0, overlayDpr = 0;
  StrokeScratch flat;  // reused between rebuilds
  BrushFrame brushes;
  TipImages tipImages;
  std::uint64_t tipsRevision = 0;
  bool haveTips = false;
  RenderQuality quality;
  Rgba paper{-1, -1, -1, -1};  // of the last build, for RenderFrame::documentLayer

  void resolve(const DrawingView& d);
  void buildLive(const Stroke* live, double scale);
  void buildOverlay(const Overlay& o, const View& v);
};

void FrameBuilder::Cache::resolve(const DrawingView& d) {
  std::size_t hidden = 0;
  for (std::size_t i = 0; i < d.strokes.size(); ++i) hidden += d.strokes[i].visible ? 0 : 1;
  faded.clear();
  faded.reserve(hidden);  // the pointers below must not move
  shown.resize(d.strokes.size());
  for (std::size_t i = 0; i < d.strokes.size(); ++i) shown[i] = shownAs(d.strokes[i], d.hiddenOpacity, faded);
}

void FrameBuilder::Cache::buildLive(const Stroke* live, double scale) {
  Mesh& mesh = frame.live;
  if (!live) {
    if (mesh.vertices.empty() && mesh.indices.empty() && liveKey == 0) return;
    mesh.clear();
    liveKey = 0;
    mesh.markAllDirty();
    return;
  }
  std::uint64_t key = mixKey(strokeRenderKey(*live), 1);
  if (key == liveKey && scale == liveScale) return;
  liveKey = key;
  liveScale = scale;
  // Over the last frame's mesh of it: the stroke grows by a few samples a frame.
  rewriteStroke(*live, {}, TessellationScale{scale, kFlattenToleranceDevicePx}, mesh.vertices, mesh.indices, flat);
  mesh.markAllDirty();
}

void FrameBuilder::Cache::buildOverlay(const Overlay& o, const View& v) {
  if (haveOverlay && overlayZoom == v.zoom && overlayDpr == v.devicePixelRatio && sameOverlay(o, overlay)) return;
  haveOverlay = true;
  overlay = o;
  overlayZoom = v.zoom;
  overlayDpr = v.devicePixelRatio;
  Mesh& mesh = frame.overlay;
  mesh.clear();
  MeshWriter w{mesh.vertices, mesh.indices};
  appendOverlay(o, v, w);
  mesh.markAllDirty();
}

FrameBuilder::FrameBuilder() : c_(std::make_unique<Cache>()) {}
FrameBuilder::~FrameBuilder() = default;

const RenderFrame& FrameBuilder::build(const DrawingView& drawing, const Stroke* live, const Overlay& overlay,
                                       const View& view) {
  Cache& c = *c_;
  RenderFrame& f = c.frame;
  f.view = view;
  f.paper[0] = drawing.paper.r;
  f.paper[1] = drawing.paper.g;
  f.paper[2] = drawing.paper.b;
  f.paper[3] = drawing.paper.a;

  double scale = deviceScale(view);
  bool rezoom = c.tessScale == 0 || scale > c.tessScale * kZoomBucket || scale * kZoomBucket < c.tessScale;
  if (rezoom) c.tessScale = scale;
  const bool newDrawing = !c.haveDocument || drawing.revision != c.revision;
  const bool newPaper = !(drawing.paper == c.paper) || !(c.quality == f.quality);
  f.layerBase = 0;
  f.layerAppend.clear();
  const std::size_t strokesBefore = c.shown.size();
  bool onTop = false;  // the drawing changed only by strokes laid on top of it
  if (rezoom || newDrawing || newPaper) ++f.documentLayer;
  c.paper = drawing.paper;
  if (rezoom || newDrawing) {
    // The view's strokes are looked at only now: between builds they may move. The view may say
    // how they came from those of the last build, if it was of the same maker's views.
    std::optional<std::span<const DrawingStep>> steps;
    if (c.haveDocument && drawing.changes && drawing.changes == c.changes) steps = drawing.changes->since(c.revision);
    c.changes = drawing.changes;
    c.resolve(drawing);
    onTop = !rezoom && !newPaper && c.haveDocument && steps && laidOnTop(*steps, strokesBefore, drawing.strokes.size());
    c.document.update(c.shown, TessellationScale{c.tessScale, kFlattenToleranceDevicePx}, rezoom, steps, f.document);
    c.haveDocument = true;
    c.revision = drawing.revision;
  }
  if (newDrawing) {
    // Tips are compared (id and PNG bytes) only when their revision moved.
    if (!c.haveTips || drawing.tipsRevision != c.tipsRevision) {
      if (c.tipImages.update(drawing.tips, f.tips)) onTop = false;
      c.tipsRevision = drawing.tipsRevision;
      c.haveTips = true;
    }
    c.brushes.updateDocument(c.shown, c.tipImages, f);
  }
  c.buildLive(live, scale);
  c.brushes.updateLive(live, c.tipImages, f);
  c.brushes.finish(f);
  c.buildOverlay(overlay, view);
  f.quality = c.quality;

  // Solid strokes are one batch in drawing order; each paint or air brush stroke splits the
  // batch where it lies, so draw calls grow with brush strokes only, never with dabs.
  c.brushes.writeCommands(c.document, c.shown.size(), f);
  if (onTop) {
    // Brush strokes are drawn through their own targets, in commands of their own: a layer
    // gaining one is drawn again whole.
    for (std::size_t i = strokesBefore; i < c.shown.size() && onTop; ++i)
      onTop = !c.shown[i] || !paintsWithDabs(*c.shown[i]);
    if (onTop) {
      f.layerBase = f.documentLayer - 1;
      c.document.appendRuns(strokesBefore, c.shown.size(), f.layerAppend);
    }
  }
  return f;
}

const RenderFrame& FrameBuilder::frame() const { return c_->frame; }

const DocumentRebuild& FrameBuilder::lastDocumentRebuild() const { return c_->document.lastRebuild(); }

const DabRebuild& FrameBuilder::lastDabRebuild() const { return c_->brushes.lastRebuild(); }

void FrameBuilder::setQuality(RenderQuality quality) {
  quality.maskScale = std::isfinite(quality.maskScale) ? std::clamp(quality.maskScale, 0.25f, 1.0f) : 1.0f;
  c_->quality = quality;
}

}  // namespace ink
