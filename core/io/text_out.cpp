#include "core/io/text_out.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace ink::io {

void TextOut::reserve(std::size_t n) {
  if (n > buf_.size()) buf_.resize(n);
}

char* TextOut::room(std::size_t n) {
  if (len_ + n > buf_.size()) buf_.resize(std::max(buf_.size() + buf_.size() / 2, len_ + n));
  return buf_.data() + len_;
}

void TextOut::raw(std::string_view s) {
  char* p = room(s.size());
  std::memcpy(p, s.data(), s.size());
  advance(p + s.size());
}

void TextOut::string(std::string_view s) {
  static constexpr char kHex[] = "0123456789abcdef";
  char* p = room(s.size() * 6 + 2);
  *p++ = '"';
  for (char ch : s) {
    auto c = static_cast<unsigned char>(ch);
    if (c == '"' || c == '\\') {
      *p++ = '\\';
      *p++ = ch;
    } else if (c < 0x20) {
      *p++ = '\\';
      *p++ = 'u';
      *p++ = '0';
      *p++ = '0';
      *p++ = kHex[c >> 4];
      *p++ = kHex[c & 15];
    } else {
      *p++ = ch;
    }
  }
  *p++ = '"';
  advance(p);
}

void TextOut::integer(std::int64_t v) {
  char* p = room(kMaxNumberChars);
  advance(std::to_chars(p, p + kMaxNumberChars, v).ptr);
}

void TextOut::exact(double v) {
  // snprintf and strtod are correctly rounded in glibc and in musl (wasm), so the text is the
  // same on both; %g never writes a trailing zero.
  char buf[32];
  for (int digits = 15; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  raw(buf);
}

std::string TextOut::take() {
  buf_.resize(len_);
  len_ = 0;
  return std::move(buf_);
}

char* TextOut::writeFixedSlow(char* p, std::int64_t steps, int decimals) {
  std::uint64_t a = std::uint64_t(steps);
  if (steps < 0) {
    *p++ = '-';
    a = ~a + 1;
  }
  std::uint64_t scale = 1;
  for (int i = 0; i < decimals; ++i) scale *= 10;
  std::uint64_t whole = a / scale, fraction = a % scale;
  p = std::to_chars(p, p + 20, whole).ptr;
  if (fraction == 0) return p;
  *p++ = '.';
  int n = decimals;
  while (fraction % 10 == 0) fraction /= 10, --n;  // no trailing zeros
  for (int i = n - 1; i >= 0; --i) p[i] = char('0' + fraction % 10), fraction /= 10;
  return p + n;
}

}  // namespace ink::io
