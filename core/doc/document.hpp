#pragma once
// The open project: strokes in drawing order (back to front) and the paper they sit on.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/stroke/stroke.hpp"

namespace ink {

struct Document {
  std::string name = "untitled";
  Rgba paper{1, 1, 1, 1};
  std::vector<Stroke> strokes;  // drawing order: later strokes cover earlier ones
  std::uint64_t nextId = 1;     // source of fresh stroke ids ("s<N>")

  std::string newStrokeId() { return "s" + std::to_string(nextId++); }
  /// Index of the stroke with this id, if any.
  std::optional<std::size_t> indexOf(const std::string& id) const;
  bool operator==(const Document&) const = default;
};

}  // namespace ink
