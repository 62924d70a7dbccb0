#pragma once
// Canonical Huffman codes of deflate (RFC 1951 3.2.2), built from code lengths, decoded through
// a lookup table of the first kFastBits bits with a bit-by-bit walk for the longer codes.
#include <array>
#include <cstdint>

#include "core/brush/inflate_bits.hpp"

namespace ink::inflate_detail {

inline constexpr int kMaxCodeBits = 15;
inline constexpr int kMaxSymbols = 288;
inline constexpr unsigned kFastBits = 10;

class Huffman {
 public:
  /// Builds the code for `n` symbols with these lengths (0 = unused). False when the lengths
  /// over-subscribe the code space (no prefix code has them). An incomplete code is accepted;
  /// decoding one of its missing codes fails.
  bool build(const std::uint8_t* lengths, int n);
  /// The next symbol, or -1 for a bit pattern that is no code. Refills the reader.
  int decode(BitReader& in) const;

 private:
  int decodeSlow(BitReader& in) const;
  std::array<std::uint16_t, kMaxCodeBits + 1> count_{};  // codes of each length
  std::array<std::uint16_t, kMaxSymbols> symbol_{};      // symbols ordered by code
  // fast_[first kFastBits bits, stream order] = symbol << 4 | length, or 0 for a longer code.
  std::array<std::uint16_t, 1u << kFastBits> fast_{};
};

}  // namespace ink::inflate_detail
