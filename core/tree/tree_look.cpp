#include "core/tree/tree_look.hpp"

#include <algorithm>
#include <cmath>
#include <string_view>

namespace ink {

TreeLook treeLookOf(const TreeSpec& spec, const std::vector<std::pair<std::string, double>>& values) {
  TreeLook look{spec.detail, spec.wind};
  for (const auto& [name, value] : values) {
    if (!std::isfinite(value)) continue;
    const std::string_view n = name;
    if (n == kTreeDetailProperty) {
      look.detail = FoliageDetail(int(std::clamp(std::round(value), 0.0, 2.0)));
    } else if (n == kTreeWindStrengthProperty) {
      look.wind.strength = value;
    } else if (n == kTreeWindDirectionProperty) {
      look.wind.direction = value;
    } else if (n == kTreeWindGustsProperty) {
      look.wind.gusts = value;
    }
  }
  if (!std::isfinite(look.wind.strength) || look.wind.strength < 0) look.wind.strength = 0;
  if (!std::isfinite(look.wind.gusts) || look.wind.gusts < 0) look.wind.gusts = 0;
  if (!std::isfinite(look.wind.direction)) look.wind.direction = 0;
  const int d = int(look.detail);
  if (d < 0 || d > 2) look.detail = FoliageDetail::EveryElement;
  return look;
}

}  // namespace ink
