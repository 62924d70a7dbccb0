#pragma once
// The drawing order of an in-between: the nearest extreme's, except that a curve hidden in a
// contributing extreme goes behind what covers it there (every curve visible in that extreme and
// in front of it in that extreme's order). So a face turning away disappears behind the faces in
// front of it, fading only where nothing covers it, instead of fading over them.
// Rules: docs/inbetweening.md, "Drawing order".
#include <cstddef>
#include <functional>
#include <vector>

#include "core/model/inbetween.hpp"

namespace ink {

/// `orders`: per extreme, every curve index once, back to front. `visible(curve, extreme)`: the
/// curve is drawn in that extreme. `weights`: the contributing extremes (linear weights);
/// `nearest`: the extreme whose order is kept where nothing is hidden. Writes the in-between's
/// order, back to front, into `out` (reusing its memory).
///
/// Constraints from heavier extremes are taken first; one that would contradict those already
/// taken (a curve behind another that must be behind it) is dropped, so the order always exists.
/// Among what the constraints leave free, the nearest extreme's order is kept: a curve that must
/// go back moves just behind the last curve it must be behind, and the others keep their places.
void inbetweenOrder(const std::vector<std::vector<std::size_t>>& orders,
                    const std::function<bool(std::size_t curve, std::size_t extreme)>& visible,
                    const std::vector<ExtremeWeight>& weights, std::size_t nearest, std::vector<std::size_t>& out);

}  // namespace ink
