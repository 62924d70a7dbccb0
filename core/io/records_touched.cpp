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

void recordsTouchedBy(const Edit& edit, std::vector<std::string>& keys) {
  namespace k = record_key;
  keys.emplace_back(k::kHead);
  if (edit.drawsOnTarget()) {
    if (edit.target.isSketch()) {
      for (const IndexedStroke& s : edit.removed) keys.push_back(k::stroke(s.stroke.id));
      for (const IndexedStroke& s : edit.added) keys.push_back(k::stroke(s.stroke.id));
      if (!sameOrder(edit.removed, edit.added)) keys.emplace_back(k::kStrokeOrder);
      keys.emplace_back(k::kGroups);  // written leaving out spans on curves the layer lacks
    } else {
      keys.push_back(k::model(edit.target.modelId));
    }
  }
  touchModelSteps(edit.modelSteps, keys);
  if (edit.sceneBefore || edit.sceneAfter) keys.emplace_back(k::kScene);
  if (edit.timelineBefore || edit.timelineAfter) keys.emplace_back(k::kTimeline);
  if (edit.groupsBefore || edit.groupsAfter) keys.emplace_back(k::kGroups);
  if (edit.deformBefore || edit.deformAfter) keys.emplace_back(k::kDeform);
  if (edit.tipsBefore || edit.tipsAfter) keys.emplace_back(k::kTips);
}

}  // namespace ink::io
