// A frame of an animated tree or gas scene in the studio: every stroke is new each frame, so the
// document mesh is laid out afresh and every stroke tessellated (DocumentMesh's relayout). The
// strokes are what such a frame hands over: filled foliage clouds and open branch sides and
// marks, about 5,000 of them, all moved a little between two frames.
#include <cmath>
#include <numbers>
#include <random>

#include "bench/harness.hpp"
#include "core/render/frame_builder.hpp"
#include "native_tests/support/drawing_of.hpp"
#include "native_tests/support/wandering_stroke.hpp"

namespace {

using namespace ink;

// A closed, filled cloud of `lobes` cubics around `centre`, its radius varying lobe to lobe.
Stroke cloud(std::mt19937& rng, Vec2 centre, double radius, int lobes) {
  std::uniform_real_distribution<double> swell(0.75, 1.25), width(1, 3);
  Stroke s;
  auto at = [&](int k, double r) {
    double a = 2 * std::numbers::pi * k / lobes;
    return centre + Vec2{std::cos(a), std::sin(a)} * r;
  };
  std::vector<double> radii(lobes);
  for (double& r : radii) r = radius * swell(rng);
  for (int k = 0; k < lobes; ++k) {
    Vec2 a = at(k, radii[k]), b = at(k + 1, radii[(k + 1) % lobes]);
    Vec2 bulge = at(k, radii[k] * 1.3) - a, bulgeEnd = at(k + 1, radii[(k + 1) % lobes] * 1.3) - b;
    float w = float(width(rng));
    float ws[4] = {w, w, w, w}, as[4] = {1, 1, 1, 1};
    s.path.append({{a, a + bulge, b + bulgeEnd, b}}, ws, as);
  }
  s.closed = true;
  s.style.fill = Rgba{0.2f, 0.5f, 0.2f, 1};
  s.style.color = {0.1f, 0.25f, 0.1f, 1};
  return s;
}

// About 40% clouds, the rest branch sides (6-14 cubics), bark marks (2-4) and a few closed
// unfilled knots (which cut holes in the clouds around them).
Document treeFrame(int strokes, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> x(0, 1000), y(0, 700), radius(6, 30);
  std::uniform_int_distribution<int> kind(0, 9), lobes(5, 10), side(6, 14), mark(2, 4);
  Document d;
  for (int i = 0; i < strokes; ++i) {
    int k = kind(rng);
    Vec2 at{x(rng), y(rng)};
    if (k < 4) d.strokes.push_back(cloud(rng, at, radius(rng), lobes(rng)));
    else if (k < 7) d.strokes.push_back(test::wanderingStroke(rng, at, side(rng), 1, 4));
    else if (k < 9 || rng() % 4) d.strokes.push_back(test::wanderingStroke(rng, at, mark(rng), 0.5, 2));
    else {
      d.strokes.push_back(cloud(rng, at, 3, 4));
      d.strokes.back().style.fill.reset();
    }
    d.strokes.back().id = d.newStrokeId();
  }
  return d;
}

// The next frame: every stroke moved by `by`.
Document moved(Document d, Vec2 by) {
  for (Stroke& s : d.strokes)
    for (Vec2& p : s.path.points) p += by;
  return d;
}

static bench::Register relayout("render.relayout", [](std::vector<bench::Figure>& out) {
  const Document frames[2] = {treeFrame(5000, 15), moved(treeFrame(5000, 15), {0.5, 0.25})};
  View view;
  FrameBuilder fb;
  std::uint64_t revision = 1;
  fb.build(drawingOf(frames[0], revision++), nullptr, Overlay{}, view);
  std::size_t vertices = 0, indices = 0, frame = 1;
  auto runs = bench::timeRuns([&] {
    const RenderFrame& f = fb.build(drawingOf(frames[frame++ % 2], revision++), nullptr, Overlay{}, view);
    vertices = f.document.vertices.size();
    indices = f.document.indices.size();
  }, 1000, 10);
  out.push_back({"render.relayout_5000", bench::median(runs) / 1000.0, "ms",
                 "frame build after every one of 5,000 strokes (40% filled clouds, branch sides, marks) moved: the "
                 "whole mesh laid out afresh (an animated tree's studio frame; median)"});
  out.push_back({"render.relayout_5000_max", bench::maxOf(runs) / 1000.0, "ms", "worst frame of the same"});
  out.push_back({"render.relayout_5000_vertices", double(vertices), "count", "vertices of that frame"});
  out.push_back({"render.relayout_5000_indices", double(indices), "count", "indices of that frame"});
});

}  // namespace
