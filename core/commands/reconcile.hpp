#pragma once
// Reconciliation: after a drawing change in one extreme, every curve still exists in every
// extreme of the model.
//  - a curve new in E (drawn, duplicated, or a piece of a partial erase) is added to every other
//    extreme as a hidden copy (same shape, visible = false): a piece right after the curve it
//    was cut from (so it keeps that curve's place), any other curve at the end of its part in
//    that extreme's drawing order, or at the top when it has no part (or its part is empty
//    there). A drawn curve joins the current part, and in E moves to the end of that part too;
//    a piece joins the part of the curve it was cut from;
//  - a curve removed from E (erased whole, or cut into pieces) comes back in E hidden, where it
//    was, unless it is hidden in every other extreme: then it leaves the model (every extreme
//    and its part).
// Curves whose content changed (oversketch, move, recolour) need nothing.
#include <string>
#include <unordered_map>
#include <vector>

#include "core/doc/model_step.hpp"

namespace ink {

/// What the drawing change in extreme E did, by curve id.
struct DrawingDelta {
  std::vector<std::string> beforeOrder;      // E's curve ids before the change, back to front
  std::vector<const Stroke*> removed;        // curves the change took out (as they were)
  std::vector<std::string> added;            // ids the change put in, in E's new order
  std::unordered_map<std::string, std::string> pieceOf;  // piece id -> id of the curve it was cut from
};

/// Applies the reconciliation to `models` (E already holds the change) and returns its steps,
/// so that reverting them and then the drawing change gives back the models as they were.
std::vector<ModelStep> reconcile(std::vector<DocumentModel>& models, const std::string& modelId,
                                 const std::string& extremeId, const DrawingDelta& delta,
                                 const std::string& currentPart);

}  // namespace ink
