#pragma once
// Where each stroke's render data sits in the document mesh, so that an edit of one stroke
// rewrites that stroke's data and nothing else moves.
//
// Slots are kept in drawing order. A slot's vertices are a range of their own anywhere in the
// vertex array (RangeAllocator). Its triangles are a range of the index array with room after
// them, filled with degenerate triangles (indices 0, 0, 0: they cover nothing); the index ranges
// lie in the array in drawing order, so one draw call over a stretch of slots draws them in the
// document's order. A slot taken out gives its index range to the slot before it as room; a
// slot put in takes the room of the slot before it, or goes to the end of the array when that
// is too small, which starts a new run (one more draw call). Runs and room are bounded: past
// kMaxRuns runs, or too much room, the index array is laid out afresh in drawing order (and
// the vertices too when too many are free): rarely, and then everything is uploaded once.
#include <cstdint>
#include <span>
#include <vector>

#include "core/render/range_allocator.hpp"
#include "core/render/render_data.hpp"

namespace ink {

/// One stroke's place in the mesh, and what its owner keeps with it.
struct MeshSlot {
  std::uint64_t key = 0;  // content key of what it holds
  std::uint32_t vFirst = 0, vCount = 0, vCap = 0;  // vertices [vFirst, vFirst + vCount) of vCap reserved
  std::uint32_t iFirst = 0, iCount = 0, iCap = 0;  // triangles [iFirst, iFirst + iCount), degenerate to iCap
  bool closed = false;    // what it holds is a closed stroke (it may cut holes, or be filled)
  bool placed = true;     // false: put in, its data not written yet
};

class MeshLayout {
 public:
  /// Runs of the index array (draw calls) allowed before it is laid out afresh: with the live
  /// stroke and the overlay a frame of solid strokes stays within 8 draw calls.
  static constexpr std::size_t kMaxRuns = 6;

  std::size_t size() const { return slots_.size(); }
  const MeshSlot& operator[](std::size_t i) const { return slots_[i]; }
  std::size_t runCount() const { return runs_.size(); }

  /// Forgets every slot and empties the mesh (then appendWritten lays everything out anew).
  void clear(Mesh& mesh);
  /// A slot at the end of the order for what was just appended to the mesh's arrays, from
  /// `verticesBefore` and `indicesBefore` on (indices already counted from the mesh's start),
  /// with no room: a fresh layout is exactly the strokes' data, one after the other.
  void appendWritten(std::uint64_t key, bool closed, std::size_t verticesBefore, std::size_t indicesBefore,
                     const Mesh& mesh);

  /// Takes the slots [from, to) out of the order and returns them (their vertices stay theirs
  /// until releaseVertices; their triangles are copied to `indices` counted from their first
  /// vertex, each slot's iFirst then saying where in `indices` its own begin).
  std::vector<MeshSlot> take(std::size_t from, std::size_t to, std::vector<std::uint32_t>& indices, Mesh& mesh);
  /// The same, leaving unplaced slots in their places.
  std::vector<MeshSlot> unplace(std::size_t from, std::size_t to, std::vector<std::uint32_t>& indices, Mesh& mesh);
  /// Puts `count` unplaced slots in at `at`.
  void insertUnplaced(std::size_t at, std::size_t count);
  /// Places the unplaced slot `at` holding `vertices` and `indices` (counted from its first
  /// vertex). Slots must be placed in drawing order (those before `at` are placed).
  void place(std::size_t at, std::uint64_t key, bool closed, std::span<const InkVertex> vertices,
             std::span<const std::uint32_t> indices, Mesh& mesh);
  /// Places the unplaced slot `at` on the vertices of a slot taken out (`was`), which it keeps.
  void placeOn(std::size_t at, const MeshSlot& was, std::span<const std::uint32_t> indices, Mesh& mesh);
  /// Gives back the vertices of a slot taken out and not placed again.
  void releaseVertices(const MeshSlot& was);
  /// Ends an update: trims the arrays, lays them out afresh if the layout has grown too loose,
  /// and sets the mesh's generation and dirty ranges.
  void finish(Mesh& mesh);

  /// Draw commands of the document mesh for slots [from, to), in drawing order, appended to `out`.
  void appendRuns(std::size_t from, std::size_t to, std::vector<DrawCommand>& out) const;

 private:
  std::vector<MeshSlot> giveUp(std::size_t from, std::size_t to, std::vector<std::uint32_t>& indices, Mesh& mesh);
  std::uint32_t placeIndices(std::size_t at, std::uint32_t count, Mesh& mesh);
  void writeIndices(const MeshSlot& s, std::span<const std::uint32_t> indices, Mesh& mesh);
  void dirtyVertices(std::size_t first, std::size_t count);
  void dirtyIndices(std::size_t first, std::size_t count);
  void measureRuns();
  void compact(Mesh& mesh, bool vertices);

  std::vector<MeshSlot> slots_;
  RangeAllocator vertices_;
  std::size_t indexEnd_ = 0;  // the index array's size
  struct Run {
    std::uint32_t first, last;  // slots, the first and the last with triangles
  };
  std::vector<Run> runs_;
  std::vector<MeshRange> dirtyV_, dirtyI_;
  bool allDirty_ = false;
};

}  // namespace ink
