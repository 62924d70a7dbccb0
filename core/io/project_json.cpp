// Loading: size check, then the streaming reader; files of an older version go through the
// migration table (as a JSON tree) and are then read like current ones.
#include "core/io/project_json.hpp"

#include "core/io/migrations.hpp"
#include "core/io/old_file_check.hpp"
#include "core/io/project_reader.hpp"

namespace ink {

namespace {
LoadResult refused(std::string error) { return {false, std::move(error), {}}; }

LoadResult loadMigrated(std::string_view text, int fromVersion, const LoadOptions& options,
                        const io::Migrations& table) {
  // The reader stopped at the header: check the whole text (syntax, nesting depth, numbers,
  // repeated fields) before nlohmann builds a tree of it.
  std::string problem = io::checkOldFileText(text, options.limits.maxDepth);
  if (!problem.empty()) return refused(problem);
  nlohmann::json tree = nlohmann::json::parse(text, nullptr, false);
  if (tree.is_discarded()) return refused("top level: malformed JSON");
  io::MigrationResult m = io::migrate(tree, fromVersion, table);
  if (!m.ok) return refused("version: cannot open format " + std::to_string(fromVersion) + ": " + m.error);
  std::string current = tree.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  io::ProjectReader reader(current, options.limits, kFormatVersion, kFormatVersion);
  Document doc;
  if (reader.read(doc) != io::ProjectReader::Outcome::Read)
    return refused(reader.error() + " (after migrating from format " + std::to_string(fromVersion) + ")");
  return {true, {}, std::move(doc)};
}
}  // namespace

LoadResult loadProject(std::string_view text) { return loadProject(text, LoadOptions{}); }

LoadResult loadProject(std::string_view text, const LoadOptions& options) {
  // Before anything else, and without touching the text: a huge file costs nothing to refuse.
  if (text.size() > options.limits.maxTextBytes)
    return refused("top level: the text is " + std::to_string(text.size()) + " bytes, more than the limit of " +
                   std::to_string(options.limits.maxTextBytes));
  const io::Migrations& table = options.migrations ? *options.migrations : io::projectMigrations();
  if (table.current() != kFormatVersion)
    return refused("internal: the migration table ends at format " + std::to_string(table.current()) +
                   ", the reader reads " + std::to_string(kFormatVersion));
  io::ProjectReader reader(text, options.limits, table.oldest, kFormatVersion);
  Document doc;
  switch (reader.read(doc)) {
    case io::ProjectReader::Outcome::Read: return {true, {}, std::move(doc)};
    case io::ProjectReader::Outcome::NeedsMigration:
      return loadMigrated(text, reader.fileVersion(), options, table);
    case io::ProjectReader::Outcome::Refused: break;
  }
  return refused(reader.error());
}

}  // namespace ink
