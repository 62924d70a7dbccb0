// Saving: the Document as compact JSON, one stroke per line, in the layout of
// project_layout.hpp. Field order puts format and version first, so readers know what they read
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

void color(TextOut& out, const Rgba& c) {
  char* p = out.room(4 * TextOut::kMaxNumberChars + 5);
  *p++ = '[';
  const float channels[] = {c.r, c.g, c.b, c.a};
  for (int i = 0; i < 4; ++i) {
    if (i) *p++ = ',';
    p = TextOut::writeGrid(p, io::gridSteps(double(channels[i]), io::kFraction), io::kFraction.decimals);
  }
  *p++ = ']';
  out.advance(p);
}

void boolean(TextOut& out, bool b) { out.raw(b ? "true" : "false"); }

// A flat array of numbers, each on its quantity's grid.
template <class T, class Get>
void numbers(TextOut& out, const std::vector<T>& items, int perItem, Get&& get) {
  char* p = out.room(items.size() * std::size_t(perItem) * (TextOut::kMaxNumberChars + 1) + 2);
  *p++ = '[';
  bool first = true;
  for (const T& item : items) {
    for (int k = 0; k < perItem; ++k) {
      if (!first) *p++ = ',';
      first = false;
      auto [v, q] = get(item, k);
      p = TextOut::writeGrid(p, io::gridSteps(double(v), q), q.decimals);
    }
  }
  *p++ = ']';
  out.advance(p);
}

const char* deviceName(Device d) {
  switch (d) {
    case Device::Mouse: return "mouse";
    case Device::Touch: return "touch";
    case Device::Pen: break;
  }
  return "pen";
}

}  // namespace

void writeStroke(TextOut& out, const Stroke& s) {
  out.raw("{\"id\":");
  out.string(s.id);
  out.raw(",\"device\":\"");
  out.raw(deviceName(s.device));
  out.raw("\",\"closed\":");
  boolean(out, s.closed);
  if (!s.visible) out.raw(",\"visible\":false");  // written only when hidden: v1 strokes look the same

  out.raw(",\"style\":{\"color\":");
  color(out, s.style.color);
  out.raw(",\"fill\":");
  if (s.style.fill) color(out, *s.style.fill);
  else out.raw("null");
  const PressureCurve& pc = s.style.pressure;
  out.raw(",\"pressure\":{\"enabled\":");
  boolean(out, pc.enabled);
  out.raw(",\"minWidth\":");
  out.quantity(pc.minWidth, kWidth);
  out.raw(",\"maxWidth\":");
  out.quantity(pc.maxWidth, kWidth);
  out.raw(",\"gamma\":");
  out.quantity(pc.gamma, kGamma);
  out.raw(",\"drivesOpacity\":");
  boolean(out, pc.drivesOpacity);
  out.raw(",\"minOpacity\":");
  out.quantity(pc.minOpacity, kFraction);
  out.raw("}");
  writeBrush(out, s.style.brush);

  out.raw("},\"fit\":{\"tolerance\":");
  out.quantity(s.fit.tolerance, kTolerance);
  out.raw(",\"cornerAngle\":");
  out.quantity(s.fit.cornerAngle, kAngle);
  out.raw(",\"stabiliser\":");
  out.quantity(s.fit.stabiliser, kFraction);
  out.raw(",\"fitterVersion\":");
  out.integer(std::clamp(s.fit.fitterVersion, 0, kMaxFitterVersion));

  out.raw("},\"path\":{\"points\":");
  numbers(out, s.path.points, 2, [](const Vec2& p, int k) { return std::pair(p[k], kPosition); });
  out.raw(",\"widths\":");
  numbers(out, s.path.widths, 1, [](float w, int) { return std::pair(double(w), kWidth); });
  out.raw(",\"alphas\":");
  numbers(out, s.path.alphas, 1, [](float a, int) { return std::pair(double(a), kFraction); });
  out.raw("},\"samples\":");
  numbers(out, s.samples, 6, [](const Sample& p, int k) {
    switch (k) {
      case 0: return std::pair(p.x, kPosition);
      case 1: return std::pair(p.y, kPosition);
      case 2: return std::pair(double(p.pressure), kFraction);
      case 3: return std::pair(double(p.tiltX), kTilt);
      case 4: return std::pair(double(p.tiltY), kTilt);
      default: return std::pair(p.time, kTime);
    }
  });
  writeFlow(out, s.flow);
  writeLean(out, s.lean);
  out.raw("}");
}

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
  io::color(out, doc.paper);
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
