// Redrawing an object's outline: its paint is re-projected onto the new surface, keeping each
// particle's x, y at rest and its sheet (front or back), and a particle the new outline leaves
// outside stays where it was, tied to the new rim.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "core/approx/paint_particles.hpp"
#include "core/approx/paint_views.hpp"
#include "core/approx/surface_sheets.hpp"
#include "native_tests/approx/paint_fixtures.hpp"

namespace ink {
namespace paint_reproject_t {

using namespace paint_test;

ApproxMesh ballMesh(double r) {
  Result<ApproxMesh> m = buildApproxObject(ellipseObject("ball", {100, 100}, r, r));
  EXPECT_TRUE(m.ok()) << m.error();
  return m.valueOr(ApproxMesh{});
}

// A particle on the ball of radius r about (100, 100, 0) at offset (dx, dy), front or back.
SurfaceParticle onBall(double r, double dx, double dy, bool back, std::uint32_t object = 0) {
  const double dz = std::sqrt(r * r - dx * dx - dy * dy) * (back ? 1 : -1);
  SurfaceParticle p;
  p.object = object;
  p.position = glm::vec3(100 + dx, 100 + dy, dz);
  p.normal = glm::normalize(glm::vec3(dx, dy, dz));
  p.radius = 3;
  p.opacity = 0.7f;
  p.angle = 0.4f;
  return p;
}

TEST(SurfaceSheets, front_and_back_of_a_ball_along_a_line_of_the_drawing_plane) {
  const ApproxMesh m = ballMesh(50);
  const SurfaceSheets sheets(m);
  for (const glm::dvec2 d : {glm::dvec2(0, 0), glm::dvec2(20, -10), glm::dvec2(-35, 30)}) {
    const double depth = std::sqrt(2500 - glm::dot(d, d));
    const auto front = sheets.at(glm::dvec2(100, 100) + d, false), back = sheets.at(glm::dvec2(100, 100) + d, true);
    ASSERT_TRUE(front && back);
    // On the ball (within the mesh's flatness: 1% of the radius), on its own side.
    const glm::dvec3 c(100, 100, 0);
    EXPECT_NEAR(glm::length(front->position - c), 50, 0.01 * 50);
    EXPECT_NEAR(glm::length(back->position - c), 50, 0.01 * 50);
    EXPECT_NEAR(front->position.z, -depth, 0.05 * depth);
    EXPECT_NEAR(back->position.z, depth, 0.05 * depth);
    EXPECT_EQ(front->position.x, 100 + d.x);
    EXPECT_LT(front->normal.z, 0);
    EXPECT_GT(back->normal.z, 0);
  }
  EXPECT_FALSE(sheets.at({100 + 60, 100}, false)) << "outside the outline";
  EXPECT_FALSE(sheets.at({std::nan(""), 100}, false));
  EXPECT_FALSE(SurfaceSheets(ApproxMesh{}).at({100, 100}, false)) << "no mesh, no sheet";
}

TEST(PaintReprojection, a_bigger_outline_carries_each_particle_to_the_same_place_on_the_same_sheet) {
  const ApproxMesh before = ballMesh(50), after = ballMesh(65);
  std::vector<SurfaceParticle> particles{onBall(50, 0, 0, false), onBall(50, 20, -15, false), onBall(50, -30, 25, true),
                                         onBall(50, 10, 40, true), onBall(50, 5, 5, false, 1)};
  const std::vector<SurfaceParticle> painted = particles;
  reprojectParticles(before, after, 0, particles);
  for (std::size_t k = 0; k + 1 < particles.size(); ++k) {
    const SurfaceParticle &p = particles[k], &was = painted[k];
    EXPECT_FLOAT_EQ(p.position.x, was.position.x) << "particle " << k;
    EXPECT_FLOAT_EQ(p.position.y, was.position.y);
    EXPECT_EQ(p.position.z > 0, was.position.z > 0) << "the same sheet";
    EXPECT_NEAR(glm::length(glm::dvec3(p.position) - glm::dvec3(100, 100, 0)), 65, 0.01 * 65);
    EXPECT_GT(glm::dot(glm::dvec3(p.normal), glm::normalize(glm::dvec3(p.position) - glm::dvec3(100, 100, 0))),
              std::cos(5 * M_PI / 180));
    EXPECT_EQ(p.radius, was.radius);
    EXPECT_EQ(p.opacity, was.opacity);
    EXPECT_EQ(p.angle, was.angle);
  }
  EXPECT_EQ(particles.back(), painted.back()) << "another object's paint is left alone";
}

TEST(PaintReprojection, a_particle_left_outside_a_smaller_outline_stays_as_a_furry_edge_and_shows) {
  const ApproxMesh before = ballMesh(50), after = ballMesh(30);
  std::vector<SurfaceParticle> particles{onBall(50, 40, 0, false)};
  reprojectParticles(before, after, 0, particles);
  EXPECT_NEAR(particles[0].position.x, 140, 0.5);
  EXPECT_NEAR(particles[0].position.y, 100, 0.5);
  // At rest it shows where it was.
  Model model = makeModel("m", "m");
  Extreme e;
  e.id = "e0";
  e.coords = {0, 0};
  model.extremes.push_back(e);
  ApproxSpec spec;
  spec.objects = {ellipseObject("ball", {100, 100}, 30, 30)};
  spec.paint = {PaintStroke{"p", "", StrokeStyle{}, particles}};
  spec.paint[0].style.brush.kind = BrushKind::Air;
  PaintViews views;
  views.build(model, spec, {after});
  Stroke out;
  views.evaluate(0, Blend{{{0, 1.0}}, 0}, DrawingTransform{}, out);
  ASSERT_EQ(out.paintDabs.size(), 1u);
  EXPECT_NEAR(out.paintDabs[0].x, 140, 0.5);
  EXPECT_NEAR(out.paintDabs[0].opacity, 0.7, 1e-4);
}

}  // namespace paint_reproject_t
}  // namespace ink
