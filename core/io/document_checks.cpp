// Rules across the whole document, checked once every field is read (a reference may point
// forwards in the text): ids unique within their kind, curve ids owned by one drawing, the sketch
// layer's groups and tips (group_checks.cpp), instances naming models (and groups and bones of
// them), tracks naming the camera or an instance and a property it has.
#include <string_view>
#include <unordered_map>
#include <unordered_set>

#include "core/doc/keyable.hpp"
#include "core/doc/tree_keyable.hpp"
#include "core/io/project_reader.hpp"

namespace ink::io {

namespace {
using Index = std::unordered_map<std::string_view, std::size_t>;
std::string quoted(const std::string& id) { return "\"" + shown(id) + "\""; }
std::string at(std::size_t i) { return "[" + std::to_string(i) + "]"; }
// Per model, the ids of its groups: instances and tracks name them by the thousand.
using GroupIds = std::vector<std::unordered_set<std::string_view>>;
GroupIds groupIds(const Document& doc) {
  GroupIds out(doc.models.size());
  for (std::size_t m = 0; m < doc.models.size(); ++m)
    for (const PointGroup& g : doc.models[m].groups) out[m].insert(g.id);
  return out;
}
// Per model, the ids of its bones: three tracks per bone name them by the thousand too.
GroupIds boneIds(const Document& doc) {
  GroupIds out(doc.models.size());
  for (std::size_t m = 0; m < doc.models.size(); ++m)
    for (const Bone& b : doc.models[m].skeleton.bones) out[m].insert(b.id);
  return out;
}
}  // namespace

bool ProjectReader::checkDocument(const Document& doc) {
  return checkIdsAcrossModels(doc) && checkGroups(doc.groups, ids_, "in the sketch layer") &&
         checkTipReferences(doc) && checkInstances(doc) && checkTracks(doc) &&
         checkMotionPaths(doc) && checkPhenomena(doc);
}

bool ProjectReader::checkIdsAcrossModels(const Document& doc) {
  Index models, parts, extremes;
  std::unordered_map<std::string_view, std::size_t> curveOwner;  // curve id -> model index
  std::vector<std::string> partPlace, extremePlace;               // for "also ..." messages
  Scope list(*this, "models");
  for (std::size_t mi = 0; mi < doc.models.size(); ++mi) {
    const DocumentModel& m = doc.models[mi];
    Scope model(*this, mi);
    if (auto [it, fresh] = models.emplace(m.id, mi); !fresh) {
      Scope s(*this, "id");
      return fail("duplicate model id " + quoted(m.id) + " (also models" + at(it->second) + ".id)");
    }
    for (std::size_t p = 0; p < m.parts.size(); ++p) {
      if (auto [it, fresh] = parts.emplace(m.parts[p].id, partPlace.size()); !fresh) {
        Scope a(*this, "parts"), b(*this, p), c(*this, "id");
        return fail("duplicate part id " + quoted(m.parts[p].id) + " (also " + partPlace[it->second] + ".id)");
      }
      partPlace.push_back("models" + at(mi) + ".parts" + at(p));
    }
    for (std::size_t e = 0; e < m.extremes.size(); ++e) {
      if (auto [it, fresh] = extremes.emplace(m.extremes[e].id, extremePlace.size()); !fresh) {
        Scope a(*this, "extremes"), b(*this, e), c(*this, "id");
        return fail("duplicate extreme id " + quoted(m.extremes[e].id) + " (also " + extremePlace[it->second] + ".id)");
      }
      extremePlace.push_back("models" + at(mi) + ".extremes" + at(e));
    }
    if (m.extremes.empty()) continue;
    // Every extreme holds the same curve ids (checkModel), so the first one names them all.
    const auto& curves = m.extremes[0].curves;
    for (std::size_t c = 0; c < curves.size(); ++c) {
      const std::string& id = curves[c].id;
      std::string clash;
      if (auto s = ids_.find(id); s != ids_.end()) clash = "a sketch-layer stroke, strokes" + at(s->second);
      else if (auto [it, fresh] = curveOwner.emplace(id, mi); !fresh) clash = "a curve of models" + at(it->second);
      if (clash.empty()) continue;
      Scope a(*this, "extremes"), b(*this, std::size_t(0)), d(*this, "curves"), e(*this, c), f(*this, "id");
      return fail("id " + quoted(id) + " is also " + clash + " (a curve belongs to one drawing)");
    }
  }
  return true;
}

bool ProjectReader::checkInstances(const Document& doc) {
  Index models, instances;
  const GroupIds groups = groupIds(doc);
  for (std::size_t i = 0; i < doc.models.size(); ++i) models.emplace(doc.models[i].id, i);
  Scope scene(*this, "scene");
  Scope list(*this, "instances");
  for (std::size_t i = 0; i < doc.scene.instances.size(); ++i) {
    const Instance& inst = doc.scene.instances[i];
    const InstanceFields& fields = instanceFields_[i];
    Scope here(*this, i);
    if (auto [it, fresh] = instances.emplace(inst.id, i); !fresh) {
      Scope s(*this, "id");
      return fail("duplicate instance id " + quoted(inst.id) + " (also scene.instances" + at(it->second) + ".id)");
    }
    auto model = models.find(inst.modelId);
    if (model == models.end()) {
      Scope s(*this, "model");
      return fail("no model " + quoted(inst.modelId) + " in models");
    }
    const DocumentModel& m = doc.models[model->second];
    {
      Scope field(*this, "channels");
      for (const auto& [id, v] : fields.channels) {
        Scope s(*this, id);
        auto c = m.channelIndex(id);
        if (!c) return fail("no channel " + quoted(id) + " in model " + quoted(m.id));
        const Channel& ch = m.channels[*c];
        if (ch.kind != ChannelKind::Custom)
          return fail(quoted(id) + " is not a custom channel (yaw and pitch follow from the orientation)");
        if (v < ch.min || v > ch.max) return failRange(v, ch.min, ch.max);
      }
    }
    {
      Scope field(*this, "groupAngles");
      for (const auto& [id, v] : fields.groupAngles) {
        if (groups[model->second].count(id)) continue;
        Scope s(*this, id);
        return fail("no group " + quoted(id) + " in model " + quoted(m.id));
      }
    }
    if (!checkBonePoses(fields.bonePoses, m)) return false;
  }
  return true;
}

bool ProjectReader::checkTracks(const Document& doc) {
  Index models, instances;
  const GroupIds groups = groupIds(doc), bones = boneIds(doc);
  for (std::size_t i = 0; i < doc.models.size(); ++i) models.emplace(doc.models[i].id, i);
  for (std::size_t i = 0; i < doc.scene.instances.size(); ++i) instances.emplace(doc.scene.instances[i].id, i);
  std::unordered_map<std::string, std::size_t> targets;  // "object\nproperty" -> track index
  Scope timeline(*this, "timeline");
  Scope list(*this, "tracks");
  for (std::size_t t = 0; t < doc.timeline.tracks.size(); ++t) {
    const Track& track = doc.timeline.tracks[t];
    const TrackTarget& target = track.target;
    Scope here(*this, t);
    const bool camera = target.object == "camera";
    const DocumentModel* model = nullptr;
    if (!camera) {
      auto it = instances.find(target.object);
      if (it == instances.end()) {
        Scope s(*this, "object");
        return fail("no instance " + quoted(target.object) + " in the scene (expected \"camera\" or an instance id)");
      }
      auto m = models.find(doc.scene.instances[it->second].modelId);
      model = &doc.models[m->second];  // checkInstances made sure it exists
    }
    // The range of the property's values, and its name for messages.
    double lo = kPosition.lo, hi = kPosition.hi;
    const std::string& p = target.property;
    {
      Scope s(*this, "property");
      const std::optional<Keyable> parsed = parseKeyable(p);  // every level's grammar
      if (!parsed)
        return fail("unknown property " + quoted(p) +
                    " (expected position.x, position.y, position.z, yaw, pitch, roll, zoom, channel:<id>, group:<id>, "
                    "bone:<id>.yaw|.pitch|.roll, tree:detail or tree:wind.strength|.direction|.gusts)");
      const std::size_t mi = camera ? 0 : std::size_t(model - doc.models.data());
      switch (parsed->level) {
        case Keyable::Level::Scene:
          switch (parsed->scene.kind) {
            case PropertyKind::PositionX:
            case PropertyKind::PositionY:
            case PropertyKind::PositionZ: break;
            case PropertyKind::Yaw:
            case PropertyKind::Pitch:
            case PropertyKind::Roll: lo = kDegrees.lo, hi = kDegrees.hi; break;
            case PropertyKind::Zoom:
              if (!camera) return fail("\"zoom\" is a property of the camera only");
              lo = kZoom.lo, hi = kZoom.hi;
              break;
            case PropertyKind::Channel: {
              if (camera) return fail("the camera has no channels");
              const std::string& channel = parsed->scene.channel;
              auto c = model->channelIndex(channel);
              if (!c || model->channels[*c].kind != ChannelKind::Custom)
                return fail("no custom channel " + quoted(channel) + " in model " + quoted(model->id) +
                            " of instance " + quoted(target.object));
              lo = model->channels[*c].min, hi = model->channels[*c].max;
              break;
            }
          }
          break;
        case Keyable::Level::Group:
          if (camera) return fail("the camera has no groups");
          if (!groups[mi].count(parsed->id))
            return fail("no group " + quoted(parsed->id) + " in model " + quoted(model->id) + " of instance " +
                        quoted(target.object));
          lo = kDegrees.lo, hi = kDegrees.hi;
          break;
        case Keyable::Level::Tree:
          if (camera || !model->tree.isTree)
            return fail(quoted(p) + " keys a tree's look, and " +
                        (camera ? std::string("the camera") : "model " + quoted(model->id) + " of instance " + quoted(target.object)) +
                        " is not a tree");
          lo = treeProperty(p)->lo, hi = treeProperty(p)->hi;
          break;
        case Keyable::Level::Bone:
          if (camera) return fail("the camera has no bones");
          if (!bones[mi].count(parsed->id))
            return fail("no bone " + quoted(parsed->id) + " in model " + quoted(model->id) + " of instance " +
                        quoted(target.object));
          lo = kDegrees.lo, hi = kDegrees.hi;
          break;
      }
    }
    if (auto [it, fresh] = targets.emplace(target.object + '\n' + p, t); !fresh)
      return fail("another track animates " + quoted(target.object) + " " + p + " (tracks" + at(it->second) + ")");
    Scope keys(*this, "keys");
    for (std::size_t k = 0; k < track.keys.size(); ++k) {
      double v = track.keys[k].value;
      if (v >= lo && v <= hi) continue;
      Scope a(*this, k), b(*this, "value");
      return failRange(v, lo, hi, p);
    }
  }
  return true;
}

}  // namespace ink::io
