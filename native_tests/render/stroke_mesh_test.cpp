#include "core/render/stroke_mesh.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/render/ink_colour.hpp"
#include "native_tests/render/render_fixtures.hpp"

namespace ink {
namespace {

struct Built {
  std::vector<InkVertex> v;
  std::vector<std::uint32_t> i;
};

Built outline(const StrokePath& p, double scale = 1, Rgba colour = {0, 0, 0, 1}, bool closed = false) {
  Built b;
  MeshWriter w{b.v, b.i};
  std::vector<FlatPoint> scratch;
  appendStrokeOutline(p, closed, colour, TessellationScale{scale}, w, scratch);
  return b;
}

TEST(StrokeMesh, straight_constant_width_outline_lies_at_half_width) {
  Built b = outline(test::linePath({0, 0}, {100, 0}, 10, 10));
  ASSERT_FALSE(b.v.empty());
  float minY = 1e9f, maxY = -1e9f;
  for (const InkVertex& v : b.v) {
    minY = std::min(minY, v.y);
    maxY = std::max(maxY, v.y);
    // Along the body every outline vertex sits exactly on the edge (or the centre line).
    if (v.x > 0.01f && v.x < 99.99f) EXPECT_TRUE(std::abs(std::abs(v.y) - 5.0f) < 1e-4f || std::abs(v.y) < 1e-4f) << v.y;
  }
  EXPECT_NEAR(minY, -5.0f, 1e-4f);
  EXPECT_NEAR(maxY, 5.0f, 1e-4f);
  for (std::size_t k = 0; k < b.i.size(); ++k) ASSERT_LT(b.i[k], b.v.size());
  EXPECT_EQ(b.i.size() % 3, 0u);
}

TEST(StrokeMesh, outline_widths_follow_the_path_widths) {
  // Evenly spaced control points: x = 100 t, and the width swells 2 -> 10 -> 2 along t.
  StrokePath swell = test::linePath({0, 0}, {100, 0}, 2, 2);
  swell.widths = {2, 12, 12, 2};
  Built b = outline(swell);
  int checked = 0;
  for (const InkVertex& v : b.v) {
    if (v.x <= 0.01f || v.x >= 99.99f || std::abs(v.y) < 1e-4f) continue;
    double t = v.x / 100.0;
    EXPECT_NEAR(std::abs(v.y), 0.5 * bernstein3(2, 12, 12, 2, t), 1e-3) << "at x=" << v.x;
    ++checked;
  }
  EXPECT_GT(checked, 4);
}

TEST(StrokeMesh, round_caps_reach_half_width_beyond_the_ends) {
  Built b = outline(test::linePath({0, 0}, {100, 0}, 10, 10));
  float minX = 1e9f, maxX = -1e9f;
  for (const InkVertex& v : b.v) {
    minX = std::min(minX, v.x);
    maxX = std::max(maxX, v.x);
    EXPECT_LE(std::hypot(std::min(v.x, 0.0f) + std::max(v.x - 100.0f, 0.0f), v.y), 5.0f + 1e-4f);
  }
  EXPECT_NEAR(minX, -5.0f, 1e-3f);
  EXPECT_NEAR(maxX, 105.0f, 1e-3f);
}

TEST(StrokeMesh, a_dot_is_a_disc_of_its_width) {
  Built b = outline(test::dotPath({10, 20}, 8));
  int rim = 0;
  for (const InkVertex& v : b.v) {
    double r = std::hypot(v.x - 10.0, v.y - 20.0);
    EXPECT_TRUE(r < 1e-4 || std::abs(r - 4.0) < 1e-4) << r;
    if (r > 1) ++rim;
  }
  EXPECT_GE(rim, 8);  // one vertex per rim point
  double area = 0;
  for (std::size_t k = 0; k < b.i.size(); k += 3)
    if (test::alphaOf(b.v[b.i[k]].rgba) == 255 && test::alphaOf(b.v[b.i[k + 1]].rgba) == 255 &&
        test::alphaOf(b.v[b.i[k + 2]].rgba) == 255)
      area += test::triangleArea(b.v[b.i[k]], b.v[b.i[k + 1]], b.v[b.i[k + 2]]);
  // The rim polygon is inscribed in the disc within the flattening tolerance.
  double tol = kFlattenToleranceDevicePx;
  EXPECT_LE(area, std::numbers::pi * 16);
  EXPECT_GE(area, std::numbers::pi * (4 - tol) * (4 - tol));
}

TEST(StrokeMesh, rim_vertices_sit_half_a_device_px_out_and_carry_the_premultiplied_colour) {
  Rgba colour{1.0f, 0.5f, 0.0f, 0.5f};
  Built b = outline(test::linePath({0, 0}, {100, 0}, 10, 10), 2, colour);
  std::uint32_t expected = 128u | 64u << 8 | 0u << 16 | 128u << 24;  // (1*.5, .5*.5, 0, .5) * 255
  EXPECT_EQ(packPremultiplied(colour), expected);
  int rims = 0, centres = 0;
  for (const InkVertex& v : b.v) {
    EXPECT_EQ(v.rgba, expected);
    EXPECT_FLOAT_EQ(v.halfWidth, 5.0f);
    double out = std::hypot(v.extrudeX, v.extrudeY);
    if (v.side == 0) {
      ++centres;  // the centre of a cap's fan
      EXPECT_EQ(out, 0.0);
    } else {
      ++rims;
      EXPECT_EQ(std::abs(v.side), 1.0f);
      EXPECT_NEAR(out, 0.5, 1e-6);  // half a device px outside the true edge
      double radial = (v.x - std::clamp(v.x, 0.0f, 100.0f)) * v.extrudeX + v.y * v.extrudeY;
      EXPECT_GT(radial, 0) << "extrusion points outwards";
    }
  }
  EXPECT_EQ(centres, 2);
  EXPECT_GT(rims, 8);
}

TEST(StrokeMesh, the_coverage_ramp_is_one_device_px_centred_on_the_true_edge) {
  Built b = outline(test::linePath({0, 0}, {100, 0}, 10, 10));
  auto at = [&](double x, double y, double scale) { return test::inkAlphaAt(b.v, b.i, {x, y}, scale); };
  EXPECT_NEAR(at(50.3, 0.1, 1), 1.0, 1e-6);
  EXPECT_NEAR(at(50.3, 4.4, 1), 1.0, 1e-6);
  EXPECT_NEAR(at(50.3, 5.0, 1), 0.5, 1e-3);
  EXPECT_NEAR(at(50.3, -5.25, 1), 0.25, 1e-3);
  EXPECT_NEAR(at(50.3, 5.6, 1), 0.0, 1e-6);
  EXPECT_NEAR(at(105.0, 0.01, 1), 0.5, 0.05);  // the round cap's tip
  // Zoomed within the bucket (tessellated at 1, seen at 1.4 device px per scene px): the ramp
  // stays one device px wide and centred on the true edge.
  EXPECT_NEAR(at(50.3, 5.0, 1.4), 0.5, 1e-3);
  EXPECT_NEAR(at(50.3, 5.0 + 0.25 / 1.4, 1.4), 0.25, 1e-3);
  EXPECT_NEAR(at(50.3, 5.0 - 0.5 / 1.4, 1.4), 1.0, 1e-3);
}

TEST(StrokeMesh, translucent_ink_never_doubles_up_along_a_smooth_curve) {
  Built b = outline(test::curvePath({0, 0}, 6), 1, {0, 0, 0, 0.5f});
  // Points on the centre line, away from the caps.
  StrokePath p = test::curvePath({0, 0}, 6);
  int checked = 0;
  for (std::size_t seg = 0; seg < 2; ++seg)
    for (double t = 0.13; t < 1; t += 0.17) {
      Vec2 q = p.segment(seg).at(t) + Vec2{0.013, 0.007};
      EXPECT_NEAR(test::inkAlphaAt(b.v, b.i, q, 1), 128.0 / 255.0, 1e-3) << "segment " << seg << " t " << t;
      ++checked;
    }
  EXPECT_GT(checked, 8);
}

TEST(StrokeMesh, per_point_alpha_multiplies_the_colour) {
  Built b = outline(test::linePath({0, 0}, {100, 0}, 6, 6, 1.0f, 0.0f));
  for (const InkVertex& v : b.v) {
    if (v.rgba == 0 || v.x < 1 || v.x > 99) continue;
    double expectedAlpha = 255.0 * (1.0 - v.x / 100.0);
    EXPECT_NEAR(test::alphaOf(v.rgba), expectedAlpha, 1.5) << "at x=" << v.x;
  }
}

TEST(StrokeMesh, hairlines_are_one_device_px_wide_with_coverage_as_alpha) {
  StrokePath thin = test::linePath({0, 0}, {100, 0}, 0.5, 0.5);
  Built atZoom1 = outline(thin, 1.0);
  for (const InkVertex& v : atZoom1.v) {
    EXPECT_NEAR(test::alphaOf(v.rgba), 128, 1);  // a quarter px either side covers half a pixel
    if (v.side != 0 && v.x > 0.01f && v.x < 99.99f) EXPECT_NEAR(std::abs(v.y) + std::abs(v.extrudeY), 1.0, 1e-5);
  }
  // A tent one device px to either side of the centre line.
  EXPECT_NEAR(test::inkAlphaAt(atZoom1.v, atZoom1.i, {50.3, 0.001}, 1), 128.0 / 255.0, 2e-3);
  EXPECT_NEAR(test::inkAlphaAt(atZoom1.v, atZoom1.i, {50.3, 0.5}, 1), 64.0 / 255.0, 2e-3);
  EXPECT_NEAR(test::inkAlphaAt(atZoom1.v, atZoom1.i, {50.3, -1.01}, 1), 0.0, 1e-6);
  Built atZoom4 = outline(thin, 4.0);  // 2 device px wide: a solid body again
  bool opaque = false;
  for (const InkVertex& v : atZoom4.v) opaque |= test::alphaOf(v.rgba) == 255;
  EXPECT_TRUE(opaque);
}

TEST(StrokeMesh, smooth_curves_share_sections_and_corners_get_round_joins) {
  // A right-angle corner gets a join fan with its own centre vertex; a gentle arc does not.
  StrokePath corner = test::linePath({0, 0}, {50, 0}, 8, 8);
  float w[4] = {8, 8, 8, 8}, a[4] = {1, 1, 1, 1};
  corner.append({{Vec2{50, 0}, Vec2{50, 50.0 / 3}, Vec2{50, 100.0 / 3}, Vec2{50, 50}}}, w, a);
  Built b = outline(corner);
  float maxX = -1e9f, minY = 1e9f;
  for (const InkVertex& v : b.v) {
    maxX = std::max(maxX, v.x);
    minY = std::min(minY, v.y);
  }
  EXPECT_NEAR(maxX, 54.0f, 1e-3f);  // the join's outer rim is round: radius 4 about (50, 0)
  EXPECT_NEAR(minY, -4.0f, 1e-3f);
  for (const InkVertex& v : b.v)
    if (v.x > 50.01f && v.y < -0.01f) EXPECT_NEAR(std::hypot(v.x - 50.0, v.y), 4.0, 1e-3);
}

TEST(StrokeMesh, closed_loops_join_at_the_seam_without_caps) {
  StrokePath square = test::polygonPath({{0, 0}, {100, 0}, {100, 100}, {0, 100}}, 4);
  Built open = outline(square, 1, {0, 0, 0, 1}, false);
  Built closed = outline(square, 1, {0, 0, 0, 1}, true);
  EXPECT_LT(closed.v.size(), open.v.size());
  for (const InkVertex& v : closed.v) {
    EXPECT_GE(v.x, -2.0f - 1e-4f);
    EXPECT_GE(v.y, -2.0f - 1e-4f);
  }
}

TEST(StrokeMesh, degenerate_paths_make_no_nan) {
  StrokePath nanPath = test::linePath({0, 0}, {100, 0}, 4, 4);
  nanPath.points[1] = {NAN, 3};
  nanPath.widths[2] = NAN;
  StrokePath still = test::linePath({5, 5}, {5, 5}, 4, 4);
  StrokePath mismatched = test::linePath({0, 0}, {10, 0}, 4, 4);
  mismatched.widths.pop_back();
  for (const StrokePath& p : {nanPath, still, mismatched, StrokePath{}}) {
    Built b = outline(p);
    for (const InkVertex& v : b.v)
      ASSERT_TRUE(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.extrudeX) && std::isfinite(v.extrudeY));
    for (std::uint32_t i : b.i) ASSERT_LT(i, b.v.size());
  }
  // A path that never moves is drawn as a dot.
  Built dot = outline(still);
  EXPECT_FALSE(dot.v.empty());
}

}  // namespace
}  // namespace ink
