#include "core/render/brush_frame.hpp"

#include <algorithm>

namespace ink {

namespace {

void markDirty(bool& dirty, std::size_t& from, std::size_t at) {
  from = dirty ? std::min(from, at) : at;
  dirty = true;
}

}  // namespace

void BrushFrame::appendBrush(const Stroke& s, const std::vector<Dab>& dabs, const TipImages& tips,
                             RenderFrame& f) const {
  BrushDraw b;
  b.kind = s.style.brush.kind;
  b.firstDab = std::uint32_t(f.dabs.dabs.size());
  b.dabCount = std::uint32_t(dabs.size());
  b.colour[0] = s.style.color.r;
  b.colour[1] = s.style.color.g;
  b.colour[2] = s.style.color.b;
  b.softness = std::clamp(s.style.brush.softness, 0.0f, 1.0f);
  b.tip = tips.indexOf(s.style.brush.tipId);
  // A textured tip turns with the dab: its square's corners reach radius * sqrt(2); a tip
  // stretched by the pen's tilt reaches `stretch` times as far along its angle.
  const float square = b.tip >= 0 ? 1.41422f : 1.0f;
  float lo[2] = {1e30f, 1e30f}, hi[2] = {-1e30f, -1e30f};
  for (const Dab& d : dabs) {
    const float reach = d.radius * square * std::max(d.stretch, 1.0f);
    lo[0] = std::min(lo[0], d.x - reach);
    lo[1] = std::min(lo[1], d.y - reach);
    hi[0] = std::max(hi[0], d.x + reach);
    hi[1] = std::max(hi[1], d.y + reach);
  }
  std::copy(lo, lo + 2, b.boundsLo);
  std::copy(hi, hi + 2, b.boundsHi);
  f.dabs.dabs.insert(f.dabs.dabs.end(), dabs.begin(), dabs.end());
  f.brushes.push_back(b);
}

void BrushFrame::updateDocument(std::span<const Stroke* const> strokes, const TipImages& tips, RenderFrame& f) {
  cache_.begin();
  const std::size_t oldDabs = f.dabs.dabs.size();
  f.dabs.dabs.resize(0);
  f.brushes.clear();
  std::size_t firstChange = std::size_t(-1);
  std::size_t k = 0;
  for (std::size_t i = 0; i < strokes.size(); ++i) {
    if (!strokes[i] || !paintsWithDabs(*strokes[i])) continue;
    const Stroke& s = *strokes[i];
    const std::uint64_t key = brushDabKey(s);
    const std::vector<Dab>& dabs = cache_.dabsOf(s, key);
    if (dabs.empty()) continue;
    if (firstChange == std::size_t(-1) && (k >= keys_.size() || keys_[k] != key)) firstChange = f.dabs.dabs.size();
    if (k < keys_.size()) {
      keys_[k] = key;
      strokeOf_[k] = std::uint32_t(i);
    } else {
      keys_.push_back(key);
      strokeOf_.push_back(std::uint32_t(i));
    }
    ++k;
    appendBrush(s, dabs, tips, f);
  }
  cache_.end();
  if (firstChange == std::size_t(-1) && k != keys_.size()) firstChange = f.dabs.dabs.size();
  keys_.resize(k);
  strokeOf_.resize(k);
  documentDabs_ = f.dabs.dabs.size();
  documentBrushes_ = f.brushes.size();
  // Brush draws are rebuilt whole (they are small); the dabs count as changed only from the
  // first brush stroke whose key moved, and the live stroke's must be written again after them.
  if (firstChange != std::size_t(-1)) markDirty(dirty_, dirtyFrom_, firstChange);
  if (haveLive_ || oldDabs != documentDabs_) markDirty(dirty_, dirtyFrom_, std::min(oldDabs, documentDabs_));
  haveLive_ = false;
  liveKey_ = 0;
}

void BrushFrame::updateLive(const Stroke* live, const TipImages& tips, RenderFrame& f) {
  if (!live || !paintsWithDabs(*live)) {
    if (!haveLive_) return;
    f.dabs.dabs.resize(documentDabs_);
    f.brushes.resize(documentBrushes_);
    haveLive_ = false;
    liveKey_ = 0;
    return;
  }
  const std::uint64_t key = brushDabKey(*live);
  if (haveLive_ && key == liveKey_) return;
  haveLive_ = true;
  liveKey_ = key;
  f.dabs.dabs.resize(documentDabs_);
  f.brushes.resize(documentBrushes_);
  std::vector<Dab> dabs;
  appendDabs(*live, dabs);
  if (!dabs.empty()) appendBrush(*live, dabs, tips, f);
  markDirty(dirty_, dirtyFrom_, documentDabs_);
}

void BrushFrame::finish(RenderFrame& f) {
  if (!dirty_) return;
  ++f.dabs.generation;
  f.dabs.dirtyFrom = std::min(dirtyFrom_, f.dabs.dabs.size());
  dirty_ = false;
}

void BrushFrame::writeCommands(const DocumentMesh& mesh, std::size_t strokeCount, RenderFrame& f) const {
  f.commands.clear();
  std::size_t runFrom = 0;
  for (std::size_t k = 0; k < documentBrushes_; ++k) {
    // The brush stroke's own fill (if closed and filled) is in its mesh run, under its paint.
    mesh.appendRuns(runFrom, strokeOf_[k] + 1, f.commands);
    runFrom = strokeOf_[k] + 1;
    f.commands.push_back({MeshId::Document, 0, 0, std::int32_t(k)});
  }
  mesh.appendRuns(runFrom, strokeCount, f.commands);
  if (!f.live.indices.empty()) f.commands.push_back({MeshId::Live, 0, std::uint32_t(f.live.indices.size())});
  if (f.brushes.size() > documentBrushes_)
    f.commands.push_back({MeshId::Live, 0, 0, std::int32_t(documentBrushes_)});
  if (!f.overlay.indices.empty())
    f.commands.push_back({MeshId::Overlay, 0, std::uint32_t(f.overlay.indices.size())});
}

}  // namespace ink
