#pragma once
// While a stroke is drawn, the part of an old stroke it would replace (or the end it would
// extend) is shown as a translucent orange band over that stroke, so the animator sees before
// pen-up what will happen; pen-up does what the band shows (pen_tool.hpp).
#include "core/editor/oversketch.hpp"
#include "core/render/overlay.hpp"

namespace ink {

/// The band's colour (orange, translucent: the old line shows through it).
inline constexpr Rgba kOversketchHighlight{1.0f, 0.5f, 0.05f, 0.6f};

/// Adds the band for match `m` on stroke `s` (scene px; `scenePerCss` at the current zoom).
void drawOversketchHighlight(const Stroke& s, const OversketchMatch& m, double scenePerCss, Overlay& out);

}  // namespace ink
