// Project files: save and load of 10,000 strokes x 200 samples (~20 segments each), the
// budget of issue 2 (save + load <= 1 s natively), and the file's bytes per sample; the same
// volume as one model's extremes (format 2: correspondence and id checks included); the same
// drawing as a file of every older format (issue 11: format 1 opened in <= 1.5 s in wasm; issue
// 19: every older format within 1.2x of the current one, save + load <= 0.5 s in wasm).
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "bench/harness.hpp"
#include "core/io/project_json.hpp"

namespace {
using namespace ink;

// Pen-like strokes at full double precision (what the fitter and the view transform produce),
// so every number takes its full width on the file grid.
Document drawing(int strokes, int samples) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Document d;
  for (int k = 0; k < strokes; ++k) {
    Stroke s;
    s.id = d.newStrokeId();
    double x = 1920 * unit(rng), y = 1080 * unit(rng), heading = 6.283 * unit(rng), t = 0;
    for (int i = 0; i < samples; ++i) {
      heading += 0.2 * (unit(rng) - 0.5);
      x += 2.7 * std::cos(heading);
      y += 2.7 * std::sin(heading);
      t += 1000.0 / 240.0;
      float p = float(0.3 + 0.6 * std::sin(3.14159 * i / samples) + 0.01 * unit(rng));
      s.samples.push_back({x, y, p, float(std::round(20 * unit(rng) - 10)), 0.0f, t});
    }
    const int segments = 20;
    for (int j = 0; j <= 3 * segments; ++j) {
      const Sample& at = s.samples[std::size_t(std::min(samples - 1, j * samples / (3 * segments)))];
      s.path.points.push_back({at.x + 0.3 * unit(rng), at.y - 0.3 * unit(rng)});
      s.path.widths.push_back(s.style.pressure.width(at.pressure));
      s.path.alphas.push_back(1.0f);
    }
    d.strokes.push_back(std::move(s));
  }
  return d;
}

// The same strokes as 10 extremes of one model, 1,000 corresponding curves each.
Document asModel(const Document& sketch) {
  Document d;
  DocumentModel m = makeDocumentModel("m1", "crowd");
  const std::size_t perExtreme = sketch.strokes.size() / 10;
  for (std::size_t k = 0; k < 10; ++k) {
    Extreme e{"e" + std::to_string(k + 2), {36.0 * double(k), 0}, {}};
    for (std::size_t i = 0; i < perExtreme; ++i) {
      Stroke s = sketch.strokes[k * perExtreme + i];
      s.id = "s" + std::to_string(i + 20);
      s.visible = (i + k) % 7 != 0;
      e.curves.push_back(std::move(s));
    }
    m.extremes.push_back(std::move(e));
  }
  d.models.push_back(std::move(m));
  return d;
}

// The same drawing as a file of an older format: the version it says, without the fields later
// formats added (the strokes of this drawing use none of format 3's or 6's brush fields).
std::string asFormat(std::string text, int version) {
  const std::string current = "\"version\":" + std::to_string(kFormatVersion);
  text.replace(text.find(current), current.size(), "\"version\":" + std::to_string(version));
  if (version == 1) return text.substr(0, text.find("\n],\n\"models\"")) + "\n]}\n";
  if (version <= 4) {  // the camera's output came with format 5
    const std::size_t output = text.find(",\"output\":{");
    text.erase(output, text.find('}', output) + 1 - output);
  }
  if (version == 2) text = text.substr(0, text.find(",\n\"groups\":")) + "}\n";  // groups, deform, tips: format 3
  return text;
}

ink::bench::Register files("io", [](std::vector<ink::bench::Figure>& out) {
  using namespace ink::bench;
  const int kStrokes = 10'000, kSamples = 200;
  Document doc = drawing(kStrokes, kSamples);
  std::string text;
  // The first save grows the heap for its text; the median of five is the save of a session
  // that has saved or opened before (the memory then reused). On this machine fresh memory costs
  // about 20 us a page (docs/performance.md, "Files in wasm").
  auto first = timeRuns([&] { text = saveProject(doc); }, 0, 1);
  auto save = timeRuns([&] { text = saveProject(doc); }, 500, 5);
  bool ok = true;
  auto load = timeRuns([&] { ok = ok && loadProject(text).ok(); }, 500, 5);
  const double samples = double(kStrokes) * kSamples;
  const double sampleBytes = [&] {
    // Bytes of the "samples" arrays alone, measured from a one-stroke file with and without them.
    Document one;
    one.strokes.push_back(doc.strokes[0]);
    std::size_t with = saveProject(one).size();
    one.strokes[0].samples.clear();
    return double(with - saveProject(one).size()) / kSamples;
  }();
  out.push_back({"io.save.10k_strokes", median(save) / 1000, "ms", "10,000 strokes x 200 samples, 61 control points each (median of 5)"});
  out.push_back({"io.save.10k_strokes.first", first[0] / 1000, "ms", "the process's first save of it (fresh memory for the text)"});
  out.push_back({"io.load.10k_strokes", median(load) / 1000, "ms", ok ? "same document, fully validated (median of 5)" : "LOAD FAILED"});
  out.push_back({"io.save_load.10k_strokes", (median(save) + median(load)) / 1000, "ms", "budget 1000 ms natively, 500 ms in wasm (19)"});
  Document model = asModel(doc);
  std::string modelText;
  auto saveModel = timeRuns([&] { modelText = saveProject(model); }, 500, 3);
  bool modelOk = true;
  auto loadModel = timeRuns([&] { modelOk = modelOk && loadProject(modelText).ok(); }, 500, 3);
  out.push_back({"io.save_load.model_10k_curves", (median(saveModel) + median(loadModel)) / 1000, "ms",
                 modelOk ? "the same strokes as 10 extremes x 1,000 curves of one model" : "LOAD FAILED"});
  modelText.clear();
  // The same drawing as a file of each older format: read by the same streaming reader (the
  // fields the format did not know are skipped), then the migration steps from it on.
  // Alternating with the current format's load, so a change in the machine's speed (it is
  // shared) falls on both.
  for (int version = 1; version < kFormatVersion; ++version) {
    const std::string old = asFormat(text, version);
    bool oldOk = true;
    std::vector<double> loadOld, loadCurrent;
    for (int i = 0; i < (version == 1 ? 5 : 3); ++i) {
      loadCurrent.push_back(timeRuns([&] { ok = ok && loadProject(text).ok(); }, 0, 1)[0]);
      loadOld.push_back(timeRuns([&] {
        LoadResult r = loadProject(old);
        oldOk = oldOk && r.ok() && r.value().strokes.size() == doc.strokes.size();
      }, 0, 1)[0]);
    }
    const std::string v = "format" + std::to_string(version);
    out.push_back({"io.load." + v + "_10k_strokes", median(loadOld) / 1000, "ms",
                   oldOk ? "the same drawing as a format-" + std::to_string(version) + " file, through the migrations" +
                               (version == 1 ? " (budget 1500 ms in wasm)" : "")
                         : "LOAD FAILED"});
    out.push_back({"io.load." + v + "_over_current", median(loadOld) / median(loadCurrent), "ratio",
                   "format-" + std::to_string(version) + " load / current-format load of the same drawing, alternated (budget <= 1.2, 19)"});
    if (version == 1) out.push_back({"io.format1_file_bytes", double(old.size()), "bytes", "the format-1 file"});
  }
  out.push_back({"io.file_bytes", double(text.size()), "bytes", "whole file"});
  out.push_back({"io.bytes_per_sample", double(text.size()) / samples, "bytes", "whole file / samples (paths and style included)"});
  out.push_back({"io.sample_bytes_per_sample", sampleBytes, "bytes", "the samples array alone"});
});
}  // namespace
