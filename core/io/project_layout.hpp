#pragma once
// The project file's layout, written once for both writers of it: saveProject, which takes
// each piece from the document, and the autosave's assembly (project_records.hpp), which
// takes each piece's text from a record. Both then give the very same bytes.
//
// `Pieces` provides head(out) (the top-level fields before the strokes), strokeCount(),
// stroke(out, i), modelCount(), model(out, i), and scene, timeline, groups, deform, tips(out).
#include <cstddef>

#include "core/io/text_out.hpp"

namespace ink::io {

template <class Pieces>
void writeProjectLayout(TextOut& out, const Pieces& p) {
  p.head(out);
  out.raw(",\n\"strokes\":[");
  const std::size_t strokes = p.strokeCount();
  for (std::size_t i = 0; i < strokes; ++i) {
    out.raw(i ? ",\n" : "\n");
    p.stroke(out, i);
  }
  out.raw("\n],\n\"models\":[");
  const std::size_t models = p.modelCount();
  for (std::size_t i = 0; i < models; ++i) {
    out.raw(i ? ",\n" : "\n");
    p.model(out, i);
  }
  out.raw(models ? "\n]" : "]");
  out.raw(",\n\"scene\":");
  p.scene(out);
  out.raw(",\n\"timeline\":");
  p.timeline(out);
  out.raw(",\n\"groups\":");
  p.groups(out);
  out.raw(",\n\"deform\":");
  p.deform(out);
  out.raw(",\n\"tips\":");  // last: the largest lines of the file
  p.tips(out);
  out.raw("}\n");
}

}  // namespace ink::io
