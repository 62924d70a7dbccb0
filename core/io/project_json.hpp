#pragma once
// The project file: a Document to JSON text and back. Loading never throws, aborts or
// half-applies: it returns the new Document or an error naming where in the file and what.
#include <string>
#include <string_view>

#include "core/doc/document.hpp"

namespace ink {

/// Current version of the file format (docs/file-format.md).
inline constexpr int kFormatVersion = 1;

struct LoadResult {
  bool ok = false;
  std::string error;  // e.g. "strokes[3].path.points: expected 3n+1 numbers pairs, got 8"
  Document document;  // valid only when ok
};

std::string saveProject(const Document& doc);
LoadResult loadProject(std::string_view text);

}  // namespace ink
