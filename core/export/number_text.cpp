#include "core/export/number_text.hpp"

#include <charconv>
#include <cmath>

namespace ink {

void appendNumber(std::string& out, double value, int decimals) {
  if (!std::isfinite(value)) value = 0;
  char buffer[64];
  // Beyond 1e15 fixed decimals no longer round-trip; no output px is ever that far out.
  value = std::fmax(-1e15, std::fmin(1e15, value));
  const std::to_chars_result r = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, decimals);
  char* end = r.ptr;
  bool point = false;
  for (char* c = buffer; c < end; ++c) point = point || *c == '.';
  if (point) {
    while (end[-1] == '0') --end;
    if (end[-1] == '.') --end;
  }
  const char* begin = buffer;
  if (end - begin == 2 && begin[0] == '-' && begin[1] == '0') ++begin;  // "-0.001" rounds to "-0"
  out.append(begin, std::size_t(end - begin));
}

}  // namespace ink
