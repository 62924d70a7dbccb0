#pragma once
// The brush kinds as the file and messages spell them: one table (kept in core/io until the UI
// or bindings need it too; it moves beside BrushKind then).
#include <optional>
#include <string_view>

#include "core/stroke/brush_style.hpp"

namespace ink {

std::string_view toName(BrushKind k);  // "solid", "paint", "air"
std::optional<BrushKind> brushKindFromName(std::string_view name);

}  // namespace ink
