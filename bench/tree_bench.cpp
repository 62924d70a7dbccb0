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

static bench::Register read("tree/read_rules", [](std::vector<bench::Figure>& out) {
  const std::string_view text = treePreset("spruce")->rules;
  const auto runs = bench::timeRuns([&] { (void)readLSystem(text); }, 200, 10);
  out.push_back({"tree.read_rules", bench::median(runs), "us", "reading the spruce preset's rule text, median"});
});

}  // namespace
