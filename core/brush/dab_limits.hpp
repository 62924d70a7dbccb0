#pragma once
// Caps that keep absurd strokes from hanging a frame (docs/brushes.md).
#include <cstddef>

namespace ink::dab {

/// Dabs along one stroke's curve. A longer (or thinner) stroke spaces its dabs wider, so it
/// still changes continuously; 65,536 dabs cover a 16,000 px stroke of a 1 px brush at 0.25.
inline constexpr std::size_t kMaxDabsAlong = 65536;
/// Airbrush flow dabs of one stroke: 20 dabs/s for over 13 minutes of holding the pen still.
inline constexpr std::size_t kMaxFlowDabs = 16384;

}  // namespace ink::dab
