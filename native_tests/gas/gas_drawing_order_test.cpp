// The per-frame drawing of particles (dissertation Listing 9.2 bottom, 9.3.3): depth buckets
// back to front, common outlines within a bucket, speedlines on top, two phenomena sorted
// together.
#include <gtest/gtest.h>

#include "core/gas/gas_drawing.hpp"
#include "native_tests/gas/gas_models.hpp"

namespace ink {
namespace {

using gas_test::puffModel;
using gas_test::Repository;
using gas_test::particleAt;
using Block = gas_test::Block;

// The x of a particle's strokes: each puff is centred on its particle's picture point.
double centreX(const Stroke& s) { return (gas_test::boxOf({s}, 0, 1)[0] + gas_test::boxOf({s}, 0, 1)[2]) / 2; }

TEST(GasDrawingOrder, common_outlines_draw_a_buckets_outlines_before_its_interiors) {
  const Repository repo({puffModel("puff")});
  Block b;
  b.spec.outlines = GasOutlines::Common;
  b.particles = {particleAt(0, 0, 0), particleAt(15, 0, 1)};  // overlapping, one bucket (20 px)
  const GasInstanceToDraw one = b.instance();
  GasDrawing drawing;
  std::vector<Stroke> out;
  ASSERT_EQ(drawing.drawInto({&one, 1}, repo.components, out, 0), 6u);
  // Two outlines (the clouds without fill, twice as wide), then each puff's interior and curl.
  for (int k : {0, 1}) {
    EXPECT_EQ(out[k].id, "cloud");
    EXPECT_FALSE(out[k].style.fill.has_value());
    EXPECT_FLOAT_EQ(out[k].path.widths[0], 6.0f);
    EXPECT_FLOAT_EQ(out[k].style.color.a, 1.0f);
  }
  EXPECT_EQ(out[2].id, "cloud");
  ASSERT_TRUE(out[2].style.fill.has_value());
  EXPECT_FLOAT_EQ(out[2].style.color.a, 0.0f);  // the interior hides the outlines under it
  EXPECT_FLOAT_EQ(out[2].path.widths[0], 3.0f);
  EXPECT_EQ(out[3].id, "curl");
  EXPECT_FLOAT_EQ(out[3].style.color.a, 1.0f);
  EXPECT_EQ(out[4].id, "cloud");
  EXPECT_EQ(out[5].id, "curl");
  // The deeper particle (z = 0, farther than z = 1) comes first in both passes.
  EXPECT_NEAR(centreX(out[0]), 0, 1e-9);
  EXPECT_NEAR(centreX(out[1]), 15, 1e-9);
  EXPECT_NEAR(centreX(out[2]), 0, 1e-9);
  EXPECT_NEAR(centreX(out[4]), 15, 1e-9);
}

TEST(GasDrawingOrder, each_draws_every_particle_whole_back_to_front) {
  const Repository repo({puffModel("puff")});
  Block b;
  b.spec.outlines = GasOutlines::Each;
  b.spec.bucketDepth = 1;
  b.particles = {particleAt(30, 0, 5), particleAt(0, 0, -5)};  // the first is nearer, 10 buckets ahead
  const GasInstanceToDraw one = b.instance();
  GasDrawing drawing;
  std::vector<Stroke> out;
  ASSERT_EQ(drawing.drawInto({&one, 1}, repo.components, out, 0), 4u);
  EXPECT_EQ(out[0].id, "cloud");
  EXPECT_TRUE(out[0].style.fill.has_value());
  EXPECT_FLOAT_EQ(out[0].style.color.a, 1.0f);
  EXPECT_FLOAT_EQ(out[0].path.widths[0], 3.0f);
  EXPECT_NEAR(centreX(out[0]), 0, 1e-9);  // the deeper one first
  EXPECT_EQ(out[1].id, "curl");
  EXPECT_NEAR(centreX(out[2]), 30, 1e-9);
}

TEST(GasDrawingOrder, common_outlines_do_not_merge_particles_of_different_buckets) {
  const Repository repo({puffModel("puff")});
  Block b;
  b.spec.outlines = GasOutlines::Common;
  b.spec.bucketDepth = 5;
  b.particles = {particleAt(15, 0, 20), particleAt(0, 0, 0)};  // 20 px apart in depth
  const GasInstanceToDraw one = b.instance();
  GasDrawing drawing;
  std::vector<Stroke> out;
  ASSERT_EQ(drawing.drawInto({&one, 1}, repo.components, out, 0), 6u);
  // Back bucket: outline, interior, curl; then the front bucket the same.
  EXPECT_FALSE(out[0].style.fill.has_value());
  EXPECT_NEAR(centreX(out[0]), 0, 1e-9);
  EXPECT_TRUE(out[1].style.fill.has_value());
  EXPECT_EQ(out[2].id, "curl");
  EXPECT_FALSE(out[3].style.fill.has_value());
  EXPECT_NEAR(centreX(out[3]), 15, 1e-9);
}

TEST(GasDrawingOrder, speedlines_are_drawn_on_top_even_from_behind) {
  const Repository repo({puffModel("puff"), gas_test::dropModel("line")});
  Block b;
  b.spec.outlines = GasOutlines::Each;
  b.speedlines = {1};
  GasParticle behind = particleAt(0, 0, -500);
  behind.speedline = true;
  b.particles = {behind, particleAt(0, 0, 50), particleAt(5, 0, 100)};
  const GasInstanceToDraw one = b.instance();
  GasDrawing drawing;
  std::vector<Stroke> out;
  ASSERT_EQ(drawing.drawInto({&one, 1}, repo.components, out, 0), 5u);
  EXPECT_EQ(out[4].id, "drop");
  for (int k = 0; k < 4; ++k) EXPECT_NE(out[k].id, "drop");
  EXPECT_EQ(drawing.counts().speedlines, 1u);
  EXPECT_EQ(drawing.counts().regular, 2u);
}

TEST(GasDrawingOrder, particles_of_two_phenomena_are_sorted_together) {
  const Repository repo({puffModel("puff"), gas_test::dropModel("drop")});
  Block smoke, water;
  smoke.spec.outlines = water.spec.outlines = GasOutlines::Each;
  smoke.spec.bucketDepth = water.spec.bucketDepth = 1;
  water.components = {1};
  smoke.particles = {particleAt(0, 0, 0), particleAt(0, 0, 40)};   // depths 1000 and 960
  water.particles = {particleAt(0, 0, 20), particleAt(0, 0, 60)};  // 980 and 940
  const GasInstanceToDraw both[] = {smoke.instance(), water.instance()};
  GasDrawing drawing;
  std::vector<Stroke> out;
  ASSERT_EQ(drawing.drawInto(both, repo.components, out, 0), 6u);
  const std::vector<std::string> ids{out[0].id, out[1].id, out[2].id, out[3].id, out[4].id, out[5].id};
  EXPECT_EQ(ids, (std::vector<std::string>{"cloud", "curl", "drop", "cloud", "curl", "drop"}));
}

TEST(GasDrawingOrder, depth_of_a_particle_is_the_instances_less_its_z_at_the_instances_scale) {
  const Repository repo({puffModel("puff"), gas_test::dropModel("drop")});
  Block near, far;
  near.spec.outlines = far.spec.outlines = GasOutlines::Each;
  near.spec.bucketDepth = 1;
  far.components = {1};
  near.particles = {particleAt(0, 0, 10)};
  far.particles = {particleAt(0, 0, 10)};
  GasInstanceToDraw a = near.instance(), b = far.instance();
  a.placement.depth = 1000;
  a.placement.scale = 1;  // depth 990
  b.placement.depth = 1015;
  b.placement.scale = 2;  // depth 995: behind the puff
  const GasInstanceToDraw both[] = {a, b};
  GasDrawing drawing;
  std::vector<Stroke> out;
  ASSERT_EQ(drawing.drawInto(both, repo.components, out, 0), 3u);
  EXPECT_EQ(out[0].id, "drop");
  b.placement.scale = 0.5;  // depth 1010
  const GasInstanceToDraw again[] = {a, b};
  drawing.drawInto(again, repo.components, out, 0);
  EXPECT_EQ(out[0].id, "drop");
  b.placement.depth = 990;  // 985: in front now
  const GasInstanceToDraw front[] = {a, b};
  drawing.drawInto(front, repo.components, out, 0);
  EXPECT_EQ(out[0].id, "cloud");
  EXPECT_EQ(out[2].id, "drop");
}

TEST(GasDrawingOrder, strokes_are_written_from_at_and_the_memory_before_is_left_alone) {
  const Repository repo({puffModel("puff")});
  Block b;
  b.particles = {particleAt(0, 0, 0)};
  const GasInstanceToDraw one = b.instance();
  GasDrawing drawing;
  std::vector<Stroke> out(3);
  out[2].id = "kept";
  out[1].id = "before";
  EXPECT_EQ(drawing.drawInto({&one, 1}, repo.components, out, 2), 3u);  // outline, interior, curl
  EXPECT_EQ(out.size(), 5u);
  EXPECT_EQ(out[1].id, "before");
  EXPECT_EQ(out[2].id, "cloud");
}

}  // namespace
}  // namespace ink
