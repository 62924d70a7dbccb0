// Building an object from its outline (dissertation 5.3.1; docs/approximate-3d.md, "Building
// an object"): an ellipse becomes an ellipsoid, another rounded form is inflated fat where
// wide and thin where narrow, and outlines nothing can be built from are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>

#include <glm/geometric.hpp>

#include "core/approx/approx_mesh.hpp"
#include "native_tests/approx/approx_fixtures.hpp"

namespace ink {
namespace {

using namespace approx_test;

// How far p is from the ellipsoid of semi-axes a, b (turned by angle) and c about centre, as a
// share of the smallest semi-axis (radially: an upper bound of the true distance).
double offEllipsoid(glm::dvec3 p, Vec2 centre, double a, double b, double c, double angle) {
  const double x = p.x - centre.x, y = p.y - centre.y;
  const double u = std::cos(angle) * x + std::sin(angle) * y, v = -std::sin(angle) * x + std::cos(angle) * y;
  const double r = std::sqrt(u * u / (a * a) + v * v / (b * b) + p.z * p.z / (c * c));
  return std::abs(1 - r) * glm::length(glm::dvec3(u, v, p.z)) / std::min({a, b, c});
}

// Every edge used by exactly two triangles, once in each direction.
bool watertight(const ApproxMesh& m) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (const auto& t : m.triangles)
    for (int e = 0; e < 3; ++e) ++directed[{t[e], t[(e + 1) % 3]}];
  for (const auto& [edge, count] : directed) {
    if (count != 1) return false;
    auto twin = directed.find({edge.second, edge.first});
    if (twin == directed.end() || twin->second != 1) return false;
  }
  return true;
}

double signedVolume(const ApproxMesh& m) {
  double v = 0;
  for (const auto& t : m.triangles)
    v += glm::dot(glm::dvec3(m.vertices[t[0]]), glm::cross(glm::dvec3(m.vertices[t[1]]), glm::dvec3(m.vertices[t[2]])));
  return v / 6;
}

// The front sheet's depth under a rest point: its most negative z among triangles covering it.
double frontDepthAt(const ApproxMesh& m, Vec2 p) {
  double best = 0;
  for (const auto& t : m.triangles) {
    const glm::dvec3 a = m.vertices[t[0]], b = m.vertices[t[1]], c = m.vertices[t[2]];
    const double d = (b.y - c.y) * (a.x - c.x) + (c.x - b.x) * (a.y - c.y);
    if (std::abs(d) < 1e-12) continue;
    const double u = ((b.y - c.y) * (p.x - c.x) + (c.x - b.x) * (p.y - c.y)) / d;
    const double v = ((c.y - a.y) * (p.x - c.x) + (a.x - c.x) * (p.y - c.y)) / d;
    if (u < 0 || v < 0 || u + v > 1) continue;
    best = std::min(best, u * a.z + v * b.z + (1 - u - v) * c.z);
  }
  return -best;
}

TEST(BuildObject, an_ellipse_gives_an_ellipsoid_with_every_vertex_on_the_surface_within_1_percent) {
  const Vec2 centre{300, 200};
  const double a = 120, b = 70, angle = 0.4;
  auto mesh = buildApproxObject(objectOf(closedStroke(ellipsePoints(centre, a, b, angle, 160))));
  ASSERT_TRUE(mesh) << mesh.error();
  EXPECT_TRUE(mesh.value().ellipsoid);
  double worst = 0;
  for (const glm::vec3& v : mesh.value().vertices) worst = std::max(worst, offEllipsoid(v, centre, a, b, b, angle));
  EXPECT_LT(worst, 0.01);
  EXPECT_NEAR(mesh.value().centre.z, 0, 1e-9);
  EXPECT_GT(mesh.value().triangles.size(), 1000u);
  EXPECT_LT(mesh.value().triangles.size(), 3000u);
}

TEST(BuildObject, an_ellipsoids_depth_is_its_smaller_semi_axis_times_the_objects_depth) {
  auto mesh = buildApproxObject(objectOf(closedStroke(ellipsePoints({0, 0}, 100, 50)), ApproxShape::Auto, 0.5));
  ASSERT_TRUE(mesh);
  double deepest = 0;
  for (const glm::vec3& v : mesh.value().vertices) deepest = std::max(deepest, double(std::abs(v.z)));
  EXPECT_NEAR(deepest, 25, 0.25);
}

TEST(BuildObject, a_wobbly_hand_drawn_ellipse_is_still_an_ellipse_and_a_peanut_is_not) {
  const EllipseFit wobbly = fitEllipse(ellipsePoints({10, 20}, 90, 60, 0.3, 200, 0.02));
  ASSERT_TRUE(wobbly.ok);
  EXPECT_LT(wobbly.error, kEllipseTolerance);
  EXPECT_NEAR(wobbly.a, 90, 3);
  EXPECT_NEAR(wobbly.b, 60, 3);
  EXPECT_NEAR(wobbly.angle, 0.3, 0.05);
  EXPECT_NEAR(wobbly.centre.x, 10, 0.5);
  const EllipseFit peanut = fitEllipse(peanutPoints());
  ASSERT_TRUE(peanut.ok);
  EXPECT_GT(peanut.error, kEllipseTolerance);
  auto mesh = buildApproxObject(objectOf(closedStroke(peanutPoints())));
  ASSERT_TRUE(mesh) << mesh.error();
  EXPECT_FALSE(mesh.value().ellipsoid);
}

TEST(BuildObject, a_free_form_inflates_fat_where_wide_and_thin_where_narrow) {
  auto built = buildApproxObject(objectOf(closedStroke(peanutPoints(100, 102))));
  ASSERT_TRUE(built) << built.error();
  const ApproxMesh& m = built.value();
  // The lobes (half-height about 52 px) against the waist (half-height 20 px).
  const double lobe = frontDepthAt(m, {100, 0}), otherLobe = frontDepthAt(m, {-100, 0}), waist = frontDepthAt(m, {0, 0});
  EXPECT_GT(lobe, 40);
  EXPECT_GT(lobe, 1.5 * waist) << waist;
  EXPECT_NEAR(lobe, otherLobe, 0.05 * lobe);
  EXPECT_GT(waist, 15);  // round, not pinched: about the waist's half-height
  EXPECT_LT(waist, 30);
  EXPECT_TRUE(watertight(m));
  EXPECT_GT(signedVolume(m), 0);
  // A deeper object is deeper everywhere, in proportion.
  auto deeper = buildApproxObject(objectOf(closedStroke(peanutPoints(100, 102)), ApproxShape::Inflated, 2));
  ASSERT_TRUE(deeper);
  EXPECT_NEAR(frontDepthAt(deeper.value(), {100, 0}), 2 * lobe, 0.02 * lobe);
}

TEST(BuildObject, an_inflated_circle_is_close_to_a_sphere) {
  auto built = buildApproxObject(objectOf(closedStroke(ellipsePoints({0, 0}, 100, 100, 0, 200)), ApproxShape::Inflated));
  ASSERT_TRUE(built) << built.error();
  EXPECT_FALSE(built.value().ellipsoid);
  EXPECT_NEAR(frontDepthAt(built.value(), {0, 0}), 100, 2);
  EXPECT_NEAR(frontDepthAt(built.value(), {60, 0}), 80, 2);  // sqrt(100^2 - 60^2)
}

TEST(BuildObject, a_circles_mesh_is_watertight_with_outward_normals_both_as_ellipsoid_and_inflated) {
  for (ApproxShape shape : {ApproxShape::Ellipsoid, ApproxShape::Inflated}) {
    auto built = buildApproxObject(objectOf(closedStroke(ellipsePoints({50, -20}, 80, 80)), shape));
    ASSERT_TRUE(built) << built.error();
    const ApproxMesh& m = built.value();
    EXPECT_TRUE(watertight(m)) << int(shape);
    EXPECT_GT(signedVolume(m), 0) << int(shape);  // counter-clockwise seen from outside
    ASSERT_EQ(m.normals.size(), m.vertices.size());
    const glm::dvec3 c{50, -20, 0};
    for (std::size_t i = 0; i < m.vertices.size(); ++i) {
      EXPECT_NEAR(glm::length(glm::dvec3(m.normals[i])), 1, 1e-5);
      EXPECT_GT(glm::dot(glm::dvec3(m.normals[i]), glm::normalize(glm::dvec3(m.vertices[i]) - c)), 0.9) << i;
    }
    for (const auto& t : m.triangles) {  // each face turned outward
      const glm::dvec3 a = m.vertices[t[0]], b = m.vertices[t[1]], d = m.vertices[t[2]];
      EXPECT_GT(glm::dot(glm::cross(b - a, d - a), (a + b + d) / 3.0 - c), 0);
    }
    EXPECT_EQ(m.neighbours.size(), m.triangles.size());
    EXPECT_EQ(m.tree.triangles, m.triangles.size());
  }
}

TEST(BuildObject, the_centre_is_the_middle_of_the_outlines_box) {
  auto built = buildApproxObject(objectOf(closedStroke({{0, 0}, {200, 0}, {200, 100}, {0, 100}})));
  ASSERT_TRUE(built) << built.error();
  EXPECT_NEAR(built.value().centre.x, 100, 1e-4);
  EXPECT_NEAR(built.value().centre.y, 50, 1e-4);
}

TEST(BuildObject, detail_bounds_the_triangles) {
  const Stroke s = closedStroke(peanutPoints());
  for (std::size_t detail : {500u, 2000u, 8000u}) {
    auto built = buildApproxObject(objectOf(s), detail);
    ASSERT_TRUE(built) << built.error();
    EXPECT_GT(built.value().triangles.size(), detail / 2) << detail;
    EXPECT_LT(built.value().triangles.size(), detail * 2) << detail;
  }
}

TEST(BuildObject, outlines_nothing_can_be_built_from_are_refused_with_what_to_draw) {
  Stroke open = closedStroke(ellipsePoints({0, 0}, 50, 30));
  open.closed = false;
  auto r = buildApproxObject(objectOf(open));
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().find("closed"), std::string::npos);

  Stroke nan = closedStroke(ellipsePoints({0, 0}, 50, 30));
  nan.path.points[7].x = std::numeric_limits<double>::quiet_NaN();
  r = buildApproxObject(objectOf(nan));
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().find("not a number"), std::string::npos);

  Stroke two;  // a tap and a flick: two samples
  two.closed = true;
  two.samples = {{0, 0}, {10, 10}};
  r = buildApproxObject(objectOf(two));
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().find("3 distinct points"), std::string::npos) << r.error();

  r = buildApproxObject(objectOf(closedStroke({{0, 0}, {50, 0}, {100, 0}, {50, 0}})));
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().find("no area"), std::string::npos) << r.error();

  r = buildApproxObject(objectOf(closedStroke(ellipsePoints({0, 0}, 5e6, 3e6))));
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().find("too"), std::string::npos) << r.error();

  r = buildApproxObject(objectOf(closedStroke({{0, 0}, {100, 100}, {100, 0}, {0, 60}})));  // a lopsided bow tie
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().find("crosses itself"), std::string::npos) << r.error();

  r = buildApproxObject(objectOf(closedStroke(ellipsePoints({0, 0}, 50, 30)), ApproxShape::Auto, 0));
  ASSERT_FALSE(r);
  r = buildApproxObject(objectOf(closedStroke(ellipsePoints({0, 0}, 50, 30)), ApproxShape::Auto,
                                 std::numeric_limits<double>::quiet_NaN()));
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().find("depth"), std::string::npos);

  Stroke empty;
  empty.closed = true;
  EXPECT_FALSE(buildApproxObject(objectOf(empty)));
}

TEST(BuildObject, a_stroke_without_a_curve_is_built_from_its_samples) {
  Stroke s;
  s.closed = true;
  for (Vec2 p : ellipsePoints({0, 0}, 60, 40)) s.samples.push_back({p.x, p.y});
  auto built = buildApproxObject(objectOf(s));
  ASSERT_TRUE(built) << built.error();
  EXPECT_TRUE(built.value().ellipsoid);
}

TEST(BuildObject, free_forms_of_any_size_and_place_build_closed_outward_meshes) {
  // Lumpy loops (a few random harmonics, as hands draw them), some concave, from 3 px to
  // 20,000 px across, near the origin and far from it.
  std::uint32_t seed = 7;
  auto next = [&] { return (seed = seed * 1664525u + 1013904223u) / 4294967296.0; };
  int built = 0;
  for (int k = 0; k < 40; ++k) {
    const double size = std::pow(10.0, 0.5 + 3.8 * next()), far = k % 3 == 0 ? 5e5 : 0;
    const Vec2 centre{far + 200 * next(), -far + 200 * next()};
    double amp[4], phase[4];
    for (int h = 0; h < 4; ++h) {
      amp[h] = 0.12 * next();
      phase[h] = 6.28 * next();
    }
    std::vector<Vec2> pts;
    const int n = 30 + int(200 * next());
    for (int i = 0; i < n; ++i) {
      const double t = 2 * M_PI * i / n;
      double r = 1;
      for (int h = 0; h < 4; ++h) r += amp[h] * std::sin((h + 2) * t + phase[h]);
      pts.push_back(centre + size * r * Vec2{1.4 * std::cos(t), std::sin(t)});
    }
    auto mesh = buildApproxObject(objectOf(closedStroke(pts), ApproxShape::Inflated), 500 + 300 * (k % 8));
    ASSERT_TRUE(mesh) << k << ": " << mesh.error();
    ++built;
    EXPECT_TRUE(watertight(mesh.value())) << k;
    EXPECT_GT(signedVolume(mesh.value()), 0) << k;
    for (const auto& v : mesh.value().vertices) ASSERT_TRUE(std::isfinite(v.x) && std::isfinite(v.z)) << k;
    for (const auto& nrm : mesh.value().normals) ASSERT_NEAR(glm::length(glm::dvec3(nrm)), 1, 1e-4) << k;
  }
  EXPECT_EQ(built, 40);
}

}  // namespace
}  // namespace ink
