// Format 3: a stroke's brush and airbrush flow, and the embedded brush tips (base64 PNG, each
// decoded through makeTip so a tip that would not paint is refused while loading).
#include "core/stroke/pen_lean.hpp"
#include "core/io/base64.hpp"
#include "core/io/brush_names.hpp"
#include "core/io/project_reader.hpp"

namespace ink::io {

bool ProjectReader::readBrush(BrushStyle& out) {
  static constexpr std::string_view kNames[] = {"kind",   "softness", "spacing",   "flowRate", "jitter",
                                                "seed",   "tip",      "tiltTurns", "tiltStretch"};
  if (!expectKind(JsonKind::Object, "a brush object")) return false;
  std::uint32_t seen = 0;
  auto onField = [&](int field) {
    switch (field) {
      case 0: {
        static constexpr BrushKind kKinds[] = {BrushKind::Solid, BrushKind::Paint, BrushKind::Air};
        return readName(out.kind, kKinds);
      }
      case 1: return readScalar(out.softness, kSoftness);
      case 2: return readScalar(out.spacing, kSpacing);
      case 3: return readScalar(out.flowRate, kFlowRate);
      case 4: return readScalar(out.jitter, kJitter);
      case 5: {
        std::int64_t v;
        if (!readInteger(v, 0, std::int64_t(UINT32_MAX))) return false;
        out.seed = std::uint32_t(v);
        return true;
      }
      case 6: return readIdText(out.tipId);  // that a tip has it is checked at the end
      case 7: return readBool(out.tiltTurns);
      default: return readScalar(out.tiltStretch, kTiltStretch);
    }
  };
  return readFields(kNames, seen, onField,
                    unknownBit(FormatField::BrushTilt, 7) | unknownBit(FormatField::BrushTilt, 8));
}

bool ProjectReader::readLean(std::vector<float>& out) {
  if (!expectKind(JsonKind::Array, "an array of lean components [x, y, ...] (each -1..1)")) return false;
  const bool ok = check(in_.elements([&](std::size_t i) {
    if (i >= 2 * kMaxLeanKnots)
      return fail("more than " + std::to_string(kMaxLeanKnots) + " lean knots (the limit)");
    JsonNumber n;
    float v;
    if (!expectElementNumber(i) || !check(in_.readNumber(n)) || !value(n, kLean, v, i)) return false;
    out.push_back(v);
    return true;
  }));
  if (!ok) return false;
  if (out.size() % 2) return fail("an odd number of lean components (x, y pairs)");
  if (out.size() == 2) return fail("a lean track needs at least two knots (one at each end)");
  return true;
}

bool ProjectReader::readFlow(std::vector<float>& out) {
  if (!expectKind(JsonKind::Array, "an array of places along the curve (0..1, ascending)")) return false;
  return check(in_.elements([&](std::size_t i) {
    if (i >= limits_.maxFlowPerStroke)
      return fail("more than " + std::to_string(limits_.maxFlowPerStroke) + " flow dabs (the limit)");
    JsonNumber n;
    float v;
    if (!expectElementNumber(i) || !check(in_.readNumber(n)) || !value(n, kArcPlace, v, i)) return false;
    if (!out.empty() && v < out.back())
      return failAt(i, shown(n.text) + " is before the previous place " + shownNumber(out.back()) +
                           " (flow places ascend along the curve)");
    out.push_back(v);
    return true;
  }));
}

bool ProjectReader::readTips(std::vector<BrushTip>& out) {
  IdIndex ids;
  return readList(limits_.maxTips, "brush tips", "an array of brush tips", [&](std::size_t i) {
    out.emplace_back();
    return readTip(out.back(), i, ids);
  });
}

bool ProjectReader::readTip(BrushTip& out, std::size_t index, IdIndex& ids) {
  static constexpr std::string_view kNames[] = {"id", "name", "png"};
  if (!expectKind(JsonKind::Object, "a brush tip object {id, name, png}")) return false;
  std::uint32_t seen = 0;
  std::string base64;
  auto onField = [&](int field) {
    switch (field) {
      case 0: {
        if (!readIdText(out.id)) return false;
        auto [it, fresh] = ids.emplace(out.id, index);
        return fresh || fail("duplicate tip id \"" + shown(out.id) + "\" (also tips[" + std::to_string(it->second) + "].id)");
      }
      case 1:  // required and not empty, as the editor requires of a tip's name
        return readText(out.name, kMaxNameBytes) && (!out.name.empty() || fail("a brush tip needs a name"));
      default: return expectKind(JsonKind::String, "a string of base64") && check(in_.readString(&base64));
    }
  };
  if (!readFields(kNames, seen, onField)) return false;
  if (!(seen & 1u)) return missing("id");
  if (!(seen & 2u)) return missing("name");
  if (!(seen & 4u)) return missing("png");
  Scope s(*this, "png");
  // The limit before decoding: nothing is allocated for a file that is too large.
  if (std::size_t bytes = base64DecodedSize(base64); bytes > kMaxTipFileBytes)
    return fail("the PNG is " + std::to_string(bytes) + " bytes, more than the limit of " +
                std::to_string(kMaxTipFileBytes) + " (2 MiB)");
  Result<std::string> png = fromBase64(base64);
  if (!png) return fail(png.error());
  Result<BrushTip> tip = makeTip(std::move(out.id), std::move(out.name), std::move(png).value());
  if (!tip) return fail("not a usable brush tip: " + tip.error());
  out = std::move(tip).value();
  return true;
}

}  // namespace ink::io
