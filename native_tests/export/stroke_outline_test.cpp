// Outline polygons of solid strokes: the boundary of the strip the renderer tessellates.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/export/stroke_outline.hpp"
#include "core/geom/box.hpp"
#include "native_tests/render/render_fixtures.hpp"

namespace ink {
namespace {

double signedArea(const Ring& r) {
  double a = 0;
  for (std::size_t i = 0, j = r.size() - 1; i < r.size(); j = i++) a += cross(r[j], r[i]);
  return 0.5 * a;
}

// The mesh's triangles, signed: by Green's theorem their sum is the signed area its boundary
// encloses, whatever overlaps, so an outline that is that boundary has the same.
double meshSignedArea(const StrokePath& path, bool closed, const TessellationScale& scale) {
  std::vector<InkVertex> v;
  std::vector<std::uint32_t> idx;
  std::vector<FlatPoint> scratch;
  MeshWriter w{v, idx};
  appendStrokeOutline(path, closed, {0, 0, 0, 1}, scale, w, scratch);
  double a = 0;
  for (std::size_t k = 0; k + 2 < idx.size(); k += 3) {
    const InkVertex &p = v[idx[k]], &q = v[idx[k + 1]], &r = v[idx[k + 2]];
    a += 0.5 * (double(q.x - p.x) * double(r.y - p.y) - double(r.x - p.x) * double(q.y - p.y));
  }
  return a;
}

double outlineSignedArea(const std::vector<Ring>& rings) {
  double a = 0;
  for (const Ring& r : rings) a += signedArea(r);
  return a;
}

}  // namespace

TEST(StrokeOutline, a_straight_stroke_is_one_ring_as_wide_as_the_stroke_with_round_caps) {
  const TessellationScale scale{1.0};
  const std::vector<Ring> rings = strokeOutline(test::linePath({100, 300}, {500, 300}, 8, 8), false, scale);
  ASSERT_EQ(rings.size(), 1u);
  Box b;
  for (Vec2 p : rings[0]) b.add(p);
  EXPECT_NEAR(b.min.y, 296, 1e-9);
  EXPECT_NEAR(b.max.y, 304, 1e-9);
  EXPECT_NEAR(b.min.x, 96, 1e-9) << "a round cap reaches half the width beyond the end";
  EXPECT_NEAR(b.max.x, 504, 1e-9);
  // Capsule: a 400 x 8 rectangle and a disc of radius 4, less at most the caps' chords'
  // sagitta (0.3 px) along their length.
  const double capsule = 400 * 8 + std::numbers::pi * 16;
  EXPECT_LE(std::abs(signedArea(rings[0])), capsule);
  EXPECT_GE(std::abs(signedArea(rings[0])), capsule - 0.3 * 2 * std::numbers::pi * 4);
}

TEST(StrokeOutline, the_width_follows_the_control_points) {
  const std::vector<Ring> rings = strokeOutline(test::linePath({0, 0}, {300, 0}, 2, 10), false, TessellationScale{1.0});
  ASSERT_EQ(rings.size(), 1u);
  double atStart = 0, atEnd = 0;
  for (Vec2 p : rings[0]) {
    if (std::abs(p.x) < 1e-9) atStart = std::max(atStart, std::abs(p.y));
    if (std::abs(p.x - 300) < 1e-9) atEnd = std::max(atEnd, std::abs(p.y));
  }
  EXPECT_NEAR(atStart, 1, 1e-6);
  EXPECT_NEAR(atEnd, 5, 1e-6);
}

TEST(StrokeOutline, encloses_what_the_mesh_covers_for_curves_corners_loops_and_dots) {
  const TessellationScale scale{1.5};
  struct Case {
    const char* name;
    StrokePath path;
    bool closed;
  };
  const std::vector<Case> cases = {
      {"curve", test::curvePath({50, 200}, 9), false},
      {"corner", test::polygonPath({{0, 0}, {200, 0}, {200, 150}}, 12), false},
      {"closed square", test::polygonPath({{0, 0}, {200, 0}, {200, 200}, {0, 200}}, 6), true},
      {"dot", test::dotPath({40, 40}, 10), false},
  };
  for (const Case& c : cases) {
    StrokePath path = c.path;
    if (std::string(c.name) == "corner") {  // an open polyline of two legs: drop the closing leg
      path.points.resize(7);
      path.widths.resize(7);
      path.alphas.resize(7);
    }
    const std::vector<Ring> rings = strokeOutline(path, c.closed, scale);
    const double mesh = meshSignedArea(path, c.closed, scale);
    ASSERT_GT(std::abs(mesh), 10) << c.name;
    EXPECT_NEAR(std::abs(outlineSignedArea(rings)), std::abs(mesh), 1e-3 * std::abs(mesh)) << c.name;
  }
}

TEST(StrokeOutline, a_closed_loop_has_an_outer_and_an_inner_rim_wound_opposite_ways) {
  const std::vector<Ring> rings =
      strokeOutline(test::polygonPath({{0, 0}, {200, 0}, {200, 200}, {0, 200}}, 10), true, TessellationScale{1.0});
  ASSERT_EQ(rings.size(), 2u);
  EXPECT_LT(signedArea(rings[0]) * signedArea(rings[1]), 0);
  // The band between them: 210^2 less the round corners' missing bits, minus 190^2; the inner
  // rim runs out to each corner point and back, where the strip's quads overlap (a 5 x 5
  // square wound twice, filled once by nonzero), so those count twice in the signed area.
  const double band = 210.0 * 210 - (4 - std::numbers::pi) * 25 - 190.0 * 190;
  EXPECT_NEAR(std::abs(signedArea(rings[0]) + signedArea(rings[1])), band + 4 * 25, 3.0);
}

TEST(StrokeOutline, translucent_points_average_along_the_line) {
  EXPECT_NEAR(meanAlpha(test::linePath({0, 0}, {100, 0}, 4, 4, 0.2f, 0.6f), TessellationScale{1.0}), 0.4, 1e-3);
  EXPECT_EQ(meanAlpha(test::linePath({0, 0}, {100, 0}, 4, 4), TessellationScale{1.0}), 1.0f);
}

}  // namespace ink
