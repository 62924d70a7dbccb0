#pragma once
// Recorded freehand strokes (native_tests/data/freehand-strokes.json, MIT, from the
// perfect-freehand project's tests) as sample lists, for tests and benchmarks.
#include <map>
#include <string>
#include <vector>

#include "core/stroke/sample.hpp"

namespace ink::test {

/// Every stroke of the corpus by name. Points without pressure get a synthetic pressure
/// profile (a smooth swell along the stroke) so widths have something to follow; times are
/// 4 ms apart where the corpus has none (a 250 Hz digitiser).
const std::map<std::string, std::vector<Sample>>& corpus();

/// The human-drawn strokes (hey, he2, waves, corners, scribble, manyPoints), not the
/// degenerate cases.
std::vector<std::string> drawnStrokeNames();

/// A long synthetic pen stroke of n samples (a wandering spiral with pressure changes), for
/// budgets stated on 2,000-sample strokes.
std::vector<Sample> longStroke(int n, unsigned seed = 1);

}  // namespace ink::test
