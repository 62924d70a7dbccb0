#pragma once
// The drawing order of an in-between. The nearest extreme's, except for curves hidden in some
// contributing extreme: where a curve is hidden, its place in that extreme's order says where it
// has gone (behind the curves drawn after it there: they cover it; or in front, fading over
// them, if the animator left it there). So a face turning away disappears behind the faces in
// front of it, fading only where nothing covers it, instead of fading over them.
// Rules: docs/inbetweening.md, "Drawing order".
#include <cstddef>
#include <vector>

#include "core/model/order_votes.hpp"

namespace ink {

/// Writes the in-between's order, back to front, into `out` (reusing its memory). `weights`:
/// the contributing extremes (linear weights); `nearest`: the extreme whose order is kept
/// where nothing is hidden.
///
/// For each pair of curves of which one is hidden in some contributing extreme: if in some
/// contributing extreme one of them is hidden and the other, seen there, is drawn after it (it
/// covers it there), the hidden one goes behind it, however light that extreme's weight. Else
/// the extremes where their order means something vote with their weights: one where exactly
/// one of the two is visible (a hidden curve left in front fades in front), and one where both
/// are visible and overlap (faces only meeting along an edge give no vote). Constraints are
/// taken strongest first; one contradicting those taken is dropped, so an order always exists.
/// Among what the constraints leave free the nearest extreme's order is kept: a curve that
/// must go back moves just behind the last curve it must be behind.
///
/// Returns false if a constraint was dropped. Where none is, the order follows from which way
/// each constraint points alone, not from their strengths (InbetweenOrderMemo relies on it).
/// Every call compares each fading curve with every curve: the cache keeps the orders it
/// found in an InbetweenOrderMemo instead of calling this each frame.
bool inbetweenOrder(const OrderFacts& facts, const std::vector<ExtremeWeight>& weights, std::size_t nearest,
                    std::vector<std::size_t>& out);

}  // namespace ink
