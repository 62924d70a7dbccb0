// Format 3: named point groups (of the sketch layer and of each model) and the two-stroke
// deformation settings. What a group refers to (curves, its parent) is checked once its drawing
// is read (group_checks.cpp).
#include "core/io/project_reader.hpp"

namespace ink::io {

bool ProjectReader::readGroups(std::vector<PointGroup>& out) {
  return readList(limits_.maxGroups, "groups", "an array of groups", [&](std::size_t) {
    out.emplace_back();
    return readGroup(out.back());
  });
}

bool ProjectReader::readGroup(PointGroup& out) {
  static constexpr std::string_view kNames[] = {"id", "name", "spans", "parent", "anchor", "limits"};
  if (!expectKind(JsonKind::Object, "a group object")) return false;
  std::uint32_t seen = 0;
  auto onField = [&](int field) {
    switch (field) {
      case 0: return readIdText(out.id);
      case 1: return readText(out.name, kMaxNameBytes);
      case 2:
        return readList(limits_.maxSpansPerGroup, "spans", "an array of spans {curve, from, to}", [&](std::size_t) {
          out.spans.emplace_back();
          return readSpan(out.spans.back());
        });
      case 3: return readIdText(out.parentId);
      case 4: return readVec2(out.anchor, kPosition);
      default: return readGroupLimits(out.limits);
    }
  };
  if (!readFields(kNames, seen, onField, unknownBit(FormatField::GroupLimits, 5))) return false;
  return (seen & 1u) || missing("id");
}

bool ProjectReader::readSpan(GroupSpan& out) {
  static constexpr std::string_view kNames[] = {"curve", "from", "to"};
  if (!expectKind(JsonKind::Object, "a span object {curve, from, to}")) return false;
  std::uint32_t seen = 0;
  auto onField = [&](int field) {
    switch (field) {
      case 0: return readIdText(out.curveId);
      case 1: return readScalar(out.from, kArcPlace);
      default: return readScalar(out.to, kArcPlace);
    }
  };
  if (!readFields(kNames, seen, onField)) return false;
  for (int f = 0; f < 3; ++f)
    if (!(seen & (1u << f))) return missing(kNames[f].data());
  if (out.from > out.to)
    return fail("from " + shownNumber(out.from) + " is after to " + shownNumber(out.to) +
                " (a span runs forwards along its curve)");
  return true;
}

bool ProjectReader::readVec2(Vec2& out, Quantity q) {
  if (!expectKind(JsonKind::Array, "an array of 2 numbers [x, y]")) return false;
  double v[2];
  std::size_t count = 0;
  bool ok = in_.elements([&](std::size_t i) {
    if (i >= 2) return fail("expected 2 numbers [x, y], got more");
    JsonNumber n;
    count = i + 1;
    return expectElementNumber(i) && check(in_.readNumber(n)) && value(n, q, v[i], i);
  });
  if (!check(ok)) return false;
  if (count != 2) return fail("expected 2 numbers [x, y], got " + std::to_string(count));
  out = {v[0], v[1]};
  return true;
}

bool ProjectReader::readDeform(DeformSettings& out) {
  static constexpr std::string_view kNames[] = {"cellsX", "cellsY", "segments", "local", "reach"};
  if (!expectKind(JsonKind::Object, "an object {cellsX, cellsY, segments, local, reach}")) return false;
  std::uint32_t seen = 0;
  auto onField = [&](int field) {
    std::int64_t v;
    switch (field) {
      case 0: return readInteger(v, 1, kMaxDeformCells) && (out.cellsX = int(v), true);
      case 1: return readInteger(v, 1, kMaxDeformCells) && (out.cellsY = int(v), true);
      case 2: return readInteger(v, 1, kMaxDeformSegments) && (out.segments = int(v), true);
      case 3: return readBool(out.local);
      default: return readScalar(out.reach, kReach);
    }
  };
  return readFields(kNames, seen, onField);
}

}  // namespace ink::io
