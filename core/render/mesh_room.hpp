#pragma once
// Writes one stroke's vertices and triangles at the end of a MeshWriter's arrays, with one
// capacity check per cross-section, arc or trapezoid (`ensure`).
//
// In wasm the writes go straight into room made at the end of the arrays: there every vector
// append was an out-of-line call, and every triangle's `insert` copied its 12 or 24 bytes
// through libc's memcpy loop (docs/performance.md, "Tessellation"). The arrays hold the room
// (zeroed) until close() trims them to what was written. Natively g++ inlines the vector
// appends already and the zeroing cost more than it saved, so there `ensure` makes room once
// (as MeshWriter::makeRoom) and the writes are MeshWriter's. Either way the same vertices and
// indices come out, and the arrays are exact again once the room is closed.
//
// A room opened `over` the arrays writes from their start: what they held (an earlier stroke's
// mesh of the same arrays, as the live stroke's each frame) is room, overwritten, and only what
// the new mesh needs beyond it is zeroed (the zeroing of the room was wasm's memset per frame).
// The native room empties them and appends, as before.
#include <algorithm>
#include <cstdint>

#include "core/render/mesh_writer.hpp"

#if defined(__GNUC__)
#define INK_ALWAYS_INLINE [[gnu::always_inline]] inline
#else
#define INK_ALWAYS_INLINE inline
#endif

namespace ink {

/// Writes into room made at the end of the arrays (wasm's MeshRoom).
class DirectMeshRoom {
 public:
  explicit DirectMeshRoom(MeshWriter& out, bool over = false)
      : out_(out), vertices0_(over ? 0 : out.vertices.size()), indices0_(over ? 0 : out.indices.size()) {
    point(vertices0_, indices0_);
  }
  DirectMeshRoom(const DirectMeshRoom&) = delete;
  DirectMeshRoom& operator=(const DirectMeshRoom&) = delete;
  ~DirectMeshRoom() { close(); }

  /// Room for `v` more vertices and `i` more indices (the first call: for the whole stroke).
  INK_ALWAYS_INLINE void ensure(std::size_t v, std::size_t i) {
    if (std::size_t(vEnd_ - vAt_) < v || std::size_t(iEnd_ - iAt_) < i) grow(v, i);
  }
  INK_ALWAYS_INLINE void reserve(std::size_t v, std::size_t i) { ensure(v, i); }
  /// A vertex without an edge of its own (fills): fully covered.
  INK_ALWAYS_INLINE std::uint32_t vertex(Vec2 at, std::uint32_t rgba) {
    *vAt_ = {float(at.x), float(at.y), 0.0f, 0.0f, kNoEdge, 0.0f, rgba};
    return out_.base + std::uint32_t(vAt_++ - vData_);
  }
  /// A stroke vertex, as MeshWriter::edgeVertex.
  INK_ALWAYS_INLINE std::uint32_t edgeVertex(Vec2 at, Vec2 extrudeDevicePx, std::uint32_t rgba, float halfWidth,
                                             float side) {
    *vAt_ = {float(at.x), float(at.y), float(extrudeDevicePx.x), float(extrudeDevicePx.y), halfWidth, side, rgba};
    return out_.base + std::uint32_t(vAt_++ - vData_);
  }
  /// A copy of vertex `v` (an index as returned above) with its side changed.
  INK_ALWAYS_INLINE std::uint32_t copyOnSide(std::uint32_t v, float side) {
    InkVertex copy = vData_[v - out_.base];
    copy.side = side;
    *vAt_ = copy;
    return out_.base + std::uint32_t(vAt_++ - vData_);
  }
  INK_ALWAYS_INLINE float sideOf(std::uint32_t v) const { return vData_[v - out_.base].side; }
  INK_ALWAYS_INLINE void triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    iAt_[0] = a, iAt_[1] = b, iAt_[2] = c;
    iAt_ += 3;
  }
  /// Quad a-b-c-d in order around its boundary.
  INK_ALWAYS_INLINE void quad(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
    iAt_[0] = a, iAt_[1] = b, iAt_[2] = c, iAt_[3] = a, iAt_[4] = c, iAt_[5] = d;
    iAt_ += 6;
  }
  /// Trims the arrays to what was written (again on destruction; nothing is written after).
  void close() {
    if (!open_) return;
    out_.vertices.resize(std::size_t(vAt_ - vData_));
    out_.indices.resize(std::size_t(iAt_ - iData_));
    open_ = false;
  }

 private:
  // Grows the room by at least what is asked and a quarter of what was written since opening;
  // the arrays' capacity grows by half again.
  [[gnu::noinline]] void grow(std::size_t v, std::size_t i) {
    const std::size_t vUsed = std::size_t(vAt_ - vData_), iUsed = std::size_t(iAt_ - iData_);
    if (std::size_t(vEnd_ - vAt_) < v) {
      const std::size_t size = vUsed + std::max(v, (vUsed - vertices0_) / 4 + 16);
      MeshWriter::grow(out_.vertices, size - out_.vertices.size());
      out_.vertices.resize(size);
    }
    if (std::size_t(iEnd_ - iAt_) < i) {
      const std::size_t size = iUsed + std::max(i, (iUsed - indices0_) / 4 + 48);
      MeshWriter::grow(out_.indices, size - out_.indices.size());
      out_.indices.resize(size);
    }
    point(vUsed, iUsed);
  }
  void point(std::size_t vUsed, std::size_t iUsed) {
    vData_ = out_.vertices.data();
    vAt_ = vData_ + vUsed;
    vEnd_ = vData_ + out_.vertices.size();
    iData_ = out_.indices.data();
    iAt_ = iData_ + iUsed;
    iEnd_ = iData_ + out_.indices.size();
  }

  MeshWriter& out_;
  bool open_ = true;
  std::size_t vertices0_, indices0_;
  InkVertex *vData_ = nullptr, *vAt_ = nullptr, *vEnd_ = nullptr;
  std::uint32_t *iData_ = nullptr, *iAt_ = nullptr, *iEnd_ = nullptr;
};

/// Writes through MeshWriter's appends (the native MeshRoom).
class AppendingMeshRoom {
 public:
  // A copy of the writer (its two array references): one indirection fewer per write.
  explicit AppendingMeshRoom(MeshWriter& out, bool over = false) : out_(out) {
    if (!over) return;
    out.vertices.clear();
    out.indices.clear();
  }
  AppendingMeshRoom(const AppendingMeshRoom&) = delete;
  AppendingMeshRoom& operator=(const AppendingMeshRoom&) = delete;

  void ensure(std::size_t, std::size_t) {}
  void reserve(std::size_t v, std::size_t i) { out_.makeRoom(v, i); }
  std::uint32_t vertex(Vec2 at, std::uint32_t rgba) { return out_.vertex(at, {0, 0}, rgba); }
  std::uint32_t edgeVertex(Vec2 at, Vec2 extrudeDevicePx, std::uint32_t rgba, float halfWidth, float side) {
    return out_.edgeVertex(at, extrudeDevicePx, rgba, halfWidth, side);
  }
  std::uint32_t copyOnSide(std::uint32_t v, float side) {
    InkVertex copy = out_.vertices[v - out_.base];
    copy.side = side;
    out_.vertices.push_back(copy);
    return out_.base + std::uint32_t(out_.vertices.size() - 1);
  }
  float sideOf(std::uint32_t v) const { return out_.vertices[v - out_.base].side; }
  void triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) { out_.triangle(a, b, c); }
  void quad(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) { out_.quad(a, b, c, d); }
  void close() {}

 private:
  MeshWriter out_;
};

// Both are compiled everywhere, so the native tests hold the wasm one to the same output.
#if defined(__wasm__)
using MeshRoom = DirectMeshRoom;
#else
using MeshRoom = AppendingMeshRoom;
#endif

}  // namespace ink
