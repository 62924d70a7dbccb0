#include "core/commands/restyle_across.hpp"

#include <algorithm>

namespace ink {

ModelSteps restyleInOtherExtremes(const DocumentModel& m, const std::string& editedExtreme,
                                  const std::vector<std::string>& ids, const Restyle& restyle) {
  ModelSteps steps;
  for (const Extreme& e : m.extremes) {
    if (e.id == editedExtreme) continue;
    for (std::size_t i = 0; i < e.curves.size(); ++i) {
      const Stroke& c = e.curves[i];
      if (std::find(ids.begin(), ids.end(), c.id) == ids.end()) continue;
      Stroke restyled = c;
      restyled.style = restyle(c.style);
      if (restyled.style == c.style) continue;
      steps.push_back(step::RemoveCurve{m.id, e.id, i, c});
      steps.push_back(step::InsertCurve{m.id, e.id, i, std::move(restyled)});
    }
  }
  return steps;
}

bool oneColourEverywhere(const DocumentModel& m, const std::vector<std::string>& ids) {
  if (ids.empty()) return false;
  for (const std::string& id : ids) {
    const StrokeStyle* first = nullptr;
    for (const Extreme& e : m.extremes)
      for (const Stroke& c : e.curves) {
        if (c.id != id) continue;
        if (!first) first = &c.style;
        else if (!(c.style.color == first->color && c.style.fill == first->fill)) return false;
      }
  }
  return true;
}

}  // namespace ink
