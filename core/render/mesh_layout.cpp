#include "core/render/mesh_layout.hpp"

#include <algorithm>
#include <cstring>
#include <numeric>

namespace ink {

namespace {

// Room left after a rewritten stroke's data for it to grow into: an eighth of its size (a stroke
// moved or turned keeps about its size; recoloured, exactly). Freshly laid out strokes get none.
std::uint32_t vertexRoomFor(std::uint32_t count) { return count / 8; }
std::uint32_t indexRoomFor(std::uint32_t count) { return count / 8 / 3 * 3; }

// Room (elements that draw nothing) worth laying the arrays out afresh for: a quarter of the
// data, and at least this much (a small drawing is never worth it).
constexpr std::size_t kMinLoose = 3 * 65536;
// Dirty ranges handed to the backend at most (each is one buffer upload).
constexpr std::size_t kMaxDirtyRanges = 32;

// Sorted, merged, within `size`, at most kMaxDirtyRanges (the narrowest gaps closed first).
void normalise(std::vector<MeshRange>& r, std::size_t size) {
  for (MeshRange& x : r) x.count = x.first < size ? std::min(x.count, size - x.first) : 0;
  std::erase_if(r, [](const MeshRange& x) { return x.count == 0; });
  std::sort(r.begin(), r.end(), [](const MeshRange& a, const MeshRange& b) { return a.first < b.first; });
  std::size_t out = 0;
  for (std::size_t k = 0; k < r.size(); ++k) {
    if (out > 0 && r[k].first <= r[out - 1].end()) {
      r[out - 1].count = std::max(r[out - 1].end(), r[k].end()) - r[out - 1].first;
      continue;
    }
    r[out++] = r[k];
  }
  r.resize(out);
  if (r.size() <= kMaxDirtyRanges) return;
  // Keep the widest gaps as breaks between uploads.
  std::vector<std::size_t> order(r.size() - 1);
  std::iota(order.begin(), order.end(), 0);
  auto gap = [&](std::size_t k) { return r[k + 1].first - r[k].end(); };
  std::nth_element(order.begin(), order.begin() + (kMaxDirtyRanges - 1), order.end(),
                   [&](std::size_t a, std::size_t b) { return gap(a) > gap(b); });
  std::vector<bool> breakAfter(r.size(), false);
  for (std::size_t k = 0; k + 1 < kMaxDirtyRanges; ++k) breakAfter[order[k]] = true;
  std::vector<MeshRange> merged;
  for (std::size_t k = 0; k < r.size(); ++k) {
    if (!merged.empty() && !breakAfter[k - 1]) merged.back().count = r[k].end() - merged.back().first;
    else merged.push_back(r[k]);
  }
  r = std::move(merged);
}

}  // namespace

void MeshLayout::clear(Mesh& mesh) {
  slots_.clear();
  vertices_.reset(0);
  indexEnd_ = 0;
  runs_.clear();
  dirtyV_.clear();
  dirtyI_.clear();
  allDirty_ = true;
  mesh.clear();
}

void MeshLayout::appendWritten(std::uint64_t key, bool closed, std::size_t verticesBefore, std::size_t indicesBefore,
                               const Mesh& mesh) {
  MeshSlot s;
  s.key = key;
  s.closed = closed;
  s.vFirst = std::uint32_t(verticesBefore);
  s.vCount = s.vCap = std::uint32_t(mesh.vertices.size() - verticesBefore);
  s.iCount = s.iCap = std::uint32_t(mesh.indices.size() - indicesBefore);
  s.iFirst = s.iCap ? std::uint32_t(indicesBefore) : 0;
  slots_.push_back(s);
  vertices_.reset(std::uint32_t(mesh.vertices.size()));
  indexEnd_ = mesh.indices.size();
  allDirty_ = true;
}

void MeshLayout::dirtyVertices(std::size_t first, std::size_t count) {
  if (count && !allDirty_) dirtyV_.push_back({first, count});
}

void MeshLayout::dirtyIndices(std::size_t first, std::size_t count) {
  if (count && !allDirty_) dirtyI_.push_back({first, count});
}

std::vector<MeshSlot> MeshLayout::take(std::size_t from, std::size_t to, std::vector<std::uint32_t>& indices,
                                       Mesh& mesh) {
  std::vector<MeshSlot> taken = giveUp(from, to, indices, mesh);
  slots_.erase(slots_.begin() + std::ptrdiff_t(from), slots_.begin() + std::ptrdiff_t(to));
  return taken;
}

std::vector<MeshSlot> MeshLayout::unplace(std::size_t from, std::size_t to, std::vector<std::uint32_t>& indices,
                                          Mesh& mesh) {
  std::vector<MeshSlot> taken = giveUp(from, to, indices, mesh);
  MeshSlot empty;
  empty.placed = false;
  std::fill(slots_.begin() + std::ptrdiff_t(from), slots_.begin() + std::ptrdiff_t(to), empty);
  return taken;
}

std::vector<MeshSlot> MeshLayout::giveUp(std::size_t from, std::size_t to, std::vector<std::uint32_t>& indices,
                                         Mesh& mesh) {
  std::vector<MeshSlot> taken(slots_.begin() + std::ptrdiff_t(from), slots_.begin() + std::ptrdiff_t(to));
  // The nearest slot before them with triangles takes their index ranges as room where they
  // follow it, so the stretch stays one run.
  std::size_t q = from;
  while (q > 0 && slots_[q - 1].iCap == 0) --q;
  MeshSlot* before = q > 0 ? &slots_[q - 1] : nullptr;
  for (MeshSlot& s : taken) {
    const std::uint32_t first = s.iFirst, count = s.iCount, cap = s.iCap;
    s.iFirst = std::uint32_t(indices.size());
    if (!s.placed || cap == 0) continue;
    for (std::uint32_t k = 0; k < count; ++k) indices.push_back(mesh.indices[first + k] - s.vFirst);
    // Degenerate from now on, so every index of the array is a live triangle or draws nothing.
    std::fill_n(mesh.indices.begin() + first, count, 0u);
    dirtyIndices(first, count);
    if (before && before->iFirst + before->iCap == first) before->iCap += cap;
    // Otherwise a gap no slot covers: never drawn, gone when the array is laid out afresh.
  }
  return taken;
}

void MeshLayout::insertUnplaced(std::size_t at, std::size_t count) {
  MeshSlot s;
  s.placed = false;
  slots_.insert(slots_.begin() + std::ptrdiff_t(at), count, s);
}

std::uint32_t MeshLayout::placeIndices(std::size_t at, std::uint32_t count, Mesh& mesh) {
  MeshSlot& s = slots_[at];
  s.iCount = count;
  if (count == 0) {
    s.iFirst = s.iCap = 0;
    return 0;
  }
  const std::uint32_t want = count + indexRoomFor(count);
  std::size_t q = at;
  while (q > 0 && slots_[q - 1].iCap == 0) --q;
  if (q > 0) {
    MeshSlot& p = slots_[q - 1];
    const std::uint32_t room = p.iCap - p.iCount, end = p.iFirst + p.iCap;
    if (room >= count) {
      // In the room of the slot before: it keeps some, this one takes the rest, so whatever
      // followed that slot still follows this one.
      const std::uint32_t keep = std::min(indexRoomFor(p.iCount), room - count);
      s.iFirst = p.iFirst + p.iCount + keep;
      s.iCap = end - s.iFirst;
      p.iCap -= s.iCap;
      dirtyIndices(s.iFirst, count);  // the room is degenerate already
      return s.iFirst;
    }
    if (end == indexEnd_) {
      // The slot before ends the array: this one follows it and the array grows.
      s.iFirst = p.iFirst + p.iCount;
      p.iCap = p.iCount;
      s.iCap = want;
      indexEnd_ = s.iFirst + want;
      mesh.indices.resize(indexEnd_);
      dirtyIndices(s.iFirst, want);
      return s.iFirst;
    }
  }
  // At the end of the array: a run of its own unless it is the first.
  s.iFirst = std::uint32_t(indexEnd_);
  s.iCap = want;
  indexEnd_ += want;
  mesh.indices.resize(indexEnd_);
  dirtyIndices(s.iFirst, want);
  return s.iFirst;
}

void MeshLayout::writeIndices(const MeshSlot& s, std::span<const std::uint32_t> indices, Mesh& mesh) {
  std::uint32_t* out = mesh.indices.data() + s.iFirst;
  for (std::size_t k = 0; k < indices.size(); ++k) out[k] = indices[k] + s.vFirst;
}

void MeshLayout::place(std::size_t at, std::uint64_t key, bool closed, std::span<const InkVertex> vertices,
                       std::span<const std::uint32_t> indices, Mesh& mesh) {
  MeshSlot& s = slots_[at];
  s.key = key;
  s.closed = closed;
  s.placed = true;
  s.vCount = std::uint32_t(vertices.size());
  s.vCap = s.vCount + vertexRoomFor(s.vCount);
  s.vFirst = s.vCap ? vertices_.allocate(s.vCap) : 0;
  if (mesh.vertices.size() < vertices_.end()) mesh.vertices.resize(vertices_.end());
  if (!vertices.empty()) std::memcpy(mesh.vertices.data() + s.vFirst, vertices.data(), vertices.size_bytes());
  dirtyVertices(s.vFirst, s.vCount);
  placeIndices(at, std::uint32_t(indices.size()), mesh);
  writeIndices(s, indices, mesh);
}

void MeshLayout::placeOn(std::size_t at, const MeshSlot& was, std::span<const std::uint32_t> indices, Mesh& mesh) {
  MeshSlot& s = slots_[at];
  s.key = was.key;
  s.closed = was.closed;
  s.placed = true;
  s.vFirst = was.vFirst;
  s.vCount = was.vCount;
  s.vCap = was.vCap;
  placeIndices(at, std::uint32_t(indices.size()), mesh);
  writeIndices(s, indices, mesh);
}

void MeshLayout::releaseVertices(const MeshSlot& was) {
  if (was.placed && was.vCap) vertices_.release(was.vFirst, was.vCap);
}

void MeshLayout::measureRuns() {
  runs_.clear();
  const MeshSlot* prev = nullptr;
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    const MeshSlot& s = slots_[i];
    if (s.iCap == 0) continue;
    if (prev && prev->iFirst + prev->iCap == s.iFirst) runs_.back().last = std::uint32_t(i);
    else runs_.push_back({std::uint32_t(i), std::uint32_t(i)});
    prev = &s;
  }
}

void MeshLayout::compact(Mesh& mesh, bool vertices) {
  std::vector<std::uint32_t> indices;
  std::vector<InkVertex> moved;
  indices.reserve(indexEnd_);
  if (vertices) moved.reserve(mesh.vertices.size());
  for (MeshSlot& s : slots_) {
    std::int64_t shift = 0;
    if (vertices) {
      const std::size_t at = moved.size();
      moved.insert(moved.end(), mesh.vertices.begin() + s.vFirst, mesh.vertices.begin() + s.vFirst + s.vCount);
      s.vCap = s.vCount + vertexRoomFor(s.vCount);
      moved.resize(at + s.vCap);
      shift = std::int64_t(at) - std::int64_t(s.vFirst);
      s.vFirst = std::uint32_t(at);
    }
    if (s.iCount == 0) {
      s.iFirst = s.iCap = 0;
      continue;
    }
    const std::size_t at = indices.size();
    for (std::uint32_t k = 0; k < s.iCount; ++k)
      indices.push_back(std::uint32_t(std::int64_t(mesh.indices[s.iFirst + k]) + shift));
    s.iFirst = std::uint32_t(at);
    s.iCap = s.iCount + indexRoomFor(s.iCount);
    indices.resize(at + s.iCap);
  }
  mesh.indices.swap(indices);
  indexEnd_ = mesh.indices.size();
  if (vertices) {
    mesh.vertices.swap(moved);
    vertices_.reset(std::uint32_t(mesh.vertices.size()));
  }
  allDirty_ = true;
  measureRuns();
}

void MeshLayout::finish(Mesh& mesh) {
  measureRuns();
  std::size_t liveIndices = 0, liveVertices = 0, vertexRoom = 0, last = slots_.size();
  std::size_t lastEnd = 0;
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    const MeshSlot& s = slots_[i];
    liveVertices += s.vCount;
    vertexRoom += s.vCap - s.vCount;
    liveIndices += s.iCount;
    if (s.iCap && s.iFirst + s.iCap > lastEnd) {
      lastEnd = s.iFirst + s.iCap;
      last = i;
    }
  }
  // The slot ending the array needs no room (it grows with the array): undoing a pen-up gives
  // the array its old size back. (A slot with room has triangles: room is only ever taken by or
  // given to such a slot.)
  if (last < slots_.size()) {
    MeshSlot& l = slots_[last];
    l.iCap = l.iCount;
    lastEnd = l.iFirst + l.iCap;
  }
  indexEnd_ = lastEnd;
  mesh.indices.resize(indexEnd_);
  mesh.vertices.resize(vertices_.end());
  const std::size_t looseIndices = indexEnd_ - liveIndices;
  const std::size_t looseVertices = vertices_.freeCount() + vertexRoom;
  const bool tooManyVertices = looseVertices > liveVertices / 4 + kMinLoose;
  if (runs_.size() > kMaxRuns || looseIndices > liveIndices / 4 + kMinLoose || tooManyVertices)
    compact(mesh, tooManyVertices);
  ++mesh.generation;
  if (allDirty_) {
    mesh.dirtyVertices.assign(1, {0, mesh.vertices.size()});
    mesh.dirtyIndices.assign(1, {0, mesh.indices.size()});
  } else {
    normalise(dirtyV_, mesh.vertices.size());
    normalise(dirtyI_, mesh.indices.size());
    mesh.dirtyVertices = std::move(dirtyV_);
    mesh.dirtyIndices = std::move(dirtyI_);
  }
  dirtyV_.clear();
  dirtyI_.clear();
  allDirty_ = false;
}

void MeshLayout::appendRuns(std::size_t from, std::size_t to, std::vector<DrawCommand>& out) const {
  if (from >= to) return;
  auto r = std::lower_bound(runs_.begin(), runs_.end(), from, [](const Run& run, std::size_t f) { return run.last < f; });
  for (; r != runs_.end() && r->first < to; ++r) {
    std::size_t a = std::max<std::size_t>(r->first, from), b = std::min<std::size_t>(r->last, to - 1);
    while (a < b && slots_[a].iCap == 0) ++a;
    while (b > a && slots_[b].iCap == 0) --b;
    if (slots_[a].iCap == 0) continue;
    const std::uint32_t first = slots_[a].iFirst, end = slots_[b].iFirst + slots_[b].iCap;
    out.push_back({MeshId::Document, first, end - first});
  }
}

}  // namespace ink
