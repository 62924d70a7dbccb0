#include "native_tests/studio/studio_script.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace ink::test {
namespace {

void put(std::vector<double>& out, int phase, Device device, Vec2 p, double t) {
  out.insert(out.end(), {double(phase), double(int(device)), 0.0, p.x, p.y, 0.5, 0.0, 0.0, t});
}

Result<> send(Studio& s, const std::vector<double>& records) {
  Result<> first;
  const std::size_t n = records.size() / pointer_record::kSize;
  for (std::size_t i = 0; i < n; i += 3) {
    const std::size_t k = std::min<std::size_t>(3, n - i);
    Result<> r = s.pointer(records.data() + i * pointer_record::kSize, k);
    if (!r && first) first = r;
    s.frame();
  }
  return first;
}

std::vector<Vec2> steps(Vec2 a, Vec2 b, double step) {
  const int n = std::max(1, int(std::ceil(glm::distance(a, b) / step)));
  std::vector<Vec2> out;
  for (int i = 0; i <= n; ++i) out.push_back(glm::mix(a, b, double(i) / n));
  return out;
}

}  // namespace

Result<> drawThrough(Studio& s, const std::vector<Vec2>& points, Device device) {
  std::vector<double> records;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const int phase = i == 0 ? pointer_record::Down : i + 1 == points.size() ? pointer_record::Up : pointer_record::Move;
    put(records, phase, device, points[i], 4.0 * double(i));
  }
  return send(s, records);
}

Result<> drawLine(Studio& s, Vec2 a, Vec2 b) { return drawThrough(s, steps(a, b, 3.0)); }

Result<> tap(Studio& s, Vec2 p) { return drawThrough(s, {p, p}, Device::Mouse); }

Result<> drag(Studio& s, Vec2 a, Vec2 b) { return drawThrough(s, steps(a, b, 4.0), Device::Mouse); }

TwoExtremes makeTwoExtremes(Studio& s) {
  (void)s.resize(800, 600, 1);
  (void)drawLine(s, {100, 100}, {300, 100});
  (void)drawLine(s, {100, 200}, {300, 260});
  (void)s.selectAll();
  TwoExtremes t;
  t.model = s.createModel("box", true).value();
  t.front = s.sliders().editing;
  (void)s.setChannel("yaw", 90);
  t.side = s.createExtreme().value();
  (void)s.setTool("select");
  (void)s.selectAll();
  (void)s.transformSelection(40, 0, 0, 1, 1);
  s.frame();
  return t;
}

std::string exampleText(const std::string& name) {
  std::ifstream in(std::string(INK_SOURCE_DIR) + "/public/examples/" + name + ".inkbetween.json");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string sketchOnlyText() {
  std::ifstream in(std::string(INK_SOURCE_DIR) + "/native_tests/io/files/bouncing-ball-v1.inkbetween.json");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace ink::test
