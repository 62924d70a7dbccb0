#include <gtest/gtest.h>

#include <cmath>

#include "core/brush/dab.hpp"
#include "dab_fixtures.hpp"

namespace ink {
namespace {

std::vector<Dab> dabsOf(const Stroke& s) {
  std::vector<Dab> out;
  appendDabs(s, out);
  return out;
}

TEST(DabPlacement, a_straight_line_gets_length_over_a_quarter_diameter_plus_one_dabs) {
  for (double length : {10.0, 37.3, 100.0, 512.9}) {
    for (float d : {2.0f, 6.0f, 17.5f}) {
      Stroke s = test::straightBrushStroke({0, 0}, {length, 0}, d);
      double expected = length / (0.25 * d) + 1;
      EXPECT_NEAR(double(dabsOf(s).size()), expected, 1.0) << "length " << length << " d " << d;
    }
  }
}

}  // namespace
}  // namespace ink
