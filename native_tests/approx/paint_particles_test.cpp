// Painting on objects (Listing 5.1, top): each dab of a stroke painted in one extreme becomes a
// particle on the surface under it, in the object's own space, and shows in that extreme
// exactly where it was painted.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "core/approx/paint_particles.hpp"
#include "core/approx/paint_views.hpp"
#include "native_tests/approx/paint_fixtures.hpp"

namespace ink {
// Named, not anonymous: the suite is compiled a few files to one unit.
namespace paint_particles_t {

using namespace paint_test;

ApproxMesh built(const ApproxObject& o) {
  Result<ApproxMesh> m = buildApproxObject(o);
  EXPECT_TRUE(m.ok()) << m.error();
  return m.valueOr(ApproxMesh{});
}

// A one-extreme model "e0" and the spec of `objects` posed there by `pose`.
struct Scene1 {
  ApproxSpec spec;
  std::vector<ApproxMesh> meshes;
  Model model = makeModel("m", "m");
  Scene1(std::vector<ApproxObject> objects, Transform3 pose, glm::dvec3 pivot) {
    spec.objects = std::move(objects);
    spec.pivot = pivot;
    for (const ApproxObject& o : spec.objects) meshes.push_back(built(o));
    spec.poses.push_back(poseOf("e0", pose, spec.objects.size()));
    Extreme e;
    e.id = "e0";
    e.coords = {0, 0};
    model.extremes.push_back(e);
  }
  std::vector<PosedObject> posed() const {
    std::vector<PosedObject> out;
    for (std::size_t i = 0; i < meshes.size(); ++i)
      out.push_back({&meshes[i], objectToView(spec.poses[0], i, meshes[i].centre, spec.pivot)});
    return out;
  }
  // The paint stroke of `particles` as the extreme shows it (an airbrush: every shown dab, no edges kept).
  std::vector<PaintDab> shown(const std::vector<SurfaceParticle>& particles) {
    spec.paint = {PaintStroke{"p1", "", StrokeStyle{}, particles}};
    spec.paint[0].style.brush.kind = BrushKind::Air;
    PaintViews views;
    views.build(model, spec, meshes);
    Stroke out;
    views.evaluate(0, Blend{{{0, 1.0}}, 0}, DrawingTransform{}, out);
    return out.paintDabs;
  }
};

std::vector<PaintDab> gridOfDabs(Vec2 centre, double halfWidth, double halfHeight, int n) {
  std::vector<PaintDab> out;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j)
      out.push_back({float(centre.x + halfWidth * (2.0 * i / n - 1)), float(centre.y + halfHeight * (2.0 * j / n - 1)),
                     3, 0.8f, 0.25f});
  return out;
}

TEST(PaintParticles, dabs_on_an_ellipsoid_land_on_its_surface_under_the_pose_they_were_painted_in) {
  const Vec2 c{200, 150};
  Scene1 s({ellipseObject("body", c, 80, 50)}, turnedBy(30, 10), {200, 150, 0});
  ASSERT_TRUE(s.meshes[0].ellipsoid);
  const std::vector<PaintDab> dabs = gridOfDabs(c, 35, 22, 8);
  const Result<std::vector<SurfaceParticle>> r = particlesFromDabs(dabs, s.posed());
  ASSERT_TRUE(r.ok()) << r.error();
  ASSERT_EQ(r.value().size(), dabs.size());
  const ObjectToView place = s.posed()[0].place;
  for (std::size_t k = 0; k < dabs.size(); ++k) {
    const SurfaceParticle& p = r.value()[k];
    EXPECT_EQ(p.object, 0u);
    // On the ellipsoid of semi-axes 80, 50 and (its depth) 50 about the outline's centre.
    const glm::dvec3 q = glm::dvec3(p.position) - glm::dvec3(c.x, c.y, 0);
    const double level = q.x * q.x / 6400 + q.y * q.y / 2500 + q.z * q.z / 2500;
    EXPECT_NEAR(level, 1.0, 0.02) << "particle " << k;
    EXPECT_LT(q.z, 0) << "painted from the front: on the front sheet at rest too, the turn being small";
    // Where the pen put the dab, seen in the extreme painted in, and facing the viewer there.
    const glm::dvec3 v = place.point(glm::dvec3(p.position));
    EXPECT_NEAR(v.x, dabs[k].x, 0.02);
    EXPECT_NEAR(v.y, dabs[k].y, 0.02);
    EXPECT_LT((place.normals * glm::dvec3(p.normal)).z, 0);
    // The surface's own normal (the gradient of the ellipsoid), within a few degrees.
    const glm::dvec3 analytic = glm::normalize(glm::dvec3(q.x / 6400, q.y / 2500, q.z / 2500));
    EXPECT_GT(glm::dot(glm::normalize(glm::dvec3(p.normal)), analytic), std::cos(4 * M_PI / 180)) << "particle " << k;
    EXPECT_FLOAT_EQ(p.opacity, 0.8f);
  }
}

TEST(PaintParticles, radius_and_angle_are_kept_in_the_objects_own_terms_and_show_again_as_painted) {
  const Vec2 c{0, 0};
  Scene1 s({ellipseObject("ball", c, 50, 50)}, turnedBy(0, 0, 30, 2), {0, 0, 0});  // rolled 30 degrees, twice the size
  const std::vector<PaintDab> dabs{{10, -20, 6, 0.9f, 0.5f}, {-30, 15, 4, 0.5f, -1.0f}, {0, 0, 8, 1, 3.0f}};
  const Result<std::vector<SurfaceParticle>> r = particlesFromDabs(dabs, s.posed());
  ASSERT_TRUE(r.ok()) << r.error();
  ASSERT_EQ(r.value().size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_NEAR(r.value()[k].radius, dabs[k].radius / 2, 1e-4);
    EXPECT_NEAR(std::remainder(r.value()[k].angle - (dabs[k].angle - M_PI / 6), 2 * M_PI), 0, 1e-5);
  }
  // The same extreme shows them where, as large and turned as they were painted.
  const std::vector<PaintDab> again = s.shown(r.value());
  ASSERT_EQ(again.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_NEAR(again[k].x, dabs[k].x, 0.02);
    EXPECT_NEAR(again[k].y, dabs[k].y, 0.02);
    EXPECT_NEAR(again[k].radius, dabs[k].radius, 1e-3);
    EXPECT_NEAR(std::remainder(again[k].angle - dabs[k].angle, 2 * M_PI), 0, 1e-4);
    EXPECT_NEAR(again[k].opacity, dabs[k].opacity, 1e-5) << "facing the viewer: fully shown";
  }
}

TEST(PaintParticles, a_dab_off_the_object_is_tied_to_its_rim_shows_where_painted_and_turns_away_with_it) {
  Scene1 s({ellipseObject("ball", {0, 0}, 50, 50)}, Transform3{}, {0, 0, 0});
  const std::vector<PaintDab> dabs{{62, 0, 3, 1, 0}};  // 12 px past the right rim: a furry edge
  const Result<std::vector<SurfaceParticle>> r = particlesFromDabs(dabs, s.posed());
  ASSERT_TRUE(r.ok()) << r.error();
  ASSERT_EQ(r.value().size(), 1u);
  const std::vector<PaintDab> shown = s.shown(r.value());
  ASSERT_EQ(shown.size(), 1u);
  EXPECT_NEAR(shown[0].x, 62, 0.5);
  EXPECT_NEAR(shown[0].y, 0, 0.5);
  EXPECT_GT(shown[0].opacity, 0.99f) << "shown where it was painted";

  s.spec.poses[0].model = turnedBy(180);  // the model turned round: that rim is at the back now
  EXPECT_TRUE(s.shown(r.value()).empty());
}

TEST(PaintParticles, only_the_chosen_primitives_object_is_painted_on) {
  // A small ball inside a big one: the big one's front is nearer the viewer everywhere.
  Scene1 s({ellipseObject("big", {0, 0}, 60, 60), ellipseObject("small", {0, 0}, 20, 20)}, Transform3{}, {0, 0, 0});
  const std::vector<PaintDab> dabs{{0, 0, 2, 1, 0}, {5, 5, 2, 1, 0}};
  const auto anywhere = particlesFromDabs(dabs, s.posed());
  ASSERT_TRUE(anywhere.ok());
  for (const SurfaceParticle& p : anywhere.value()) EXPECT_EQ(p.object, 0u);
  const auto onSmall = particlesFromDabs(dabs, s.posed(), 1u);
  ASSERT_TRUE(onSmall.ok());
  ASSERT_EQ(onSmall.value().size(), 2u);
  for (const SurfaceParticle& p : onSmall.value()) {
    EXPECT_EQ(p.object, 1u);
    EXPECT_NEAR(glm::length(p.position), 20, 0.3);
  }
}

TEST(PaintParticles, refusals_say_why_and_give_nothing) {
  const std::vector<PaintDab> dabs{{0, 0, 2, 1, 0}};
  const auto none = particlesFromDabs(dabs, {});
  ASSERT_FALSE(none.ok());
  EXPECT_EQ(none.error(), "Paint lands on objects: make one first");
  Scene1 s({ellipseObject("ball", {0, 0}, 50, 50)}, Transform3{}, {0, 0, 0});
  EXPECT_FALSE(particlesFromDabs(dabs, s.posed(), 3u).ok()) << "no object 3";
  EXPECT_FALSE(particlesFromDabs({{std::nanf(""), 0, 2, 1, 0}}, s.posed()).ok());
  EXPECT_FALSE(particlesFromDabs({{0, 0, INFINITY, 1, 0}}, s.posed()).ok());
  EXPECT_FALSE(particlesFromDabs({{3e6f, 0, 2, 1, 0}}, s.posed()).ok());
  // Dabs that paint nothing make no particles (and are no refusal).
  const auto nothing = particlesFromDabs({{0, 0, 0, 1, 0}, {0, 0, 2, 0, 0}}, s.posed());
  ASSERT_TRUE(nothing.ok());
  EXPECT_TRUE(nothing.value().empty());
}

}  // namespace paint_particles_t
}  // namespace ink
