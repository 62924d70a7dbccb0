#pragma once
// Builds a RenderFrame from the document, the live stroke and the overlay, re-tessellating
// only what changed: committed strokes are cached per stroke (document_mesh.hpp); the live
// stroke is rebuilt whenever it changes.
#include <memory>

#include "core/doc/document.hpp"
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

 private:
  struct Cache;
  std::unique_ptr<Cache> c_;
};

}  // namespace ink
