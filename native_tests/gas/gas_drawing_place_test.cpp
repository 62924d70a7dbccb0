// Each particle's component: in-betweened at its view and age (memoised by a quantised key),
// placed at its picture point, scaled and turned about Z (dissertation Listing 9.2 bottom);
// particles that cannot be drawn are skipped and counted.
#include <gtest/gtest.h>

#include <cmath>

#include "core/gas/gas_drawing.hpp"
#include "native_tests/gas/gas_models.hpp"

namespace ink {
namespace {

using gas_test::boxOf;
using gas_test::particleAt;
using gas_test::puffModel;
using gas_test::Repository;
using Block = gas_test::Block;

std::vector<Stroke> drawnOf(const Block& b, const Repository& repo, GasDrawing& drawing) {
  const GasInstanceToDraw one = b.instance();
  std::vector<Stroke> out;
  out.resize(drawing.drawInto({&one, 1}, repo.components, out, 0));
  return out;
}

TEST(GasDrawingPlace, a_component_lands_at_the_particles_picture_point_scaled_and_rolled) {
  const Repository repo({gas_test::dropModel("drop")});
  Block b;
  b.spec.size = 1.5;
  b.particles = {particleAt(10, 20, 0)};
  GasInstanceToDraw one = b.instance();
  one.placement.origin = {100, 50};
  one.placement.scale = 2;
  one.placement.roll = 90;
  GasDrawing drawing;
  std::vector<Stroke> out;
  ASSERT_EQ(drawing.drawInto({&one, 1}, repo.components, out, 0), 2u);  // outline + interior
  // The particle: (100, 50) + 2 * rot90 (10, 20) = (60, 70). The drop's tip (0, -12) of its
  // drawing: + 3 * rot90 (0, -12) = (36, 0).
  const Stroke& drop = out[1];
  EXPECT_NEAR(drop.path.points[3].x, 60, 1e-9);  // its origin
  EXPECT_NEAR(drop.path.points[3].y, 70, 1e-9);
  EXPECT_NEAR(drop.path.points[0].x, 96, 1e-9);
  EXPECT_NEAR(drop.path.points[0].y, 70, 1e-9);
  EXPECT_FLOAT_EQ(drop.path.widths[0], 3.0f);  // 1 px at size 1.5 and scale 2
}

TEST(GasDrawingPlace, align_to_flow_points_the_components_up_along_the_direction_of_travel) {
  const Repository repo({gas_test::dropModel("drop")});
  Block b;
  b.spec.alignToFlow = true;
  GasParticle p = particleAt(0, 0, 0);
  p.direction = {3, 0, 0};  // travelling right
  p.roll = 10;              // its own deviation on top
  b.particles = {p};
  GasDrawing drawing;
  const std::vector<Stroke> out = drawnOf(b, repo, drawing);
  ASSERT_EQ(out.size(), 2u);
  const double a = 100 * M_PI / 180;
  EXPECT_NEAR(out[1].path.points[0].x, 12 * std::sin(a), 1e-9);
  EXPECT_NEAR(out[1].path.points[0].y, -12 * std::cos(a), 1e-9);
  b.spec.alignToFlow = false;  // upright, its roll alone
  const std::vector<Stroke> upright = drawnOf(b, repo, drawing);
  EXPECT_NEAR(upright[1].path.points[0].x, 12 * std::sin(10 * M_PI / 180), 1e-9);
}

TEST(GasDrawingPlace, the_particles_age_picks_the_components_age_inbetween) {
  const Repository repo({puffModel("puff")});
  Block b;
  b.spec.outlines = GasOutlines::Each;
  GasParticle young = particleAt(0, 0, 0), middle = particleAt(0, 0, 0), old = particleAt(0, 0, 0);
  young.age = 0;
  middle.age = 0.5;
  old.age = 1;
  for (const auto& [p, radius, alpha] : {std::tuple{young, 10.0, 1.0}, {middle, 20.0, 0.6}, {old, 30.0, 0.2}}) {
    b.particles = {p};
    GasDrawing drawing;
    const std::vector<Stroke> out = drawnOf(b, repo, drawing);
    ASSERT_EQ(out.size(), 2u);
    const std::vector<double> box = boxOf(out, 0, 1);
    EXPECT_NEAR(box[2] - box[0], 2 * radius, 1e-6);
    EXPECT_NEAR(out[0].style.fill->a, alpha, 1e-6);  // smoke fades as it ages
  }
}

TEST(GasDrawingPlace, the_view_is_the_instances_plus_the_particles_deviation) {
  const Repository repo({gas_test::dropModel("drop")});
  Block b;
  GasParticle p = particleAt(0, 0, 0);
  p.yaw = 40;
  b.particles = {p};
  GasInstanceToDraw one = b.instance();
  one.yaw = 50;  // seen at 90: the side view, 18 px wide
  GasDrawing drawing;
  std::vector<Stroke> out;
  ASSERT_EQ(drawing.drawInto({&one, 1}, repo.components, out, 0), 2u);
  std::vector<double> box = boxOf(out, 1, 1);
  EXPECT_NEAR(box[2] - box[0], 18, 1e-6);
  one.yaw = 320;  // 360: the front again, wrapped
  drawing.drawInto({&one, 1}, repo.components, out, 0);
  box = boxOf(out, 1, 1);
  EXPECT_NEAR(box[2] - box[0], 6, 1e-6);
}

TEST(GasDrawingPlace, ten_thousand_particles_cost_one_inbetween_per_quantised_key) {
  const Repository repo({puffModel("puff"), puffModel("still", false)});
  Block b;
  b.components = {0, 1};
  for (int k = 0; k < 10000; ++k) {
    GasParticle p = particleAt(k % 100, k / 100, 0, k);
    p.age = (k % 1000) / 999.0;  // 1,000 different ages
    p.yaw = (k % 7) * 0.1;       // within one 2-degree step
    p.component = std::uint32_t(k % 2);
    b.particles.push_back(p);
  }
  GasDrawing drawing;
  const std::vector<Stroke> out = drawnOf(b, repo, drawing);
  EXPECT_EQ(drawing.counts().regular, 10000u);
  // The aged puff: one in-between per age step (0..100); the puff without an age channel: one.
  EXPECT_EQ(drawing.counts().inbetweens, 101u + 1u);
  const std::vector<Stroke> again = drawnOf(b, repo, drawing);
  EXPECT_EQ(drawing.counts().inbetweens, 0u);  // the next frame finds them memoised
  EXPECT_EQ(again, out);
  drawing.forgetInbetweens();
  EXPECT_EQ(drawnOf(b, repo, drawing), out);  // memoised or not, the same picture
  EXPECT_EQ(drawing.counts().inbetweens, 102u);
}

TEST(GasDrawingPlace, physics_swaps_to_an_after_physics_component_when_there_is_one) {
  const Repository repo({gas_test::dropModel("drop"), puffModel("foam")});
  Block b;
  b.spec.outlines = GasOutlines::Each;
  GasParticle p = particleAt(0, 0, 0);
  p.phase = GasPhase::Physics;
  b.particles = {p};
  GasDrawing drawing;
  EXPECT_EQ(drawnOf(b, repo, drawing)[0].id, "drop");  // no after-physics list: it stays a drop
  b.afterPhysics = {1};
  b.particles[0].afterPhysics = true;  // as particlesAt marks it when the list is not empty
  EXPECT_EQ(drawnOf(b, repo, drawing)[0].id, "cloud");
}

TEST(GasDrawingPlace, particles_that_cannot_be_drawn_are_skipped_and_counted) {
  const Repository repo({puffModel("puff")});
  Block b;
  b.components = {0, -1};  // the second names no model
  GasParticle nan = particleAt(std::nan(""), 0, 0), infinite = particleAt(0, 0, INFINITY);
  GasParticle unnamed = particleAt(0, 0, 0), beyond = particleAt(0, 0, 0), badAge = particleAt(0, 0, 0);
  unnamed.component = 1;
  beyond.component = 7;
  badAge.age = std::nan("");
  GasParticle fine = particleAt(0, 0, 0);
  b.particles = {nan, infinite, unnamed, beyond, badAge, fine};
  GasDrawing drawing;
  EXPECT_EQ(drawnOf(b, repo, drawing).size(), 3u);  // the fine one: outline, interior, curl
  EXPECT_EQ(drawing.counts().skipped, 5u);
  EXPECT_EQ(drawing.counts().regular, 1u);
  GasInstanceToDraw one = b.instance();
  one.placement.scale = std::nan("");
  std::vector<Stroke> out;
  EXPECT_EQ(drawing.drawInto({&one, 1}, repo.components, out, 0), 0u);
  EXPECT_EQ(drawing.counts().skipped, 6u);
  const GasRepository none;
  EXPECT_EQ(drawing.drawInto({&one, 1}, none, out, 0), 0u);  // index 0 names nothing there
}

}  // namespace
}  // namespace ink
