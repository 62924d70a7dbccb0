#pragma once
// Settings of the two-stroke free-form deformation (saved with the project).
#include <string>

namespace ink {

struct DeformSettings {
  static constexpr int kMaxCells = 32, kMaxSegments = 64;
  static constexpr double kMaxReach = 1e9;  // scene px, as in the file format
  int cellsX = 8, cellsY = 8;  // cells of the Sederberg-Parry lattice per axis (1..32)
  int segments = 8;            // N: corresponding pieces of the source and deformation strokes (1..64)
  bool local = true;           // true: only grid points within `reach` of the source stroke move
  double reach = 80;           // D, scene px
  bool operator==(const DeformSettings&) const = default;
};

/// Why `settings` cannot be used ("" when they can): cells outside 1..32, segments outside
/// 1..64, a reach outside 0..10^9 px or not a number. A reach of 0 is allowed (the file format
/// allows it): only lattice points on the source stroke itself move.
std::string deformSettingsProblem(const DeformSettings& settings);

}  // namespace ink
