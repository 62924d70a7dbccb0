#pragma once
// Bounds a loaded file must stay within; each is checked before anything is allocated for it.
// Tests pass smaller limits to exercise the checks without building huge files.
#include <cstddef>

namespace ink::io {

inline constexpr std::size_t kMaxNameBytes = 4096;  // project name, UTF-8
inline constexpr std::size_t kMaxIdBytes = 256;     // stroke id, UTF-8
inline constexpr int kMaxFitterVersion = 1'000'000'000;

struct LoadLimits {
  std::size_t maxTextBytes = std::size_t(128) << 20;  // 128 MiB of JSON text
  int maxDepth = 64;                                  // nesting of arrays and objects
  std::size_t maxStrokes = 1'000'000;
  std::size_t maxSamplesPerStroke = 1'000'000;
  std::size_t maxControlPointsPerStroke = 1'000'000;
};

}  // namespace ink::io
