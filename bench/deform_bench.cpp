// Free-form deformation budget: 10,000 control points through a 16 x 16 lattice, the work of one
// preview frame while the deformation stroke is drawn. Runs natively and as wasm under node.
#include <algorithm>
#include <random>

#include "bench/harness.hpp"
#include "core/deform/ffd.hpp"
#include "core/deform/two_stroke.hpp"

namespace {

using namespace ink;

static bench::Register deformation("deform", [](std::vector<bench::Figure>& out) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 1), jitter(-20, 20);
  Vec2 min{0, 0}, max{800, 600};
  FfdGrid grid = restGrid(min, max, 16, 16);
  for (Vec2& p : grid.points) p += Vec2{jitter(rng), jitter(rng)};  // every lattice point moved
  std::vector<Vec2> points(10000);
  for (Vec2& p : points) p = min + (max - min) * Vec2{u(rng), u(rng)};

  std::vector<Vec2> work;
  auto runs = bench::timeRuns([&] {
    work = points;
    deformPoints(grid, work);
  }, 300, 5);
  out.push_back({"deform.ffd_10k_points_16x16", bench::median(runs) / 1000.0, "ms",
                 "deformPoints of 10,000 points through a 16x16 lattice with every point moved, median"});
  // The fastest run as well: on a shared machine the median can carry scheduler preemptions.
  out.push_back({"deform.ffd_10k_points_16x16_best", *std::min_element(runs.begin(), runs.end()) / 1000.0, "ms",
                 "the same, fastest run"});

  // The lattice half of a preview frame: two strokes of 200 samples, N = 8, cut and applied.
  std::vector<Vec2> source, bent;
  for (int k = 0; k < 200; ++k) {
    double f = k / 199.0;
    source.push_back({400, 550 - 500 * f});
    bent.push_back({400 + 150 * f * f, 550 - 480 * f});
  }
  DeformSettings settings;
  settings.cellsX = settings.cellsY = 16;
  FfdGrid rest = restGrid(min, max, 16, 16);
  auto grids = bench::timeRuns([&] { (void)deformGrid(rest, source, bent, settings); }, 200, 5);
  out.push_back({"deform.grid_16x16_two_strokes", bench::median(grids) / 1000.0, "ms",
                 "deformGrid of a 16x16 lattice by two 200-sample strokes, N = 8, median"});
});

}  // namespace
