#pragma once
// Colour across extremes (dissertation 2.3 item 5): a curve recoloured or filled in one extreme
// may take the same colour in every extreme of its model, so an in-between never blends from a
// red sleeve to a blue one the animator meant to repaint. Planned as model steps (a curve taken
// out and put back restyled at the same place), so undo gives back every extreme exactly.
#include <functional>
#include <string>
#include <vector>

#include "core/doc/document_model.hpp"
#include "core/doc/model_step.hpp"

namespace ink {

using Restyle = std::function<StrokeStyle(StrokeStyle)>;

/// Steps giving curves `ids` of every extreme of `m` except `editedExtreme` the style `restyle`
/// makes of theirs; curves whose style it leaves as it is take no step.
ModelSteps restyleInOtherExtremes(const DocumentModel& m, const std::string& editedExtreme,
                                  const std::vector<std::string>& ids, const Restyle& restyle);

/// True if each of `ids` has one line colour and one fill in every extreme of `m` it is in (so
/// a recolour meant for one extreme is, by default, meant for all). False for no ids.
bool oneColourEverywhere(const DocumentModel& m, const std::vector<std::string>& ids);

}  // namespace ink
