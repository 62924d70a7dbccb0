#pragma once
// The committed strokes' render data, one mesh in drawing order, kept up to date stroke by
// stroke: each stroke's data has a place of its own (mesh_layout.hpp), so an edit rewrites the
// strokes it changed and leaves the others where they are. When the drawing says how its
// strokes changed (DrawingChanges) only those strokes are looked at; otherwise every stroke is
// keyed again (stroke_key.hpp) and those whose key is new are tessellated.
#include <cstdint>
#include <optional>
#include <span>
#include <unordered_map>
#include <vector>

#include "core/render/document_keys.hpp"
#include "core/render/mesh_layout.hpp"
#include "core/render/render_data.hpp"
#include "core/render/stroke_render.hpp"
#include "core/stroke/drawing_step.hpp"
#include "core/stroke/stroke.hpp"

namespace ink {

/// What the last update did, stroke by stroke (for tests and benchmarks).
struct DocumentRebuild {
  std::size_t tessellated = 0;  // strokes tessellated anew
  std::size_t copied = 0;       // strokes whose old render data was reused (moved in drawing order)
  std::size_t kept = 0;         // strokes left where they were
  std::size_t keyed = 0;        // strokes whose content key was computed (read whole)
};

class DocumentMesh {
 public:
  /// Brings `mesh` up to date with `strokes` (drawing order; a null entry draws nothing)
  /// tessellated at `scale`; `retessellateAll` after a change of scale. `steps`, when given, took
  /// the strokes of the last update to these (DrawingChanges::since): only the strokes they put
  /// in are looked at. Returns whether the mesh changed (its generation and dirty ranges are
  /// then set).
  bool update(std::span<const Stroke* const> strokes, const TessellationScale& scale, bool retessellateAll,
              std::optional<std::span<const DrawingStep>> steps, Mesh& mesh);
  const DocumentRebuild& lastRebuild() const { return stats_; }
  /// Appends the draw commands of strokes [from, to) (drawing order; after the last update).
  void appendRuns(std::size_t from, std::size_t to, std::vector<DrawCommand>& out) const {
    layout_.appendRuns(from, to, out);
  }
  /// Draw calls the whole document takes (without brush strokes between its runs).
  std::size_t runCount() const { return layout_.runCount(); }

 private:
  void rebuild(std::span<const Stroke* const> strokes, const TessellationScale& scale, Mesh& mesh);
  bool follow(std::span<const DrawingStep> steps, std::size_t strokeCount, Mesh& mesh);
  bool realign(std::span<const Stroke* const> strokes, const TessellationScale& scale, Mesh& mesh);
  void relayout(std::span<const Stroke* const> strokes, const TessellationScale& scale, Mesh& mesh);
  void setAside(std::vector<MeshSlot> slots);
  void placePending(std::span<const Stroke* const> strokes, const TessellationScale& scale, bool keyed, Mesh& mesh);

  MeshLayout layout_;
  DocumentKeys keys_;
  DocumentRebuild stats_;
  // One update's work, reused between updates: the places of strokes to (re)place, ascending;
  // the slots taken out, whose data a stroke with the same key may take over.
  std::vector<std::uint32_t> pending_;
  std::vector<MeshSlot> pool_;
  std::vector<std::uint32_t> poolIndices_;
  std::unordered_multimap<std::uint64_t, std::size_t> poolByKey_;
  std::vector<bool> poolUsed_;
  std::vector<std::uint64_t> pendingKeys_;
  std::vector<InkVertex> vertices_;
  std::vector<std::uint32_t> indices_;
  StrokeScratch flat_;
  std::vector<const Stroke*> holes_;
  // relayout's: old slots by key, the old slot each stroke takes over, and the data of those
  // slots put aside (indices counted from each slot's first vertex).
  struct Aside {
    std::uint32_t vFirst, vCount, iFirst, iCount;
  };
  std::unordered_map<std::uint64_t, std::size_t> byKey_;
  std::vector<std::uint32_t> takesOver_;
  std::vector<Aside> aside_;
  std::vector<bool> keptInPlace_;
};

}  // namespace ink
