#include "core/io/stroke_ids.hpp"

#include <algorithm>

namespace ink::io {

namespace {
// N of an id spelt exactly "<lowercase letter><N>" (decimal, no leading zero), as newId makes them.
bool freshIdNumber(const std::string& id, std::uint64_t& n) {
  if (id.size() < 2 || id.size() > 20 || id[0] < 'a' || id[0] > 'z' || id[1] == '0') return false;
  n = 0;
  for (std::size_t i = 1; i < id.size(); ++i) {
    if (id[i] < '0' || id[i] > '9') return false;
    std::uint64_t d = std::uint64_t(id[i] - '0');
    if (n > (UINT64_MAX - d) / 10) return false;
    n = n * 10 + d;
  }
  return true;
}

struct NextId {
  std::uint64_t next;
  void past(const std::string& id) {
    std::uint64_t n;
    if (freshIdNumber(id, n) && n < kMaxNextId) next = std::max(next, n + 1);
  }
};
}  // namespace

std::uint64_t safeNextId(const std::vector<Stroke>& strokes, std::uint64_t claimed) {
  NextId ids{std::max<std::uint64_t>(claimed, 1)};
  for (const Stroke& s : strokes) ids.past(s.id);
  return std::min(ids.next, kMaxNextId);
}

std::uint64_t safeNextId(const Document& doc, std::uint64_t claimed) {
  NextId ids{safeNextId(doc.strokes, claimed)};
  for (const DocumentModel& m : doc.models) {
    ids.past(m.id);
    for (const Channel& c : m.channels) ids.past(c.id);
    for (const Part& p : m.parts) ids.past(p.id);
    for (const PointGroup& g : m.groups) ids.past(g.id);
    for (const Bone& b : m.skeleton.bones) ids.past(b.id);
    for (const OrderOverride& o : m.skeleton.overrides) ids.past(o.id);
    for (const Extreme& e : m.extremes) {
      ids.past(e.id);
      for (const Stroke& s : e.curves) ids.past(s.id);
    }
  }
  for (const Instance& i : doc.scene.instances) ids.past(i.id);
  for (const PointGroup& g : doc.groups) ids.past(g.id);
  for (const BrushTip& t : doc.tips) ids.past(t.id);
  return std::min(ids.next, kMaxNextId);
}

}  // namespace ink::io
