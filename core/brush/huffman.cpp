#include "core/brush/huffman.hpp"

namespace ink::inflate_detail {

namespace {
std::uint32_t reversed(std::uint32_t code, int length) {
  std::uint32_t r = 0;
  for (int i = 0; i < length; ++i, code >>= 1) r = (r << 1) | (code & 1);
  return r;
}
}  // namespace

bool Huffman::build(const std::uint8_t* lengths, int n) {
  count_.fill(0);
  fast_.fill(0);
  for (int s = 0; s < n; ++s) ++count_[lengths[s]];
  count_[0] = 0;
  int left = 1;  // code space still free, in units of the current length
  for (int len = 1; len <= kMaxCodeBits; ++len) {
    left = left * 2 - count_[len];
    if (left < 0) return false;
  }
  std::array<std::uint16_t, kMaxCodeBits + 2> offset{};
  for (int len = 1; len <= kMaxCodeBits; ++len) offset[len + 1] = std::uint16_t(offset[len] + count_[len]);
  // Canonical codes: shorter first, then by symbol (RFC 1951 3.2.2 step 2-3).
  std::array<std::uint32_t, kMaxCodeBits + 2> next{};
  std::uint32_t code = 0;
  for (int len = 1; len <= kMaxCodeBits; ++len) {
    code = (code + count_[len - 1]) << 1;
    next[len] = code;
  }
  for (int s = 0; s < n; ++s) {
    int len = lengths[s];
    if (len == 0) continue;
    symbol_[offset[len]++] = std::uint16_t(s);
    std::uint32_t c = next[len]++;
    if (len <= int(kFastBits)) {
      std::uint32_t r = reversed(c, len);
      for (std::uint32_t fill = r; fill < (1u << kFastBits); fill += 1u << len)
        fast_[fill] = std::uint16_t(s << 4 | len);
    }
  }
  return true;
}

int Huffman::decode(BitReader& in) const {
  in.refill();
  std::uint16_t e = fast_[in.peek(kFastBits)];
  if (e != 0) {
    in.drop(e & 15);
    return e >> 4;
  }
  return decodeSlow(in);
}

int Huffman::decodeSlow(BitReader& in) const {
  // Walks the canonical code one bit at a time (codes are sent most significant bit first).
  int code = 0, first = 0, index = 0;
  for (int len = 1; len <= kMaxCodeBits; ++len) {
    code |= int(in.peek(len) >> (len - 1)) & 1;
    int count = count_[len];
    if (code - first < count) {
      in.drop(unsigned(len));
      return symbol_[std::size_t(index + code - first)];
    }
    index += count;
    first = (first + count) << 1;
    code <<= 1;
  }
  return -1;
}

}  // namespace ink::inflate_detail
