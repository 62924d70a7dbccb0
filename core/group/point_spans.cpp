#include "core/group/point_selection.hpp"
// Picks as places along curves, so a group outlives the points it was drawn with.
#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "core/group/span_membership.hpp"

namespace ink {

bool namesCurve(std::string_view curveId, const std::vector<GroupSpan>& spans) {
  for (const GroupSpan& span : spans)
    if (span.curveId == curveId) return true;
  return false;
}

namespace {

// How far a place may drift from a span's end and still belong to it: a quarter of the gap to
// the nearer neighbouring point (so the neighbour just outside the span never joins), at least
// kPlaceTolerance. Saving rounds positions to the file's grid, which moves places by more than
// the span ends' own rounding on a long curve; the neighbour gap is what tells them apart.
double placeSlack(const std::vector<double>& places, std::size_t i) {
  double gap = 1.0;
  if (i > 0) gap = std::min(gap, places[i] - places[i - 1]);
  if (i + 1 < places.size()) gap = std::min(gap, places[i + 1] - places[i]);
  return std::max(kPlaceTolerance, 0.25 * gap);
}

}  // namespace

bool markHeld(std::string_view curveId, const std::vector<double>& places, const std::vector<GroupSpan>& spans,
              std::vector<bool>& held) {
  held.assign(places.size(), false);
  bool named = false;
  for (const GroupSpan& span : spans) {
    if (span.curveId != curveId || !std::isfinite(span.from) || !std::isfinite(span.to)) continue;
    named = true;
    bool any = false;
    for (std::size_t i = 0; i < places.size(); ++i) {
      const double slack = placeSlack(places, i);
      if (places[i] >= span.from - slack && places[i] <= span.to + slack) held[i] = any = true;
    }
    if (!any && !places.empty()) {
      const double middle = 0.5 * (span.from + span.to);
      std::size_t nearest = 0;
      for (std::size_t i = 1; i < places.size(); ++i)
        if (std::abs(places[i] - middle) < std::abs(places[nearest] - middle)) nearest = i;
      held[nearest] = true;
    }
  }
  return named;
}

std::vector<double> placesAlong(const StrokePath& path) {
  const std::size_t count = path.points.size(), segments = path.segmentCount();
  std::vector<double> places(count, 0.0);
  if (segments == 0) return places;
  // Arc length from the start to each control point: the handles of segment i at its
  // parameters 1/3 and 2/3.
  double total = 0;
  for (std::size_t i = 0; i < segments; ++i) {
    const Cubic c = path.segment(i);
    const auto [first, rest] = c.split(1.0 / 3.0);
    const double toFirst = first.length(), toSecond = toFirst + rest.split(0.5).first.length();
    places[3 * i + 1] = total + toFirst;
    places[3 * i + 2] = total + toSecond;
    total += std::max(c.length(), toSecond);
    places[3 * i + 3] = total;
  }
  for (std::size_t k = 0; k < count; ++k) {
    // A curve of no length (every point in one spot): places by parameter instead.
    places[k] = total > 0 && std::isfinite(total) ? places[k] / total : double(k) / double(count - 1);
    places[k] = std::clamp(places[k], 0.0, 1.0);
  }
  return places;
}

std::vector<GroupSpan> spansOf(const std::vector<Stroke>& drawing, const PointPick& pick) {
  std::unordered_map<std::string_view, const Stroke*> byId;
  for (const Stroke& s : drawing) byId.emplace(s.id, &s);
  std::vector<GroupSpan> spans;
  for (const PickedPoints& picked : pick) {
    auto found = byId.find(picked.curveId);
    if (found == byId.end() || picked.indices.empty()) continue;
    const std::vector<double> places = placesAlong(found->second->path);
    std::vector<std::uint32_t> indices = picked.indices;
    std::sort(indices.begin(), indices.end());
    indices.erase(std::unique(indices.begin(), indices.end()), indices.end());
    for (std::size_t k = 0; k < indices.size();) {
      if (indices[k] >= places.size()) break;  // indices past the curve's end: not its points
      std::size_t last = k;
      while (last + 1 < indices.size() && indices[last + 1] == indices[last] + 1 && indices[last + 1] < places.size()) ++last;
      spans.push_back({picked.curveId, places[indices[k]], places[indices[last]]});
      k = last + 1;
    }
  }
  return spans;
}

PointPick pickOf(const std::vector<Stroke>& drawing, const std::vector<GroupSpan>& spans) {
  PointPick pick;
  std::vector<bool> held;
  for (const Stroke& s : drawing) {
    if (s.path.empty() || !namesCurve(s.id, spans)) continue;
    if (!markHeld(s.id, placesAlong(s.path), spans, held)) continue;
    PickedPoints picked{s.id, {}};
    for (std::size_t i = 0; i < held.size(); ++i)
      if (held[i]) picked.indices.push_back(std::uint32_t(i));
    pick.push_back(std::move(picked));
  }
  return pick;
}

}  // namespace ink
