#pragma once
// Old files always open: each format version k has one migration step that turns a version-k
// project (as a JSON tree) into a version k+1 project. Loading an old file runs the steps in
// order up to the current version and then reads the result like any current file.
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace ink::io {

struct MigrationStep {
  int from;                 // the version this step reads; it writes from + 1
  std::string what;         // one line: what changed, for messages and docs
  // Rewrites the project in place; returns "" on success or what was wrong with the input.
  std::function<std::string(nlohmann::json& project)> apply;
};

struct Migrations {
  int oldest = 1;                   // oldest version that can be opened
  std::vector<MigrationStep> steps; // steps[i].from == oldest + i
  int current() const { return oldest + int(steps.size()); }
};

/// The format's migration table, from version 1 (the first published format): 1 -> 2 adds
/// empty models, a default scene and a 24 fps timeline; 2 -> 3 adds no groups, no tips and the
/// default deformation settings (every stroke keeps the solid line); 3 -> 4 adds nothing (no
/// skeletons, no part extremes, no bone poses). A format bump adds one step here (with
/// its own test) and raises kFormatVersion.
const Migrations& projectMigrations();

struct MigrationResult {
  bool ok = false;
  std::string error;
};

/// Runs the steps from fromVersion up to table.current(), setting "version" after each one.
/// The project is only meaningful when ok.
MigrationResult migrate(nlohmann::json& project, int fromVersion, const Migrations& table);

}  // namespace ink::io
