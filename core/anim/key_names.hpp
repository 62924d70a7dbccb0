#pragma once
// Interpolation names as the file and the UI spell them: "hold", "linear", "ease", "tcb".
#include <optional>
#include <string_view>

#include "core/anim/key.hpp"

namespace ink {

std::string_view toName(KeyInterpolation i);
std::optional<KeyInterpolation> keyInterpolationFromName(std::string_view name);

}  // namespace ink
