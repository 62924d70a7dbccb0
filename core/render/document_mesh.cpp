#include "core/render/document_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <unordered_map>

#include "core/render/stroke_render.hpp"

namespace ink {

namespace {

// Measured on pen strokes (bench/render_bench.cpp) at the default tolerance, with headroom.
constexpr std::size_t kVerticesPerSegmentEstimate = 20, kIndicesPerSegmentEstimate = 90;

// The key of a stroke the view does not draw (a hidden curve): no render data.
constexpr std::uint64_t kNothingDrawn = 0x6E6F7468696E6721ull;

template <class T>
void makeRoom(std::vector<T>& v, std::size_t extra) {
  MeshWriter::grow(v, extra);
}

// Replaces v[from, to) by `with`, moving the tail once.
template <class T>
void splice(std::vector<T>& v, std::size_t from, std::size_t to, const std::vector<T>& with) {
  const std::size_t tail = v.size() - to, oldSize = v.size();
  if (with.size() > to - from) {
    makeRoom(v, with.size() - (to - from));
    v.resize(oldSize + with.size() - (to - from));
  }
  if (tail) std::memmove(v.data() + from + with.size(), v.data() + to, tail * sizeof(T));
  if (!with.empty()) std::memcpy(v.data() + from, with.data(), with.size() * sizeof(T));
  v.resize(from + with.size() + tail);
}

}  // namespace

// The key of each stroke's render data: its own content, plus (for fills) the closed strokes
// that lie wholly inside it and cut holes. Only unfilled closed lines cut holes (the inside of an
// O): a filled shape inside another is a shape of its own, over or under it by the drawing
// order, so a part behind the body stays hidden and a fading shape does not show the paper.
void DocumentMesh::computeKeys(std::span<const Stroke* const> strokes, double toleranceScene) {
  const std::size_t n = strokes.size();
  keys_.resize(n);
  // Each stroke's path arrays lie apart in memory (between its samples): ask for the ones a few
  // strokes ahead while hashing this one, so the cache misses overlap instead of queueing.
  constexpr std::size_t kAhead = 6;
  auto prefetch = [&](std::size_t i) {
    if (!strokes[i]) return;
    const StrokePath& p = strokes[i]->path;
    for (const void* a : {static_cast<const void*>(p.points.data()), static_cast<const void*>(p.widths.data()),
                          static_cast<const void*>(p.alphas.data())})
      if (a) __builtin_prefetch(a);
  };
  for (std::size_t i = 0; i < std::min(n, kAhead); ++i) prefetch(i);
  for (std::size_t i = 0; i < n; ++i) {
    if (i + kAhead < n) prefetch(i + kAhead);
    keys_[i] = strokes[i] ? strokeRenderKey(*strokes[i]) : kNothingDrawn;
  }
  holes_.clear();
  closed_.clear();
  for (std::size_t i = 0; i < n; ++i)
    if (strokes[i] && strokes[i]->closed && strokes[i]->path.segmentCount() > 0) closed_.push_back(std::uint32_t(i));
  if (closed_.size() < 2) return;
  closedBounds_.assign(closed_.size(), {});
  for (std::size_t c = 0; c < closed_.size(); ++c) {
    const auto& pts = strokes[closed_[c]]->path.points;
    for (std::size_t k = 0; k < pts.size(); ++k) {
      closedBounds_[c].first.add(pts[k]);
      if (k % 3 == 0) closedBounds_[c].second.add(pts[k]);
    }
  }
  for (std::size_t c = 0; c < closed_.size(); ++c) {
    const Stroke& outer = *strokes[closed_[c]];
    if (!drawsFill(outer)) continue;
    bool ringMade = false;
    for (std::size_t d = 0; d < closed_.size(); ++d) {
      if (d == c || drawsFill(*strokes[closed_[d]]) || !closedBounds_[c].first.contains(closedBounds_[d].second))
        continue;
      if (!ringMade) {
        centreRing(outer, toleranceScene, ring_, flat_);
        ringMade = true;
      }
      const Stroke& inner = *strokes[closed_[d]];
      if (liesInside(inner, ring_)) {
        holes_.push_back({closed_[c], &inner});
        keys_[closed_[c]] = mixKey(keys_[closed_[c]], strokeRenderKey(inner));
      }
    }
  }
}

void DocumentMesh::holesOf(std::size_t stroke, std::vector<const Stroke*>& out) const {
  out.clear();
  auto it = std::lower_bound(holes_.begin(), holes_.end(), std::uint32_t(stroke),
                             [](const auto& h, std::uint32_t s) { return h.first < s; });
  for (; it != holes_.end() && it->first == stroke; ++it) out.push_back(it->second);
}

bool DocumentMesh::update(std::span<const Stroke* const> strokes, const TessellationScale& scale,
                          bool retessellateAll, Mesh& mesh) {
  computeKeys(strokes, scale.toleranceScene());
  stats_ = {};
  const std::size_t n = strokes.size(), old = retessellateAll ? 0 : entries_.size();
  if (retessellateAll) {
    entries_.clear();
    mesh.clear();
  }
  // Unchanged head and tail of the drawing order; only what lies between is looked at.
  std::size_t head = 0, tail = 0;
  while (head < n && head < old && entries_[head].key == keys_[head]) ++head;
  while (tail < n - head && tail < old - head && entries_[old - 1 - tail].key == keys_[n - 1 - tail]) ++tail;
  if (!retessellateAll && head == n && old == n) return false;

  const std::size_t vFrom = head < old ? entries_[head].vFirst : mesh.vertices.size();
  const std::size_t iFrom = head < old ? entries_[head].iFirst : mesh.indices.size();
  const std::size_t vTo = tail ? entries_[old - tail].vFirst : mesh.vertices.size();
  const std::size_t iTo = tail ? entries_[old - tail].iFirst : mesh.indices.size();
  // Strokes of the old middle that reappear (moved in drawing order) are copied, not
  // re-tessellated.
  std::unordered_map<std::uint64_t, std::size_t> reusable;
  for (std::size_t k = head; k < old - tail; ++k) reusable.emplace(entries_[k].key, k);
  // Appending (pen-up), or tessellating everything, writes straight into the mesh.
  const bool direct = vFrom == vTo && iFrom == iTo && tail == 0;
  std::vector<InkVertex>& outV = direct ? mesh.vertices : midVertices_;
  std::vector<std::uint32_t>& outI = direct ? mesh.indices : midIndices_;
  if (!direct) {
    outV.clear();
    outI.clear();
  }
  const std::uint32_t base = direct ? 0 : std::uint32_t(vFrom), indexBase = direct ? 0 : std::uint32_t(iFrom);
  if (retessellateAll) {
    std::size_t segments = 0;
    for (const Stroke* s : strokes)
      if (s) segments += s->path.segmentCount() + 1;
    // Flattening steps grow with the square root of the scale (Wang's formula).
    double perSegment = std::max(1.0, std::sqrt(scale.devicePxPerScenePx));
    makeRoom(outV, std::size_t(double(segments * kVerticesPerSegmentEstimate) * perSegment));
    makeRoom(outI, std::size_t(double(segments * kIndicesPerSegmentEstimate) * perSegment));
  }
  std::vector<Entry> middle;
  middle.reserve(n - tail - head);
  for (std::size_t i = head; i < n - tail; ++i) {
    Entry e{keys_[i], base + std::uint32_t(outV.size()), 0, indexBase + std::uint32_t(outI.size()), 0};
    auto found = reusable.find(keys_[i]);
    if (found != reusable.end()) {
      const Entry& was = entries_[found->second];
      outV.insert(outV.end(), mesh.vertices.begin() + was.vFirst, mesh.vertices.begin() + was.vFirst + was.vCount);
      makeRoom(outI, was.iCount);
      for (std::uint32_t k = 0; k < was.iCount; ++k) outI.push_back(mesh.indices[was.iFirst + k] - was.vFirst + e.vFirst);
      ++stats_.copied;
    } else if (strokes[i]) {
      holesOf(i, strokeHoles_);
      MeshWriter w{outV, outI, base};
      appendStroke(*strokes[i], strokeHoles_, scale, w, flat_);
      ++stats_.tessellated;
    }
    e.vCount = base + std::uint32_t(outV.size()) - e.vFirst;
    e.iCount = indexBase + std::uint32_t(outI.size()) - e.iFirst;
    middle.push_back(e);
  }
  stats_.kept = head + tail;

  if (!direct) {
    // The tail's vertices move by the change in the middle's size; its indices follow them.
    const std::uint32_t vShift = std::uint32_t(vFrom + outV.size() - vTo);
    const std::uint32_t iShift = std::uint32_t(iFrom + outI.size() - iTo);
    splice(mesh.vertices, vFrom, vTo, outV);
    splice(mesh.indices, iFrom, iTo, outI);
    if (vShift != 0)
      for (std::size_t k = iFrom + outI.size(); k < mesh.indices.size(); ++k) mesh.indices[k] += vShift;
    for (std::size_t k = old - tail; k < old; ++k) {
      entries_[k].vFirst += vShift;
      entries_[k].iFirst += iShift;
    }
  }
  entries_.erase(entries_.begin() + std::ptrdiff_t(head), entries_.begin() + std::ptrdiff_t(old - tail));
  entries_.insert(entries_.begin() + std::ptrdiff_t(head), middle.begin(), middle.end());
  ++mesh.generation;
  mesh.dirtyVertexFrom = vFrom;
  mesh.dirtyIndexFrom = iFrom;
  return true;
}

}  // namespace ink
