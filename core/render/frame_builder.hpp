#pragma once
// Builds a RenderFrame from a drawing view (what the paper shows), the live stroke and the
// overlay, re-tessellating only what changed: committed strokes are cached per stroke
// (document_mesh.hpp); the live stroke is rebuilt whenever it changes. Paint and air brush
// strokes become dab instances (cached per stroke, brush_dabs.hpp) and brush commands between
// the runs of the document mesh, so strokes cover each other in drawing order whatever brush
// painted them.
#include <memory>

#include "core/render/brush_dabs.hpp"
#include "core/render/document_mesh.hpp"
#include "core/render/drawing_view.hpp"
#include "core/render/overlay.hpp"
#include "core/render/render_data.hpp"

namespace ink {

class FrameBuilder {
 public:
  FrameBuilder();
  ~FrameBuilder();
  /// The frame of `drawing` (looked at again only when its revision moved), `live` (may be
  /// null) and `overlay`, seen through `view`.
  const RenderFrame& build(const DrawingView& drawing, const Stroke* live, const Overlay& overlay,
                           const View& view);
  const RenderFrame& frame() const;
  /// What the last document update re-tessellated, copied and kept.
  const DocumentRebuild& lastDocumentRebuild() const;
  /// Which brush strokes' dabs the last document update generated and which it reused.
  const DabRebuild& lastDabRebuild() const;

  /// Brush rendering quality (clamped to its ranges), carried in every frame.
  void setQuality(RenderQuality quality);

 private:
  struct Cache;
  std::unique_ptr<Cache> c_;
};

}  // namespace ink
