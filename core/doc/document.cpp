#include "core/doc/document.hpp"

namespace ink {

std::optional<std::size_t> Document::indexOf(const std::string& id) const {
  for (std::size_t i = 0; i < strokes.size(); ++i)
    if (strokes[i].id == id) return i;
  return std::nullopt;
}

bool isBlank(const Document& d) {
  Document fresh;
  fresh.nextId = d.nextId;
  return d == fresh;
}

}  // namespace ink
