#pragma once
// A number as a message shows it: at most `significant` significant digits, no trailing zeros
// ("0.005", "10", "1e+308"), the same in every build (printf's %g, not locale-dependent streams).
#include <cstdio>
#include <string>

namespace ink {

inline std::string numberText(double v, int significant = 10) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*g", significant, v);
  return text;
}

}  // namespace ink
