#include "core/doc/tree_keyable.hpp"

namespace ink {

std::optional<double> treeRestValue(const TreeSpec& spec, std::string_view name) {
  if (name == kTreeDetailProperty) return double(int(spec.detail));
  if (name == kTreeWindStrengthProperty) return spec.wind.strength;
  if (name == kTreeWindDirectionProperty) return spec.wind.direction;
  if (name == kTreeWindGustsProperty) return spec.wind.gusts;
  return std::nullopt;
}

}  // namespace ink
