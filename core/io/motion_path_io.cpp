// Format 7: the timeline's drawn arcs of motion, {instance, drawn, curve} each (scene px as flat
// x, y arrays). Written only when there are any; read and checked here (the curve must be a
// usable path; the instance must exist and have one path).
#include <unordered_set>

#include "core/io/file_quantities.hpp"
#include "core/io/project_reader.hpp"
#include "core/io/project_writer_parts.hpp"

namespace ink::io {

namespace {

void points(TextOut& out, const std::vector<Vec2>& pts) {
  out.raw("[");
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (i) out.raw(",");
    out.quantity(pts[i].x, kPosition);
    out.raw(",");
    out.quantity(pts[i].y, kPosition);
  }
  out.raw("]");
}

}  // namespace

void writeMotionPaths(TextOut& out, const std::vector<MotionPath>& paths) {
  out.raw(",\"motionPaths\":[");
  for (std::size_t i = 0; i < paths.size(); ++i) {
    out.raw(i ? ",\n{\"instance\":" : "\n{\"instance\":");
    out.string(paths[i].instance);
    out.raw(",\"drawn\":");
    points(out, paths[i].drawn);
    out.raw(",\"curve\":");
    points(out, paths[i].curve);
    out.raw("}");
  }
  out.raw("\n]");
}

bool ProjectReader::readMotionPath(MotionPath& out) {
  static constexpr std::string_view kNames[] = {"instance", "drawn", "curve"};
  if (!expectKind(JsonKind::Object, "a motion path {instance, drawn, curve}")) return false;
  std::uint32_t seen = 0;
  auto onField = [&](int field) {
    switch (field) {
      case 0: return readIdText(out.instance);
      case 1: return readPoints(out.drawn);
      default: return readPoints(out.curve);
    }
  };
  if (!readFields(kNames, seen, onField)) return false;
  if (!(seen & 1u)) return missing("instance");
  if (!(seen & 4u)) return missing("curve");
  if (std::string why = motionCurveProblem(out.curve); !why.empty()) {
    Scope s(*this, "curve");
    return fail(why);
  }
  if (out.drawn.size() > kMaxMotionPathPoints) {
    Scope s(*this, "drawn");
    return fail("a path is drawn with at most " + std::to_string(kMaxMotionPathPoints) + " points");
  }
  for (Vec2 p : out.drawn)
    if (std::abs(p.x) > kMaxMotionPathExtent || std::abs(p.y) > kMaxMotionPathExtent) {
      Scope s(*this, "drawn");
      return fail("a path's points are within ±1000000 scene px");
    }
  return true;
}

bool ProjectReader::checkMotionPaths(const Document& doc) {
  std::unordered_set<std::string_view> instances, withPath;
  for (const Instance& i : doc.scene.instances) instances.insert(i.id);
  Scope timeline(*this, "timeline");
  Scope list(*this, "motionPaths");
  for (std::size_t k = 0; k < doc.timeline.motionPaths.size(); ++k) {
    const std::string& id = doc.timeline.motionPaths[k].instance;
    Scope here(*this, k);
    Scope s(*this, "instance");
    if (!instances.count(id)) return fail("no instance \"" + id + "\" in the scene");
    if (!withPath.insert(id).second) return fail("instance \"" + id + "\" has another path before this one");
  }
  return true;
}

}  // namespace ink::io
