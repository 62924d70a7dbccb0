// Saving: the Document as compact JSON, one stroke per line (stroke_writer.cpp), in the layout
// of project_layout.hpp. Field order puts format and version first, so readers know what they read
// before they read it; format 2's models, scene and timeline follow the sketch layer
// (model_writer.cpp), then format 3's groups, deformation settings and brush tips
// (group_writer.cpp, brush_writer.cpp).
#include <algorithm>

#include "core/io/load_limits.hpp"
#include "core/io/project_json.hpp"
#include "core/io/project_layout.hpp"
#include "core/io/project_writer_parts.hpp"
#include "core/io/stroke_ids.hpp"
#include "core/io/text_out.hpp"
#include "core/io/utf8.hpp"

namespace ink {

namespace io {
namespace {
// Typical file size: ~7 bytes per number written on the grids, plus the fixed fields.
std::size_t expectedBytes(const Document& doc) {
  std::size_t bytes = 1024 + doc.name.size();
  auto add = [&](const Stroke& s) {
    bytes += 600 + s.id.size() + 7 * (6 * s.samples.size() + 4 * s.path.points.size());
  };
  for (const Stroke& s : doc.strokes) add(s);
  for (const DocumentModel& m : doc.models)
    for (const Extreme& e : m.extremes)
      for (const Stroke& s : e.curves) add(s);
  for (const Track& t : doc.timeline.tracks) bytes += 64 + 48 * t.keys.size();
  for (const BrushTip& t : doc.tips) bytes += 64 + t.png.size() / 3 * 4;
  return bytes;
}
}  // namespace
}  // namespace io

void io::writeHead(TextOut& out, const Document& doc) {
  out.raw("{\"format\":\"inkbetween\",\"version\":");
  out.integer(kFormatVersion);
  out.raw(",\"name\":");
  out.string(io::validUtf8Prefix(doc.name, io::kMaxNameBytes));
  out.raw(",\"paper\":");
  io::writeColor(out, doc.paper);
  out.raw(",\"nextId\":");
  out.integer(std::int64_t(io::safeNextId(doc, doc.nextId)));
  out.raw(",\n\"sampleLayout\":[\"x\",\"y\",\"pressure\",\"tiltX\",\"tiltY\",\"timeMs\"]");
}

namespace {
// Every piece of the file straight from the document.
struct DocumentPieces {
  const Document& doc;
  void head(io::TextOut& out) const { io::writeHead(out, doc); }
  std::size_t strokeCount() const { return doc.strokes.size(); }
  void stroke(io::TextOut& out, std::size_t i) const { io::writeStroke(out, doc.strokes[i]); }
  std::size_t modelCount() const { return doc.models.size(); }
  void model(io::TextOut& out, std::size_t i) const { io::writeModel(out, doc.models[i]); }
  void scene(io::TextOut& out) const { io::writeScene(out, doc.scene); }
  void timeline(io::TextOut& out) const { io::writeTimeline(out, doc.timeline); }
  void groups(io::TextOut& out) const { io::writeGroups(out, doc.groups, doc.strokes); }
  void deform(io::TextOut& out) const { io::writeDeform(out, doc.deform); }
  void tips(io::TextOut& out) const { io::writeTips(out, doc.tips); }
};
}  // namespace

std::string saveProject(const Document& doc) {
  io::TextOut out;
  out.reserve(io::expectedBytes(doc));
  io::writeProjectLayout(out, DocumentPieces{doc});
  return out.take();
}

}  // namespace ink
