#pragma once
// SVG of one frame: a standalone document the size of the camera's output, what the paper
// shows as vector paths (docs/export.md).
#include <string>

#include "core/anim/camera_output.hpp"
#include "core/render/drawing_view.hpp"

namespace ink {

/// `drawing` is the frame in picture px, back to front, with the paper colour and the tips it
/// paints with. The document is output.width x output.height px (viewBox in output px):
/// - the paper as a rect, unless output.background is Transparent;
/// - per visible stroke, in drawing order: its fill (closed and filled: a path with its holes,
///   fill-rule evenodd), then its line: a solid stroke's outline as a filled path (nonzero), a
///   brush stroke's dabs as circles (a soft tip by a radial gradient) or, with a textured
///   tip, copies of the tip's coverage as an embedded PNG in the stroke's colour;
/// - colours as #rrggbb, opacities as fill-opacity / opacity (omitted when 1).
/// Deterministic: coordinates with 2 decimals, factors with 4, no locale, ids numbered in order.
std::string frameSvg(const DrawingView& drawing, const CameraOutput& output);

}  // namespace ink
