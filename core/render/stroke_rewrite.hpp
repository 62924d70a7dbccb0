#pragma once
// One stroke's mesh written over the arrays that held an earlier one (the live stroke's each
// frame, the document's scratch for a stroke placed): the arrays end as clearing them and
// appendStroke would leave them, but in wasm the old contents are the room the new mesh is
// written into, so only what it needs beyond them is zeroed first (docs/performance.md, "The pen
// frame's room"). Kept out of stroke_render.hpp, which most of the core includes.
#include <cstdint>
#include <vector>

#include "core/render/render_data.hpp"
#include "core/render/stroke_render.hpp"

namespace ink {

/// The arrays emptied and `s` appended as appendStroke does, written over their old contents.
void rewriteStroke(const Stroke& s, const std::vector<const Stroke*>& holes, const TessellationScale& scale,
                   std::vector<InkVertex>& vertices, std::vector<std::uint32_t>& indices, StrokeScratch& scratch);

/// appendFlatOutline into arrays emptied first, written over their old contents.
void rewriteFlatOutline(std::vector<FlatPoint>& pts, bool closed, const Rgba& colour,
                        const TessellationScale& scale, MeshWriter& out);

}  // namespace ink
