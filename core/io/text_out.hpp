#pragma once
// A growing text buffer for the writer: numbers are formatted straight into it, a whole array
// at a time, so saving 10,000 strokes costs little more than the bytes it writes.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <string_view>

#include "core/io/file_quantities.hpp"

namespace ink::io {

class TextOut {
 public:
  /// Longest text of one number: sign, 19 digits, point.
  static constexpr std::size_t kMaxNumberChars = 24;

  /// Expected size of the whole text, so it is allocated once (and never zeroed first).
  void reserve(std::size_t n) { text_.reserve(n); }
  /// Room for n more bytes; write them through the pointer and pass the end to advance().
  char* room(std::size_t n) {
    if (used_ + n > capacity_) [[unlikely]]
      makeRoom(n);
    return scratch_.get() + used_;
  }
  void advance(char* end) { used_ = std::size_t(end - scratch_.get()); }

  void raw(std::string_view s) {
    char* p = room(s.size());
    std::memcpy(p, s.data(), s.size());
    used_ += s.size();
  }
  void string(std::string_view s);  // as a JSON string, escaped
  void integer(std::int64_t v);
  /// A finite double at full precision, the shortest of 15..17 significant digits that reads
  /// back as the same double (for values no decimal grid may round: rest rotations).
  void exact(double v);
  template <class T>
  void quantity(T v, Quantity q) {
    advance(writeGrid(room(kMaxNumberChars), gridSteps(double(v), q), q.decimals));
  }
  std::string take();

  /// Writes steps * 10^-decimals as a short decimal ("12.5", "-3", "0.0401").
  static char* writeGrid(char* p, std::int64_t steps, int decimals) {
    switch (decimals) {
      case 3: return writeFixed<3>(p, steps);  // px, ms, degrees
      case 4: return writeFixed<4>(p, steps);  // fractions
      default: return writeFixedSlow(p, steps, decimals);
    }
  }
  /// The value on its quantity's grid, as writeGrid writes it.
  template <class T>
  static char* grid(char* p, T v, Quantity q) {
    return writeGrid(p, gridSteps(double(v), q), q.decimals);
  }

 private:
  // The writer formats every number of the file here, so this is inline, with constant
  // divisors, in 32-bit arithmetic (wasm divides 64-bit integers slowly) and two digits a step.
  static constexpr char kDigitPairs[] =
      "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
      "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
      "8081828384858687888990919293949596979899";
  static char* pair(char* p, std::uint32_t v) {  // v < 100, as two digits
    std::memcpy(p, kDigitPairs + 2 * v, 2);
    return p + 2;
  }
  static char* writeUnsigned(char* p, std::uint32_t v) {
    const int n = v < 10 ? 1 : v < 100 ? 2 : v < 1000 ? 3 : v < 10000 ? 4 : v < 100000 ? 5
                : v < 1000000 ? 6 : v < 10000000 ? 7 : v < 100000000 ? 8 : v < 1000000000 ? 9 : 10;
    char* q = p + n;
    while (v >= 100) pair(q -= 2, v % 100), v /= 100;
    if (v >= 10) pair(q - 2, v);
    else q[-1] = char('0' + v);
    return p + n;
  }
  template <int D>
  static char* writeFixed(char* p, std::int64_t steps) {
    std::uint64_t a = std::uint64_t(steps);
    if (steps < 0) *p++ = '-', a = ~a + 1;
    if (a >> 32) [[unlikely]]
      return writeFixedWide(p, a, D);
    constexpr std::uint32_t kScale = D == 3 ? 1000 : 10000;
    const std::uint32_t v = std::uint32_t(a), fraction = v % kScale;
    p = writeUnsigned(p, v / kScale);
    if (fraction == 0) return p;
    *p++ = '.';
    // Then D digits without the trailing zeros.
    std::uint32_t last;
    if constexpr (D == 3) {
      *p++ = char('0' + fraction / 100);
      last = fraction % 100;
      if (last == 0) return p;
    } else {
      const std::uint32_t first = fraction / 100;
      last = fraction % 100;
      if (last == 0) return pair(p, first) - (first % 10 == 0);
      p = pair(p, first);
    }
    return pair(p, last) - (last % 10 == 0);
  }
  static char* writeFixedWide(char* p, std::uint64_t magnitude, int decimals);
  static char* writeFixedSlow(char* p, std::int64_t steps, int decimals);
  void makeRoom(std::size_t n);

  // Numbers are written into a small buffer that stays in the cache, which is appended to the
  // text when full: a string cannot grow without zeroing what it grows by, which cost a pass
  // over memory the size of the file (most of a save, natively).
  std::string text_;
  std::unique_ptr<char[]> scratch_;
  std::size_t used_ = 0, capacity_ = 0;
};

}  // namespace ink::io
