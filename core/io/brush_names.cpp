#include "core/io/brush_names.hpp"

#include <utility>

namespace ink {

namespace {
constexpr std::pair<BrushKind, std::string_view> kKinds[] = {
    {BrushKind::Solid, "solid"}, {BrushKind::Paint, "paint"}, {BrushKind::Air, "air"}};
}  // namespace

std::string_view toName(BrushKind k) {
  for (const auto& [value, name] : kKinds)
    if (value == k) return name;
  return kKinds[0].second;
}

std::optional<BrushKind> brushKindFromName(std::string_view n) {
  for (const auto& [value, name] : kKinds)
    if (name == n) return value;
  return std::nullopt;
}

}  // namespace ink
