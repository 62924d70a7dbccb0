// Saving format 2's models (one curve per line, as the sketch layer; format 3 adds their groups),
// scene (and format 3's group angles) and timeline; format 4's skeletons, part coords and bone
// poses go in where skeleton_writer.cpp says.
#include <algorithm>

#include "core/anim/key_names.hpp"
#include "core/io/file_quantities.hpp"
#include "core/io/instance_fields.hpp"
#include "core/io/load_limits.hpp"
#include "core/io/project_writer_parts.hpp"
#include "core/io/utf8.hpp"
#include "core/model/channel_names.hpp"

namespace ink::io {

namespace {
void name(TextOut& out, const std::string& text) { out.string(validUtf8Prefix(text, kMaxNameBytes)); }

void values(TextOut& out, std::initializer_list<double> vs, Quantity q) {
  out.raw("[");
  bool first = true;
  for (double v : vs) {
    if (!first) out.raw(",");
    first = false;
    out.quantity(v, q);
  }
  out.raw("]");
}

// A name from the shared tables (channel_names.hpp, key_names.hpp), quoted.
void quotedName(TextOut& out, std::string_view n) {
  out.raw("\"");
  out.raw(n);
  out.raw("\"");
}

void channel(TextOut& out, const Channel& c) {
  out.raw("{\"id\":");
  out.string(c.id);
  out.raw(",\"name\":");
  name(out, c.name);
  out.raw(",\"kind\":");
  quotedName(out, toName(c.kind));
  out.raw(",\"min\":");
  out.quantity(c.min, kChannelValue);
  out.raw(",\"max\":");
  out.quantity(c.max, kChannelValue);
  out.raw(",\"default\":");
  out.quantity(c.defaultValue, kChannelValue);
  writeChannelParts(out, c.partIds);
  out.raw("}");
}

void part(TextOut& out, const Part& p) {
  out.raw("{\"id\":");
  out.string(p.id);
  out.raw(",\"name\":");
  name(out, p.name);
  out.raw(",\"curves\":[");
  for (std::size_t i = 0; i < p.curveIds.size(); ++i) {
    if (i) out.raw(",");
    out.string(p.curveIds[i]);
  }
  out.raw("]}");
}

void extreme(TextOut& out, const Extreme& e) {
  out.raw("{\"id\":");
  out.string(e.id);
  out.raw(",\"coords\":[");
  for (std::size_t i = 0; i < e.coords.size(); ++i) {
    if (i) out.raw(",");
    out.quantity(e.coords[i], kChannelValue);
  }
  out.raw("]");
  writePartCoords(out, e.partCoords);
  writeGenerated(out, e.generated);
  out.raw(",\"curves\":[");
  for (std::size_t i = 0; i < e.curves.size(); ++i) {
    out.raw(i ? ",\n" : "\n");
    writeStroke(out, e.curves[i]);
  }
  out.raw(e.curves.empty() ? "]}" : "\n]}");
}

void model(TextOut& out, const DocumentModel& m) {
  out.raw("{\"id\":");
  out.string(m.id);
  out.raw(",\"name\":");
  name(out, m.name);
  out.raw(",\"blend\":");
  quotedName(out, toName(m.blend));
  out.raw(",\n\"channels\":[");
  for (std::size_t i = 0; i < m.channels.size(); ++i) {
    if (i) out.raw(",");
    channel(out, m.channels[i]);
  }
  out.raw("],\n\"parts\":[");
  for (std::size_t i = 0; i < m.parts.size(); ++i) {
    if (i) out.raw(",");
    part(out, m.parts[i]);
  }
  out.raw("],\n\"groups\":");
  static const std::vector<Stroke> kNoCurves;
  writeGroups(out, m.groups, m.extremes.empty() ? kNoCurves : m.extremes[0].curves);  // every extreme has the same curves
  writeSkeleton(out, m.skeleton, m.channels);
  writeTree(out, m);
  writeEmotionGroups(out, m.emotionGroups);
  writeGas(out, m);
  writeApprox(out, m);
  out.raw(",\n\"extremes\":[");
  for (std::size_t i = 0; i < m.extremes.size(); ++i) {
    out.raw(i ? ",\n" : "\n");
    extreme(out, m.extremes[i]);
  }
  out.raw(m.extremes.empty() ? "]}" : "\n]}");
}

void key(TextOut& out, const Key& k) {
  out.raw("{\"frame\":");
  out.quantity(k.frame, kFrame);
  out.raw(",\"value\":");
  out.quantity(k.value, kKeyValue);
  out.raw(",\"interpolation\":");
  quotedName(out, toName(k.interpolation));
  // Zero is the default: written only when set, whatever the interpolation, so nothing is lost.
  const std::pair<const char*, double> tcb[] = {
      {",\"tension\":", k.tension}, {",\"continuity\":", k.continuity}, {",\"bias\":", k.bias}};
  for (auto [field, v] : tcb) {
    if (gridSteps(v, kTcb) == 0) continue;
    out.raw(field);
    out.quantity(v, kTcb);
  }
  out.raw("}");
}
}  // namespace

bool keysInFileOrderAlready(const std::vector<Key>& keys) {
  for (std::size_t i = 1; i < keys.size(); ++i)
    if (gridSteps(keys[i].frame, kFrame) <= gridSteps(keys[i - 1].frame, kFrame)) return false;
  return true;
}

std::vector<Key> keysInFileOrder(const std::vector<Key>& keys) {
  std::vector<Key> sorted = keys;
  auto frame = [](const Key& k) { return gridSteps(k.frame, kFrame); };
  std::stable_sort(sorted.begin(), sorted.end(), [&](const Key& a, const Key& b) { return frame(a) < frame(b); });
  std::vector<Key> out;
  out.reserve(sorted.size());
  for (const Key& k : sorted) {
    if (!out.empty() && frame(out.back()) == frame(k)) out.back() = k;  // the later one wins
    else out.push_back(k);
  }
  return out;
}

void writeModel(TextOut& out, const DocumentModel& m) { model(out, m); }

void writeModels(TextOut& out, const std::vector<DocumentModel>& models) {
  out.raw("[");
  for (std::size_t i = 0; i < models.size(); ++i) {
    out.raw(i ? ",\n" : "\n");
    model(out, models[i]);
  }
  out.raw(models.empty() ? "]" : "\n]");
}

void writeScene(TextOut& out, const Scene& scene) {
  out.raw("{\"instances\":[");
  for (std::size_t i = 0; i < scene.instances.size(); ++i) {
    const Instance& inst = scene.instances[i];
    out.raw(i ? ",\n" : "\n");
    out.raw("{\"id\":");
    out.string(inst.id);
    out.raw(",\"model\":");
    out.string(inst.modelId);
    out.raw(",\"position\":");
    values(out, {inst.position.x, inst.position.y, inst.position.z}, kPosition);
    out.raw(",\"orientation\":");
    values(out, {inst.orientation.yaw, inst.orientation.pitch, inst.orientation.roll}, kDegrees);
    const InstanceFields fields = fieldsOf(inst);
    out.raw(",\"channels\":{");
    for (std::size_t c = 0; c < fields.channels.size(); ++c) {
      if (c) out.raw(",");
      out.string(fields.channels[c].first);
      out.raw(":");
      out.quantity(fields.channels[c].second, kChannelValue);
    }
    out.raw("}");
    if (!fields.groupAngles.empty()) {  // only instances of models with groups turn them
      out.raw(",\"groupAngles\":{");
      for (std::size_t g = 0; g < fields.groupAngles.size(); ++g) {
        if (g) out.raw(",");
        out.string(fields.groupAngles[g].first);
        out.raw(":");
        out.quantity(fields.groupAngles[g].second, kDegrees);
      }
      out.raw("}");
    }
    writeBonePoses(out, fields.bonePoses);
    out.raw("}");
  }
  out.raw(scene.instances.empty() ? "]" : "\n]");
  const Camera& cam = scene.camera;
  out.raw(",\n\"camera\":{\"position\":");
  values(out, {cam.position.x, cam.position.y, cam.position.z}, kPosition);
  out.raw(",\"orientation\":");
  values(out, {cam.orientation.yaw, cam.orientation.pitch, cam.orientation.roll}, kDegrees);
  out.raw(",\"zoom\":");
  out.quantity(cam.zoom, kZoom);
  const CameraOutput& o = cam.output;
  out.raw(",\"output\":{\"width\":");
  out.integer(std::clamp(o.width, kMinOutputSide, kMaxOutputSide));
  out.raw(",\"height\":");
  out.integer(std::clamp(o.height, kMinOutputSide, kMaxOutputSide));
  out.raw(",\"background\":");
  out.string(toName(o.background));
  out.raw(o.safeArea ? ",\"safeArea\":true}}}" : ",\"safeArea\":false}}}");
}

void writeTimeline(TextOut& out, const Timeline& timeline) {
  const int fps = timeline.fps == 12 || timeline.fps == 25 || timeline.fps == 30 ? timeline.fps : 24;
  out.raw("{\"fps\":");
  out.integer(fps);
  out.raw(",\"frameCount\":");
  out.integer(std::clamp(timeline.frameCount, 1, kMaxFrameCount));
  out.raw(",\"tracks\":[");
  for (std::size_t i = 0; i < timeline.tracks.size(); ++i) {
    const Track& t = timeline.tracks[i];
    out.raw(i ? ",\n" : "\n");
    out.raw("{\"object\":");
    out.string(t.target.object);
    out.raw(",\"property\":");
    out.string(t.target.property);
    out.raw(",\"keys\":[");
    auto write = [&](const std::vector<Key>& keys) {
      for (std::size_t k = 0; k < keys.size(); ++k) {
        if (k) out.raw(",");
        key(out, keys[k]);
      }
    };
    if (keysInFileOrderAlready(t.keys)) write(t.keys);
    else write(keysInFileOrder(t.keys));
    out.raw("]}");
  }
  out.raw(timeline.tracks.empty() ? "]" : "\n]");
  if (!timeline.motionPaths.empty()) writeMotionPaths(out, timeline.motionPaths);
  out.raw("}");
}

}  // namespace ink::io
