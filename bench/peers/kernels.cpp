// The core's fitting and outline kernels as a small wasm module for bench/peers_bench.mjs, which
// times them in the same node process as the JavaScript peers (fit-curve, Paper.js, perfect-
// freehand) on the same strokes. Bench only: built by scripts/bench, never part of the app.
#include <emscripten/bind.h>
#include <emscripten/val.h>

#include <string>
#include <vector>

#include "core/render/stroke_mesh.hpp"
#include "core/stroke/online_fitter.hpp"
#include "native_tests/support/corpus.hpp"

namespace {

using emscripten::val;

constexpr int kSamplesPerFrame = 4;  // a 240 Hz pen at 60 frames per second

// Samples travel as one Float64Array of (x, y, pressure, time) per sample.
std::vector<ink::Sample> samplesFrom(const val& packed) {
  std::vector<double> v = emscripten::convertJSArrayToNumberVector<double>(packed);
  std::vector<ink::Sample> out(v.size() / 4);
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = {v[4 * i], v[4 * i + 1], float(v[4 * i + 2]), 0, 0, v[4 * i + 3]};
  return out;
}

val packedSamples(const std::vector<ink::Sample>& samples) {
  std::vector<double> v;
  v.reserve(samples.size() * 4);
  for (const ink::Sample& s : samples) v.insert(v.end(), {s.x, s.y, double(s.pressure), s.time});
  return val::global("Float64Array").new_(emscripten::typed_memory_view(v.size(), v.data()));
}

// Control points (anchor, handle, handle, anchor, ...) as x, y pairs.
val packedPath(const ink::StrokePath& path) {
  std::vector<double> v;
  v.reserve(path.points.size() * 2);
  for (const ink::Vec2& p : path.points) v.insert(v.end(), {p.x, p.y});
  return val::global("Float64Array").new_(emscripten::typed_memory_view(v.size(), v.data()));
}

ink::FitSettings settings(double tolerance) {
  ink::FitSettings s;
  s.tolerance = tolerance;
  return s;
}

// Drawing: one add() per sample and the picture's current() once per frame, as the studio does.
ink::StrokePath onlineFit(const std::vector<ink::Sample>& samples, double tolerance) {
  ink::OnlineFitter fitter(settings(tolerance), ink::PressureCurve{}, ink::Device::Pen);
  double sink = 0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    fitter.add(samples[i]);
    if ((i + 1) % kSamplesPerFrame == 0) sink += double(fitter.current().points.size());
  }
  fitter.finish();
  ink::StrokePath path = fitter.current();
  if (sink < 0) path.points.clear();  // keeps the per-frame current() from being optimised away
  return path;
}

val fitOnline(val packed, double tolerance) { return packedPath(onlineFit(samplesFrom(packed), tolerance)); }

val fitBatch(val packed, double tolerance) {
  return packedPath(ink::fitBatch(samplesFrom(packed), settings(tolerance), ink::PressureCurve{}, ink::Device::Pen));
}

// The stroke's outline as the renderer builds it at zoom 1: fitted once, then tessellated
// `repeats` times (a stroke is re-tessellated at every zoom change). Returns the vertex count.
int outline(val packed, double tolerance, int repeats) {
  ink::StrokePath path = onlineFit(samplesFrom(packed), tolerance);
  std::vector<ink::InkVertex> vertices;
  std::vector<std::uint32_t> indices;
  std::vector<ink::FlatPoint> scratch;
  for (int r = 0; r < repeats; ++r) {
    vertices.clear();
    indices.clear();
    ink::MeshWriter out{vertices, indices};
    ink::appendStrokeOutline(path, false, ink::Rgba{0, 0, 0, 1}, ink::TessellationScale{}, out, scratch);
  }
  return int(vertices.size());
}

// Fit and outline together: what it costs to get from pen samples to something drawable.
int fitAndOutline(val packed, double tolerance) { return outline(std::move(packed), tolerance, 1); }

val corpusNames() {
  val names = val::array();
  for (const std::string& n : ink::test::drawnStrokeNames()) names.call<void>("push", n);
  return names;
}

val corpusStroke(std::string name) { return packedSamples(ink::test::corpus().at(name)); }
val longStroke(int n) { return packedSamples(ink::test::longStroke(n)); }

}  // namespace

EMSCRIPTEN_BINDINGS(peer_kernels) {
  emscripten::function("fitOnline", &fitOnline);
  emscripten::function("fitBatch", &fitBatch);
  emscripten::function("outline", &outline);
  emscripten::function("fitAndOutline", &fitAndOutline);
  emscripten::function("corpusNames", &corpusNames);
  emscripten::function("corpusStroke", &corpusStroke);
  emscripten::function("longStroke", &longStroke);
}
