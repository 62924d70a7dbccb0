#include "native_tests/support/corpus.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#ifndef INK_SOURCE_DIR
#error "INK_SOURCE_DIR must point at the repository"
#endif

namespace ink::test {

namespace {

std::map<std::string, std::vector<Sample>> load() {
  std::ifstream in(std::string(INK_SOURCE_DIR) + "/native_tests/data/freehand-strokes.json");
  std::stringstream text;
  text << in.rdbuf();
  auto j = nlohmann::json::parse(text.str(), nullptr, false);
  std::map<std::string, std::vector<Sample>> out;
  if (j.is_discarded() || !j.is_object()) return out;
  for (auto& [name, points] : j.items()) {
    std::vector<Sample> samples;
    std::size_t n = points.size();
    for (std::size_t i = 0; i < n; ++i) {
      const auto& p = points[i];
      Sample s;
      if (p.is_object()) {
        s.x = p.value("x", 0.0);
        s.y = p.value("y", 0.0);
      } else {
        s.x = p[0].get<double>();
        s.y = p[1].get<double>();
      }
      double u = n > 1 ? double(i) / double(n - 1) : 0.0;
      s.pressure = float(0.25 + 0.6 * std::sin(3.14159265 * u));
      if (p.is_array() && p.size() >= 4) s.time = p[3].get<double>();
      else s.time = 4.0 * double(i);
      samples.push_back(s);
    }
    out[name] = std::move(samples);
  }
  return out;
}

}  // namespace

const std::map<std::string, std::vector<Sample>>& corpus() {
  static const auto strokes = load();
  return strokes;
}

std::vector<std::string> drawnStrokeNames() {
  return {"hey", "he2", "waves", "corners", "scribble", "manyPoints"};
}

std::vector<Sample> longStroke(int n, unsigned seed) {
  std::vector<Sample> out;
  out.reserve(n);
  double phase = 0.37 * seed;
  for (int i = 0; i < n; ++i) {
    double t = double(i) / 60.0;  // samples ~ 1.5 px apart
    double r = 80.0 + 40.0 * std::sin(0.21 * t + phase);
    Sample s;
    s.x = 400.0 + r * std::cos(t) + 0.8 * t * std::cos(0.05 * t);
    s.y = 300.0 + r * std::sin(1.3 * t) + 0.4 * std::sin(3.1 * t + phase);
    s.pressure = float(0.5 + 0.4 * std::sin(0.7 * t + phase));
    s.time = 4.0 * i;
    out.push_back(s);
  }
  return out;
}

}  // namespace ink::test
