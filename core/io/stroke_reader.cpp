// One stroke of the file: id, device, raw samples, fit settings, fitted path and style (with,
// from format 3, its brush and airbrush flow: brush_reader.cpp).
#include "core/io/project_reader.hpp"

namespace ink::io {

bool ProjectReader::readStroke(Stroke& s, std::size_t index, IdIndex& ids, const char* list) {
  static constexpr std::string_view kNames[] = {"id", "device", "closed", "style",
                                                "fit", "path", "samples", "visible", "flow", "lean"};
  if (!expectKind(JsonKind::Object, "a stroke object")) return false;
  // A stroke that does not say which fitter made its curve was made by the first one, not by
  // whatever fitter reads the file today.
  s.fit.fitterVersion = kFirstFitterVersion;
  std::uint32_t seen = 0;
  auto onField = [&](int field) {
    switch (field) {
      case 0: return readStrokeId(s.id, index, ids, list);
      case 1: return readDevice(s.device);
      case 2: return readBool(s.closed);
      case 3: return readStyle(s.style);
      case 4: return readFit(s.fit);
      case 5: return readPath(s.path);
      case 6: return readSamples(s.samples);
      case 7: return readBool(s.visible);
      case 8: return readFlow(s.flow);
      default: return readLean(s.lean);
    }
  };
  if (!readFields(kNames, seen, onField,
                  unknownBit(FormatField::StrokeVisible, 7) | unknownBit(FormatField::StrokeFlow, 8) |
                      unknownBit(FormatField::StrokeLean, 9)))
    return false;
  if (!(seen & 1u)) return missing("id");
  if (!(seen & (1u << 5))) return missing("path");
  return true;
}

bool ProjectReader::readStrokeId(std::string& out, std::size_t index, IdIndex& ids, const char* list) {
  if (!expectKind(JsonKind::String, "a string") || !check(in_.readString(&out))) return false;
  if (out.empty()) return fail("a stroke id must not be empty");
  if (out.size() > kMaxIdBytes) return fail("longer than " + std::to_string(kMaxIdBytes) + " bytes");
  auto [it, fresh] = ids.emplace(out, index);
  if (!fresh)
    return fail("duplicate id \"" + shown(out) + "\" (also " + list + "[" + std::to_string(it->second) + "].id)");
  return true;
}

bool ProjectReader::readDevice(Device& out) {
  std::string name;
  if (!expectKind(JsonKind::String, "a string") || !check(in_.readString(&name))) return false;
  if (name == "pen") out = Device::Pen;
  else if (name == "mouse") out = Device::Mouse;
  else if (name == "touch") out = Device::Touch;
  else return fail("expected \"pen\", \"mouse\" or \"touch\", got \"" + shown(name) + "\"");
  return true;
}

bool ProjectReader::readSamplesCarefully(std::vector<Sample>& out) {
  static constexpr const char* kWhat[] = {"x", "y", "pressure", "tiltX", "tiltY", "timeMs"};
  if (!expectKind(JsonKind::Array, "an array of numbers [x, y, pressure, tiltX, tiltY, timeMs, ...]"))
    return false;
  const std::size_t maxNumbers = limits_.maxSamplesPerStroke * 6;
  std::size_t count = 0;
  Sample cur;
  bool ok = in_.elements([&](std::size_t i) {
    if (i >= maxNumbers)
      return fail("more than " + std::to_string(limits_.maxSamplesPerStroke) + " samples (the limit)");
    JsonNumber n;
    if (!expectElementNumber(i) || !check(in_.readNumber(n))) return false;
    count = i + 1;
    bool good, finite;
    switch (i % 6) {
      case 0: good = convert(n, kPosition, cur.x, finite); break;
      case 1: good = convert(n, kPosition, cur.y, finite); break;
      case 2: good = convert(n, kFraction, cur.pressure, finite); break;
      case 3: good = convert(n, kTilt, cur.tiltX, finite); break;
      case 4: good = convert(n, kTilt, cur.tiltY, finite); break;
      default: good = convert(n, kTime, cur.time, finite); out.push_back(cur); break;
    }
    if (good) [[likely]]
      return true;
    static constexpr Quantity kLayout[] = {kPosition, kPosition, kFraction, kTilt, kTilt, kTime};
    return refuse(n, kLayout[i % 6], finite, i,
                  std::string(kWhat[i % 6]) + " of sample " + std::to_string(i / 6));
  });
  if (!check(ok)) return false;
  if (count % 6 != 0)
    return fail("expected 6 numbers per sample [x, y, pressure, tiltX, tiltY, timeMs], got " +
                std::to_string(count) + " numbers");
  return true;
}

bool ProjectReader::readFit(FitSettings& out) {
  static constexpr std::string_view kNames[] = {"tolerance", "cornerAngle", "stabiliser", "fitterVersion"};
  if (!expectKind(JsonKind::Object, "an object")) return false;
  std::uint32_t seen = 0;
  auto onField = [&](int field) {
    switch (field) {
      case 0: return readScalar(out.tolerance, kTolerance);
      case 1: return readScalar(out.cornerAngle, kAngle);
      case 2: return readScalar(out.stabiliser, kFraction);
      default: {
        if (!expectKind(JsonKind::Number, "an integer")) return false;
        JsonNumber n;
        std::int64_t v;
        if (!check(in_.readNumber(n))) return false;
        if (!toInteger(n, v) || v < 0 || v > kMaxFitterVersion)
          return fail("expected an integer from 0 to 1000000000, got " + shown(n.text));
        out.fitterVersion = int(v);
        return true;
      }
    }
  };
  return readFields(kNames, seen, onField);
}

bool ProjectReader::readPath(StrokePath& out) {
  static constexpr std::string_view kNames[] = {"points", "widths", "alphas"};
  if (!expectKind(JsonKind::Object, "an object {points, widths, alphas}")) return false;
  std::uint32_t seen = 0;
  auto onField = [&](int field) {
    switch (field) {
      case 0: return readPoints(out.points);
      case 1: return readPerPoint(out.widths, kWidth);
      default: return readPerPoint(out.alphas, kFraction);
    }
  };
  if (!readFields(kNames, seen, onField)) return false;
  for (int f = 0; f < 3; ++f)
    if (!(seen & (1u << f))) return missing(kNames[f].data());
  return checkPathCounts(out);
}

bool ProjectReader::readPointsCarefully(std::vector<Vec2>& out) {
  if (!expectKind(JsonKind::Array, "an array of numbers [x0, y0, x1, y1, ...]")) return false;
  const std::size_t maxNumbers = limits_.maxControlPointsPerStroke * 2;
  std::size_t count = 0;
  double x = 0;
  bool ok = in_.elements([&](std::size_t i) {
    if (i >= maxNumbers)
      return fail("more than " + std::to_string(limits_.maxControlPointsPerStroke) +
                  " control points (the limit)");
    JsonNumber n;
    double v;
    if (!expectElementNumber(i) || !check(in_.readNumber(n)) || !value(n, kPosition, v, i))
      return false;
    count = i + 1;
    if (i % 2 == 0) x = v;
    else out.push_back({x, v});
    return true;
  });
  if (!check(ok)) return false;
  if (count % 2 != 0) return fail("expected x, y pairs, got " + std::to_string(count) + " numbers");
  return true;
}

bool ProjectReader::readPerPointCarefully(std::vector<float>& out, Quantity q) {
  if (!expectKind(JsonKind::Array, "an array of numbers")) return false;
  bool ok = in_.elements([&](std::size_t i) {
    if (i >= limits_.maxControlPointsPerStroke)
      return fail("more than " + std::to_string(limits_.maxControlPointsPerStroke) +
                  " control points (the limit)");
    JsonNumber n;
    float v;
    if (!expectElementNumber(i) || !check(in_.readNumber(n)) || !value(n, q, v, i)) return false;
    out.push_back(v);
    return true;
  });
  return check(ok);
}

bool ProjectReader::checkPathCounts(const StrokePath& p) {
  const std::size_t n = p.points.size();
  {
    Scope s(*this, "points");
    if (n == 0) return fail("expected at least one control point");
    if ((n - 1) % 3 != 0)
      return fail("expected 3n+1 control points (x, y pairs), got " + std::to_string(n) + " points");
  }
  const std::pair<const char*, std::size_t> perPoint[] = {{"widths", p.widths.size()},
                                                          {"alphas", p.alphas.size()}};
  for (auto [name, size] : perPoint) {
    if (size == n) continue;
    Scope s(*this, name);
    return fail("expected one value per control point (" + std::to_string(n) + "), got " +
                std::to_string(size));
  }
  return true;
}

bool ProjectReader::readStyle(StrokeStyle& out) {
  static constexpr std::string_view kNames[] = {"color", "fill", "pressure", "brush"};
  if (!expectKind(JsonKind::Object, "an object")) return false;
  std::uint32_t seen = 0;
  auto onField = [&](int field) {
    switch (field) {
      case 0: return readColor(out.color);
      case 1:
        if (in_.peek() == JsonKind::Null) return out.fill.reset(), check(in_.readNull());
        out.fill.emplace();
        return readColor(*out.fill);
      case 2: return readPressure(out.pressure);
      default: return readBrush(out.brush);
    }
  };
  return readFields(kNames, seen, onField, unknownBit(FormatField::StyleBrush, 3));
}

bool ProjectReader::readPressure(PressureCurve& out) {
  static constexpr std::string_view kNames[] = {"enabled", "minWidth", "maxWidth",
                                                "gamma", "drivesOpacity", "minOpacity"};
  if (!expectKind(JsonKind::Object, "an object")) return false;
  std::uint32_t seen = 0;
  auto onField = [&](int field) {
    switch (field) {
      case 0: return readBool(out.enabled);
      case 1: return readScalar(out.minWidth, kWidth);
      case 2: return readScalar(out.maxWidth, kWidth);
      case 3: return readScalar(out.gamma, kGamma);
      case 4: return readBool(out.drivesOpacity);
      default: return readScalar(out.minOpacity, kFraction);
    }
  };
  return readFields(kNames, seen, onField);
}

}  // namespace ink::io
