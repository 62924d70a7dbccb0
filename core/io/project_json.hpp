#pragma once
// The project file: a Document to JSON text and back (docs/file-format.md). Loading never
// throws, aborts or half-applies: it returns the new Document or an error naming where in the
// file and what, e.g. "strokes[3].path.points: expected 3n+1 control points (x, y pairs), got 8
// points", so the caller's open project stays as it was.
#include <string>
#include <string_view>

#include "core/base/result.hpp"
#include "core/doc/document.hpp"
#include "core/io/load_limits.hpp"

namespace ink {

namespace io {
struct Migrations;
}

/// Current version of the file format (docs/file-format.md).
inline constexpr int kFormatVersion = 11;

/// The document, or why the file was refused (the message starts with the path in the file).
using LoadResult = Result<Document>;

struct LoadOptions {
  io::LoadLimits limits;
  const io::Migrations* migrations = nullptr;  // nullptr: the format's own table
};

/// Compact JSON; numbers on the grids of core/io/file_quantities.hpp, so
/// loadProject(saveProject(d)).value() == io::onFileGrid(d).
std::string saveProject(const Document& doc);
LoadResult loadProject(std::string_view text);
LoadResult loadProject(std::string_view text, const LoadOptions& options);

}  // namespace ink
