#pragma once
// Fit-to-drawing: the view that shows every stroke with a margin.
#include "core/doc/document.hpp"
#include "core/render/render_data.hpp"

namespace ink {

/// Margin around the drawing, CSS px.
inline constexpr double kFitMarginCss = 24.0;
inline constexpr double kMinZoom = 0.01, kMaxZoom = 64.0;

/// `view` with pan and zoom changed so the bounds of all paths (widths included) as the view's
/// rotation turns them sit centred in the canvas with a margin; the rotation is kept. An empty
/// drawing gives the identity pan and zoom.
View fittedView(const std::vector<Stroke>& strokes, View view);

}  // namespace ink
