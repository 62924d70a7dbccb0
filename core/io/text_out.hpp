#pragma once
// A growing text buffer for the writer: numbers are formatted straight into it, a whole array
// at a time, so saving 10,000 strokes costs little more than the bytes it writes.
#include <charconv>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/io/file_quantities.hpp"

namespace ink::io {

class TextOut {
 public:
  /// Longest text of one number: sign, 19 digits, point.
  static constexpr std::size_t kMaxNumberChars = 24;

  /// Expected size of the whole text, to avoid growing (and copying) it while writing.
  void reserve(std::size_t n);
  /// Room for n more bytes; write them through the pointer and pass the end to advance().
  char* room(std::size_t n);
  void advance(char* end) { len_ = std::size_t(end - buf_.data()); }

  void raw(std::string_view s);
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

 private:
  // Inline with a constant divisor: the writer formats every number of the file here.
  template <int D>
  static char* writeFixed(char* p, std::int64_t steps) {
    constexpr std::uint64_t kScale = D == 3 ? 1000 : 10000;
    std::uint64_t a = std::uint64_t(steps);
    if (steps < 0) *p++ = '-', a = ~a + 1;
    std::uint64_t whole = a / kScale, fraction = a % kScale;
    p = std::to_chars(p, p + 20, whole).ptr;
    if (fraction == 0) return p;
    *p++ = '.';
    int n = D;
    while (fraction % 10 == 0) fraction /= 10, --n;  // no trailing zeros
    for (int i = n - 1; i >= 0; --i) p[i] = char('0' + fraction % 10), fraction /= 10;
    return p + n;
  }
  static char* writeFixedSlow(char* p, std::int64_t steps, int decimals);

  std::string buf_;
  std::size_t len_ = 0;
};

}  // namespace ink::io
