#include "core/edit/edit_context.hpp"

#include <algorithm>
#include <unordered_set>

namespace ink {

std::vector<std::size_t> EditContext::selectedIndices() const {
  std::unordered_set<std::string> ids(selection.begin(), selection.end());
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < doc.strokes.size() && out.size() < ids.size(); ++i)
    if (ids.count(doc.strokes[i].id)) out.push_back(i);
  return out;
}

void EditContext::setSelection(std::vector<std::string> ids) {
  // Keep only ids in the document, once each, in drawing order.
  std::unordered_set<std::string> wanted(ids.begin(), ids.end());
  selection.clear();
  for (const Stroke& s : doc.strokes)
    if (wanted.count(s.id)) selection.push_back(s.id);
  pivot.reset();
}

}  // namespace ink
