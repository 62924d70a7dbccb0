#include "core/tree/module_string.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace ink {

std::string symbolText(Symbol s) {
  if (isOpenSymbol(s)) return std::string("?") + char(s - kOpenSymbol);
  return std::string(1, char(s));
}

namespace {

// The fewest significant digits that read back as the same double ("0.1", not
// "0.10000000000000001"). snprintf and strtod, not floating-point to_chars: the wasm build's
// libc++ lacks it; both see only the "C" locale there.
void appendShortest(std::string& out, double v) {
  char text[40];
  if (v > -1e15 && v < 1e15 && v == std::floor(v)) {  // whole: "100", never "1e+02"
    std::snprintf(text, sizeof text, "%.0f", v);
    out += text;
    return;
  }
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, v);
    if (std::strtod(text, nullptr) == v || digits == 17) break;
  }
  out += text;
}

}  // namespace

void ModuleString::append(Symbol symbol, std::span<const double> values) {
  modules.push_back({symbol, std::uint16_t(values.size()), std::uint32_t(params.size())});
  params.insert(params.end(), values.begin(), values.end());
}

std::string ModuleString::text() const {
  std::string out;
  for (std::size_t i = 0; i < modules.size(); ++i) {
    out += symbolText(modules[i].symbol);
    const auto p = paramsOf(i);
    if (p.empty()) continue;
    out += '(';
    for (std::size_t k = 0; k < p.size(); ++k) {
      if (k) out += ',';
      appendShortest(out, p[k]);
    }
    out += ')';
  }
  return out;
}

}  // namespace ink
