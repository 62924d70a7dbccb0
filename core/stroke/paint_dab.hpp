#pragma once
// A dab placed by something other than the brush's spacing along the curve: the paint that
// lives on an approximate 3D object (dissertation 5.3.3). The frame writes one per surface
// particle, already in-betweened and placed; the brush then paints exactly these.
namespace ink {

struct PaintDab {
  float x = 0, y = 0;   // centre, scene px
  float radius = 0;     // scene px
  float opacity = 0;    // 0..1, the particle's visibility fade already laid on
  float angle = 0;      // radians: rotation of the tip in the picture plane
  bool operator==(const PaintDab&) const = default;
};

}  // namespace ink
