#pragma once
// Deformation driven by two sketched strokes: a source stroke drawn over the object as it is,
// and a deformation stroke showing how it should become. Both are cut into N pieces of equal
// arc length; each piece's move (rotation, uniform scale, translation from source piece to
// deformation piece) is applied to the lattice points nearest that source piece (within a
// reach D, or all of them for a global deformation).
#include <span>
#include <string>

#include "core/deform/deform_settings.hpp"
#include "core/deform/ffd.hpp"

#include "core/base/result.hpp"

namespace ink {

/// A deformation stroke more than this many times longer (or shorter) than the source stroke is
/// refused: beyond it the pieces' scales tear the lattice apart rather than bend it, and the
/// strokes were most likely not meant to correspond (a tap, a slip of the pen). The Deform tool
/// checks the same ratio (kMaxDeformLengthRatio) before calling.
constexpr double kMaxStrokeLengthRatio = 4;

/// `rest` with its lattice points moved as the two polylines (scene px) ask. Refused (saying
/// why) for settings out of range, a malformed or non-finite
/// grid, a stroke with a non-finite point, fewer than 2 distinct points or no length, and
/// strokes whose lengths differ by more than kMaxStrokeLengthRatio.
Result<FfdGrid> deformGrid(const FfdGrid& rest, std::span<const Vec2> source,
                            std::span<const Vec2> deformation, const DeformSettings& settings);

}  // namespace ink
