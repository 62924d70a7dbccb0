#include "core/export/number_text.hpp"

#include <cassert>
#include <cmath>
#include <cstdint>

namespace ink {

// Rounded to an integer count of 10^-decimals and written digit by digit: no locale, and no
// floating-point std::to_chars (the wasm build's libc++ lacks it). IEEE multiplication and
// rounding give the same digits natively and in wasm.
void appendNumber(std::string& out, double value, int decimals) {
  assert(decimals >= 0 && decimals <= 6);
  if (!std::isfinite(value)) value = 0;
  std::uint64_t unit = 1;
  for (int k = 0; k < decimals; ++k) unit *= 10;
  // Beyond 1e12 output px nothing is a picture any more; the bound keeps the count in 64 bits.
  const double scaled = std::round(std::fmax(-1e12, std::fmin(1e12, value)) * double(unit));
  const bool negative = scaled < 0;
  const std::uint64_t count = std::uint64_t(negative ? -scaled : scaled);
  if (count == 0) {
    out += '0';  // never "-0"
    return;
  }
  if (negative) out += '-';
  char digits[24];
  int n = 0;
  std::uint64_t whole = count / unit, fraction = count % unit;
  do {
    digits[n++] = char('0' + whole % 10);
    whole /= 10;
  } while (whole > 0);
  while (n > 0) out += digits[--n];
  if (fraction == 0) return;
  int width = decimals;
  while (fraction % 10 == 0) {  // trailing zeros dropped
    fraction /= 10;
    --width;
  }
  out += '.';
  for (int k = width - 1; k >= 0; --k) {
    std::uint64_t d = fraction;
    for (int j = 0; j < k; ++j) d /= 10;
    out += char('0' + d % 10);
  }
}

}  // namespace ink
