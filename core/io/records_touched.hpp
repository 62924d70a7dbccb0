#pragma once
// Which of the file's records (project_records.hpp) an undoable edit changes, read from the
// edit itself: the strokes it took out and put in, the models its steps name, the orders when
// something joined, left or moved, and the scene, timeline, groups, deformation settings or
// tips when it holds them. The head (name, paper, nextId) is counted as changed by every edit:
// it is a line of text. The same keys whether the edit is applied or reverted.
#include <cstddef>
#include <string>
#include <vector>

#include "core/doc/edit.hpp"

namespace ink::io {

/// The sketch layer as it is now (the edit applied or reverted), as far as records depend on it.
struct SketchNow {
  std::size_t strokes = 0;  // for the chunks of its drawing order
  bool hasGroups = false;   // its groups' text leaves out spans on curves it lacks
};

/// Appends the keys of the records `edit` may change (some twice): of the sketch layer's drawing
/// order, the chunks from the first place the edit touched to the end (a key past the end is a
/// chunk gone), and the count of chunks when it may have moved.
void recordsTouchedBy(const Edit& edit, SketchNow sketch, std::vector<std::string>& keys);

}  // namespace ink::io
