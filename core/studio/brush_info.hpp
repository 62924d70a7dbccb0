#pragma once
// The pen's brush and the project's brush tips as the Brush section shows them.
#include <string>

#include "core/base/fields.hpp"

namespace ink {

struct BrushStyleInfo {
  std::string kind;  // "solid", "paint" or "air"
  double softness = 0, spacing = 0, flowRate = 0, jitter = 0;
  std::string tipId;
  double opacity = 1;  // the colour's alpha
  bool tiltTurns = false;
  double tiltStretch = 0;
  static constexpr auto fields() {
    return std::tuple{field("kind", &BrushStyleInfo::kind),         field("softness", &BrushStyleInfo::softness),
                      field("spacing", &BrushStyleInfo::spacing),   field("flowRate", &BrushStyleInfo::flowRate),
                      field("jitter", &BrushStyleInfo::jitter),     field("tipId", &BrushStyleInfo::tipId),
                      field("opacity", &BrushStyleInfo::opacity),   field("tiltTurns", &BrushStyleInfo::tiltTurns),
                      field("tiltStretch", &BrushStyleInfo::tiltStretch)};
  }
  bool operator==(const BrushStyleInfo&) const = default;
};

struct TipInfo {
  std::string id, name;
  int width = 0, height = 0;
  static constexpr auto fields() {
    return std::tuple{field("id", &TipInfo::id), field("name", &TipInfo::name), field("width", &TipInfo::width),
                      field("height", &TipInfo::height)};
  }
  bool operator==(const TipInfo&) const = default;
};

}  // namespace ink
