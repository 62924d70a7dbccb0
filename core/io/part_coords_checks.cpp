// Format 4 rules of extremes drawn for bound parts and of instances' bone poses: an extreme
// names bound parts of its model, each once, at one value per channel within the channel's
// range, and no part has two extremes at coordinates the file cannot tell apart; a pose names
// bones of the instance's model, each once.
#include <algorithm>
#include <map>
#include <string_view>
#include <unordered_map>
#include <unordered_set>

#include "core/io/project_reader.hpp"
#include "core/model/channel_values.hpp"

namespace ink::io {

namespace {
std::string quoted(const std::string& id) { return "\"" + shown(id) + "\""; }
std::string at(std::size_t i) { return "[" + std::to_string(i) + "]"; }
}  // namespace

bool ProjectReader::checkPartCoords(const DocumentModel& m) {
  std::unordered_set<std::string_view> parts, bound;
  for (const Part& p : m.parts) parts.insert(p.id);
  for (const BoneBinding& b : m.skeleton.bindings)
    if (!b.partId.empty()) bound.insert(b.partId);
  // (part, coordinate steps with yaw wrapped) -> "extremes[k].partCoords[j]", to find clashes.
  std::map<std::pair<std::string_view, std::vector<std::int64_t>>, std::string> places;
  Scope list(*this, "extremes");
  for (std::size_t k = 0; k < m.extremes.size(); ++k) {
    const Extreme& e = m.extremes[k];
    if (e.partCoords.empty()) continue;
    Scope here(*this, k);
    Scope field(*this, "partCoords");
    std::unordered_map<std::string_view, std::size_t> listed;
    for (std::size_t j = 0; j < e.partCoords.size(); ++j) {
      const PartCoords& pc = e.partCoords[j];
      Scope entry(*this, j);
      {
        Scope f(*this, "part");
        if (!parts.count(pc.partId)) return fail("no part " + quoted(pc.partId) + " in this model");
        if (!bound.count(pc.partId))
          return fail("part " + quoted(pc.partId) + " is not bound to a bone (an extreme drawn for a part follows its bone)");
        if (auto [it, fresh] = listed.emplace(pc.partId, j); !fresh)
          return fail("part " + quoted(pc.partId) + " is listed twice (also partCoords" + at(it->second) + ")");
      }
      Scope f(*this, "coords");
      if (pc.coords.size() != m.channels.size())
        return fail("expected one value per channel (" + std::to_string(m.channels.size()) + "), got " +
                    std::to_string(pc.coords.size()));
      std::vector<std::int64_t> steps;
      steps.reserve(pc.coords.size());
      for (std::size_t c = 0; c < pc.coords.size(); ++c) {
        const Channel& ch = m.channels[c];
        if (pc.coords[c] < ch.min || pc.coords[c] > ch.max) {
          Scope v(*this, c);
          return failRange(pc.coords[c], ch.min, ch.max, "channel " + quoted(ch.id));
        }
        steps.push_back(coordinateStep(ch, pc.coords[c]));
      }
      std::string place = "extremes" + at(k) + ".partCoords" + at(j);
      if (auto [it, fresh] = places.emplace(std::pair{std::string_view(pc.partId), std::move(steps)}, place); !fresh)
        return fail("part " + quoted(pc.partId) + " already has an extreme at these coordinates (" + it->second + ")");
    }
  }
  return true;
}

bool ProjectReader::checkBonePoses(const std::vector<BonePose>& poses, const DocumentModel& m) {
  if (poses.empty()) return true;
  std::unordered_set<std::string_view> bones;
  for (const Bone& b : m.skeleton.bones) bones.insert(b.id);
  std::unordered_map<std::string_view, std::size_t> posed;
  Scope field(*this, "bonePoses");
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const std::string& id = poses[i].boneId;
    Scope a(*this, i), b(*this, "bone");
    if (!bones.count(id)) return fail("no bone " + quoted(id) + " in model " + quoted(m.id));
    if (auto [it, fresh] = posed.emplace(id, i); !fresh)
      return fail("bone " + quoted(id) + " is posed twice (also bonePoses" + at(it->second) + ")");
  }
  return true;
}

}  // namespace ink::io
