#include "core/render/stroke_rewrite.hpp"

#include "core/render/brush_dabs.hpp"

namespace ink {

void rewriteStroke(const Stroke& s, const std::vector<const Stroke*>& holes, const TessellationScale& scale,
                   std::vector<InkVertex>& vertices, std::vector<std::uint32_t>& indices, StrokeScratch& scratch) {
  MeshWriter out{vertices, indices};
  // A fill's sweep retries from the arrays' sizes on entry: appended to emptied arrays, as is
  // what draws nothing.
  const bool fill = drawsFill(s) && s.path.segmentCount() > 0;
  if (fill || paintsWithDabs(s)) {
    vertices.clear();
    indices.clear();
    appendStroke(s, holes, scale, out, scratch);
    return;
  }
  // appendStroke's outline alone.
  flattenPath(s.path, scale.toleranceScene(), scratch.flat);
  rewriteFlatOutline(scratch.flat, s.closed, s.style.color, scale, out);
}

}  // namespace ink
