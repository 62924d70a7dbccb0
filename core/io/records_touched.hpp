#pragma once
// Which of the file's records (project_records.hpp) an undoable edit changes, read from the
// edit itself: the strokes it took out and put in, the models its steps name, the orders when
// something joined, left or moved, and the scene, timeline, groups, deformation settings or
// tips when it holds them. The head (name, paper, nextId) is counted as changed by every edit:
// it is a line of text. The same keys whether the edit is applied or reverted.
#include <string>
#include <vector>

#include "core/doc/edit.hpp"

namespace ink::io {

/// Appends the keys of the records `edit` may change (some twice).
void recordsTouchedBy(const Edit& edit, std::vector<std::string>& keys);

}  // namespace ink::io
