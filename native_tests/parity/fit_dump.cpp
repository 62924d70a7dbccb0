// ink_fit_dump: draws every recorded corpus stroke through a fresh Editor with pen pointer
// batches (as the page sends them, 4 records per animation frame) and prints the pointer
// records and the fitted paths as JSON. web/test/parity.test.mjs replays the same records
// through the wasm App and compares its paths with these.
#include <cstdio>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/editor/editor.hpp"
#include "native_tests/support/corpus.hpp"

namespace {

constexpr std::size_t kRecordsPerFrame = 4;

std::vector<double> penRecords(const std::vector<ink::Sample>& samples) {
  namespace pr = ink::pointer_record;
  std::vector<double> out;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const ink::Sample& s = samples[i];
    int phase = i == 0 ? pr::Down : pr::Move;
    out.insert(out.end(), {double(phase), double(ink::Device::Pen), 0.0, s.x, s.y,
                           double(s.pressure), double(s.tiltX), double(s.tiltY), s.time});
  }
  if (!samples.empty()) {
    const ink::Sample& s = samples.back();
    out.insert(out.end(), {double(pr::Up), double(ink::Device::Pen), 0.0, s.x, s.y,
                           double(s.pressure), double(s.tiltX), double(s.tiltY), s.time});
  }
  return out;
}

}  // namespace

int main() {
  nlohmann::json strokes = nlohmann::json::array();
  for (const auto& [name, samples] : ink::test::corpus()) {
    std::vector<double> records = penRecords(samples);
    ink::Editor editor;
    std::size_t count = records.size() / ink::pointer_record::kSize;
    for (std::size_t i = 0; i < count; i += kRecordsPerFrame) {
      std::size_t n = std::min(kRecordsPerFrame, count - i);
      editor.pointer(records.data() + i * ink::pointer_record::kSize, n);
    }
    nlohmann::json entry = {{"name", name}, {"records", records},
                            {"recordsPerFrame", kRecordsPerFrame}};
    const auto& doc = editor.document();
    entry["strokes"] = doc.strokes.size();
    if (!doc.strokes.empty()) {
      const ink::StrokePath& p = doc.strokes.back().path;
      std::vector<double> points;
      for (const auto& v : p.points) points.insert(points.end(), {v.x, v.y});
      entry["points"] = points;
      entry["widths"] = p.widths;
      entry["alphas"] = p.alphas;
    }
    strokes.push_back(entry);
  }
  std::puts(nlohmann::json{{"strokes", strokes}}.dump().c_str());
  return 0;
}
