#include "core/tree/tree_look.hpp"

#include <algorithm>
#include <cmath>
#include <string_view>

namespace ink {

namespace {
constexpr TreeProperty kTreeProperties[] = {
    {kTreeDetailProperty, 0, 2},
    {kTreeWindStrengthProperty, 0, 90},
    {kTreeWindDirectionProperty, -1e6, 1e6},
    {kTreeWindGustsProperty, 0, 10},
};

double clampTo(const TreeProperty& p, double v) { return std::clamp(v, p.lo, p.hi); }
}  // namespace

std::span<const TreeProperty> treeProperties() { return kTreeProperties; }

const TreeProperty* treeProperty(std::string_view name) {
  for (const TreeProperty& p : kTreeProperties)
    if (p.name == name) return &p;
  return nullptr;
}

TreeLook treeLookOf(const TreeSpec& spec, const std::vector<std::pair<std::string, double>>& values) {
  double detail = double(int(spec.detail)), strength = spec.wind.strength, direction = spec.wind.direction,
         gusts = spec.wind.gusts;
  for (const auto& [name, value] : values) {
    if (!std::isfinite(value)) continue;
    const std::string_view n = name;
    if (n == kTreeDetailProperty) detail = value;
    else if (n == kTreeWindStrengthProperty) strength = value;
    else if (n == kTreeWindDirectionProperty) direction = value;
    else if (n == kTreeWindGustsProperty) gusts = value;
  }
  TreeLook look;
  look.detail = FoliageDetail(int(std::lround(std::isfinite(detail) ? clampTo(kTreeProperties[0], detail) : 2)));
  look.wind.strength = std::isfinite(strength) ? clampTo(kTreeProperties[1], strength) : 0;
  look.wind.direction = std::isfinite(direction) ? clampTo(kTreeProperties[2], direction) : 0;
  look.wind.gusts = std::isfinite(gusts) ? clampTo(kTreeProperties[3], gusts) : 0;
  return look;
}

}  // namespace ink
