#pragma once
// Every step of the format's migration table has its own test, as tldraw's record migrations
// do: each migration_<k>_to_<k+1>_test.cpp registers a case for its step, and the test
// MigrationSteps.<step> (migrations_test.cpp) is made from the table itself, so a step added
// without a case fails the suite instead of going untested.
#include <functional>
#include <string>

#include "core/base/result.hpp"
#include "core/doc/document.hpp"

namespace ink::test {

struct MigrationCase {
  int from;          // the step from -> from + 1
  std::string text;  // a version-`from` file that holds the fields the step adds
  /// Checks the document the step made of it (throughStep).
  std::function<void(const Document& migrated)> check;
};

/// Registers a case at static initialisation: `const bool registered = registerMigrationCase(...)`.
bool registerMigrationCase(MigrationCase c);
/// The case registered for the step from `from`, or nullptr.
const MigrationCase* migrationCase(int from);

/// What the real table's step from -> from + 1 alone makes of a version-`from` file: read by
/// the project reader with only that step's fields unknown, then the step's fill. No later
/// step runs, so what this one writes is seen before later ones build on it.
Result<Document> throughStep(int from, const std::string& text);

}  // namespace ink::test
