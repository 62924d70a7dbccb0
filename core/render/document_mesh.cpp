#include "core/render/document_mesh.hpp"

#include <algorithm>
#include <cmath>

#include "core/render/mesh_writer.hpp"
#include "core/render/stroke_key.hpp"
#include "core/render/stroke_render.hpp"
#include "core/render/stroke_rewrite.hpp"

namespace ink {

namespace {

// Measured on pen strokes (bench/render_bench.cpp) at the default tolerance, with headroom.
constexpr std::size_t kVerticesPerSegmentEstimate = 20, kIndicesPerSegmentEstimate = 90;

// The places in `pending` (ascending) after the places [from, to) were taken out.
void takeOut(std::vector<std::uint32_t>& pending, std::uint32_t from, std::uint32_t to) {
  auto a = std::lower_bound(pending.begin(), pending.end(), from);
  auto b = std::lower_bound(a, pending.end(), to);
  for (auto k = b; k != pending.end(); ++k) *k -= to - from;
  pending.erase(a, b);
}

// The places in `pending` after `count` were put in at `at`, which are pending too.
void putIn(std::vector<std::uint32_t>& pending, std::uint32_t at, std::uint32_t count) {
  auto a = std::lower_bound(pending.begin(), pending.end(), at);
  for (auto k = a; k != pending.end(); ++k) *k += count;
  std::vector<std::uint32_t> in(count);
  for (std::uint32_t k = 0; k < count; ++k) in[k] = at + k;
  pending.insert(a, in.begin(), in.end());
}

}  // namespace

void DocumentMesh::rebuild(std::span<const Stroke* const> strokes, const TessellationScale& scale, Mesh& mesh) {
  keys_.compute(strokes, scale.toleranceScene());
  stats_.keyed = strokes.size();
  layout_.clear(mesh);
  std::size_t segments = 0;
  for (const Stroke* s : strokes)
    if (s) segments += s->path.segmentCount() + 1;
  // Flattening steps grow with the square root of the scale (Wang's formula).
  const double perSegment = std::max(1.0, std::sqrt(scale.devicePxPerScenePx));
  MeshWriter::grow(mesh.vertices, std::size_t(double(segments * kVerticesPerSegmentEstimate) * perSegment));
  MeshWriter::grow(mesh.indices, std::size_t(double(segments * kIndicesPerSegmentEstimate) * perSegment));
  // Straight into the mesh, one stroke after the other: no room, one run.
  for (std::size_t i = 0; i < strokes.size(); ++i) {
    const std::size_t verticesBefore = mesh.vertices.size(), indicesBefore = mesh.indices.size();
    const Stroke* s = strokes[i];
    if (s) {
      keys_.holesOf(i, holes_);
      MeshWriter w{mesh.vertices, mesh.indices};
      appendStroke(*s, holes_, scale, w, flat_);
      ++stats_.tessellated;
    }
    layout_.appendWritten(keys_.keys()[i], s && takesPartInFills(*s), verticesBefore, indicesBefore, mesh);
  }
  layout_.finish(mesh);
}

void DocumentMesh::setAside(std::vector<MeshSlot> slots) {
  for (const MeshSlot& s : slots) {
    if (!s.placed) continue;
    poolByKey_.emplace(s.key, pool_.size());
    pool_.push_back(s);
  }
}

// The steps applied to the slots: taken out ones set aside, put in ones unplaced and pending.
bool DocumentMesh::follow(std::span<const DrawingStep> steps, std::size_t strokeCount, Mesh& mesh) {
  for (const DrawingStep& step : steps) {
    const auto& out = step.removed;
    for (std::size_t k = out.size(); k > 0;) {
      // Back to front, a stretch of consecutive places at a time.
      const std::size_t last = --k;
      while (k > 0 && out[k - 1] + 1 == out[k]) --k;
      if (k > 0 && out[k - 1] >= out[k]) return false;
      const std::uint32_t from = out[k], to = out[last] + 1;
      if (to > layout_.size()) return false;
      setAside(layout_.take(from, to, poolIndices_, mesh));
      takeOut(pending_, from, to);
    }
    const auto& in = step.added;
    for (std::size_t k = 0; k < in.size();) {
      const std::size_t first = k++;
      while (k < in.size() && in[k - 1] + 1 == in[k]) ++k;
      if (k < in.size() && in[k - 1] >= in[k]) return false;
      const std::uint32_t at = in[first], count = std::uint32_t(k - first);
      if (at > layout_.size()) return false;
      layout_.insertUnplaced(at, count);
      putIn(pending_, at, count);
    }
  }
  return layout_.size() == strokeCount;
}

// Everything laid out anew, one stroke after the other, each stroke's data copied from its
// slot when its key was there already (a frame of an animation, where most curves changed: as
// fast as one pass can be, and no room left loose). The mesh's arrays are rewritten in place,
// keeping their memory: only the slots taken over are copied aside first (none in a frame of an
// animated tree, where every stroke is new).
void DocumentMesh::relayout(std::span<const Stroke* const> strokes, const TessellationScale& scale, Mesh& mesh) {
  const std::span<const std::uint64_t> keys = keys_.keys();
  byKey_.clear();
  for (std::size_t i = 0; i < layout_.size(); ++i)
    if (layout_[i].placed) byKey_.emplace(layout_[i].key, i);
  // Per stroke, the old slot it takes over (or none); per old slot, where its data was put aside.
  constexpr std::uint32_t kNone = UINT32_MAX;
  takesOver_.assign(strokes.size(), kNone);
  aside_.assign(layout_.size(), {kNone, 0, 0, 0});
  // Local: a frame that takes nothing over allocates nothing, and none of it outlives the frame.
  std::vector<InkVertex> keptVertices;
  std::vector<std::uint32_t> keptIndices;
  if (!byKey_.empty()) {
    for (std::size_t i = 0; i < strokes.size(); ++i) {
      auto it = byKey_.find(keys[i]);
      if (it == byKey_.end()) continue;
      const std::uint32_t from = std::uint32_t(it->second);
      takesOver_[i] = from;
      if (aside_[from].vFirst != kNone) continue;
      const MeshSlot& was = layout_[from];
      aside_[from] = {std::uint32_t(keptVertices.size()), was.vCount, std::uint32_t(keptIndices.size()), was.iCount};
      keptVertices.insert(keptVertices.end(), mesh.vertices.begin() + was.vFirst,
                           mesh.vertices.begin() + was.vFirst + was.vCount);
      // Counted from the slot's first vertex.
      for (std::uint32_t k = 0; k < was.iCount; ++k) keptIndices.push_back(mesh.indices[was.iFirst + k] - was.vFirst);
    }
  }
  // Whether stroke i keeps the place it had (for the statistics), read before the layout is cleared.
  keptInPlace_.assign(strokes.size(), false);
  for (std::size_t i = 0; i < strokes.size(); ++i)
    keptInPlace_[i] = takesOver_[i] != kNone && i < layout_.size() && layout_[i].key == keys[i];
  const std::size_t oldVertices = mesh.vertices.size(), oldIndices = mesh.indices.size();
  layout_.clear(mesh);
  MeshWriter::grow(mesh.vertices, oldVertices);
  MeshWriter::grow(mesh.indices, oldIndices);
  for (std::size_t i = 0; i < strokes.size(); ++i) {
    const std::size_t verticesBefore = mesh.vertices.size(), indicesBefore = mesh.indices.size();
    const Stroke* s = strokes[i];
    if (takesOver_[i] != kNone) {
      const Aside& was = aside_[takesOver_[i]];
      mesh.vertices.insert(mesh.vertices.end(), keptVertices.begin() + was.vFirst,
                           keptVertices.begin() + was.vFirst + was.vCount);
      const std::uint32_t shift = std::uint32_t(verticesBefore);
      for (std::uint32_t k = 0; k < was.iCount; ++k) mesh.indices.push_back(keptIndices[was.iFirst + k] + shift);
      ++(keptInPlace_[i] ? stats_.kept : stats_.copied);
    } else if (s) {
      keys_.holesOf(i, holes_);
      MeshWriter w{mesh.vertices, mesh.indices};
      appendStroke(*s, holes_, scale, w, flat_);
      ++stats_.tessellated;
    }
    layout_.appendWritten(keys[i], s && takesPartInFills(*s), verticesBefore, indicesBefore, mesh);
  }
  layout_.finish(mesh);
}

// Every stroke keyed; the slots whose key differs are set aside and their strokes pending.
// Returns false when so much changed that everything was laid out anew instead.
bool DocumentMesh::realign(std::span<const Stroke* const> strokes, const TessellationScale& scale, Mesh& mesh) {
  keys_.compute(strokes, scale.toleranceScene());
  stats_.keyed = strokes.size();
  const std::span<const std::uint64_t> keys = keys_.keys();
  pending_.clear();
  const std::size_t n = strokes.size(), old = layout_.size();
  auto same = [&](std::size_t slot, std::size_t stroke) {
    return layout_[slot].placed && layout_[slot].key == keys[stroke];
  };
  // Past this many strokes to place, one pass laying everything out costs less.
  const std::size_t most = std::max<std::size_t>(64, n / 4);
  if (old == n) {
    std::size_t changed = 0;
    for (std::size_t i = 0; i < n && changed <= most; ++i) changed += !same(i, i);
    if (changed > most) {
      relayout(strokes, scale, mesh);
      return false;
    }
    // Changed in place (a recolour, a move): each changed stretch alone.
    for (std::size_t i = 0; i < n;) {
      if (same(i, i)) {
        ++i;
        continue;
      }
      std::size_t j = i;
      while (j < n && !same(j, j)) ++j;
      setAside(layout_.unplace(i, j, poolIndices_, mesh));
      for (std::size_t k = i; k < j; ++k) pending_.push_back(std::uint32_t(k));
      i = j;
    }
    return true;
  }
  // Strokes taken out or put in: what lies between the unchanged head and tail is looked at.
  std::size_t head = 0, tail = 0;
  while (head < n && head < old && same(head, head)) ++head;
  while (tail < n - head && tail < old - head && same(old - 1 - tail, n - 1 - tail)) ++tail;
  if (n - tail - head > most) {
    relayout(strokes, scale, mesh);
    return false;
  }
  setAside(layout_.take(head, old - tail, poolIndices_, mesh));
  layout_.insertUnplaced(head, n - tail - head);
  for (std::size_t k = head; k < n - tail; ++k) pending_.push_back(std::uint32_t(k));
  return true;
}

void DocumentMesh::placePending(std::span<const Stroke* const> strokes, const TessellationScale& scale, bool keyed,
                                Mesh& mesh) {
  poolUsed_.assign(pool_.size(), false);
  for (std::size_t k = 0; k < pending_.size(); ++k) {
    const std::size_t at = pending_[k];
    const std::uint64_t key = keyed ? keys_.keys()[at] : pendingKeys_[k];
    // A stroke only moved in drawing order (or not changed after all) keeps its vertices.
    if (auto it = poolByKey_.find(key); it != poolByKey_.end()) {
      const MeshSlot& was = pool_[it->second];
      poolUsed_[it->second] = true;
      poolByKey_.erase(it);
      layout_.placeOn(at, was, std::span<const std::uint32_t>(poolIndices_).subspan(was.iFirst, was.iCount), mesh);
      ++stats_.copied;
      continue;
    }
    const Stroke* s = strokes[at];
    if (s) {
      // Holes are known after keying everything; a stroke keyed alone takes part in no fill.
      if (keyed) keys_.holesOf(at, holes_);
      else holes_.clear();
      rewriteStroke(*s, holes_, scale, vertices_, indices_, flat_);  // over the last stroke placed
      ++stats_.tessellated;
    } else {
      vertices_.clear();
      indices_.clear();
    }
    layout_.place(at, key, s && takesPartInFills(*s), vertices_, indices_, mesh);
  }
  for (std::size_t k = 0; k < pool_.size(); ++k)
    if (!poolUsed_[k]) layout_.releaseVertices(pool_[k]);
}

bool DocumentMesh::update(std::span<const Stroke* const> strokes, const TessellationScale& scale,
                          bool retessellateAll, std::optional<std::span<const DrawingStep>> steps, Mesh& mesh) {
  stats_ = {};
  pending_.clear();
  pool_.clear();
  poolIndices_.clear();
  poolByKey_.clear();
  if (retessellateAll || layout_.size() == 0) {
    if (!retessellateAll && strokes.empty()) return false;
    rebuild(strokes, scale, mesh);
    return true;
  }
  bool keyed = true;
  if (steps && follow(*steps, strokes.size(), mesh)) {
    // Only the strokes put in are keyed, unless one of them, or one taken out, takes part in
    // fills: a fill's key holds its holes', so then everything is keyed again.
    keyed = false;
    bool fills = false;
    for (const MeshSlot& s : pool_) fills = fills || s.closed;
    pendingKeys_.resize(pending_.size());
    for (std::size_t k = 0; k < pending_.size(); ++k) {
      const Stroke* s = strokes[pending_[k]];
      pendingKeys_[k] = s ? strokeRenderKey(*s) : kNothingDrawn;
      fills = fills || (s && takesPartInFills(*s));
    }
    stats_.keyed = pending_.size();
    if (fills) {
      if (!realign(strokes, scale, mesh)) return true;
      keyed = true;
    }
  } else if (!realign(strokes, scale, mesh)) {
    return true;
  }
  if (pending_.empty() && pool_.empty()) return false;
  placePending(strokes, scale, keyed, mesh);
  layout_.finish(mesh);
  stats_.kept = strokes.size() - pending_.size();
  return true;
}

}  // namespace ink
