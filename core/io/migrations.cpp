#include "core/io/migrations.hpp"

namespace ink::io {

namespace {
using nlohmann::json;

// 1 -> 2: format 2 adds the 2.5D models, the scene and the timeline, and lets a stroke be
// hidden. A version-1 file has none of them; a field of those names in it was unknown to its
// readers and meant nothing, so it is replaced, not interpreted. The defaults are spelt out
// here, not taken from the structs, so the step means the same forever.
std::string oneToTwo(json& p) {
  if (auto strokes = p.find("strokes"); strokes != p.end() && strokes->is_array())
    for (json& s : *strokes)
      if (s.is_object()) s.erase("visible");
  p["models"] = json::array();
  json camera = json::object();
  camera["position"] = json::array({0, 0, -1000});
  camera["orientation"] = json::array({0, 0, 0});
  camera["zoom"] = 1;
  p["scene"] = json::object();
  p["scene"]["instances"] = json::array();
  p["scene"]["camera"] = camera;
  p["timeline"] = json::object();
  p["timeline"]["fps"] = 24;
  p["timeline"]["frameCount"] = 48;
  p["timeline"]["tracks"] = json::array();
  return {};
}
}  // namespace

const Migrations& projectMigrations() {
  static const Migrations table{
      1, {{1, "models, scene and timeline added; strokes may be hidden", oneToTwo}}};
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
