#pragma once
// Builds a RenderFrame from the document, the live stroke and the overlay, re-tessellating
// only what changed: committed strokes are cached per stroke (document_mesh.hpp); the live
// stroke is rebuilt whenever it changes. Paint and air brush strokes become dab instances
// (cached per stroke, brush_dabs.hpp) and brush commands between the runs of the document mesh,
// so strokes cover each other in drawing order whatever brush painted them.
#include <memory>

#include "core/doc/document.hpp"
#include "core/render/brush_dabs.hpp"
#include "core/render/document_mesh.hpp"
#include "core/render/overlay.hpp"
#include "core/render/render_data.hpp"

namespace ink {

class FrameBuilder {
 public:
  FrameBuilder();
  ~FrameBuilder();
  /// `documentRevision` changes whenever doc.strokes changes; `live` may be null.
  const RenderFrame& build(const Document& doc, std::uint64_t documentRevision, const Stroke* live,
                           const Overlay& overlay, const View& view);
  const RenderFrame& frame() const;
  /// What the last document update re-tessellated, copied and kept.
  const DocumentRebuild& lastDocumentRebuild() const;
  /// Which brush strokes' dabs the last document update generated and which it reused.
  const DabRebuild& lastDabRebuild() const;

  /// Where the brush tips come from: `tips` (kept by the caller, e.g. the project's when the
  /// paper shows a copy of one of its drawings), looked at again when `revision` changes; null =
  /// the tips of the document given to build().
  void useTips(const std::vector<BrushTip>* tips, std::uint64_t revision);
  /// Brush rendering quality (clamped to its ranges), carried in every frame.
  void setQuality(RenderQuality quality);

 private:
  struct Cache;
  std::unique_ptr<Cache> c_;
};

}  // namespace ink
