// Format 3 rules no single field shows: a drawing's groups have distinct ids, spans on its own
// curves and a hierarchy without loops; every brush tip a stroke names is embedded.
#include <string_view>
#include <unordered_map>

#include "core/io/project_reader.hpp"

namespace ink::io {

namespace {
std::string quoted(const std::string& id) { return "\"" + shown(id) + "\""; }
}  // namespace

bool ProjectReader::checkGroups(const std::vector<PointGroup>& groups, const IdIndex& curves,
                                const char* missingCurve) {
  Scope list(*this, "groups");
  std::unordered_map<std::string_view, std::size_t> index;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    if (auto [it, fresh] = index.emplace(groups[g].id, g); !fresh) {
      Scope a(*this, g), b(*this, "id");
      return fail("duplicate group id " + quoted(groups[g].id) + " (also groups[" + std::to_string(it->second) + "].id)");
    }
  }
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const PointGroup& group = groups[g];
    Scope at(*this, g);
    for (std::size_t k = 0; k < group.spans.size(); ++k) {
      const std::string& curve = group.spans[k].curveId;
      if (curves.count(curve)) continue;
      Scope a(*this, "spans"), b(*this, k), c(*this, "curve");
      return fail("no curve " + quoted(curve) + " " + missingCurve);
    }
    if (!group.parentId.empty() && !index.count(group.parentId)) {
      Scope s(*this, "parent");
      return fail("no group " + quoted(group.parentId) + " among these groups");
    }
  }
  // Loops: follow each chain of parents, stopping at a group already known to reach a root.
  // Each group is walked past once, so a deep hierarchy costs linear time.
  enum : char { kUnknown, kWalking, kRooted };
  std::vector<char> state(groups.size(), kUnknown);
  std::vector<std::size_t> chain;
  for (std::size_t start = 0; start < groups.size(); ++start) {
    chain.clear();
    std::size_t g = start;
    bool loop = false;
    for (;;) {
      if (state[g] == kRooted) break;
      if (state[g] == kWalking) {
        loop = true;  // back at a group of this very chain
        break;
      }
      state[g] = kWalking;
      chain.push_back(g);
      if (groups[g].parentId.empty()) break;
      g = index.at(groups[g].parentId);
    }
    if (loop) {
      std::string names;
      bool inLoop = false;
      for (std::size_t c : chain) {
        inLoop = inLoop || c == g;
        if (inLoop) names += groups[c].id + " -> ";
      }
      names += groups[g].id;
      Scope a(*this, g), b(*this, "parent");
      return fail("the parents make a loop (" + names + ")");
    }
    for (std::size_t c : chain) state[c] = kRooted;
  }
  return true;
}

bool ProjectReader::checkModelGroups(const DocumentModel& m) {
  IdIndex curves;
  if (!m.extremes.empty())
    for (std::size_t c = 0; c < m.extremes[0].curves.size(); ++c) curves.emplace(m.extremes[0].curves[c].id, c);
  return checkGroups(m.groups, curves, "in this model's extremes");
}

bool ProjectReader::checkTipReferences(const Document& doc) {
  std::unordered_map<std::string_view, std::size_t> tips;
  for (std::size_t t = 0; t < doc.tips.size(); ++t) tips.emplace(doc.tips[t].id, t);
  auto named = [&](const Stroke& s) { return s.style.brush.tipId.empty() || tips.count(s.style.brush.tipId); };
  auto refuse = [&](const Stroke& s) {
    Scope a(*this, "style"), b(*this, "brush"), c(*this, "tip");
    return fail("no brush tip " + quoted(s.style.brush.tipId) + " in tips");
  };
  {
    Scope list(*this, "strokes");
    for (std::size_t i = 0; i < doc.strokes.size(); ++i) {
      if (named(doc.strokes[i])) continue;
      Scope at(*this, i);
      return refuse(doc.strokes[i]);
    }
  }
  Scope list(*this, "models");
  for (std::size_t mi = 0; mi < doc.models.size(); ++mi) {
    const DocumentModel& m = doc.models[mi];
    for (std::size_t e = 0; e < m.extremes.size(); ++e) {
      const auto& curves = m.extremes[e].curves;
      for (std::size_t c = 0; c < curves.size(); ++c) {
        if (named(curves[c])) continue;
        Scope a(*this, mi), b(*this, "extremes"), d(*this, e), f(*this, "curves"), h(*this, c);
        return refuse(curves[c]);
      }
    }
  }
  return true;
}

}  // namespace ink::io
