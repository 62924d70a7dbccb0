#pragma once
// The benchmarks' big drawing: a few fitted pen shapes copied across a large sheet, 10,000
// strokes of 200 samples each (the document of the issues' per-frame budgets).
#include <vector>

#include "core/doc/document.hpp"
#include "core/stroke/stroke.hpp"

namespace ink::bench {

/// Eight 200-sample strokes (test::longStroke, seeds 1-8) fitted as a pen draws them.
std::vector<Stroke> fittedShapes();
/// A document of 10,000 copies of `shapes` on a 100 x 100 grid 60 px apart.
Document bigSketch(const std::vector<Stroke>& shapes);

}  // namespace ink::bench
