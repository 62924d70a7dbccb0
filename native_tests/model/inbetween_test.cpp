#include <gtest/gtest.h>

#include <cmath>

#include "core/model/common_segments.hpp"
#include "core/model/inbetween_cache.hpp"
#include "native_tests/model/model_fixtures.hpp"

namespace ink {
namespace {

using test::find;

TEST(Inbetween, the_house_between_its_corners_is_their_bilinear_blend) {
  Model m = test::house();
  std::vector<Stroke> d = inbetween(m, {15, 22.5});
  ASSERT_EQ(d.size(), 3u);
  for (const Stroke& s : d) {
    const Stroke* c[4];
    for (int e = 0; e < 4; ++e) c[e] = find(m.extremes[e].curves, s.id);
    ASSERT_EQ(s.path.points.size(), c[0]->path.points.size());
    for (std::size_t i = 0; i < s.path.points.size(); ++i) {
      Vec2 expected = 0.25 * (c[0]->path.points[i] + c[1]->path.points[i] + c[2]->path.points[i] + c[3]->path.points[i]);
      EXPECT_NEAR(s.path.points[i].x, expected.x, 1e-9);
      EXPECT_NEAR(s.path.points[i].y, expected.y, 1e-9);
      float w = 0.25f * (c[0]->path.widths[i] + c[1]->path.widths[i] + c[2]->path.widths[i] + c[3]->path.widths[i]);
      EXPECT_NEAR(s.path.widths[i], w, 1e-5);
    }
    float r = 0.25f * (c[0]->style.color.r + c[1]->style.color.r + c[2]->style.color.r + c[3]->style.color.r);
    EXPECT_NEAR(s.style.color.r, r, 1e-6);
    EXPECT_TRUE(s.visible);
    EXPECT_TRUE(s.samples.empty());
  }
  const Stroke* walls = find(d, "walls");
  ASSERT_TRUE(walls && walls->style.fill);
  EXPECT_TRUE(walls->closed);
  float g = 0;
  for (int e = 0; e < 4; ++e) g += 0.25f * find(m.extremes[e].curves, "walls")->style.fill->g;
  EXPECT_NEAR(walls->style.fill->g, g, 1e-6);
}

TEST(Inbetween, each_corner_of_the_house_reproduces_its_extreme_exactly) {
  Model m = test::house();
  for (const Extreme& e : m.extremes) {
    std::vector<Stroke> d = inbetween(m, e.coords);
    ASSERT_EQ(d.size(), e.curves.size());
    for (std::size_t i = 0; i < d.size(); ++i) {
      EXPECT_EQ(d[i].id, e.curves[i].id);
      EXPECT_EQ(d[i].path, e.curves[i].path);
      EXPECT_EQ(d[i].style, e.curves[i].style);
      EXPECT_EQ(d[i].closed, e.curves[i].closed);
    }
  }
}

TEST(Inbetween, two_extremes_blend_linearly_along_one_axis) {
  Model m = test::yawModel({0, 60}, [](double yaw) {
    return std::vector<Stroke>{test::strokeThrough("a", {{yaw, 0}, {yaw + 10, 20}, {yaw, 40}})};
  });
  std::vector<Stroke> d = inbetween(m, {15, 0});
  ASSERT_EQ(d.size(), 1u);
  EXPECT_NEAR(d[0].path.points[0].x, 15.0, 1e-12);
  EXPECT_NEAR(d[0].path.points.back().x, 15.0, 1e-12);
}

TEST(Inbetween, curves_with_different_segment_counts_blend_after_refinement) {
  Model m = test::yawModel({0, 60}, [](double yaw) {
    std::vector<Vec2> joints = yaw == 0 ? std::vector<Vec2>{{0, 0}, {50, 30}, {100, 0}}
                                        : std::vector<Vec2>{{0, 10}, {20, 40}, {45, 35}, {70, 20}, {100, 10}};
    return std::vector<Stroke>{test::strokeThrough("a", joints)};
  });
  const StrokePath &a = m.extremes[0].curves[0].path, &b = m.extremes[1].curves[0].path;
  std::vector<Stroke> mid = inbetween(m, {30, 0});
  ASSERT_EQ(mid.size(), 1u);
  auto common = commonSegments({&a, &b});
  ASSERT_EQ(mid[0].path.segmentCount(), common[0].segmentCount());
  for (std::size_t i = 0; i < mid[0].path.points.size(); ++i) {
    Vec2 expected = 0.5 * (common[0].points[i] + common[1].points[i]);
    EXPECT_NEAR(glm::length(mid[0].path.points[i] - expected), 0.0, 1e-9);
  }
  // At an extreme, the refined curve still has that extreme's shape.
  std::vector<Stroke> at0 = inbetween(m, {0, 0});
  for (std::size_t i = 0; i < a.segmentCount(); ++i)
    for (double t : {0.0, 0.3, 0.7}) {
      Vec2 q = a.segment(i).at(t);
      double best = 1e9;
      for (std::size_t k = 0; k < at0[0].path.segmentCount(); ++k) {
        Cubic c = at0[0].path.segment(k);
        best = std::min(best, glm::length(c.at(c.nearestT(q)) - q));
      }
      EXPECT_LT(best, 1e-9);
    }
}

TEST(Inbetween, drawing_order_switches_where_the_nearest_extreme_changes) {
  Model m = test::yawModel({0, 60}, [](double yaw) {
    Stroke face = test::strokeThrough("face", {{0, 0}, {10, 10}}), ear = test::strokeThrough("ear", {{5, 0}, {15, 10}});
    return yaw == 0 ? std::vector<Stroke>{ear, face} : std::vector<Stroke>{face, ear};
  });
  auto order = [&](double yaw) {
    std::vector<Stroke> d = inbetween(m, {yaw, 0});
    return d.size() == 2 ? d[0].id + "," + d[1].id : std::string();
  };
  EXPECT_EQ(order(10), "ear,face");
  EXPECT_EQ(order(29.99), "ear,face");
  EXPECT_EQ(order(30), "ear,face");  // tie: the lower index
  EXPECT_EQ(order(30.01), "face,ear");
  EXPECT_EQ(order(59), "face,ear");
}

TEST(Inbetween, agreeing_orders_never_flicker) {
  Model m = test::yawModel({0, 30, 60, 90}, [](double yaw) {
    return std::vector<Stroke>{test::strokeThrough("b", {{yaw, 0}, {10, 10}}), test::strokeThrough("c", {{0, yaw}, {5, 5}}),
                               test::strokeThrough("a", {{1, 1}, {yaw, 9}})};
  });
  InbetweenCache cache;
  cache.build(m);
  std::vector<Stroke> d;
  for (double yaw = -10; yaw < 100; yaw += 0.37) {
    cache.evaluate({yaw, 0}, d);
    ASSERT_EQ(d.size(), 3u);
    EXPECT_EQ(d[0].id + d[1].id + d[2].id, "bca") << yaw;
  }
}

TEST(Inbetween, hidden_curves_fade_with_the_blended_visibility) {
  Model m = test::yawModel({0, 90}, [](double) {
    return std::vector<Stroke>{test::strokeThrough("head", {{0, 0}, {10, 10}}), test::strokeThrough("ear", {{5, 0}, {15, 10}})};
  });
  m.extremes[1].curves[1].visible = false;
  m.extremes[0].curves[1].style.color.a = 0.8f;
  m.extremes[1].curves[1].style.color.a = 0.8f;
  float previous = 1;
  for (double yaw = 0; yaw < 90; yaw += 4.5) {
    std::vector<Stroke> d = inbetween(m, {yaw, 0});
    const Stroke* ear = find(d, "ear");
    ASSERT_TRUE(ear) << yaw;
    EXPECT_NEAR(ear->style.color.a, 0.8 * (1 - yaw / 90), 1e-6) << yaw;
    EXPECT_LE(ear->style.color.a, previous);
    EXPECT_NEAR(find(d, "head")->style.color.a, m.extremes[0].curves[0].style.color.a, 1e-6);
    previous = ear->style.color.a;
  }
  std::vector<Stroke> hidden = inbetween(m, {90, 0});
  EXPECT_EQ(find(hidden, "ear"), nullptr);
  EXPECT_NE(find(hidden, "head"), nullptr);
}

TEST(Inbetween, the_closed_flag_follows_the_nearest_extreme) {
  Model m = test::yawModel({0, 60}, [](double) { return std::vector<Stroke>{test::strokeThrough("a", {{0, 0}, {10, 0}, {5, 8}, {0, 0}})}; });
  m.extremes[0].curves[0].closed = true;
  EXPECT_TRUE(inbetween(m, {20, 0})[0].closed);
  EXPECT_FALSE(inbetween(m, {40, 0})[0].closed);
}

TEST(Inbetween, colours_blend_in_straight_rgba) {
  Model m = test::yawModel({0, 60}, [](double yaw) {
    Stroke s = test::strokeThrough("a", {{0, 0}, {10, 0}});
    s.style.color = yaw == 0 ? Rgba{1, 0, 0, 1} : Rgba{0, 0, 1, 0.5f};
    return std::vector<Stroke>{s};
  });
  Rgba c = inbetween(m, {15, 0})[0].style.color;
  EXPECT_NEAR(c.r, 0.75, 1e-6);
  EXPECT_NEAR(c.b, 0.25, 1e-6);
  EXPECT_NEAR(c.a, 0.875, 1e-6);
}

TEST(Inbetween, degenerate_models) {
  Model empty = makeModel("m", "M");
  EXPECT_TRUE(inbetween(empty, {0, 0}).empty());
  Model one = test::yawModel({30}, [](double) { return test::houseCurves(0, 0); });
  std::vector<Stroke> d = inbetween(one, {200, -70});
  ASSERT_EQ(d.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(d[i].path, one.extremes[0].curves[i].path);
  Model two = test::yawModel({0, 60}, [](double yaw) { return std::vector<Stroke>{test::strokeThrough("a", {{yaw, 0}, {10, 0}})}; });
  double nan = std::nan("");
  EXPECT_EQ(inbetween(two, {nan, nan})[0].path, two.extremes[0].curves[0].path);  // yaw default 0
  EXPECT_EQ(inbetween(two, {})[0].path, two.extremes[0].curves[0].path);
  EXPECT_NEAR(inbetween(two, {30, 0, 1, 2})[0].path.points[0].x, 30.0, 1e-12);
}

TEST(Inbetween, a_curve_missing_from_an_extreme_still_draws) {
  Model m = test::yawModel({0, 60}, [](double yaw) {
    return std::vector<Stroke>{test::strokeThrough("a", {{yaw, 0}, {10, 0}}), test::strokeThrough("b", {{yaw, 5}, {10, 5}})};
  });
  m.extremes[1].curves.pop_back();  // invalid: "b" only in the first extreme
  std::vector<Stroke> d = inbetween(m, {45, 0});
  const Stroke* b = find(d, "b");
  ASSERT_TRUE(b);
  EXPECT_EQ(b->path, m.extremes[0].curves[1].path);  // its only shape
  EXPECT_NEAR(b->style.color.a, 0.25 * m.extremes[0].curves[1].style.color.a, 1e-6);  // fading as hidden
}

TEST(Inbetween, the_cache_gives_the_convenience_result_and_reuses_its_output) {
  Model m = test::house();
  InbetweenCache cache;
  cache.build(m);
  std::vector<Stroke> d;
  cache.evaluate({10, 40}, d);
  EXPECT_EQ(d, inbetween(m, {10, 40}));
  cache.evaluate({25, 5}, d);
  EXPECT_EQ(d, inbetween(m, {25, 5}));
  EXPECT_EQ(cache.curveCount(), 3u);
}

TEST(Inbetween, a_curve_the_caller_redraws_keeps_its_points_and_gets_everything_else) {
  Model m = test::house();
  InbetweenCache cache;
  cache.build(m);
  const std::size_t walls = cache.curveIndex("walls");
  ASSERT_LT(walls, cache.curveCount());
  EXPECT_EQ(cache.curveIndex("no such curve"), cache.curveCount());
  for (const std::vector<double>& at : {std::vector<double>{10, 40}, {25, 5}, {0, 0}}) {
    std::vector<Stroke> whole, redrawn;
    cache.evaluate(at, whole);
    redrawn.resize(whole.size());
    for (std::size_t i = 0; i < whole.size(); ++i)  // what the caller left there
      redrawn[i].path.points.assign(whole[i].path.points.size(), Vec2{-7, 7});
    ASSERT_EQ(cache.evaluateInto(at, DrawingTransform{}, redrawn, 0, walls), whole.size());
    for (std::size_t i = 0; i < whole.size(); ++i) {
      Stroke expected = whole[i];
      if (whole[i].id == "walls") expected.path.points.assign(whole[i].path.points.size(), Vec2{-7, 7});
      EXPECT_EQ(redrawn[i], expected) << whole[i].id;
    }
  }
}

}  // namespace
}  // namespace ink
