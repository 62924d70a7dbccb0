#include "core/io/file_quantities.hpp"

#include <algorithm>

#include "core/doc/document.hpp"
#include "core/io/load_limits.hpp"
#include "core/io/stroke_ids.hpp"
#include "core/io/utf8.hpp"

namespace ink::io {

double onGrid(double v, Quantity q) { return double(gridSteps(v, q)) / gridScale(q.decimals); }

float onGrid(float v, Quantity q) {
  // Both operands are exact floats (steps < 2^24 for every float quantity), so the division is
  // the correctly rounded float of the decimal, as the reader computes it.
  return float(gridSteps(double(v), q)) / float(gridScale(q.decimals));
}

namespace {
Rgba onGrid(Rgba c) {
  return {onGrid(c.r, kFraction), onGrid(c.g, kFraction), onGrid(c.b, kFraction),
          onGrid(c.a, kFraction)};
}

Stroke onGrid(Stroke s) {
  for (Sample& p : s.samples) {
    p.x = onGrid(p.x, kPosition);
    p.y = onGrid(p.y, kPosition);
    p.pressure = onGrid(p.pressure, kFraction);
    p.tiltX = onGrid(p.tiltX, kTilt);
    p.tiltY = onGrid(p.tiltY, kTilt);
    p.time = onGrid(p.time, kTime);
  }
  s.fit.tolerance = onGrid(s.fit.tolerance, kTolerance);
  s.fit.cornerAngle = onGrid(s.fit.cornerAngle, kAngle);
  s.fit.stabiliser = onGrid(s.fit.stabiliser, kFraction);
  s.fit.fitterVersion = std::clamp(s.fit.fitterVersion, 0, kMaxFitterVersion);
  for (Vec2& p : s.path.points) p = {onGrid(p.x, kPosition), onGrid(p.y, kPosition)};
  for (float& w : s.path.widths) w = onGrid(w, kWidth);
  for (float& a : s.path.alphas) a = onGrid(a, kFraction);
  s.style.color = onGrid(s.style.color);
  if (s.style.fill) s.style.fill = onGrid(*s.style.fill);
  PressureCurve& pc = s.style.pressure;
  pc.minWidth = onGrid(pc.minWidth, kWidth);
  pc.maxWidth = onGrid(pc.maxWidth, kWidth);
  pc.gamma = onGrid(pc.gamma, kGamma);
  pc.minOpacity = onGrid(pc.minOpacity, kFraction);
  return s;
}
}  // namespace

Document onFileGrid(const Document& doc) {
  Document out;
  out.name = validUtf8Prefix(doc.name, kMaxNameBytes);
  out.paper = onGrid(doc.paper);
  out.nextId = safeNextId(doc.strokes, doc.nextId);
  out.strokes.reserve(doc.strokes.size());
  for (const Stroke& s : doc.strokes) out.strokes.push_back(onGrid(s));
  return out;
}

}  // namespace ink::io
