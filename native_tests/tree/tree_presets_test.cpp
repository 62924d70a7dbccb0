// The presets: each reads, grows within the default module limit into a branching tree standing
// up from the ground, and has the shape of the system it comes from.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/tree/grow.hpp"
#include "core/tree/lsystem_reader.hpp"
#include "core/tree/tree_presets.hpp"

namespace ink {
namespace {

TreeSkeleton grownPreset(std::string_view id) {
  const TreePreset* p = treePreset(id);
  EXPECT_NE(p, nullptr) << id;
  if (!p) return {};
  auto t = growSkeleton(p->rules);
  EXPECT_TRUE(t.ok()) << id << ": " << t.error();
  return t.valueOr(TreeSkeleton{});
}

TEST(TreePresets, every_preset_reads_grows_and_stands_up) {
  ASSERT_EQ(treePresets().size(), 5u);
  for (const TreePreset& p : treePresets()) {
    SCOPED_TRACE(std::string(p.id));
    EXPECT_FALSE(p.source.empty());
    const auto read = readLSystem(p.rules);
    ASSERT_TRUE(read.system.ok()) << read.system.error();
    const TreeSkeleton t = grownPreset(p.id);
    EXPECT_GT(t.branches.size(), 100u);
    EXPECT_LT(t.branches.size(), 5000u) << "within the drawing's budget";
    EXPECT_GE(t.highestOrder(), 2);
    double top = 0;
    for (const Branch& b : t.branches) {
      EXPECT_TRUE(std::isfinite(b.tip.x) && std::isfinite(b.tip.y) && std::isfinite(b.tip.z));
      top = std::min(top, b.tip.y);
    }
    EXPECT_LT(top, -100) << "grows up (-y) by more than 100 px";
    std::printf("%-10s %5zu branches, oldest age %d, highest order %d, %.0f px tall\n", std::string(p.id).c_str(),
                t.branches.size(), t.oldestAge(), t.highestOrder(), -top);
  }
  EXPECT_EQ(treePreset("willow"), nullptr);
}

TEST(TreePresets, the_deciduous_tree_has_the_ternary_systems_count) {
  // One trunk segment, then every A makes four segments and three As: 1 + 2 (3^6 - 1).
  EXPECT_EQ(grownPreset("deciduous").branches.size(), 1u + 2u * (729u - 1u));
}

TEST(TreePresets, the_oak_forks_in_two_at_every_node) {
  const TreeSkeleton t = grownPreset("oak");
  EXPECT_EQ(t.branches.size(), 1023u);  // a binary tree of ten generations
  EXPECT_EQ(t.oldestAge(), 10);
  EXPECT_EQ(t.highestOrder(), 9) << "every fork starts two new axes";
}

TEST(TreePresets, pine_and_spruce_have_a_straight_upright_trunk) {
  for (const char* id : {"pine", "spruce"}) {
    const TreeSkeleton t = grownPreset(id);
    int trunk = 0;
    for (const Branch& b : t.branches) {
      if (b.order != 0) continue;
      ++trunk;
      EXPECT_NEAR(b.world[0].y, -1, 1e-12) << id;
    }
    EXPECT_EQ(trunk, std::string_view(id) == "pine" ? 10 : 18) << "one trunk segment per step";
  }
}

}  // namespace
}  // namespace ink
