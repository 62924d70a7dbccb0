#include "core/render/frame_builder.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "core/render/overlay_mesh.hpp"
#include "core/render/stroke_key.hpp"
#include "core/render/stroke_render.hpp"

namespace ink {

namespace {

/// Committed strokes are re-tessellated only when the zoom has moved this far (either way)
/// since they were tessellated; panning never re-tessellates.
constexpr double kZoomBucket = 1.5;
// Measured on pen strokes (bench/render_bench.cpp) at the default tolerance, with headroom.
constexpr std::size_t kVerticesPerSegmentEstimate = 20, kIndicesPerSegmentEstimate = 90;

bool sameOverlay(const Overlay& a, const Overlay& b) {
  if (a.lines.size() != b.lines.size() || a.handles.size() != b.handles.size()) return false;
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

double deviceScale(const View& v) {
  double s = v.zoom * v.devicePixelRatio;
  return std::isfinite(s) && s > 0 ? s : 1.0;
}

void markAllDirty(Mesh& m) {
  ++m.generation;
  m.dirtyVertexFrom = 0;
  m.dirtyIndexFrom = 0;
}

}  // namespace

struct FrameBuilder::Cache {
  // Where each stroke's render data sits in frame.document, in drawing order.
  struct Entry {
    std::uint64_t key;
    std::uint32_t vFirst, vCount, iFirst, iCount;
  };
  RenderFrame frame;
  std::vector<Entry> entries;
  bool haveDocument = false;
  std::uint64_t revision = 0;
  double tessScale = 0;  // device px per scene px the document was tessellated at
  std::uint64_t liveKey = 0;
  double liveScale = 0;
  bool haveOverlay = false;
  Overlay overlay;
  double overlayZoom = 0, overlayDpr = 0;
  // Reused between rebuilds.
  std::vector<FlatPoint> flat;
  std::vector<Vec2> ring;
  std::vector<InkVertex> tailVertices;
  std::vector<std::uint32_t> tailIndices;

  void rebuildDocument(const Document& doc, bool retessellateAll);
  std::vector<std::uint64_t> entryKeys(const Document& doc, std::vector<std::vector<const Stroke*>>& holes);
  void buildLive(const Stroke* live, double scale);
  void buildOverlay(const Overlay& o, const View& v);
};

// The key of each stroke's render data: its own content, plus (for fills) the closed strokes
// that lie wholly inside it and cut holes.
std::vector<std::uint64_t> FrameBuilder::Cache::entryKeys(const Document& doc,
                                                          std::vector<std::vector<const Stroke*>>& holes) {
  const std::size_t n = doc.strokes.size();
  std::vector<std::uint64_t> keys(n);
  for (std::size_t i = 0; i < n; ++i) keys[i] = strokeRenderKey(doc.strokes[i]);
  std::vector<std::size_t> closed;
  for (std::size_t i = 0; i < n; ++i)
    if (doc.strokes[i].closed && doc.strokes[i].path.segmentCount() > 0) closed.push_back(i);
  if (closed.size() < 2) return keys;
  std::vector<Box> hull(n), anchors(n);
  for (std::size_t i : closed) {
    const auto& pts = doc.strokes[i].path.points;
    for (std::size_t k = 0; k < pts.size(); ++k) {
      hull[i].add(pts[k]);
      if (k % 3 == 0) anchors[i].add(pts[k]);
    }
  }
  for (std::size_t i : closed) {
    const Stroke& outer = doc.strokes[i];
    if (!drawsFill(outer)) continue;
    bool ringMade = false;
    for (std::size_t j : closed) {
      if (j == i || !hull[i].contains(anchors[j])) continue;
      if (!ringMade) {
        centreRing(outer, kFlattenToleranceDevicePx / tessScale, ring, flat);
        ringMade = true;
      }
      if (liesInside(doc.strokes[j], ring)) {
        holes[i].push_back(&doc.strokes[j]);
        keys[i] = mixKey(keys[i], strokeRenderKey(doc.strokes[j]));
      }
    }
  }
  return keys;
}

void FrameBuilder::Cache::rebuildDocument(const Document& doc, bool retessellateAll) {
  const std::size_t n = doc.strokes.size();
  std::vector<std::vector<const Stroke*>> holes(n);
  std::vector<std::uint64_t> keys = entryKeys(doc, holes);
  Mesh& mesh = frame.document;
  // Everything before the first changed stroke stays where it is.
  std::size_t first = 0;
  if (!retessellateAll)
    while (first < n && first < entries.size() && entries[first].key == keys[first]) ++first;
  if (!retessellateAll && first == n && entries.size() == n) return;

  std::uint32_t vFrom = first < entries.size() ? entries[first].vFirst : std::uint32_t(mesh.vertices.size());
  std::uint32_t iFrom = first < entries.size() ? entries[first].iFirst : std::uint32_t(mesh.indices.size());
  if (retessellateAll) vFrom = iFrom = 0;
  // Later strokes that were only moved in drawing order (or kept after a deletion) are copied
  // from the old mesh, not re-tessellated.
  std::unordered_map<std::uint64_t, std::size_t> reusable;
  if (!retessellateAll)
    for (std::size_t k = first; k < entries.size(); ++k) reusable.emplace(entries[k].key, k);
  tailVertices.clear();
  tailIndices.clear();
  // With nothing to copy from the old mesh, tessellate straight into it.
  const bool direct = reusable.empty();
  if (direct) {
    mesh.vertices.resize(vFrom);
    mesh.indices.resize(iFrom);
  }
  std::vector<InkVertex>& outV = direct ? mesh.vertices : tailVertices;
  std::vector<std::uint32_t>& outI = direct ? mesh.indices : tailIndices;
  // Growing by doubling would copy (and fault in) the mesh several times over: reserve about
  // what typical strokes need per cubic at the working tolerance.
  std::size_t segments = 0;
  for (std::size_t i = first; i < n; ++i) segments += doc.strokes[i].path.segmentCount() + 1;
  // Flattening steps grow with the square root of the zoom (Wang's formula).
  double perSegment = std::max(1.0, std::sqrt(tessScale));
  outV.reserve(outV.size() + std::size_t(double(segments * kVerticesPerSegmentEstimate) * perSegment));
  outI.reserve(outI.size() + std::size_t(double(segments * kIndicesPerSegmentEstimate) * perSegment));
  const std::uint32_t outBase = direct ? 0 : vFrom, outIndexBase = direct ? 0 : iFrom;
  std::vector<Entry> next(entries.begin(), entries.begin() + std::ptrdiff_t(first));
  next.reserve(n);
  TessellationScale scale{tessScale, kFlattenToleranceDevicePx};
  for (std::size_t i = first; i < n; ++i) {
    Entry e{keys[i], outBase + std::uint32_t(outV.size()), 0, outIndexBase + std::uint32_t(outI.size()), 0};
    auto found = reusable.find(keys[i]);
    if (found != reusable.end()) {
      const Entry& old = entries[found->second];
      tailVertices.insert(tailVertices.end(), mesh.vertices.begin() + old.vFirst,
                          mesh.vertices.begin() + old.vFirst + old.vCount);
      for (std::uint32_t k = 0; k < old.iCount; ++k) tailIndices.push_back(mesh.indices[old.iFirst + k] - old.vFirst + e.vFirst);
    } else {
      MeshWriter w{outV, outI, outBase};
      appendStroke(doc.strokes[i], holes[i], scale, w, flat);
    }
    e.vCount = outBase + std::uint32_t(outV.size()) - e.vFirst;
    e.iCount = outIndexBase + std::uint32_t(outI.size()) - e.iFirst;
    next.push_back(e);
  }
  if (!direct) {
    mesh.vertices.resize(vFrom);
    mesh.indices.resize(iFrom);
    mesh.vertices.insert(mesh.vertices.end(), tailVertices.begin(), tailVertices.end());
    mesh.indices.insert(mesh.indices.end(), tailIndices.begin(), tailIndices.end());
  }
  entries = std::move(next);
  ++mesh.generation;
  mesh.dirtyVertexFrom = vFrom;
  mesh.dirtyIndexFrom = iFrom;
}

void FrameBuilder::Cache::buildLive(const Stroke* live, double scale) {
  Mesh& mesh = frame.live;
  if (!live) {
    if (mesh.vertices.empty() && mesh.indices.empty() && liveKey == 0) return;
    mesh.clear();
    liveKey = 0;
    markAllDirty(mesh);
    return;
  }
  std::uint64_t key = mixKey(strokeRenderKey(*live), 1);
  if (key == liveKey && scale == liveScale) return;
  liveKey = key;
  liveScale = scale;
  mesh.clear();
  MeshWriter w{mesh.vertices, mesh.indices};
  appendStroke(*live, {}, TessellationScale{scale, kFlattenToleranceDevicePx}, w, flat);
  markAllDirty(mesh);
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
  markAllDirty(mesh);
}

FrameBuilder::FrameBuilder() : c_(std::make_unique<Cache>()) {}
FrameBuilder::~FrameBuilder() = default;

const RenderFrame& FrameBuilder::build(const Document& doc, std::uint64_t documentRevision, const Stroke* live,
                                       const Overlay& overlay, const View& view) {
  Cache& c = *c_;
  RenderFrame& f = c.frame;
  f.view = view;
  f.paper[0] = doc.paper.r;
  f.paper[1] = doc.paper.g;
  f.paper[2] = doc.paper.b;
  f.paper[3] = doc.paper.a;

  double scale = deviceScale(view);
  bool rezoom = c.tessScale == 0 || scale > c.tessScale * kZoomBucket || scale * kZoomBucket < c.tessScale;
  if (rezoom) c.tessScale = scale;
  if (rezoom || !c.haveDocument || documentRevision != c.revision) {
    c.rebuildDocument(doc, rezoom);
    c.haveDocument = true;
    c.revision = documentRevision;
  }
  c.buildLive(live, scale);
  c.buildOverlay(overlay, view);

  // One draw call per mesh, whatever the number of strokes: everything is one batch in
  // drawing order (the document), then the live stroke, then the overlay on top.
  f.commands.clear();
  for (auto [id, mesh] : {std::pair{MeshId::Document, &f.document}, std::pair{MeshId::Live, &f.live},
                          std::pair{MeshId::Overlay, &f.overlay}})
    if (!mesh->indices.empty()) f.commands.push_back({id, 0, std::uint32_t(mesh->indices.size())});
  return f;
}

const RenderFrame& FrameBuilder::frame() const { return c_->frame; }

}  // namespace ink
