#include "core/io/records_touched.hpp"

#include <algorithm>
#include <type_traits>
#include <variant>

#include "core/io/project_records.hpp"

namespace ink::io {

namespace {
// Whether the strokes taken out and put back are the same ids at the same places (a recolour,
// a move): then the drawing order is as it was.
bool sameOrder(const std::vector<IndexedStroke>& removed, const std::vector<IndexedStroke>& added) {
  if (removed.size() != added.size()) return false;
  return std::equal(removed.begin(), removed.end(), added.begin(), [](const IndexedStroke& a, const IndexedStroke& b) {
    return a.index == b.index && a.stroke.id == b.stroke.id;
  });
}

// The chunks of the drawing order from the first place the edit touched on (every later place may
// hold another id now), up to the longer of the order before and after; the count of chunks when
// the edit may have moved it.
void touchOrder(const Edit& edit, std::size_t now, std::vector<std::string>& keys) {
  std::size_t first = now;
  for (const IndexedStroke& s : edit.removed) first = std::min(first, s.index);
  for (const IndexedStroke& s : edit.added) first = std::min(first, s.index);
  const std::size_t out = edit.removed.size(), in = edit.added.size();
  const std::size_t longest = now + out + in;
  for (std::size_t c = first / kOrderChunk; c < orderChunks(longest); ++c) keys.push_back(record_key::orderChunk(c));
  // Applied, the order went from now - in + out to now; reverted, from now + in - out.
  const std::size_t applied = now + out >= in ? now + out - in : 0;
  const std::size_t reverted = now + in >= out ? now + in - out : 0;
  if (orderChunks(applied) != orderChunks(now) || orderChunks(reverted) != orderChunks(now))
    keys.emplace_back(record_key::kStrokeOrder);
}

void touchModelSteps(const std::vector<ModelStep>& steps, std::vector<std::string>& keys) {
  for (const ModelStep& s : steps) {
    std::visit([&](const auto& st) {
      using T = std::decay_t<decltype(st)>;
      if constexpr (std::is_same_v<T, step::InsertModel> || std::is_same_v<T, step::RemoveModel>) {
        keys.push_back(record_key::model(st.model.id));
        keys.emplace_back(record_key::kModelOrder);
      } else {
        keys.push_back(record_key::model(st.model));
      }
    }, s);
  }
}
}  // namespace

void recordsTouchedBy(const Edit& edit, SketchNow sketch, std::vector<std::string>& keys) {
  namespace k = record_key;
  keys.emplace_back(k::kHead);
  if (edit.drawsOnTarget()) {
    if (edit.target.isSketch()) {
      for (const IndexedStroke& s : edit.removed) keys.push_back(k::stroke(s.stroke.id));
      for (const IndexedStroke& s : edit.added) keys.push_back(k::stroke(s.stroke.id));
      if (!sameOrder(edit.removed, edit.added)) touchOrder(edit, sketch.strokes, keys);
      if (sketch.hasGroups) keys.emplace_back(k::kGroups);
    } else {
      keys.push_back(k::model(edit.target.modelId));
    }
  }
  touchModelSteps(edit.stepsBefore, keys);
  touchModelSteps(edit.modelSteps, keys);
  if (edit.sceneBefore || edit.sceneAfter) keys.emplace_back(k::kScene);
  if (edit.timelineBefore || edit.timelineAfter) keys.emplace_back(k::kTimeline);
  if (edit.groupsBefore || edit.groupsAfter) keys.emplace_back(k::kGroups);
  if (edit.deformBefore || edit.deformAfter) keys.emplace_back(k::kDeform);
  if (edit.tipsBefore || edit.tipsAfter) keys.emplace_back(k::kTips);
}

}  // namespace ink::io
