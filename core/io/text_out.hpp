#pragma once
// A growing text buffer for the writer: numbers are formatted straight into it, a whole array
// at a time, so saving 10,000 strokes costs little more than the bytes it writes.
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

  /// Room for n more bytes; write them through the pointer and pass the end to advance().
  char* room(std::size_t n);
  void advance(char* end) { len_ = std::size_t(end - buf_.data()); }

  void raw(std::string_view s);
  void string(std::string_view s);  // as a JSON string, escaped
  void integer(std::int64_t v);
  template <class T>
  void quantity(T v, Quantity q) {
    advance(writeGrid(room(kMaxNumberChars), gridSteps(double(v), q), q.decimals));
  }
  std::string take();

  /// Writes steps * 10^-decimals as a short decimal ("12.5", "-3", "0.0401").
  static char* writeGrid(char* p, std::int64_t steps, int decimals);

 private:
  std::string buf_;
  std::size_t len_ = 0;
};

}  // namespace ink::io
