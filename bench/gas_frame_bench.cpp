// Issue 16's frame budget: one frame of 10,000 particles (evolution along the inflated path,
// the depth-bucket sort, the components' in-betweens, placement into strokes) <= 2 ms native,
// wasm <= 1.5x. A Count phenomenon of 10,000 particles along a 200 px path, drawn with a puff
// model (a filled cloud and a curl, grown and faded over an age channel) and a drop model (a
// filled teardrop drawn from 4 yaws), common outlines, orientation deviations of 15 degrees;
// frames of a running second, so the memo of in-betweens holds what the frames before made
// (as in playback).
#include "bench/harness.hpp"
#include "core/gas/gas_drawing.hpp"
#include "core/gas/gas_path.hpp"
#include "core/gas/gas_particles.hpp"
#include "native_tests/gas/gas_models.hpp"

namespace {

using namespace ink;

static bench::Register frame10k("gas/frame_10k", [](std::vector<bench::Figure>& out) {
  const DocumentModel smoke = gas_test::phenomenonModel("smoke", {"puff", "drop"});
  GasSpec spec = smoke.gas;
  spec.emission = GasEmission::Count;
  spec.count = 10'000;
  spec.orientationDeviation = 15;
  spec.speedDeviation = 0.2;
  const Stroke& a = smoke.extremes[0].curves[0];
  const Stroke& b = smoke.extremes[0].curves[1];
  const GasPath path = GasPath::make(a, b, nullptr, spec).value();
  const gas_test::Repository repo({gas_test::puffModel("puff"), gas_test::dropModel("drop")});
  const std::vector<std::int32_t> components{0, 1};
  std::vector<GasParticle> particles;
  GasDrawing drawing;
  std::vector<Stroke> strokes;
  std::size_t drawn = 0, alive = 0, inbetweens = 0;
  int frame = 0;
  const double start = 2 * path.travelSeconds(1);  // every slot born and in its second life
  const auto one = [&] {
    particlesAt(spec, path, start + frame++ / 24.0, 2, 0, 0, particles);
    GasInstanceToDraw d;
    d.spec = &spec;
    d.particles = particles;
    d.components = components;
    d.placement.depth = 1000;
    drawn = drawing.drawInto({&d, 1}, repo.components, strokes, 0);
    alive = particles.size();
    inbetweens = drawing.counts().inbetweens;
  };
  for (int k = 0; k < 24; ++k) one();  // a second of playback first: the memo as it runs
  const auto runs = bench::timeRuns(one, 400, 20);
  const std::string what = std::to_string(alive) + " particles, " + std::to_string(drawn) + " strokes";
  out.push_back({"gas.frame_10k", bench::median(runs) / 1000, "ms",
                 "one frame: particles, bucket sort, in-betweens, placement; " + what + ", median (budget 2 ms native)"});
  out.push_back({"gas.frame_10k_inbetweens", double(inbetweens), "count",
                 "component in-betweens made in the last frame (memo misses; " + std::to_string(drawing.memoised()) +
                     " memoised)"});
  // The same frame with the memo emptied first: the worst case, a frame after an edit.
  const auto coldRuns = bench::timeRuns([&] {
    drawing.forgetInbetweens();
    one();
  }, 300, 10);
  out.push_back({"gas.frame_10k_cold_memo", bench::median(coldRuns) / 1000, "ms",
                 "the same with every in-between made afresh (" + std::to_string(inbetweens) + " of them), median"});
});

}  // namespace
