#pragma once
// Drives an Editor the way the browser does: pointer records (canvas CSS px) handed over in
// batches of 3 records, from recorded or hand-made strokes.
#include <vector>

#include "core/editor/editor.hpp"

namespace ink::test {

struct Record {
  int phase = pointer_record::Move;
  Device device = Device::Pen;
  int flags = 0;
  double x = 0, y = 0;
  double pressure = 0.5, tiltX = 0, tiltY = 0, time = 0;
};

/// Sends the records in batches of `perBatch`.
void send(Editor& ed, const std::vector<Record>& records, std::size_t perBatch = 3);

/// Down, moves, up through the samples (their x, y taken as CSS px).
std::vector<Record> strokeRecords(const std::vector<Sample>& samples, Device device = Device::Pen);
/// Draws the samples as one stroke, batches of 3.
void draw(Editor& ed, const std::vector<Sample>& samples, Device device = Device::Pen);

/// A straight line of samples from a to b, about `step` px apart, constant pressure.
std::vector<Sample> line(Vec2 a, Vec2 b, double step = 2.0, float pressure = 0.5f);
/// A tap (down + up) at p.
void tap(Editor& ed, Vec2 p, Device device = Device::Mouse);
/// A mouse drag from a to b in small steps.
void drag(Editor& ed, Vec2 a, Vec2 b, Device device = Device::Mouse);

}  // namespace ink::test
