// Saving one stroke: most of a file's bytes, so its arrays are written in one loop each, every
// field on its quantity's grid (compiled for speed in wasm, cmake/wasm.cmake).
#include <algorithm>

#include "core/io/load_limits.hpp"
#include "core/io/project_writer_parts.hpp"
#include "core/io/text_out.hpp"

namespace ink::io {

void writeColor(TextOut& out, const Rgba& c) {
  char* p = out.room(4 * TextOut::kMaxNumberChars + 5);
  *p++ = '[';
  p = TextOut::grid(p, c.r, kFraction);
  *p++ = ',';
  p = TextOut::grid(p, c.g, kFraction);
  *p++ = ',';
  p = TextOut::grid(p, c.b, kFraction);
  *p++ = ',';
  p = TextOut::grid(p, c.a, kFraction);
  *p++ = ']';
  out.advance(p);
}

namespace {

void boolean(TextOut& out, bool b) { out.raw(b ? "true" : "false"); }

// Room for `numbers` numbers, their commas and the brackets.
char* arrayRoom(TextOut& out, std::size_t numbers) {
  char* p = out.room(numbers * (TextOut::kMaxNumberChars + 1) + 2);
  *p++ = '[';
  return p;
}

// After the last number's comma (or the bracket of an empty array).
void endArray(TextOut& out, char* p, bool empty) {
  if (!empty) --p;
  *p++ = ']';
  out.advance(p);
}

void points(TextOut& out, const std::vector<Vec2>& points) {
  char* p = arrayRoom(out, 2 * points.size());
  for (const Vec2& v : points) {
    p = TextOut::grid(p, v.x, kPosition), *p++ = ',';
    p = TextOut::grid(p, v.y, kPosition), *p++ = ',';
  }
  endArray(out, p, points.empty());
}

void perPoint(TextOut& out, const std::vector<float>& values, Quantity q) {
  char* p = arrayRoom(out, values.size());
  for (float v : values) p = TextOut::grid(p, v, q), *p++ = ',';
  endArray(out, p, values.empty());
}

void samples(TextOut& out, const std::vector<Sample>& samples) {
  char* p = arrayRoom(out, 6 * samples.size());
  for (const Sample& s : samples) {
    p = TextOut::grid(p, s.x, kPosition), *p++ = ',';
    p = TextOut::grid(p, s.y, kPosition), *p++ = ',';
    p = TextOut::grid(p, s.pressure, kFraction), *p++ = ',';
    p = TextOut::grid(p, s.tiltX, kTilt), *p++ = ',';
    p = TextOut::grid(p, s.tiltY, kTilt), *p++ = ',';
    p = TextOut::grid(p, s.time, kTime), *p++ = ',';
  }
  endArray(out, p, samples.empty());
}

const char* deviceName(Device d) {
  switch (d) {
    case Device::Mouse: return "mouse";
    case Device::Touch: return "touch";
    case Device::Pen: break;
  }
  return "pen";
}

}  // namespace

void writeStyle(TextOut& out, const StrokeStyle& st) {
  out.raw("{\"color\":");
  writeColor(out, st.color);
  out.raw(",\"fill\":");
  if (st.fill) writeColor(out, *st.fill);
  else out.raw("null");
  const PressureCurve& pc = st.pressure;
  out.raw(",\"pressure\":{\"enabled\":");
  boolean(out, pc.enabled);
  out.raw(",\"minWidth\":");
  out.quantity(pc.minWidth, kWidth);
  out.raw(",\"maxWidth\":");
  out.quantity(pc.maxWidth, kWidth);
  out.raw(",\"gamma\":");
  out.quantity(pc.gamma, kGamma);
  out.raw(",\"drivesOpacity\":");
  boolean(out, pc.drivesOpacity);
  out.raw(",\"minOpacity\":");
  out.quantity(pc.minOpacity, kFraction);
  out.raw("}");
  writeBrush(out, st.brush);
  out.raw("}");
}

void writeStroke(TextOut& out, const Stroke& s) {
  out.raw("{\"id\":");
  out.string(s.id);
  out.raw(",\"device\":\"");
  out.raw(deviceName(s.device));
  out.raw("\",\"closed\":");
  boolean(out, s.closed);
  if (!s.visible) out.raw(",\"visible\":false");  // written only when hidden: v1 strokes look the same

  out.raw(",\"style\":");
  writeStyle(out, s.style);

  out.raw(",\"fit\":{\"tolerance\":");
  out.quantity(s.fit.tolerance, kTolerance);
  out.raw(",\"cornerAngle\":");
  out.quantity(s.fit.cornerAngle, kAngle);
  out.raw(",\"stabiliser\":");
  out.quantity(s.fit.stabiliser, kFraction);
  out.raw(",\"fitterVersion\":");
  out.integer(std::clamp(s.fit.fitterVersion, 0, kMaxFitterVersion));

  out.raw("},\"path\":{\"points\":");
  points(out, s.path.points);
  out.raw(",\"widths\":");
  perPoint(out, s.path.widths, kWidth);
  out.raw(",\"alphas\":");
  perPoint(out, s.path.alphas, kFraction);
  out.raw("},\"samples\":");
  samples(out, s.samples);
  writeFlow(out, s.flow);
  writeLean(out, s.lean);
  out.raw("}");
}

}  // namespace ink::io
