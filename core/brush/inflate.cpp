#include "core/brush/inflate.hpp"

#include <cstring>

#include "core/brush/huffman.hpp"

namespace ink {

using inflate_detail::BitReader;
using inflate_detail::Huffman;

namespace {

// RFC 1951 3.2.5: base values and extra bits of length codes 257..285 and distance codes 0..29.
constexpr std::uint16_t kLengthBase[29] = {3,  4,  5,  6,  7,  8,  9,  10, 11,  13,  15,  17,  19,  23, 27,
                                           31, 35, 43, 51, 59, 67, 83, 99, 115, 131, 163, 195, 227, 258};
constexpr std::uint8_t kLengthExtra[29] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2,
                                           2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
constexpr std::uint16_t kDistBase[30] = {1,   2,   3,   4,   5,   7,    9,    13,   17,   25,   33,   49,   65,    97,    129,
                                         193, 257, 385, 513, 769, 1025, 1537, 2049, 3073, 4097, 6145, 8193, 12289, 16385, 24577};
constexpr std::uint8_t kDistExtra[30] = {0, 0, 0, 0, 1, 1, 2, 2,  3,  3,  4,  4,  5,  5,  6,
                                         6, 7, 7, 8, 8, 9, 9, 10, 10, 11, 11, 12, 12, 13, 13};
// RFC 1951 3.2.7: the order in which code length code lengths are sent.
constexpr std::uint8_t kCodeLengthOrder[19] = {16, 17, 18, 0, 8, 7, 9, 6, 10, 5, 11, 4, 12, 3, 13, 2, 14, 1, 15};

struct Inflater {
  BitReader in;
  std::uint8_t* out;
  std::size_t capacity;
  std::size_t pos = 0;
  std::string error;

  bool fail(std::string why) {
    if (error.empty()) error = in.overrun() ? "truncated image data" : "corrupt image data: " + why;
    return false;
  }

  bool stored() {
    in.alignToByte();
    if (in.overrun() || in.bytesLeft() < 4) return fail("stored block header");
    const std::uint8_t* p = in.bytePtr();
    std::size_t len = p[0] | p[1] << 8, nlen = p[2] | p[3] << 8;
    in.skipBytes(4);
    if ((len ^ 0xffff) != nlen) return fail("stored block length check");
    if (in.bytesLeft() < len) return fail("stored block runs past the data");
    if (capacity - pos < len) return fail("more image data than the image holds");
    std::memcpy(out + pos, in.bytePtr(), len);
    in.skipBytes(len);
    pos += len;
    return true;
  }

  bool codes(const Huffman& lit, const Huffman& dist) {
    for (;;) {
      int sym = lit.decode(in);
      if (in.overrun()) return fail("");
      if (sym < 0) return fail("invalid literal/length code");
      if (sym < 256) {
        if (pos == capacity) return fail("more image data than the image holds");
        out[pos++] = std::uint8_t(sym);
        continue;
      }
      if (sym == 256) return true;
      sym -= 257;
      if (sym >= 29) return fail("invalid length symbol");
      std::size_t len = kLengthBase[sym] + in.bits(kLengthExtra[sym]);
      int d = dist.decode(in);
      if (d < 0 || d >= 30) return in.overrun() ? fail("") : fail("invalid distance code");
      std::size_t distance = kDistBase[d] + in.bits(kDistExtra[d]);
      if (in.overrun()) return fail("");
      if (distance > pos) return fail("distance reaches before the start");
      if (capacity - pos < len) return fail("more image data than the image holds");
      std::uint8_t* dst = out + pos;
      const std::uint8_t* src = dst - distance;
      if (distance >= len) {
        std::memcpy(dst, src, len);
      } else {
        for (std::size_t i = 0; i < len; ++i) dst[i] = src[i];  // overlapping: repeats the run
      }
      pos += len;
    }
  }

  bool fixed() {
    static const struct Fixed {
      Huffman lit, dist;
      Fixed() {
        std::uint8_t l[288];
        for (int i = 0; i < 288; ++i) l[i] = i < 144 ? 8 : i < 256 ? 9 : i < 280 ? 7 : 8;
        lit.build(l, 288);
        std::uint8_t d[30];
        for (auto& x : d) x = 5;
        dist.build(d, 30);
      }
    } table;
    return codes(table.lit, table.dist);
  }

  bool dynamic() {
    int nlit = int(in.bits(5)) + 257, ndist = int(in.bits(5)) + 1, ncode = int(in.bits(4)) + 4;
    if (nlit > 286 || ndist > 30) return fail("too many codes in a dynamic block");
    std::uint8_t lengths[286 + 30] = {};
    for (int i = 0; i < ncode; ++i) lengths[kCodeLengthOrder[i]] = std::uint8_t(in.bits(3));
    Huffman lencode;
    if (in.overrun()) return fail("");
    if (!lencode.build(lengths, 19)) return fail("over-subscribed code length code");
    for (int i = 0; i < 19; ++i) lengths[i] = 0;
    for (int i = 0; i < nlit + ndist;) {
      int sym = lencode.decode(in);
      if (in.overrun()) return fail("");
      if (sym < 0) return fail("invalid code length code");
      if (sym < 16) {
        lengths[i++] = std::uint8_t(sym);
        continue;
      }
      std::uint8_t value = 0;
      int repeat;
      if (sym == 16) {
        if (i == 0) return fail("repeat with no previous length");
        value = lengths[i - 1];
        repeat = 3 + int(in.bits(2));
      } else if (sym == 17) {
        repeat = 3 + int(in.bits(3));
      } else {
        repeat = 11 + int(in.bits(7));
      }
      if (i + repeat > nlit + ndist) return fail("code lengths run past their count");
      while (repeat-- > 0) lengths[i++] = value;
    }
    if (lengths[256] == 0) return fail("no end-of-block code");
    Huffman lit, dist;
    if (!lit.build(lengths, nlit)) return fail("over-subscribed literal/length code");
    if (!dist.build(lengths + nlit, ndist)) return fail("over-subscribed distance code");
    return codes(lit, dist);
  }

  bool blocks() {
    for (bool last = false; !last;) {
      last = in.bits(1) == 1;
      unsigned type = in.bits(2);
      if (in.overrun()) return fail("");
      bool ok = type == 0 ? stored() : type == 1 ? fixed() : type == 2 ? dynamic() : fail("reserved block type");
      if (!ok) return false;
    }
    return true;
  }
};

std::uint32_t adler32(const std::uint8_t* p, std::size_t n) {
  std::uint32_t a = 1, b = 0;
  while (n > 0) {
    std::size_t chunk = n < 5552 ? n : 5552;  // the largest run without overflowing 32 bits
    n -= chunk;
    for (; chunk >= 4; chunk -= 4, p += 4) {
      a += p[0], b += a;
      a += p[1], b += a;
      a += p[2], b += a;
      a += p[3], b += a;
    }
    for (; chunk > 0; --chunk) a += *p++, b += a;
    a %= 65521;
    b %= 65521;
  }
  return b << 16 | a;
}

}  // namespace

Result<> inflateZlib(const std::uint8_t* data, std::size_t size, std::size_t expectedSize,
                          std::vector<std::uint8_t>& out) {
  if (size < 2) return refuse("truncated image data");
  unsigned cmf = data[0], flg = data[1];
  if ((cmf & 15) != 8 || (cmf >> 4) > 7 || (cmf << 8 | flg) % 31 != 0)
    return refuse("corrupt image data: not a zlib stream");
  if (flg & 0x20) return refuse("unsupported image data: preset dictionary");
  out.assign(expectedSize, 0);
  Inflater z{BitReader(data + 2, size - 2), out.data(), expectedSize, 0, {}};
  if (!z.blocks()) return refuse(z.error);
  if (z.pos < expectedSize) return refuse("truncated image data: it ends before the image does");
  z.in.alignToByte();
  if (z.in.overrun() || z.in.bytesLeft() < 4) return refuse("truncated image data");
  const std::uint8_t* t = z.in.bytePtr();
  std::uint32_t stored = std::uint32_t(t[0]) << 24 | t[1] << 16 | t[2] << 8 | t[3];
  if (stored != adler32(out.data(), out.size())) return refuse("corrupt image data: checksum mismatch");
  return {};
}

}  // namespace ink
