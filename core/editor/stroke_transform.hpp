#pragma once
// Moving a whole stroke through an affine map.
#include "core/geom/affine.hpp"
#include "core/stroke/stroke.hpp"

namespace ink {

/// The stroke moved by m: path points and raw samples alike; widths scale by m.widthScale();
/// the pen's tilt (samples and lean track) turns with the linear part, keeping its altitude.
Stroke transformed(const Stroke& s, const Affine& m);

}  // namespace ink
