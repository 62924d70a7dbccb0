// The in-between drawn as an extreme (InbetweenCache::evaluateExtreme): what an edit of an
// in-between puts in as the new extreme there.
#include <gtest/gtest.h>

#include "core/model/inbetween_cache.hpp"
#include "native_tests/model/model_fixtures.hpp"

namespace ink {
namespace {

using test::find;

Model headAndEar() {
  Model m = test::yawModel({0, 90}, [](double yaw) {
    return std::vector<Stroke>{test::strokeThrough("head", {{yaw, 0}, {10 + yaw, 10}}),
                               test::strokeThrough("ear", {{5, 0}, {15, 10}})};
  });
  m.extremes[1].curves[1].visible = false;  // the ear turns away at 90
  m.extremes[0].curves[1].style.color.a = 0.8f;
  m.extremes[1].curves[1].style.color.a = 0.8f;
  return m;
}

std::vector<Stroke> asExtreme(const Model& m, std::vector<double> coords) {
  InbetweenCache cache;
  cache.build(m);
  std::vector<Stroke> out;
  cache.evaluateExtreme(coords, out);
  return out;
}

TEST(InbetweenExtreme, every_curve_is_shaped_as_the_inbetween_but_not_faded) {
  const Model m = headAndEar();
  const std::vector<Stroke> shown = inbetween(m, {30, 0});
  const std::vector<Stroke> e = asExtreme(m, {30, 0});
  ASSERT_EQ(e.size(), 2u);
  for (const Stroke& s : e) {
    const Stroke* b = find(shown, s.id);
    ASSERT_TRUE(b);
    EXPECT_EQ(s.path, b->path) << s.id;
    EXPECT_EQ(s.style.color.r, b->style.color.r);
  }
  EXPECT_NEAR(find(e, "ear")->style.color.a, 0.8, 1e-6) << "its own opacity, not faded by 2/3";
  EXPECT_LT(find(shown, "ear")->style.color.a, 0.6f);
  EXPECT_TRUE(find(e, "ear")->visible) << "shown at 2/3: visible";
}

TEST(InbetweenExtreme, a_curve_shown_less_than_half_is_hidden_and_one_left_out_is_kept) {
  const Model m = headAndEar();
  EXPECT_FALSE(find(asExtreme(m, {60, 0}), "ear")->visible) << "shown at 1/3";
  EXPECT_TRUE(find(asExtreme(m, {44, 0}), "ear")->visible);
  // Past the side extreme the in-between leaves the ear out; the extreme still holds it, hidden.
  EXPECT_EQ(find(inbetween(m, {120, 0}), "ear"), nullptr);
  const std::vector<Stroke> e = asExtreme(m, {120, 0});
  ASSERT_EQ(e.size(), 2u);
  EXPECT_FALSE(find(e, "ear")->visible);
  EXPECT_EQ(find(e, "ear")->path, m.extremes[1].curves[1].path) << "where it was parked";
}

TEST(InbetweenExtreme, on_an_extreme_it_is_that_extremes_drawing) {
  const Model m = headAndEar();
  const std::vector<Stroke> e = asExtreme(m, {0, 0});
  ASSERT_EQ(e.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(e[i].id, m.extremes[0].curves[i].id);
    EXPECT_EQ(e[i].path, m.extremes[0].curves[i].path);
    EXPECT_EQ(e[i].style, m.extremes[0].curves[i].style);
  }
}

}  // namespace
}  // namespace ink
