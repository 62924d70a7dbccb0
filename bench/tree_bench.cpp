// Trees budget (issue 15): deriving and interpreting 100,000 modules <= 20 ms natively. The
// deciduous preset (ABOP fig. 2.8a: parameters, brackets, tropism) grown one step deeper than
// the studio's default, past 100,000 modules; the time is also given per 100,000 modules.
#include "bench/harness.hpp"
#include "core/tree/derivation.hpp"
#include "core/tree/lsystem_reader.hpp"
#include "core/tree/tree_presets.hpp"
#include "core/anim/rotation.hpp"
#include "core/tree/grow.hpp"
#include "core/tree/tree_draw_order.hpp"
#include "core/tree/turtle.hpp"
#include "core/tree/tree_drawing.hpp"
#include "native_tests/tree/tree_models.hpp"

namespace {

using namespace ink;

std::vector<double> afterOneRun(const std::function<void()>& fn, double minMillis, int minRuns) {
  fn();
  return bench::timeRuns(fn, minMillis, minRuns);
}

static bench::Register grow("tree/derive_interpret", [](std::vector<bench::Figure>& out) {
  const LSystem rules = readLSystem(treePreset("deciduous")->rules).system.value();
  DeriveOptions options;
  options.moduleLimit = 1'000'000;
  options.depth = rules.depth;
  while (derive(rules, options).value().size() < 100'000) ++*options.depth;
  const std::size_t modules = derive(rules, options).value().size();
  std::size_t branches = 0;
  // Each measurement starts after one untimed run: the first touch of tens of MB of fresh pages
  // (and the allocator settling how it serves them) is the process's, not the algorithm's.
  const auto both = afterOneRun([&] {
    auto d = derive(rules, options);
    branches = interpret(d.value(), rules.turtle).value().branches.size();
  }, 400, 8);
  const auto derived = afterOneRun([&] { (void)derive(rules, options); }, 300, 5);
  const ModuleString s = derive(rules, options).value();
  const auto interpreted = afterOneRun([&] { branches = interpret(s, rules.turtle).value().branches.size(); }, 300, 5);
  const std::string what = "the deciduous preset at depth " + std::to_string(*options.depth) + ": " +
                           std::to_string(modules) + " modules, " + std::to_string(branches) + " branches";
  out.push_back({"tree.derive_interpret", bench::median(both) / 1000, "ms", "derive + interpret, " + what + ", median"});
  out.push_back({"tree.derive_interpret_per_100k", bench::median(both) / 1000 * 100'000 / double(modules), "ms",
                 "the same per 100,000 modules (budget 20 ms native)"});
  out.push_back({"tree.derive", bench::median(derived) / 1000, "ms", "derive alone, median"});
  out.push_back({"tree.interpret", bench::median(interpreted) / 1000, "ms", "interpret alone (the turtle), median"});
});

// Per frame of a camera orbit, the parts of drawing a tree built so far: every branch seen by
// the camera (projection, view angles) and the back-to-front order with hysteresis. The oak one
// step deeper: 2,047 branches (the frame budget speaks of 2,000).
static bench::Register frame("tree/frame_view_order", [](std::vector<bench::Figure>& out) {
  DeriveOptions options;
  options.depth = 11;
  const TreeSkeleton tree = growSkeleton(treePreset("oak")->rules, options).value();
  std::vector<BranchInView> seen;
  std::vector<std::size_t> previous, order;
  int degree = 0;
  const auto runs = afterOneRun([&] {
    Camera c;
    c.orientation.yaw = degree++ % 360;
    c.position = glm::dvec3(0, -250, 0) - 1500.0 * rotationOf(c.orientation)[2];
    seeBranches(tree, {}, c, seen);
    orderBranches(seen, previous, 2.0, order);
    std::swap(previous, order);
  }, 300, 50);
  out.push_back({"tree.frame_view_order", bench::median(runs), "us",
                 "seeing and ordering the " + std::to_string(tree.branches.size()) +
                     " branches of the oak at depth 11, a frame of a 1-degree orbit, median"});
});

// Issue 15's frame budget: one frame of a 2,000-branch tree with 1,000 foliage elements
// (in-betweens, alignment, widths, connections, sort) <= 2 ms native, wasm <= 1.5x. The oak at
// depth 11 (2,047 branches), foliage from the order that gives about 1,000, a repository of two
// branch and two foliage models with 4 yaw x 3 pitch extremes; a frame of a 1-degree orbit.
static bench::Register drawFrame("tree/frame_draw", [](std::vector<bench::Figure>& out) {
  DeriveOptions options;
  options.depth = 11;
  const TreeSkeleton tree = growSkeleton(treePreset("oak")->rules, options).value();
  int foliageOrder = 0;
  const auto leafy = [&](int order) {
    std::size_t n = 0;
    for (const Branch& b : tree.branches) n += b.order >= order;
    return n;
  };
  while (leafy(foliageOrder + 1) >= 1000) ++foliageOrder;
  const tree_test::Repository repo({tree_test::branchModel("b0"), tree_test::branchModel("b1", 1),
                                    tree_test::foliageModel("f0"), tree_test::foliageModel("f1", 1)});
  const TreeAssignment assignment = assignElements(tree, 2, 2, {1, foliageOrder}).value();
  TreeToDraw d;
  d.skeleton = &tree;
  d.assignment = &assignment;
  d.repository = &repo.elements;
  d.foliageOrder = foliageOrder;
  d.widths = {2, 24, 1};
  TreeDrawing drawing;
  std::vector<std::size_t> order;
  std::vector<Stroke> strokes;
  std::size_t drawn = 0;
  const auto frameOf = [&](FoliageDetail detail, double strength) {
    int degree = 0;
    d.look.detail = detail;
    d.look.wind = {strength, 30, 0.8};
    return afterOneRun([&] {
      Camera c;
      c.orientation.yaw = degree % 360;
      c.position = glm::dvec3(0, -250, 0) - 1500.0 * rotationOf(c.orientation)[2];
      d.camera = c;
      d.seconds = degree++ / 24.0;
      drawn = drawing.drawInto(d, order, strokes, 0);
    }, 400, 30);
  };
  const auto every = frameOf(FoliageDetail::EveryElement, 0);
  const std::size_t everyStrokes = drawn;
  const auto global = frameOf(FoliageDetail::GlobalOutline, 0);
  const auto windy = frameOf(FoliageDetail::EveryElement, 15);
  const std::string what = std::to_string(tree.branches.size()) + " branches, " + std::to_string(leafy(foliageOrder)) +
                           " with foliage (order >= " + std::to_string(foliageOrder) + "), " +
                           std::to_string(everyStrokes) + " strokes";
  out.push_back({"tree.frame_draw", bench::median(every) / 1000, "ms",
                 "one frame of the oak at depth 11 drawn from 2 branch + 2 foliage models: " + what +
                     ", every element, median (budget 2 ms native)"});
  out.push_back({"tree.frame_draw_global_outline", bench::median(global) / 1000, "ms",
                 "the same frame with only the global outline, median"});
  out.push_back({"tree.frame_draw_wind", bench::median(windy) / 1000, "ms", "the same frame in wind, median"});
});

static bench::Register read("tree/read_rules", [](std::vector<bench::Figure>& out) {
  const std::string_view text = treePreset("spruce")->rules;
  const auto runs = bench::timeRuns([&] { (void)readLSystem(text); }, 200, 10);
  out.push_back({"tree.read_rules", bench::median(runs), "us", "reading the spruce preset's rule text, median"});
});

}  // namespace
