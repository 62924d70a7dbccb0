#pragma once
// Tessellation of the editor's overlay (lasso, selection box, handles, curve structure): lines
// and handles of constant size on screen, whatever the zoom.
#include "core/render/mesh_writer.hpp"
#include "core/render/overlay.hpp"
#include "core/render/render_data.hpp"

namespace ink {

/// Dashes of dashed overlay lines, in CSS px along the line.
inline constexpr double kDashCssPx = 6.0, kDashGapCssPx = 4.0;

/// Appends every line and handle of `overlay`. Vertices sit at scene positions; widths and
/// sizes live in the extrusion (device px), so they stay constant on screen between frames.
void appendOverlay(const Overlay& overlay, const View& view, MeshWriter& out);

}  // namespace ink
