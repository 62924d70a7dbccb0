#include <gtest/gtest.h>

#include <cmath>

#include "core/editor/segment_grid.hpp"
#include "native_tests/support/corpus.hpp"

namespace ink {

TEST(SegmentGrid, finds_what_a_search_of_every_segment_finds_within_the_radius) {
  for (const std::string& name : test::drawnStrokeNames()) {
    const std::vector<Sample>& s = test::corpus().at(name);
    Polyline line(s);
    for (double cell : {2.0, 9.0, 40.0}) {
      SegmentGrid grid(s, cell);
      for (int i = 0; i < 400; ++i) {
        // Points along the stroke pushed off it by up to 12 px, and some far away.
        const Sample& at = s[(i * 7919) % s.size()];
        Vec2 q{at.x + 12.0 * std::sin(i * 1.7), at.y + 12.0 * std::cos(i * 2.3)};
        if (i % 10 == 0) q += Vec2(500, -300);
        for (double r : {0.5, 4.0, 10.0}) {
          Polyline::Projection all = line.project(q), near = grid.nearestWithin(line, q, r);
          if (all.distance <= r) {
            EXPECT_NEAR(near.distance, all.distance, 1e-9) << name;
            EXPECT_NEAR(near.arc, all.arc, 1e-6) << name;
          } else {
            EXPECT_TRUE(std::isinf(near.distance)) << name;
          }
        }
      }
    }
  }
}

}  // namespace ink
