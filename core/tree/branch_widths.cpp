#include "core/tree/branch_widths.hpp"

#include <algorithm>
#include <cmath>

namespace ink {

double ageWidth(int age, int oldest, const AgeWidths& w) {
  if (oldest <= 0) return w.tip;
  const double t = double(std::clamp(age, 0, oldest)) / double(oldest);
  const double exponent = std::isfinite(w.exponent) && w.exponent > 0 ? w.exponent : 1.0;
  return w.tip + (w.trunk - w.tip) * std::pow(t, exponent);
}

}  // namespace ink
