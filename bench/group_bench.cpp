// Level 3 budgets: a lasso over 100,000 control points (<= 5 ms), restoring a group's picks
// from its spans, and posing a hierarchy on every frame.
#include <cmath>
#include <ctime>
#include <random>

#include "bench/harness.hpp"
#include "core/group/group_turns.hpp"
#include "core/group/point_selection.hpp"

namespace {

using namespace ink;

// 1,000 wandering curves of 33 segments (100 control points each) over a 2,000 px page.
std::vector<Stroke> busyDrawing() {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> start(0, 2000), turn(-0.5, 0.5), step(4, 12);
  std::vector<Stroke> drawing;
  for (int c = 0; c < 1000; ++c) {
    Stroke s;
    s.id = "c" + std::to_string(c);
    Vec2 p{start(rng), start(rng)};
    double heading = turn(rng) * 12;
    const float w[4] = {2, 2, 2, 2}, a[4] = {1, 1, 1, 1};
    for (int k = 0; k < 33; ++k) {
      heading += turn(rng);
      Vec2 q = p + step(rng) * Vec2{std::cos(heading), std::sin(heading)};
      s.path.append({{p, glm::mix(p, q, 1 / 3.0), glm::mix(p, q, 2 / 3.0), q}}, w, a);
      p = q;
    }
    drawing.push_back(std::move(s));
  }
  return drawing;
}

// A hand-drawn loop: `corners` samples round a wobbly blob centred on the page, reaching
// `radius` px, so most curves' boxes meet it and the points need a close look.
std::vector<Vec2> handLasso(int corners, double radius) {
  std::vector<Vec2> lasso;
  for (int k = 0; k < corners; ++k) {
    double a = 2 * M_PI * k / corners, r = radius * (1 + 0.15 * std::sin(7 * a) + 0.05 * std::sin(31 * a));
    lasso.push_back(Vec2{1000, 1000} + r * Vec2{std::cos(a), std::sin(a)});
  }
  return lasso;
}

static bench::Register lasso("group", [](std::vector<bench::Figure>& out) {
  const std::vector<Stroke> drawing = busyDrawing();
  for (int corners : {100, 1000}) {
    const std::vector<Vec2> loop = handLasso(corners, 800);
    std::size_t picked = 0;
    auto runs = bench::timeRuns([&] { picked = pointCount(pickInLasso(drawing, loop)); }, 300, 10);
    out.push_back({"group.lasso_100k_" + std::to_string(corners), bench::median(runs) / 1000.0, "ms",
                   "pickInLasso over 100,000 control points (1,000 curves), a " + std::to_string(corners) +
                       "-sample lasso over most of the page (" + std::to_string(picked) + " picked), median"});
    // Processor time too: on the shared machine the wall clock is mostly waiting for a core.
    const std::clock_t start = std::clock();
    for (int k = 0; k < 20; ++k) picked += pointCount(pickInLasso(drawing, loop));
    out.push_back({"group.lasso_100k_" + std::to_string(corners) + "_cpu",
                   1000.0 * double(std::clock() - start) / CLOCKS_PER_SEC / 20, "ms",
                   "the same, processor time (std::clock), mean of 20"});
  }
  auto box = bench::timeRuns([&] { pickInBox(drawing, {300, 300}, {1700, 1700}); }, 200, 10);
  out.push_back({"group.box_100k", bench::median(box) / 1000.0, "ms", "pickInBox over the same 100,000 points, median"});

  // A group over a tenth of the drawing: spans from the pick, and back.
  PointPick pick = pickInBox(drawing, {0, 0}, {630, 630});
  std::vector<GroupSpan> spans;
  auto toSpans = bench::timeRuns([&] { spans = spansOf(drawing, pick); }, 200, 3);
  out.push_back({"group.spans_of", bench::median(toSpans) / 1000.0, "ms",
                 "spansOf a box pick of " + std::to_string(pointCount(pick)) + " points (" + std::to_string(spans.size()) + " spans), median"});
  auto restore = bench::timeRuns([&] { pickOf(drawing, spans); }, 200, 3);
  out.push_back({"group.pick_of", bench::median(restore) / 1000.0, "ms", "pickOf the same spans (places along each of their curves), median"});

  // A three-level hierarchy over 200 of the curves (20,000 points), posed as on a frame.
  std::vector<Stroke> figure(drawing.begin(), drawing.begin() + 200);
  std::vector<PointGroup> groups = {{"g1", "body", {}, "", {1000, 1000}},
                                    {"g2", "arm", {}, "g1", {900, 900}},
                                    {"g3", "hand", {}, "g2", {800, 800}}};
  for (int c = 0; c < 200; ++c) groups[c % 3].spans.push_back({figure[c].id, 0.25, 1.0});
  double angle = 0;
  auto pose = bench::timeRuns([&] {
    std::vector<Stroke> posed = figure;
    angle += 1.3;
    turnGroups(posed, groups, {{"g1", angle}, {"g2", -angle}, {"g3", 2 * angle}});
  }, 300, 10);
  out.push_back({"group.pose_20k", bench::median(pose) / 1000.0, "ms", "copy and poseDrawing of 200 curves (20,000 points), 3 nested groups of 200 spans, median"});
});

}  // namespace
