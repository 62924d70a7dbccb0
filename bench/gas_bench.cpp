// Gaseous phenomena's budgets (issue 16): the particles of a frame with 10,000 alive (emission,
// evolution along the inflated path timed by an acceleration curve, physics take-over), and
// the O(n) depth-bucket sort's time per particle at 1,000 and 100,000 particles (the issue
// asks the latter within 1.3x of the former).
#include <cmath>

#include "bench/harness.hpp"
#include "core/gas/depth_buckets.hpp"
#include "core/gas/gas_particles.hpp"
#include "core/gas/gas_random.hpp"
#include "native_tests/gas/gas_path_fixtures.hpp"

namespace {

using namespace ink;

static bench::Register particles("gas/particles_10k", [](std::vector<bench::Figure>& out) {
  GasSpec spec;
  spec.isGas = true;
  spec.emission = GasEmission::Count;
  spec.count = 10'000;
  spec.speedDeviation = 0.3;
  spec.massDeviation = 0.2;
  spec.massInfluence = 30;
  spec.speedlineShare = 0.1;
  spec.physics.enabled = true;
  spec.physics.groundY = 50;
  spec.physics.seconds = 0.5;
  // A bending plume with a drawn acceleration curve (fast, slower, fast again).
  const Stroke a = gas_test::strokeThrough({{0, 0}, {-40, -150}, {30, -300}, {0, -450}});
  const Stroke b = gas_test::strokeThrough({{30, 0}, {60, -150}, {160, -300}, {180, -450}});
  const Stroke acc = gas_test::strokeThrough({{0, 0}, {40, -60}, {70, -20}, {100, -80}});
  const GasPath path = GasPath::make(a, b, &acc, spec).value();
  std::vector<GasParticle> alive;
  int frame = 240;
  particlesAt(spec, path, frame / 24.0, 4, 2, 2, alive);
  const std::size_t n = alive.size();
  const auto runs = bench::timeRuns([&] { particlesAt(spec, path, ++frame / 24.0, 4, 2, 2, alive); }, 300, 20);
  out.push_back({"gas.particles_10k", bench::median(runs) / 1000, "ms",
                 "particlesAt with " + std::to_string(n) + " alive (Count, deviations, physics on), a frame, median"});
});

/// Median microseconds to sort `n` depths spread over 1,000 px in 20 px buckets.
double sortMicros(std::size_t n) {
  std::vector<double> depth(n);
  for (std::size_t i = 0; i < n; ++i) depth[i] = 1000 * gasUniform(5, i, GasDraw::Depth);
  DepthBuckets sorter;
  std::vector<std::uint32_t> order;
  sorter.sort(depth, 20, order);
  return bench::median(bench::timeRuns([&] { sorter.sort(depth, 20, order); }, 300, 20));
}

static bench::Register buckets("gas/bucket_sort", [](std::vector<bench::Figure>& out) {
  const double small = sortMicros(1'000) / 1'000 * 1000, large = sortMicros(100'000) / 100'000 * 1000;
  out.push_back({"gas.bucket_sort_1k", small, "ns", "depth-bucket sort per particle, 1,000 particles in 50 buckets, median"});
  out.push_back({"gas.bucket_sort_100k", large, "ns", "the same per particle at 100,000 particles"});
  out.push_back({"gas.bucket_sort_linearity", large / small, "ratio",
                 "time per particle at 100,000 over that at 1,000 (budget <= 1.3: O(n))"});
});

}  // namespace
