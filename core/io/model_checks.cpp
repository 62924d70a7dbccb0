// The rules of one model that no single field shows (docs/file-format.md, "Validation"):
// built-in channels first, valid ranges, one coordinate per channel, no two extremes at the
// same place, every extreme holding exactly the model's curves, parts naming existing curves;
// format 4's skeleton and part coords (skeleton_file_checks.cpp, part_coords_checks.cpp).
#include <algorithm>
#include <string_view>
#include <unordered_map>

#include "core/io/project_reader.hpp"
#include "core/model/channel_names.hpp"
#include "core/model/channel_values.hpp"

namespace ink::io {

namespace {
std::string quoted(const std::string& id) { return "\"" + shown(id) + "\""; }
}  // namespace

bool ProjectReader::failRange(double v, double lo, double hi, const std::string& what) {
  std::string message = shownNumber(v) + " is outside " + shownNumber(lo) + ".." + shownNumber(hi);
  if (!what.empty()) message += " (" + what + ")";
  return fail(message);
}

bool ProjectReader::checkModel(const DocumentModel& m) {
  // Emotion rules right after the channels': an emotion channel's range is named as such before
  // the extremes' coordinates are judged against it.
  return checkChannels(m) && checkEmotions(m) && checkCoords(m) && checkCurveCorrespondence(m) && checkParts(m) &&
         checkModelGroups(m) && checkModelSkeleton(m) && checkPartCoords(m);
}

bool ProjectReader::checkChannels(const DocumentModel& m) {
  Scope list(*this, "channels");
  if (m.channels.size() < 2)
    return fail("expected the yaw and pitch channels first, got " + std::to_string(m.channels.size()) +
                " channel" + (m.channels.size() == 1 ? "" : "s"));
  std::unordered_map<std::string_view, std::size_t> ids;
  for (std::size_t i = 0; i < m.channels.size(); ++i) {
    const Channel& c = m.channels[i];
    Scope at(*this, i);
    ChannelKind expected = i == 0 ? ChannelKind::Yaw : i == 1 ? ChannelKind::Pitch : ChannelKind::Custom;
    if (c.kind != expected) {
      Scope s(*this, "kind");
      return fail(std::string(i < 2 ? "channel " + std::to_string(i) + " must be " : "channels after the first two must be ") +
                  "\"" + std::string(toName(expected)) + "\", got \"" + std::string(toName(c.kind)) + "\"");
    }
    if (auto [it, fresh] = ids.emplace(c.id, i); !fresh) {
      Scope s(*this, "id");
      return fail("duplicate id " + quoted(c.id) + " (also channels[" + std::to_string(it->second) + "].id)");
    }
    if (ChannelRangeProblem p = channelRangeProblem(c); p != ChannelRangeProblem::None) {
      if (p != ChannelRangeProblem::DefaultOutside) return fail(describe(p, c));
      Scope s(*this, "default");
      return failRange(c.defaultValue, c.min, c.max);
    }
  }
  return true;
}

bool ProjectReader::checkCoords(const DocumentModel& m) {
  Scope list(*this, "extremes");
  // Grid steps with yaw wrapped (360 is 0), so two extremes the file cannot tell apart clash:
  // the editor's rule (sameChannelCoords), sorted to find clashes without comparing all pairs.
  std::vector<std::pair<std::vector<std::int64_t>, std::size_t>> places;
  places.reserve(m.extremes.size());
  for (std::size_t k = 0; k < m.extremes.size(); ++k) {
    const Extreme& e = m.extremes[k];
    Scope at(*this, k);
    Scope s(*this, "coords");
    if (e.coords.size() != m.channels.size())
      return fail("expected one value per channel (" + std::to_string(m.channels.size()) + "), got " +
                  std::to_string(e.coords.size()));
    std::vector<std::int64_t> steps;
    steps.reserve(e.coords.size());
    for (std::size_t c = 0; c < e.coords.size(); ++c) {
      const Channel& ch = m.channels[c];
      if (e.coords[c] < ch.min || e.coords[c] > ch.max) {
        Scope v(*this, c);
        return failRange(e.coords[c], ch.min, ch.max, "channel " + quoted(ch.id));
      }
      steps.push_back(coordinateStep(ch, e.coords[c]));
    }
    // An extreme drawn for bound parts is not one of the whole model's places: its parts' own
    // coords are checked for clashes instead (part_coords_checks.cpp).
    if (e.partCoords.empty()) places.emplace_back(std::move(steps), k);
  }
  std::sort(places.begin(), places.end());
  for (std::size_t i = 1; i < places.size(); ++i) {
    if (places[i].first != places[i - 1].first) continue;
    auto [first, second] = std::minmax(places[i - 1].second, places[i].second);
    Scope at(*this, second);
    Scope s(*this, "coords");
    return fail("the same coordinates as extremes[" + std::to_string(first) + "]");
  }
  return true;
}

bool ProjectReader::checkCurveCorrespondence(const DocumentModel& m) {
  if (m.extremes.size() < 2) return true;
  Scope list(*this, "extremes");
  const Extreme& reference = m.extremes[0];
  std::unordered_map<std::string_view, std::size_t> inReference;
  for (std::size_t i = 0; i < reference.curves.size(); ++i) inReference.emplace(reference.curves[i].id, i);
  std::vector<char> met(reference.curves.size());
  for (std::size_t k = 1; k < m.extremes.size(); ++k) {
    const Extreme& e = m.extremes[k];
    std::fill(met.begin(), met.end(), 0);
    for (const Stroke& s : e.curves) {
      auto it = inReference.find(s.id);
      if (it != inReference.end()) {
        met[it->second] = 1;
        continue;
      }
      // Not in extremes[0]: either only this extreme has it, or extremes[0] lacks it.
      for (std::size_t other = 1; other < m.extremes.size(); ++other) {
        if (other == k) continue;
        const auto& curves = m.extremes[other].curves;
        if (std::any_of(curves.begin(), curves.end(), [&](const Stroke& c) { return c.id == s.id; })) {
          Scope at(*this, std::size_t(0));
          return fail("curve " + quoted(s.id) + " is missing (extremes[" + std::to_string(k) + "] has it)");
        }
      }
      Scope at(*this, k);
      return fail("has curve " + quoted(s.id) + " that no other extreme of the model has");
    }
    for (std::size_t i = 0; i < met.size(); ++i) {
      if (met[i]) continue;
      Scope at(*this, k);
      return fail("curve " + quoted(reference.curves[i].id) + " is missing (extremes[0] has it)");
    }
  }
  return true;
}

bool ProjectReader::checkParts(const DocumentModel& m) {
  std::unordered_map<std::string_view, std::size_t> curves;  // curve id -> part index, or npos
  if (!m.extremes.empty())
    for (const Stroke& s : m.extremes[0].curves) curves.emplace(s.id, std::size_t(-1));
  Scope list(*this, "parts");
  for (std::size_t p = 0; p < m.parts.size(); ++p) {
    Scope at(*this, p);
    Scope field(*this, "curves");
    const auto& ids = m.parts[p].curveIds;
    for (std::size_t i = 0; i < ids.size(); ++i) {
      auto it = curves.find(ids[i]);
      Scope c(*this, i);
      if (it == curves.end()) return fail("no curve " + quoted(ids[i]) + " in this model's extremes");
      if (it->second != std::size_t(-1))
        return fail("curve " + quoted(ids[i]) + " is already in " +
                    (it->second == p ? std::string("this part") : "parts[" + std::to_string(it->second) + "]"));
      it->second = p;
    }
  }
  return true;
}

}  // namespace ink::io
