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

// Format 3 gives these stroke fields a meaning; in format 2 they were unknown and meant nothing.
void dropBrushFields(json& stroke) {
  if (!stroke.is_object()) return;
  stroke.erase("flow");
  if (auto style = stroke.find("style"); style != stroke.end() && style->is_object()) style->erase("brush");
}

// 2 -> 3: format 3 adds brushes (per stroke, with airbrush flow), embedded brush tips, point
// groups (of the sketch layer and of each model, posed per instance) and the deformation
// settings. A format-2 file has none: the same fields in it are dropped or replaced, never
// interpreted, and the settings are spelt out here so the step means the same forever.
std::string twoToThree(json& p) {
  if (auto strokes = p.find("strokes"); strokes != p.end() && strokes->is_array())
    for (json& s : *strokes) dropBrushFields(s);
  if (auto models = p.find("models"); models != p.end() && models->is_array()) {
    for (json& m : *models) {
      if (!m.is_object()) continue;
      m["groups"] = json::array();
      auto extremes = m.find("extremes");
      if (extremes == m.end() || !extremes->is_array()) continue;
      for (json& e : *extremes) {
        if (!e.is_object()) continue;
        if (auto curves = e.find("curves"); curves != e.end() && curves->is_array())
          for (json& c : *curves) dropBrushFields(c);
      }
    }
  }
  if (auto scene = p.find("scene"); scene != p.end() && scene->is_object())
    if (auto instances = scene->find("instances"); instances != scene->end() && instances->is_array())
      for (json& i : *instances)
        if (i.is_object()) i.erase("groupAngles");
  p["groups"] = json::array();
  p["tips"] = json::array();
  json deform = json::object();
  deform["cellsX"] = 8;
  deform["cellsY"] = 8;
  deform["segments"] = 8;
  deform["local"] = true;
  deform["reach"] = 80;
  p["deform"] = deform;
  return {};
}
// 3 -> 4: format 4 adds skeletons (level 2): each model's bones, bindings and order overrides,
// extremes drawn for bound parts, and each instance's bone pose. A format-3 file has none, and
// nothing needs adding (no skeleton means an unrigged model); the same fields in it were
// unknown to its readers and meant nothing, so they are dropped, never interpreted.
std::string threeToFour(json& p) {
  if (auto models = p.find("models"); models != p.end() && models->is_array()) {
    for (json& m : *models) {
      if (!m.is_object()) continue;
      m.erase("skeleton");
      auto extremes = m.find("extremes");
      if (extremes == m.end() || !extremes->is_array()) continue;
      for (json& e : *extremes)
        if (e.is_object()) e.erase("partCoords");
    }
  }
  if (auto scene = p.find("scene"); scene != p.end() && scene->is_object())
    if (auto instances = scene->find("instances"); instances != scene->end() && instances->is_array())
      for (json& i : *instances)
        if (i.is_object()) i.erase("bonePoses");
  return {};
}
}  // namespace

const Migrations& projectMigrations() {
  static const Migrations table{
      1, {{1, "models, scene and timeline added; strokes may be hidden", oneToTwo},
          {2, "brushes, brush tips, point groups and deformation settings added", twoToThree},
          {3, "skeletons, extremes drawn for bound parts and bone poses added", threeToFour}}};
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
