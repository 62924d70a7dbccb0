#pragma once
// Synthetic strokes with sharp corners, drawn as a pen would sample them: lettering, zig-zags,
// stars and back-and-forth hatching, each optionally with pen noise. The recorded corpus has
// few corners; these are the shapes where an online fitter is tempted to commit stubs.
#include <string>
#include <vector>

#include "core/geom/vec2.hpp"
#include "core/stroke/sample.hpp"

namespace ink::test {

struct PenMotion {
  double fastSpeed = 0.8;   // px per ms along the legs
  double slowSpeed = 0.15;  // px per ms at a corner (a hand slows into a corner)
  double ramp = 20.0;       // px over which the pen slows down before and speeds up after one
  double noise = 0.0;       // px, standard deviation of the digitiser's jitter
  unsigned seed = 1;
};

/// Samples 4 ms apart (a 250 Hz digitiser) along the polyline through `corners`, passing every
/// vertex exactly (before noise), with a pressure swell along the stroke.
std::vector<Sample> drawPolyline(const std::vector<Vec2>& corners, const PenMotion& motion = {});

struct CornerStroke {
  std::string name;
  std::vector<Sample> samples;
  int legs = 0;  // straight pieces between corners (the number of segments a fit needs at least)
};

/// A zig-zag of 8 straight legs (7 corners of about 113 degrees), legs 72 px long.
std::vector<Vec2> zigZag();
/// Every synthetic corner stroke: zig-zag (clean, noisy, at one speed), the letters M, I, N, K,
/// W, Z, a five-pointed star, hatching back and forth (clean and noisy).
const std::vector<CornerStroke>& cornerStrokes();

}  // namespace ink::test
