// One frame of a tree (Listing 8.1) on real in-betweens: children joined to their parents,
// each level of detail's emission order, sticks, purity, and no popping in a camera orbit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include <glm/geometric.hpp>

#include "core/anim/rotation.hpp"
#include "core/tree/grow.hpp"
#include "core/tree/tree_drawing.hpp"
#include "core/tree/tree_growth.hpp"
#include "core/tree/tree_presets.hpp"
#include "native_tests/tree/tree_models.hpp"

namespace ink {
namespace {

using tree_test::Repository;

Repository leafyRepository() {
  return Repository({tree_test::branchModel("b0"), tree_test::branchModel("b1", 1), tree_test::foliageModel("f0"),
                     tree_test::foliageModel("f1", 1)});
}

// A camera orbiting the point (0, centreY, 0) at `degrees` about the vertical, `distance` away.
Camera orbitingCamera(double degrees, double centreY, double distance = 1500) {
  Camera c;
  c.orientation.yaw = degrees;
  c.position = glm::dvec3(0, centreY, 0) - distance * rotationOf(c.orientation)[2];
  return c;
}

struct PassTree {
  TreeSkeleton skeleton;
  TreeAssignment assignment;
  TreeToDraw draw;
  PassTree(const TreeSkeleton& s, const TreeRepository& r, int foliageOrder, FoliageDetail detail) : skeleton(s) {
    assignment = assignElements(skeleton, std::max<std::size_t>(r.branches.size(), 1), r.foliage.size(),
                                {5, foliageOrder})
                     .value();
    draw.skeleton = &skeleton;
    draw.assignment = &assignment;
    draw.repository = &r;
    draw.foliageOrder = foliageOrder;
    draw.look.detail = detail;
    draw.widths = {2, 20, 1};
  }
};

bool finiteStrokes(const std::vector<Stroke>& s, std::size_t n) {
  for (std::size_t k = 0; k < n; ++k) {
    for (const Vec2& p : s[k].path.points)
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) return false;
    for (float w : s[k].path.widths)
      if (!std::isfinite(w) || w < 0) return false;
  }
  return true;
}

TEST(TreePass, one_child_joins_its_feet_to_its_parents_top_and_of_two_the_outer_ones) {
  const Repository repo = leafyRepository();
  // A trunk with one continuation (the same axis), which forks in two.
  PassTree t(growSkeleton("axiom: F(120) F(100) [ +(35) F(80) ] [ -(30) F(70) ]\n").value(), repo.elements, 9,
             FoliageDetail::EveryElement);
  t.draw.camera = orbitingCamera(20, -150);
  TreeDrawing drawing;
  std::vector<std::size_t> order;
  std::vector<Stroke> out;
  const std::size_t n = drawing.drawInto(t.draw, order, out, 0);
  ASSERT_EQ(n, 4u * 4u) << "four branches of four curves, no foliage";
  const auto& b = drawing.branches();
  EXPECT_EQ(b[1].sides.lowerLeft(), b[0].sides.upperLeft()) << "the only child joins the parent's upper-left";
  EXPECT_EQ(b[1].sides.lowerRight(), b[0].sides.upperRight());
  // Of the fork, + turns left: branch 2 is the leftmost, branch 3 the rightmost.
  EXPECT_EQ(b[2].sides.lowerLeft(), b[1].sides.upperLeft());
  EXPECT_EQ(b[3].sides.lowerRight(), b[1].sides.upperRight());
  EXPECT_NE(b[2].sides.lowerRight(), b[1].sides.upperRight());
  // The emitted strokes carry the joint: the left stroke of branch 1 starts on branch 0's top.
  bool found = false;
  for (std::size_t k = 0; k < n; ++k)
    if (out[k].id == "left" && out[k].path.points.front() == b[0].sides.upperLeft()) found = true;
  EXPECT_TRUE(found);
  EXPECT_TRUE(finiteStrokes(out, n));
}

// How one emitted stroke reads: a branch curve, a foliage outline, a foliage interior, or a
// foliage element drawn whole (with its leaf mark).
enum class Kind { Branch, Outline, Interior, Whole, Leaf };
Kind kindOf(const Stroke& s) {
  if (s.id == "cloud") {
    if (!s.style.fill) return Kind::Outline;
    return s.path.widths[0] == 0 ? Kind::Interior : Kind::Whole;
  }
  return s.id == "leaf" ? Kind::Leaf : Kind::Branch;
}

std::vector<Kind> kindsOf(const std::vector<Stroke>& out, std::size_t n) {
  std::vector<Kind> k;
  for (std::size_t i = 0; i < n; ++i) k.push_back(kindOf(out[i]));
  return k;
}

TEST(FoliageDetail, global_outline_draws_every_branch_then_all_outlines_then_all_interiors) {
  const Repository repo = leafyRepository();
  PassTree t(growSkeleton(treePreset("oak")->rules).value(), repo.elements, 3, FoliageDetail::GlobalOutline);
  t.draw.camera = orbitingCamera(0, -300);
  TreeDrawing drawing;
  std::vector<std::size_t> order;
  std::vector<Stroke> out;
  const std::size_t n = drawing.drawInto(t.draw, order, out, 0);
  const std::vector<Kind> k = kindsOf(out, n);
  const auto firstOutline = std::find(k.begin(), k.end(), Kind::Outline);
  const auto firstInterior = std::find(k.begin(), k.end(), Kind::Interior);
  ASSERT_NE(firstOutline, k.end());
  EXPECT_TRUE(std::all_of(k.begin(), firstOutline, [](Kind x) { return x == Kind::Branch; }));
  EXPECT_TRUE(std::all_of(firstOutline, firstInterior, [](Kind x) { return x == Kind::Outline; }));
  EXPECT_TRUE(std::all_of(firstInterior, k.end(), [](Kind x) { return x == Kind::Interior; })) << "no leaf marks";
  EXPECT_EQ(firstInterior - firstOutline, k.end() - firstInterior) << "one outline per interior";
  // The outline is the element's line doubled (the fill covers its inner half).
  const Stroke& outline = out[std::size_t(firstOutline - k.begin())];
  const Stroke& interior = out[std::size_t(firstInterior - k.begin())];
  EXPECT_GT(outline.path.widths[0], 0);
  EXPECT_EQ(outline.path.points, interior.path.points) << "the same element, first outlined";
  EXPECT_TRUE(finiteStrokes(out, n));
}

TEST(FoliageDetail, branch_outlines_draw_each_local_foliage_outlines_then_interiors_after_its_frontmost_member) {
  const Repository repo = leafyRepository();
  const TreeSkeleton s = growSkeleton(treePreset("oak")->rules).value();
  PassTree t(s, repo.elements, 3, FoliageDetail::BranchOutlines);
  t.draw.camera = orbitingCamera(30, -300);
  TreeDrawing drawing;
  std::vector<std::size_t> order;
  std::vector<Stroke> out;
  const std::size_t n = drawing.drawInto(t.draw, order, out, 0);
  const std::vector<Kind> k = kindsOf(out, n);
  // Runs of foliage: each a block of outlines then as many interiors; several blocks.
  int blocks = 0;
  for (std::size_t i = 0; i < k.size();) {
    if (k[i] == Kind::Branch) {
      ++i;
      continue;
    }
    ASSERT_EQ(k[i], Kind::Outline) << "a local foliage starts with its outlines, at " << i;
    std::size_t outlines = 0, interiors = 0;
    while (i < k.size() && k[i] == Kind::Outline) ++outlines, ++i;
    while (i < k.size() && k[i] == Kind::Interior) ++interiors, ++i;
    EXPECT_EQ(outlines, interiors);
    ++blocks;
  }
  std::vector<std::uint32_t> group;
  localFoliage(s, 3, group);
  std::vector<std::uint32_t> leafyGroups;
  for (std::size_t i = 0; i < s.branches.size(); ++i)
    if (s.branches[i].order >= 3) leafyGroups.push_back(group[i]);
  std::sort(leafyGroups.begin(), leafyGroups.end());
  leafyGroups.erase(std::unique(leafyGroups.begin(), leafyGroups.end()), leafyGroups.end());
  EXPECT_GT(leafyGroups.size(), 5u);
  EXPECT_EQ(std::size_t(blocks), leafyGroups.size()) << "one block per local foliage";
  // Every member of a group shares the ancestor at the foliage order.
  for (std::size_t i = 0; i < s.branches.size(); ++i)
    if (s.branches[i].order >= 3) EXPECT_EQ(s.branches[group[i]].order, 3);
}

// The renderer cuts a hole in a fill for every unfilled closed stroke inside it
// (docs/rendering.md, "Fills"): outlines left closed would punch thousands of holes in the
// interiors drawn over them (wrong, and out of memory in wasm at the oak's 5,000 elements).
TEST(FoliageDetail, outlines_are_open_lines_so_they_never_cut_holes_in_the_interiors) {
  const Repository repo = leafyRepository();
  for (FoliageDetail detail : {FoliageDetail::GlobalOutline, FoliageDetail::BranchOutlines}) {
    PassTree t(growSkeleton(treePreset("oak")->rules).value(), repo.elements, 3, detail);
    t.draw.camera = orbitingCamera(30, -300);
    TreeDrawing drawing;
    std::vector<std::size_t> order;
    std::vector<Stroke> out;
    const std::size_t n = drawing.drawInto(t.draw, order, out, 0);
    std::size_t outlines = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (kindOf(out[i]) != Kind::Outline) continue;
      ++outlines;
      EXPECT_FALSE(out[i].closed) << "outline " << i;
      EXPECT_EQ(out[i].path.points.front(), out[i].path.points.back()) << "it still goes all the way round";
    }
    EXPECT_GT(outlines, 100u);
    for (std::size_t i = 0; i < n; ++i)
      if (out[i].closed) EXPECT_TRUE(out[i].style.fill.has_value()) << "no closed stroke without a fill, " << i;
  }
}

TEST(FoliageDetail, every_element_draws_each_foliage_whole_right_after_its_branch) {
  const Repository repo = leafyRepository();
  PassTree t(growSkeleton("axiom: F(100) [ +(30) F(60) ] [ -(30) F(60) ]\n").value(), repo.elements, 1,
             FoliageDetail::EveryElement);
  t.draw.camera = orbitingCamera(0, -100);
  TreeDrawing drawing;
  std::vector<std::size_t> order;
  std::vector<Stroke> out;
  const std::size_t n = drawing.drawInto(t.draw, order, out, 0);
  const std::vector<Kind> k = kindsOf(out, n);
  // The trunk (4 curves), then per lateral its 4 curves, its cloud whole and its leaf mark.
  const std::vector<Kind> want = {Kind::Branch, Kind::Branch, Kind::Branch, Kind::Branch,
                                  Kind::Branch, Kind::Branch, Kind::Branch, Kind::Branch, Kind::Whole, Kind::Leaf,
                                  Kind::Branch, Kind::Branch, Kind::Branch, Kind::Branch, Kind::Whole, Kind::Leaf};
  EXPECT_EQ(k, want);
}

TEST(Sticks, without_a_branch_drawing_each_branch_is_a_stick_and_foliage_still_grows) {
  const Repository repo({tree_test::foliageModel("f")});
  const TreeSkeleton s = growSkeleton("axiom: F(100) [ +(30) F(60) ] F(80)\n").value();
  TreeSpec spec;
  spec.foliageOrder = 1;
  spec.seed = 3;
  const TreeAssignment a = currentAssignment(spec, s, 0, 1);
  TreeToDraw d;
  d.skeleton = &s;
  d.assignment = &a;
  d.repository = &repo.elements;
  d.camera = orbitingCamera(0, -90);
  d.widths = {2, 12, 1};
  TreeDrawing drawing;
  std::vector<std::size_t> order;
  std::vector<Stroke> out;
  const std::size_t n = drawing.drawInto(d, order, out, 0);
  ASSERT_EQ(n, 3u + 2u) << "three sticks and the lateral's foliage";
  int sticks = 0;
  for (std::size_t k = 0; k < n; ++k)
    if (out[k].id.empty()) {
      ++sticks;
      EXPECT_EQ(out[k].path.points.size(), 4u);
      EXPECT_FALSE(out[k].closed);
    }
  EXPECT_EQ(sticks, 3);
  // The trunk's stick (age 2 of 2) starts w_2 = 12 px wide (scale 1 at that depth... nearly).
  const BranchInView& trunk = drawing.seen()[0];
  for (std::size_t k = 0; k < n; ++k)
    if (out[k].id.empty() && out[k].path.points.front() == trunk.base)
      EXPECT_NEAR(out[k].path.widths[0], 12 * trunk.scale, 1e-5);
}

TEST(TreePass, the_same_frame_twice_gives_the_same_strokes_and_nan_never_reaches_one) {
  const Repository repo = leafyRepository();
  PassTree t(growSkeleton(treePreset("deciduous")->rules).value(), repo.elements, 2, FoliageDetail::BranchOutlines);
  t.draw.look.wind = {15, 30, 0.7};
  t.draw.seconds = 1.25;
  // The camera stands inside the crown: some branches are behind it.
  t.draw.camera = orbitingCamera(10, -400, 150);
  TreeDrawing one, other;
  std::vector<std::size_t> o1, o2;
  std::vector<Stroke> a, b;
  const std::size_t n = one.drawInto(t.draw, o1, a, 0);
  (void)other.drawInto(t.draw, o2, b, 3);  // a second pass first writes elsewhere
  const std::size_t m = other.drawInto(t.draw, o2, b, 0);
  ASSERT_EQ(n, m);
  a.resize(n), b.resize(m);
  EXPECT_EQ(a, b);
  EXPECT_EQ(o1, o2);
  EXPECT_TRUE(finiteStrokes(a, n));
  std::size_t hidden = 0;
  for (const DrawnBranch& d : one.branches()) hidden += !d.drawn;
  EXPECT_GT(hidden, 0u) << "the camera is inside the tree";
}

// No popping (issue 15's budget): a leafy tree orbited in 1-degree steps; the drawn ends of
// every branch (the midpoints of its foot and top after the joints) step no more than 3x their
// mean step, and the order changes only between branches whose depths crossed.
TEST(TreePass, in_a_camera_orbit_no_drawn_branch_end_jumps_and_the_order_changes_only_where_depths_cross) {
  const Repository repo = leafyRepository();
  PassTree t(growSkeleton(treePreset("oak")->rules).value(), repo.elements, 3, FoliageDetail::GlobalOutline);
  const std::size_t branches = t.skeleton.branches.size();
  TreeDrawing drawing;
  std::vector<std::size_t> order, previous;
  std::vector<Stroke> out;
  std::vector<std::array<Vec2, 2>> before(branches), now(branches);
  std::vector<double> steps(branches * 2 * 360);
  int swaps = 0;
  for (int degree = 0; degree <= 360; ++degree) {
    t.draw.camera = orbitingCamera(degree, -300);
    previous = order;
    drawing.drawInto(t.draw, order, out, 0);
    for (std::size_t i = 0; i < branches; ++i) {
      const BranchSides& s = drawing.branches()[i].sides;
      ASSERT_TRUE(drawing.branches()[i].drawn);
      now[i] = {0.5 * (s.lowerLeft() + s.lowerRight()), 0.5 * (s.upperLeft() + s.upperRight())};
      if (degree > 0)
        for (int c = 0; c < 2; ++c)
          steps[(i * 2 + std::size_t(c)) * 360 + std::size_t(degree - 1)] = glm::length(now[i][c] - before[i][c]);
    }
    if (degree > 0) {
      std::vector<std::size_t> lastRank(branches);
      for (std::size_t k = 0; k < branches; ++k) lastRank[previous[k]] = k;
      for (std::size_t k = 0; k + 1 < branches; ++k) {
        const std::size_t back = order[k], front = order[k + 1];
        if (lastRank[back] > lastRank[front]) {
          ++swaps;
          EXPECT_GT(drawing.seen()[back].depth, drawing.seen()[front].depth) << "degree " << degree;
        }
      }
    }
    before = now;
  }
  EXPECT_GT(swaps, 0);
  // An end near the orbit's axis barely moves (hundredths of a px a step), and there the joint's
  // share (a sibling turning end-on) dominates: a jump counts when it passes 3x the mean step by
  // more than a quarter of a pixel, which nobody sees.
  double worstRatio = 0, worstExcess = 0;
  for (std::size_t c = 0; c < branches * 2; ++c) {
    const double* s = &steps[c * 360];
    const double mean = std::accumulate(s, s + 360, 0.0) / 360;
    const double worst = *std::max_element(s, s + 360);
    if (mean > 1) worstRatio = std::max(worstRatio, worst / mean);
    worstExcess = std::max(worstExcess, worst - 3 * mean);
    EXPECT_LE(worst, 3 * mean + 0.25) << "branch " << c / 2 << (c % 2 ? " top" : " foot");
  }
  std::cout << "drawn ends stepping over 1 px on average: worst step / mean step " << worstRatio
            << "; worst step beyond 3x the mean " << worstExcess << " px\n";
}

}  // namespace
}  // namespace ink
