#pragma once
// Old files always open, read by the same streaming reader as current ones, without a tree of
// the file (docs/file-format.md, "Versioning and migration"). Each format version k has one
// step to k+1, at the level of the records: the fields k+1 gave a meaning to, which the reader
// leaves unread in a file of version k or older (they meant nothing there), and a fill that
// gives a document read from a version-k file what version k+1 holds for it.
#include <functional>
#include <string>
#include <vector>

#include "core/base/result.hpp"
#include "core/doc/document.hpp"
#include "core/io/format_fields.hpp"

namespace ink::io {

struct MigrationStep {
  int from;        // the version this step reads; it makes from + 1
  std::string what;  // one line: what changed, for messages and docs
  FieldSet added;  // the fields version from + 1 gave a meaning to
  // Turns a document read from a version-`from` file into one of version from + 1. Runs on a
  // fresh document that the caller drops when refused, so a refusal changes nothing the user has.
  std::function<Result<>(Document& doc)> fill;
};

struct Migrations {
  int oldest = 1;                    // oldest version that can be opened
  std::vector<MigrationStep> steps;  // steps[i].from == oldest + i
  int current() const { return oldest + int(steps.size()); }
  /// The fields a file of `version` does not know: those added by the steps from it on.
  FieldSet unknownIn(int version) const;
};

/// The format's migration table, from version 1 (the first published format): 1 -> 2 adds
/// empty models, a default scene and a 24 fps timeline; 2 -> 3 adds no groups, no tips and the
/// default deformation settings (every stroke keeps the solid line); 3 -> 4 adds nothing (no
/// skeletons, no part extremes, no bone poses); 4 -> 5 gives the camera a 1280x720 output on
/// the paper colour, safe areas shown; 5 -> 6 turns tilt off on every brush and turns the
/// airbrush's resting flow dabs into flow ticks (the same paint); 6 -> 7 gives every point group
/// free joint limits (off) and adds no drawn arcs of motion (migration_6_to_7.hpp); 7 -> 8 adds no
/// trees (no tree model, no element of the tree repository); 8 -> 9 adds no emotion channels,
/// emotion groups or generated marks (chapter 6); 9 -> 10 adds no gaseous phenomena (chapter 9);
/// 10 -> 11 adds no approximate 3D objects (chapter 5).
/// A format bump adds one step here (with its own
/// test, migration_<k>_to_<k+1>_test.cpp) and raises kFormatVersion.
const Migrations& projectMigrations();

/// Runs the fills from fromVersion up to table.current(), in order, each once. A refusal names
/// the step ("migrating format 2 to 3 (...): why").
Result<> migrate(Document& doc, int fromVersion, const Migrations& table);

}  // namespace ink::io
