#include "core/anim/key_names.hpp"

#include <utility>

namespace ink {

namespace {
constexpr std::pair<KeyInterpolation, std::string_view> kNames[] = {
    {KeyInterpolation::Hold, "hold"},
    {KeyInterpolation::Linear, "linear"},
    {KeyInterpolation::EaseInOut, "ease"},
    {KeyInterpolation::KochanekBartels, "tcb"},
};
}  // namespace

std::string_view toName(KeyInterpolation i) {
  for (const auto& [value, name] : kNames)
    if (value == i) return name;
  return "linear";
}

std::optional<KeyInterpolation> keyInterpolationFromName(std::string_view n) {
  for (const auto& [value, name] : kNames)
    if (name == n) return value;
  return std::nullopt;
}

}  // namespace ink
