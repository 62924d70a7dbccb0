#pragma once
// Bounds a loaded file must stay within; each is checked before anything is allocated for it.
// Tests pass smaller limits to exercise the checks without building huge files.
#include <cstddef>

#include "core/anim/timeline.hpp"
#include "core/brush/brush_tip.hpp"
#include "core/doc/name_limit.hpp"

namespace ink::io {

using ink::kMaxNameBytes;  // every name, UTF-8 (core/doc/name_limit.hpp)
inline constexpr std::size_t kMaxIdBytes = 256;     // every id, UTF-8
inline constexpr int kMaxFitterVersion = 1'000'000'000;
inline constexpr int kFirstFitterVersion = 1;  // what made a stroke saved without a version
using ink::kMaxFrameCount;  // timeline length in frames (core/anim/timeline.hpp)
inline constexpr int kMaxDeformCells = 32;          // lattice cells per axis
inline constexpr int kMaxDeformSegments = 64;       // corresponding pieces of the two strokes
inline constexpr std::size_t kMaxEmotionGroupsPerModel = 1000;  // format 9

struct LoadLimits {
  std::size_t maxTextBytes = std::size_t(128) << 20;  // 128 MiB of JSON text
  int maxDepth = 64;                                  // nesting of arrays and objects
  /// Strokes in the whole file: the sketch layer plus every curve of every extreme.
  std::size_t maxStrokes = 1'000'000;
  std::size_t maxSamplesPerStroke = 1'000'000;
  std::size_t maxControlPointsPerStroke = 1'000'000;
  std::size_t maxModels = 1000;
  std::size_t maxChannelsPerModel = 100;
  std::size_t maxPartsPerModel = 10'000;
  std::size_t maxExtremesPerModel = 1000;
  std::size_t maxInstances = 10'000;
  std::size_t maxTracks = 100'000;
  std::size_t maxKeys = 1'000'000;  // in the whole timeline
  // Format 3.
  std::size_t maxFlowPerStroke = 1'000'000;  // airbrush flow dabs
  std::size_t maxGroups = 10'000;            // per drawing: the sketch layer, or one model
  std::size_t maxSpansPerGroup = 1'000'000;
  std::size_t maxTips = kMaxTipsPerProject;  // brush tips (core/brush/brush_tip.hpp)
  // Format 4: skeletons (per model), their pose per instance.
  std::size_t maxBonesPerModel = 1000;
  std::size_t maxBindingsPerModel = 1'000'000;  // one per part or curve at most
  std::size_t maxWeightKnotsPerBinding = 1000;
  std::size_t maxOverridesPerModel = 10'000;
};

}  // namespace ink::io
