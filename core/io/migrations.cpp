#include "core/io/migrations.hpp"

namespace ink::io {

const Migrations& projectMigrations() {
  static const Migrations table{1, {}};
  return table;
}

MigrationResult migrate(nlohmann::json& project, int fromVersion, const Migrations& table) {
  if (fromVersion < table.oldest || fromVersion > table.current())
    return {false, "no migration from format " + std::to_string(fromVersion) + " (this Inkbetween reads " +
                       std::to_string(table.oldest) + " to " + std::to_string(table.current()) + ")"};
  for (int v = fromVersion; v < table.current(); ++v) {
    const MigrationStep& step = table.steps[std::size_t(v - table.oldest)];
    if (step.from != v)
      return {false, "migration table is out of order: step " + std::to_string(v - table.oldest) +
                         " reads format " + std::to_string(step.from) + ", not " + std::to_string(v)};
    if (!project.is_object()) return {false, "expected a project object"};
    std::string error = step.apply(project);
    if (!error.empty())
      return {false, "migrating format " + std::to_string(v) + " to " + std::to_string(v + 1) + " (" +
                         step.what + "): " + error};
    if (!project.is_object()) return {false, "migration step " + std::to_string(v) + " broke the project"};
    project["version"] = v + 1;
  }
  return {true, {}};
}

}  // namespace ink::io
