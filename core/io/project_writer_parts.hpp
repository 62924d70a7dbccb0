#pragma once
// The pieces of the writer (project_writer.cpp: top level and strokes; model_writer.cpp: format
// 2's models, scene and timeline), each appending compact JSON on the file grids.
#include <vector>

#include "core/doc/document.hpp"
#include "core/io/text_out.hpp"

namespace ink::io {

void writeStroke(TextOut& out, const Stroke& s);
void writeModels(TextOut& out, const std::vector<Model>& models);
void writeScene(TextOut& out, const Scene& scene);
void writeTimeline(TextOut& out, const Timeline& timeline);

/// Keys as the file holds them: in frame order on the frame grid, one per frame (of keys that
/// land on the same frame, the later in the list wins). Also used by onFileGrid.
std::vector<Key> keysInFileOrder(const std::vector<Key>& keys);
bool keysInFileOrderAlready(const std::vector<Key>& keys);

}  // namespace ink::io
