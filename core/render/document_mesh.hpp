#pragma once
// The committed strokes' render data, kept in one mesh in drawing order and updated in place:
// after an edit only the strokes between the unchanged head and the unchanged tail of the
// drawing order are looked at again, and only those whose content changed are tessellated.
#include <cstdint>
#include <vector>

#include <span>

#include "core/stroke/stroke.hpp"
#include "core/geom/box.hpp"
#include "core/render/render_data.hpp"
#include "core/render/stroke_key.hpp"
#include "core/render/stroke_mesh.hpp"

namespace ink {

/// What the last update did, stroke by stroke (for tests and benchmarks).
struct DocumentRebuild {
  std::size_t tessellated = 0;  // strokes tessellated anew
  std::size_t copied = 0;       // strokes whose old render data was copied (moved in drawing order)
  std::size_t kept = 0;         // strokes left where they were, or only shifted with the tail
};

class DocumentMesh {
 public:
  /// Brings `mesh` up to date with `strokes` (drawing order; a null entry draws nothing)
  /// tessellated at `scale`; `retessellateAll` after a change of scale. Returns whether the mesh
  /// changed (its generation and dirty offsets are then set).
  bool update(std::span<const Stroke* const> strokes, const TessellationScale& scale, bool retessellateAll,
              Mesh& mesh);
  const DocumentRebuild& lastRebuild() const { return stats_; }
  /// One past the last index of stroke `i`'s render data in the mesh (after the last update):
  /// where a run of the mesh must stop to draw a brush stroke over stroke i and what precedes it.
  std::uint32_t indexEndOf(std::size_t i) const { return entries_[i].iFirst + entries_[i].iCount; }

 private:
  // Where each stroke's render data sits in the mesh, in drawing order.
  struct Entry {
    std::uint64_t key;
    std::uint32_t vFirst, vCount, iFirst, iCount;
  };
  void computeKeys(std::span<const Stroke* const> strokes, double toleranceScene);
  void holesOf(std::size_t stroke, std::vector<const Stroke*>& out) const;

  std::vector<Entry> entries_;
  std::vector<std::uint64_t> keys_;
  // Holes of fills: (fill's index, hole) pairs sorted by fill.
  std::vector<std::pair<std::uint32_t, const Stroke*>> holes_;
  DocumentRebuild stats_;
  // Reused between updates.
  std::vector<std::uint32_t> closed_;
  std::vector<std::pair<Box, Box>> closedBounds_;  // hull of the control points, box of the anchors
  std::vector<Vec2> ring_;
  std::vector<FlatPoint> flat_;
  std::vector<const Stroke*> strokeHoles_;
  std::vector<InkVertex> midVertices_;
  std::vector<std::uint32_t> midIndices_;
};

}  // namespace ink
