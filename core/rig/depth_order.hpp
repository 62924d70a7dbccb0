#pragma once
// The automatic drawing order of parts from their depth, made stable by hysteresis, and the
// animator's "A in front of B" overrides applied on top.
#include <cstddef>
#include <vector>

namespace ink {

/// Default hysteresis, px of depth: two parts swap only once the one drawn in front is this
/// much deeper than the one behind it.
inline constexpr double kDepthHysteresis = 2.0;

/// Back-to-front order (indices into `depths`, deepest first) into `order`. With a
/// `previous` order of the same items (a permutation of 0..n-1), adjacent items keep their
/// previous relative order unless the front one is deeper than the back one by more than
/// `hysteresis`; without one (empty or of another size) a plain sort, ties by index.
void orderByDepth(const std::vector<double>& depths, const std::vector<std::size_t>& previous,
                  double hysteresis, std::vector<std::size_t>& order);

/// "front in front of back": if `front` is drawn before `back` in `order`, it moves to just
/// after `back`. Items not in the order are ignored.
void putInFront(std::vector<std::size_t>& order, std::size_t front, std::size_t back);

}  // namespace ink
