#pragma once
// Test helper: a one-point stroke with a fresh id of `doc`, at (x, 0): the smallest stroke an
// edit can add, for tests of the history and its journal that look at ids, not shapes.
#include "core/doc/document.hpp"

namespace ink::test {

inline Stroke dotStroke(Document& doc, double x) {
  Stroke s;
  s.id = doc.newStrokeId();
  s.path.points = {{x, 0}};
  s.path.widths = {2};
  s.path.alphas = {1};
  return s;
}

}  // namespace ink::test
