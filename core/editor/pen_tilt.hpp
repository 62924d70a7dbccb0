#pragma once
// The pen's tilt in the scene's frame. Pointer Events report tiltX / tiltY as plane angles on
// the screen (tiltX: towards +x, right; tiltY: towards +y, the animator): when the view is
// turned, the pen leaning right on screen leans along the turned paper's axes, so the lean's
// direction (its azimuth) is turned back by the view's rotation; its altitude stays.
#include "core/render/view_transform.hpp"

namespace ink {

struct Tilt {
  float x = 0, y = 0;  // degrees, -90..90
};

/// The screen tilt (finite, -90..90) as the scene sees it through a view turned by `turn`.
Tilt tiltInScene(Tilt screen, const ViewTurn& turn);

}  // namespace ink
