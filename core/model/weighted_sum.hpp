#pragma once
// The blend kernel: a weighted sum of a few arrays in one pass over the output, the sum of each
// element kept in a register. The sums are exactly those that adding one weighted array at a
// time to zeros would give (same terms, same order), so results stay bit-for-bit.
#include <cstddef>

namespace ink {

inline constexpr std::size_t kFusedSources = 4;  // a grid's four corners; more go one at a time

/// out[i] = finish(((0 + k[0]·src[0][i]) + k[1]·src[1][i]) + ...) for N sources.
template <std::size_t N, class T, class K, class Finish>
void weightedSumOf(T* out, const T* const* src, const K* k, std::size_t n, Finish finish) {
  for (std::size_t i = 0; i < n; ++i) {
    T acc = T(0);
    for (std::size_t j = 0; j < N; ++j) acc += k[j] * src[j][i];
    out[i] = finish(acc);
  }
}

/// The same for m sources, 1 <= m <= kFusedSources (m = 0 gives finish(0)).
template <class T, class K, class Finish>
void weightedSum(T* out, const T* const* src, const K* k, std::size_t m, std::size_t n, Finish finish) {
  switch (m) {
    case 1: return weightedSumOf<1>(out, src, k, n, finish);
    case 2: return weightedSumOf<2>(out, src, k, n, finish);
    case 3: return weightedSumOf<3>(out, src, k, n, finish);
    case 4: return weightedSumOf<4>(out, src, k, n, finish);
    default: return weightedSumOf<0>(out, src, k, n, finish);
  }
}

}  // namespace ink
