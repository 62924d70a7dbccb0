#include "core/io/text_out.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cstdlib>

namespace ink::io {

void TextOut::makeRoom(std::size_t n) {
  // 64 KB: a 200-sample stroke's samples at most, well inside the cache.
  constexpr std::size_t kScratch = 64 * 1024;
  if (used_) text_.append(scratch_.get(), used_);
  used_ = 0;
  if (n > capacity_) {
    capacity_ = std::max(n, kScratch);
    scratch_.reset(new char[capacity_]);  // not zeroed: only written bytes are appended
  }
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
  if (used_) text_.append(scratch_.get(), used_);
  used_ = 0;
  return std::move(text_);
}

char* TextOut::writeFixedSlow(char* p, std::int64_t steps, int decimals) {
  std::uint64_t a = std::uint64_t(steps);
  if (steps < 0) {
    *p++ = '-';
    a = ~a + 1;
  }
  return writeFixedWide(p, a, decimals);
}

char* TextOut::writeFixedWide(char* p, std::uint64_t magnitude, int decimals) {
  std::uint64_t scale = 1;
  for (int i = 0; i < decimals; ++i) scale *= 10;
  std::uint64_t whole = magnitude / scale, fraction = magnitude % scale;
  p = std::to_chars(p, p + 20, whole).ptr;
  if (fraction == 0) return p;
  *p++ = '.';
  int n = decimals;
  while (fraction % 10 == 0) fraction /= 10, --n;  // no trailing zeros
  for (int i = n - 1; i >= 0; --i) p[i] = char('0' + fraction % 10), fraction /= 10;
  return p + n;
}

}  // namespace ink::io
