#pragma once
// The brush strokes of a frame: their dabs (one DabBuffer), their BrushDraws, and the command
// list that interleaves them with runs of the document mesh in drawing order, so a paint stroke
// covers the solid strokes under it and is covered by those drawn after it.
#include <cstdint>
#include <vector>

#include <span>

#include "core/stroke/stroke.hpp"
#include "core/render/brush_dabs.hpp"
#include "core/render/brush_tips.hpp"
#include "core/render/document_mesh.hpp"
#include "core/render/render_data.hpp"

namespace ink {

class BrushFrame {
 public:
  /// After the drawing changed: the dabs of its brush strokes (cached per stroke; null entries
  /// draw nothing) and their BrushDraws, in drawing order, at the front of f.dabs and f.brushes.
  void updateDocument(std::span<const Stroke* const> strokes, const TipImages& tips, RenderFrame& f);
  /// The live stroke's dabs and BrushDraw after the document's (none for null or a solid stroke).
  void updateLive(const Stroke* live, const TipImages& tips, RenderFrame& f);
  /// Bumps f.dabs' generation if the updates since the last finish changed any dab.
  void finish(RenderFrame& f);
  /// f.commands: runs of the document mesh (of its `strokeCount` strokes) with its brush strokes
  /// between them, then the live stroke's mesh and brush, then the overlay. Draw calls: at most 2
  /// per brush stroke plus one per mesh run, and the runs are at most the brush strokes + the
  /// mesh's own runs (+ live + overlay).
  void writeCommands(const DocumentMesh& mesh, std::size_t strokeCount, RenderFrame& f) const;
  const DabRebuild& lastRebuild() const { return cache_.lastRebuild(); }

 private:
  void appendBrush(const Stroke& s, const std::vector<Dab>& dabs, const TipImages& tips, RenderFrame& f) const;

  BrushDabCache cache_;
  std::vector<std::uint32_t> strokeOf_;  // document stroke index of each document brush stroke
  std::vector<std::uint64_t> keys_;      // dab key of each document brush stroke
  std::size_t documentDabs_ = 0, documentBrushes_ = 0;
  std::uint64_t liveKey_ = 0;
  bool haveLive_ = false;
  bool dirty_ = false;
  std::size_t dirtyFrom_ = 0;
};

}  // namespace ink
