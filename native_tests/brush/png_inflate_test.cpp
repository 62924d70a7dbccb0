// The zlib / deflate layer on streams written bit by bit here: each breaks one rule of RFC 1950
// or 1951 and must be refused with its reason, never read or write outside its buffers.
#include <gtest/gtest.h>

#include "core/brush/inflate.hpp"

namespace ink {
namespace {

/// Writes deflate's bit stream: values least significant bit first, Huffman codes most first.
struct BitWriter {
  std::vector<std::uint8_t> bytes;
  int used = 8;
  void put(std::uint32_t value, int n) {
    for (int i = 0; i < n; ++i) {
      if (used == 8) bytes.push_back(0), used = 0;
      bytes.back() |= std::uint8_t(((value >> i) & 1) << used++);
    }
  }
  void code(std::uint32_t code, int n) {
    for (int i = n - 1; i >= 0; --i) put((code >> i) & 1, 1);
  }
};

std::uint32_t adler(const std::vector<std::uint8_t>& d) {
  std::uint32_t a = 1, b = 0;
  for (auto c : d) a = (a + c) % 65521, b = (b + a) % 65521;
  return b << 16 | a;
}

/// zlib header + the deflate bits + the Adler-32 of `expected`.
std::vector<std::uint8_t> zlib(const BitWriter& w, const std::vector<std::uint8_t>& expected) {
  std::vector<std::uint8_t> z = {0x78, 0x01};
  z.insert(z.end(), w.bytes.begin(), w.bytes.end());
  std::uint32_t s = adler(expected);
  for (int k = 3; k >= 0; --k) z.push_back(std::uint8_t(s >> (8 * k)));
  return z;
}

Result<> run(const std::vector<std::uint8_t>& z, std::size_t expected, std::vector<std::uint8_t>* out = nullptr) {
  std::vector<std::uint8_t> o;
  Result<> r = inflateZlib(z.data(), z.size(), expected, o);
  if (out) *out = o;
  return r;
}

// Fixed Huffman codes (RFC 1951 3.2.6).
void literal(BitWriter& w, int v) { v < 144 ? w.code(0x30 + v, 8) : w.code(0x190 + v - 144, 9); }
void endOfBlock(BitWriter& w) { w.code(0, 7); }

TEST(Inflate, a_fixed_block_with_a_back_reference_repeats_the_run) {
  BitWriter w;
  w.put(1, 1), w.put(1, 2);
  literal(w, 'a'), literal(w, 'b');
  w.code(1, 7);  // length 3 (symbol 257)
  w.code(1, 5);  // distance 2
  endOfBlock(w);
  std::vector<std::uint8_t> expected = {'a', 'b', 'a', 'b', 'a'}, out;
  Result<> r = run(zlib(w, expected), 5, &out);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(out, expected);
}

TEST(Inflate, a_distance_before_the_start_is_corrupt) {
  BitWriter w;
  w.put(1, 1), w.put(1, 2);
  literal(w, 'a');
  w.code(1, 7), w.code(1, 5);  // length 3, distance 2: one byte written so far
  endOfBlock(w);
  EXPECT_EQ(run(zlib(w, {}), 4).error(), "corrupt image data: distance reaches before the start");
}

TEST(Inflate, distance_codes_30_and_31_are_corrupt) {
  BitWriter w;
  w.put(1, 1), w.put(1, 2);
  literal(w, 'a');
  w.code(1, 7), w.code(30, 5);
  endOfBlock(w);
  EXPECT_EQ(run(zlib(w, {}), 4).error(), "corrupt image data: invalid distance code");
}

TEST(Inflate, length_symbols_286_and_287_are_corrupt) {
  BitWriter w;
  w.put(1, 1), w.put(1, 2);
  literal(w, 'a');
  w.code(0xc6, 8);  // symbol 286
  EXPECT_EQ(run(zlib(w, {}), 4).error(), "corrupt image data: invalid length symbol");
}

TEST(Inflate, the_reserved_block_type_is_corrupt) {
  BitWriter w;
  w.put(1, 1), w.put(3, 2);
  EXPECT_EQ(run(zlib(w, {}), 4).error(), "corrupt image data: reserved block type");
}

TEST(Inflate, a_stored_block_whose_length_check_fails_is_corrupt) {
  std::vector<std::uint8_t> z = {0x78, 0x01, 0x01, 0x02, 0x00, 0xfd, 0xfe, 'a', 'b', 0, 0, 0, 0};
  EXPECT_EQ(run(z, 2).error(), "corrupt image data: stored block length check");
  z[5] = 0xff, z[6] = 0xfe;
  EXPECT_EQ(run(z, 2).error(), "corrupt image data: stored block length check");
}

TEST(Inflate, a_stored_block_longer_than_the_data_is_refused) {
  std::vector<std::uint8_t> z = {0x78, 0x01, 0x01, 0x10, 0x00, 0xef, 0xff, 'a', 'b'};
  EXPECT_EQ(run(z, 16).error(), "corrupt image data: stored block runs past the data");
}

TEST(Inflate, the_zlib_header_is_checked) {
  EXPECT_EQ(run({0x78}, 1).error(), "truncated image data");
  EXPECT_EQ(run({0x79, 0x01, 0x03, 0x00}, 1).error(), "corrupt image data: not a zlib stream");  // CM 9
  EXPECT_EQ(run({0x78, 0x02, 0x03, 0x00}, 1).error(), "corrupt image data: not a zlib stream");  // check bits
  EXPECT_EQ(run({0x78, 0x20, 0, 0, 0, 0}, 1).error(), "unsupported image data: preset dictionary");
}

TEST(Inflate, a_wrong_adler32_is_corrupt_and_a_missing_one_truncated) {
  BitWriter w;
  w.put(1, 1), w.put(1, 2);
  literal(w, 200);
  endOfBlock(w);
  std::vector<std::uint8_t> z = zlib(w, {200});
  ASSERT_TRUE(run(z, 1).ok());
  z.back() ^= 1;
  EXPECT_EQ(run(z, 1).error(), "corrupt image data: checksum mismatch");
  z.resize(z.size() - 2);
  EXPECT_EQ(run(z, 1).error(), "truncated image data");
}

TEST(Inflate, every_truncation_of_a_stream_is_refused) {
  BitWriter w;
  w.put(1, 1), w.put(1, 2);
  std::vector<std::uint8_t> expected;
  for (int i = 0; i < 40; ++i) literal(w, (i * 7) & 0xff), expected.push_back(std::uint8_t((i * 7) & 0xff));
  w.code(9, 7), w.put(1, 1);  // length 12 (symbol 265: 11 + one extra bit)
  w.code(3, 5);               // distance 4
  for (int i = 0; i < 12; ++i) expected.push_back(expected[expected.size() - 4]);
  endOfBlock(w);
  std::vector<std::uint8_t> z = zlib(w, expected), out;
  ASSERT_TRUE(run(z, expected.size(), &out).ok());
  EXPECT_EQ(out, expected);
  for (std::size_t n = 0; n < z.size(); ++n) {
    std::vector<std::uint8_t> cut(z.begin(), z.begin() + std::ptrdiff_t(n));
    Result<> r = run(cut, expected.size());
    EXPECT_FALSE(r.ok()) << n;
    EXPECT_FALSE(r.error().empty()) << n;
  }
}

/// The dynamic block header: HLIT, HDIST, HCLEN and the code length code lengths (in RFC order).
void dynamicHeader(BitWriter& w, int nlit, int ndist, const std::vector<int>& clen) {
  w.put(1, 1), w.put(2, 2);
  w.put(std::uint32_t(nlit - 257), 5), w.put(std::uint32_t(ndist - 1), 5), w.put(std::uint32_t(clen.size() - 4), 4);
  for (int l : clen) w.put(std::uint32_t(l), 3);
}

TEST(Inflate, dynamic_block_headers_that_break_the_rules_are_corrupt) {
  {
    BitWriter w;
    dynamicHeader(w, 287, 1, {0, 0, 0, 1});
    EXPECT_EQ(run(zlib(w, {}), 4).error(), "corrupt image data: too many codes in a dynamic block");
  }
  {
    BitWriter w;
    dynamicHeader(w, 257, 1, std::vector<int>(19, 1));
    EXPECT_EQ(run(zlib(w, {}), 4).error(), "corrupt image data: over-subscribed code length code");
  }
  {
    BitWriter w;  // only symbol 0 has a code ('0'): '1' is no code
    dynamicHeader(w, 257, 1, {0, 0, 0, 1});
    w.put(1, 1);
    EXPECT_EQ(run(zlib(w, {}), 4).error(), "corrupt image data: invalid code length code");
  }
  {
    BitWriter w;  // symbols 16 ('1') and 0 ('0'): a repeat first has nothing to repeat
    dynamicHeader(w, 257, 1, {1, 0, 0, 1});
    w.code(1, 1);
    EXPECT_EQ(run(zlib(w, {}), 4).error(), "corrupt image data: repeat with no previous length");
  }
  {
    BitWriter w;  // symbol 18 only ('0'): 138 + 120 zeros, so symbol 256 has no code
    dynamicHeader(w, 257, 1, {0, 0, 1, 0});
    w.code(0, 1), w.put(127, 7), w.code(0, 1), w.put(109, 7);
    EXPECT_EQ(run(zlib(w, {}), 4).error(), "corrupt image data: no end-of-block code");
  }
  {
    BitWriter w;  // 138 zeros, then 138 more: past the 258 lengths announced
    dynamicHeader(w, 257, 1, {0, 0, 1, 0});
    w.code(0, 1), w.put(127, 7), w.code(0, 1), w.put(127, 7);
    EXPECT_EQ(run(zlib(w, {}), 4).error(), "corrupt image data: code lengths run past their count");
  }
}

TEST(Inflate, output_longer_than_the_image_is_refused_by_a_literal_or_a_copy) {
  BitWriter w;
  w.put(1, 1), w.put(1, 2);
  literal(w, 1), literal(w, 2), literal(w, 3);
  endOfBlock(w);
  EXPECT_EQ(run(zlib(w, {1, 2, 3}), 2).error(), "corrupt image data: more image data than the image holds");
  BitWriter c;
  c.put(1, 1), c.put(1, 2);
  literal(c, 1);
  c.code(1, 7), c.code(0, 5);  // 3 more copies of it
  endOfBlock(c);
  EXPECT_EQ(run(zlib(c, {1, 1, 1, 1}), 3).error(), "corrupt image data: more image data than the image holds");
}

}  // namespace
}  // namespace ink
