#include "core/io/migration_6_to_7.hpp"

namespace ink::io {

Result<> sixToSevenGroupLimits(Document& d) {
  // Spelt out, not taken from GroupLimits' defaults, so the step means the same forever.
  auto free = [](PointGroup& g) { g.limits.on = false, g.limits.min = -180, g.limits.max = 180; };
  for (PointGroup& g : d.groups) free(g);
  for (DocumentModel& m : d.models)
    for (PointGroup& g : m.groups) free(g);
  return {};
}

Result<> sixToSeven(Document& d) {
  if (auto r = sixToSevenGroupLimits(d); !r) return r;
  return sixToSevenMotionPaths(d);
}

}  // namespace ink::io
