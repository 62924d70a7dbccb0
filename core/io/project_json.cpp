// Loading: size check, then the streaming reader, for a file of any version it reads; a file of
// an older version then runs the migration steps from its version on (core/io/migrations.hpp).
#include "core/io/project_json.hpp"

#include "core/io/migrations.hpp"
#include "core/io/project_reader.hpp"
#include "core/io/stroke_ids.hpp"

namespace ink {

LoadResult loadProject(std::string_view text) { return loadProject(text, LoadOptions{}); }

LoadResult loadProject(std::string_view text, const LoadOptions& options) {
  // Before anything else, and without touching the text: a huge file costs nothing to refuse.
  if (text.size() > options.limits.maxTextBytes)
    return refuse("top level: the text is " + std::to_string(text.size()) + " bytes, more than the limit of " +
                   std::to_string(options.limits.maxTextBytes));
  const io::Migrations& table = options.migrations ? *options.migrations : io::projectMigrations();
  if (table.current() != kFormatVersion)
    return refuse("internal: the migration table ends at format " + std::to_string(table.current()) +
                   ", the reader reads " + std::to_string(kFormatVersion));
  io::ProjectReader reader(text, options.limits, table);
  Result<Document> read = reader.read();
  const int version = reader.fileVersion();
  const bool old = version >= 0 && version < kFormatVersion;
  // The paths are those of the file as it stands; its version says what they meant there.
  if (!read) return refuse(read.error() + (old ? " (a format-" + std::to_string(version) + " file)" : ""));
  Document doc = std::move(read).value();
  if (old) {
    if (Result<> m = io::migrate(doc, version, table); !m)
      return refuse("version: cannot open format " + std::to_string(version) + ": " + m.error());
    doc.nextId = io::safeNextId(doc, doc.nextId);  // in case a step added ids
  }
  return doc;
}

}  // namespace ink
