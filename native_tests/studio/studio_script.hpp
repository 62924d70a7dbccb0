#pragma once
// Drives a headless Studio as the page does: pointer records in canvas CSS px, a frame after
// each batch; and small scenes the studio tests share.
#include <string>
#include <vector>

#include "core/geom/vec2.hpp"
#include "core/studio/studio.hpp"

namespace ink::test {

/// A pen stroke along the points (CSS px), in batches of 3 records with a frame after each;
/// the first refusal of a batch, if any.
Result<> drawThrough(Studio& s, const std::vector<Vec2>& points, Device device = Device::Pen);
/// A straight stroke from a to b, a sample about every 3 px.
Result<> drawLine(Studio& s, Vec2 a, Vec2 b);
/// A mouse tap at p.
Result<> tap(Studio& s, Vec2 p);
/// A mouse drag from a to b in small steps.
Result<> drag(Studio& s, Vec2 a, Vec2 b);

/// A studio with an 800 x 600 canvas and a model "box" made of two sketched lines: its first
/// extreme at yaw 0, the second at yaw 90 (both lines moved right by 40 px). The model is
/// selected; the yaw-90 extreme is edited.
struct TwoExtremes {
  std::string model, front, side;
};
TwoExtremes makeTwoExtremes(Studio& s);

/// The project file of an example in public/examples ("hand", "house", ...).
std::string exampleText(const std::string& name);
/// The bouncing ball as it first shipped: key poses drawn on the sketch layer, no scene.
std::string sketchOnlyText();

}  // namespace ink::test
