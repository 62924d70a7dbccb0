// A stroke's arrays (samples, control points, widths, alphas): nearly every number of a
// drawing. Each is read whole by the cursor's fast path, then converted and range-checked in one
// loop (compiled for speed in wasm, cmake/wasm.cmake). Anything else, a bad or out-of-range
// value included, is read again by the careful readers of stroke_reader.cpp, which refuse it
// with the reason: both give the same numbers, the conversions being the same functions.
#include "core/io/project_reader.hpp"

namespace ink::io {

bool ProjectReader::readSamples(std::vector<Sample>& out) {
  const std::size_t start = in_.offset();
  out.clear();
  if (in_.numberArray(numbers_, limits_.maxSamplesPerStroke * 6) && numbers_.size() % 6 == 0) {
    out.resize(numbers_.size() / 6);
    bool good = true, finite;
    const JsonNumber* n = numbers_.data();
    for (Sample& s : out) {
      good &= convert(n[0], kPosition, s.x, finite);
      good &= convert(n[1], kPosition, s.y, finite);
      good &= convert(n[2], kFraction, s.pressure, finite);
      good &= convert(n[3], kTilt, s.tiltX, finite);
      good &= convert(n[4], kTilt, s.tiltY, finite);
      good &= convert(n[5], kTime, s.time, finite);
      n += 6;
    }
    if (good) return true;
    out.clear();
  }
  in_.seek(start);
  return readSamplesCarefully(out);
}

bool ProjectReader::readPoints(std::vector<Vec2>& out) {
  const std::size_t start = in_.offset();
  out.clear();
  if (in_.numberArray(numbers_, limits_.maxControlPointsPerStroke * 2) && numbers_.size() % 2 == 0) {
    out.resize(numbers_.size() / 2);
    bool good = true, finite;
    const JsonNumber* n = numbers_.data();
    for (Vec2& p : out) {
      good &= convert(n[0], kPosition, p.x, finite);
      good &= convert(n[1], kPosition, p.y, finite);
      n += 2;
    }
    if (good) return true;
    out.clear();
  }
  in_.seek(start);
  return readPointsCarefully(out);
}

bool ProjectReader::readPerPoint(std::vector<float>& out, Quantity q) {
  const std::size_t start = in_.offset();
  out.clear();
  if (in_.numberArray(numbers_, limits_.maxControlPointsPerStroke)) {
    out.resize(numbers_.size());
    bool good = true, finite;
    for (std::size_t i = 0; i < out.size(); ++i) good &= convert(numbers_[i], q, out[i], finite);
    if (good) return true;
    out.clear();
  }
  in_.seek(start);
  return readPerPointCarefully(out, q);
}

}  // namespace ink::io
