// Format 7: a point group's joint limits, {"on": bool, "min": degrees, "max": degrees}, written
// when they are not the default (off, -180..180) so limits switched off keep their range.
#include "core/io/file_quantities.hpp"
#include "core/io/project_reader.hpp"
#include "core/io/project_writer_parts.hpp"

namespace ink::io {

bool ProjectReader::readGroupLimits(GroupLimits& out) {
  static constexpr std::string_view kNames[] = {"on", "min", "max"};
  if (!expectKind(JsonKind::Object, "an object {on, min, max} (degrees)")) return false;
  std::uint32_t seen = 0;
  auto onField = [&](int field) {
    switch (field) {
      case 0: return readBool(out.on);
      case 1: return readScalar(out.min, kGroupLimit);
      default: return readScalar(out.max, kGroupLimit);
    }
  };
  if (!readFields(kNames, seen, onField)) return false;
  for (int f = 0; f < 3; ++f)
    if (!(seen & (1u << f))) return missing(kNames[f].data());
  if (out.min > out.max)
    return fail("the least angle " + shownNumber(out.min) + " is above the greatest " + shownNumber(out.max));
  return true;
}

void writeGroupLimits(TextOut& out, const GroupLimits& limits) {
  out.raw(",\"limits\":{\"on\":");
  out.raw(limits.on ? "true" : "false");
  out.raw(",\"min\":");
  out.quantity(limits.min, kGroupLimit);
  out.raw(",\"max\":");
  out.quantity(limits.max, kGroupLimit);
  out.raw("}");
}

}  // namespace ink::io
