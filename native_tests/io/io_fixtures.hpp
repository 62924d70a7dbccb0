#pragma once
// Documents for the file-format tests: one that exercises every field with values already on
// the file's grids (so a round trip must give it back exactly), and synthetic drawings.
#include <string>

#include "core/anim/track_property.hpp"
#include "core/doc/document.hpp"
#include "core/io/instance_fields.hpp"
#include "core/rig/bone_property.hpp"

namespace ink::test {

/// A pen stroke, a dot, a closed filled mouse stroke and a touch stroke without samples, with
/// every style and fit field away from its default.
Document everyFieldDocument();

/// Format 2 in full: a sketch stroke; a model with two custom channels, parts and three
/// extremes whose curves differ in segment count, drawing order and visibility; a second model;
/// a scene with two instances and a moved camera; a 25 fps timeline with every interpolation
/// kind. Every number is on the file grid.
Document modelDocument();

/// Format 3 in full: modelDocument() plus a paint stroke with a textured tip, an airbrush
/// stroke with flow, a model curve with a brush, two brush tips (real PNGs), a hierarchy of
/// groups in the sketch layer and in a model, changed deformation settings, an instance's group
/// angles and a track of one. Every number is on the file grid.
Document levelThreeDocument();

/// `doc` as a file from before format 6 opens: every airbrush's resting flow dabs made ticks
/// by the 5 -> 6 step (the first place's n dabs n + 1 ticks, every later place's n).
Document withFlowAsTicks(Document doc);

/// `{"format":"inkbetween","version":<current>,`: the start of a file of the current format.
std::string currentHeader();

/// n strokes of `samples` samples each, ~20 segments per stroke, positions and times at full
/// double precision (not on the file grid).
Document syntheticDocument(int strokes, int samples, unsigned seed = 7);

/// Text of a test file in native_tests/io/files/.
std::string readTestFile(const std::string& name);

}  // namespace ink::test
