#include "bench/big_sketch.hpp"

#include "core/stroke/online_fitter.hpp"
#include "native_tests/support/corpus.hpp"

namespace ink::bench {

std::vector<Stroke> fittedShapes() {
  std::vector<Stroke> shapes;
  for (unsigned seed = 1; seed <= 8; ++seed) {
    std::vector<Sample> raw = test::longStroke(200, seed);
    OnlineFitter f(FitSettings{}, PressureCurve{}, Device::Pen);
    for (const Sample& s : raw) f.add(s);
    f.finish();
    Stroke s;
    s.samples = raw;
    s.path = f.committed();
    shapes.push_back(std::move(s));
  }
  return shapes;
}

Document bigSketch(const std::vector<Stroke>& shapes) {
  Document doc;
  for (int i = 0; i < 10000; ++i) {
    Stroke s = shapes[std::size_t(i) % shapes.size()];
    Vec2 off{double(i % 100) * 60.0, double(i / 100) * 60.0};
    for (Vec2& p : s.path.points) p += off;
    for (Sample& x : s.samples) x.x += off.x, x.y += off.y;
    s.id = doc.newStrokeId();
    doc.strokes.push_back(std::move(s));
  }
  return doc;
}

}  // namespace ink::bench
