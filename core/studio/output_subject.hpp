#pragma once
// What an output frame shows: the camera's picture of the scene; a project without a scene (its
// drawing on the sketch layer only, say a sheet of key poses) hands in its sketch as a still, seen
// through the same field, so a drawing can be exported too. A project with neither is refused.
#include <string_view>

#include "core/doc/document.hpp"

namespace ink {

inline bool outputShowsSketch(const Document& doc) { return doc.scene.instances.empty(); }

/// Why there is nothing to hand in, or empty when there is something.
inline std::string_view nothingToOutput(const Document& doc) {
  if (doc.scene.instances.empty() && doc.strokes.empty())
    return "there is nothing to export: draw something, or place a model in the scene (+ Instance)";
  return {};
}

}  // namespace ink
