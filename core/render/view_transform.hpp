#pragma once
// The view's arithmetic in one place: screen (CSS px of the canvas) = R(rotation) * scene * zoom
// + pan, with screen y pointing down, so a positive rotation turns the paper clockwise on
// screen (Krita's sense). Every consumer (GL transform, scissor and damage boxes, pointer
// decoding, fitting) goes through these, so they cannot disagree.
#include <cmath>

#include "core/geom/vec2.hpp"
#include "core/render/render_data.hpp"

namespace ink {

/// cos and sin of the view's rotation; exact at quarter turns, so a view turned by 90 degrees
/// maps whole pixels to whole pixels.
struct ViewTurn {
  double c = 1, s = 0;
  Vec2 apply(Vec2 p) const { return {c * p.x - s * p.y, s * p.x + c * p.y}; }
  Vec2 undo(Vec2 p) const { return {c * p.x + s * p.y, -s * p.x + c * p.y}; }
};
ViewTurn turnOf(double degrees);
inline ViewTurn turnOf(const View& v) { return turnOf(v.rotation); }

/// `degrees` in [-180, 180); not finite: 0.
double normalisedDegrees(double degrees);

/// The view's zoom, or 1 when it is not a number above 0.
inline double zoomOf(const View& v) { return std::isfinite(v.zoom) && v.zoom > 0 ? v.zoom : 1.0; }

/// Scene px -> canvas CSS px, and back.
inline Vec2 sceneToScreen(Vec2 scene, const View& v) { return turnOf(v).apply(scene) * zoomOf(v) + Vec2(v.panX, v.panY); }
inline Vec2 screenToScene(Vec2 css, const View& v) { return turnOf(v).undo(css - Vec2(v.panX, v.panY)) / zoomOf(v); }

/// The axis-aligned box on screen, in px of a target showing the view at `pxPerCss` (device
/// px: devicePixelRatio; a smaller mask: less), of the scene box lo..hi: the bound of its
/// four turned corners. Rows from the top.
struct ScreenBox {
  double x0, y0, x1, y1;
};
ScreenBox screenBoundsOf(const float lo[2], const float hi[2], const View& v, double pxPerCss);

}  // namespace ink
