#include "core/deform/deform_settings.hpp"

#include <cmath>

namespace ink {

std::string deformSettingsProblem(const DeformSettings& s) {
  auto range = [](int v, int hi) { return v >= 1 && v <= hi; };
  if (!range(s.cellsX, DeformSettings::kMaxCells) || !range(s.cellsY, DeformSettings::kMaxCells))
    return "the deformation grid needs 1 to " + std::to_string(DeformSettings::kMaxCells) + " cells per axis";
  if (!range(s.segments, DeformSettings::kMaxSegments))
    return "the strokes are cut into 1 to " + std::to_string(DeformSettings::kMaxSegments) + " pieces";
  if (!(s.reach >= 0 && s.reach <= DeformSettings::kMaxReach))
    return "the reach of a local deformation must be a distance of 0 to 10^9 px";
  return "";
}

}  // namespace ink
