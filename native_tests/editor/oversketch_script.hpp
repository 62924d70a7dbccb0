#pragma once
// Strokes for the oversketch tests, in scene px, drawn through the editor's view (so the same
// drawing can be made at any zoom), with or without Alt held.
#include <vector>

#include "core/editor/editor.hpp"

namespace ink::test {

/// Draws scene-px samples as pen records through the editor's current view; `flags` on every
/// record (pointer_record::kFlagPlainStroke for Alt). Stops before pen-up when `lift` is false.
void drawScene(Editor& ed, const std::vector<Sample>& scene, int flags = 0, bool lift = true);
/// Pen-up at the last sample of a stroke drawn with lift = false.
void liftScene(Editor& ed, const Sample& last);

/// A circle (or an arc from `fromDeg` to `toDeg`) about `c`, a sample every ~2 scene px.
std::vector<Sample> arcSamples(Vec2 c, double radius, double fromDeg, double toDeg, double wobble = 0);
/// A line from a to b with a slight hand-drawn bow of `bow` px, a sample every ~2 px.
std::vector<Sample> handLine(Vec2 a, Vec2 b, double bow = 0);
/// `s` moved by d.
std::vector<Sample> shifted(std::vector<Sample> s, Vec2 d);

/// Sets the zoom, keeping no pan.
void setZoom(Editor& ed, double zoom);

}  // namespace ink::test
