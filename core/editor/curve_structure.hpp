#pragma once
// The optional "show curve structure" view, for inspection: every stroke's control polygon as
// thin lines, anchors as small squares and inner control points as small circles. Control
// points are never shown otherwise.
#include "core/doc/document.hpp"
#include "core/render/overlay.hpp"

namespace ink {

void drawCurveStructure(const std::vector<Stroke>& strokes, const Stroke* live, Overlay& out);

}  // namespace ink
