#include "native_tests/editor/pointer_script.hpp"

#include <algorithm>
#include <cmath>

namespace ink::test {

void send(Editor& ed, const std::vector<Record>& records, std::size_t perBatch) {
  std::vector<double> buf;
  for (std::size_t i = 0; i < records.size(); i += perBatch) {
    buf.clear();
    std::size_t n = std::min(perBatch, records.size() - i);
    for (std::size_t k = i; k < i + n; ++k) {
      const Record& r = records[k];
      buf.insert(buf.end(), {double(r.phase), double(int(r.device)), double(r.flags), r.x, r.y,
                             r.pressure, r.tiltX, r.tiltY, r.time});
    }
    ed.pointer(buf.data(), n);
  }
}

std::vector<Record> strokeRecords(const std::vector<Sample>& samples, Device device) {
  std::vector<Record> out;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const Sample& s = samples[i];
    int phase = i == 0 ? pointer_record::Down
                : i + 1 == samples.size() ? pointer_record::Up : pointer_record::Move;
    out.push_back({phase, device, 0, s.x, s.y, s.pressure, s.tiltX, s.tiltY, s.time});
  }
  if (samples.size() == 1) {
    Record up = out[0];
    up.phase = pointer_record::Up;
    out.push_back(up);
  }
  return out;
}

void draw(Editor& ed, const std::vector<Sample>& samples, Device device) {
  send(ed, strokeRecords(samples, device));
}

std::vector<Sample> line(Vec2 a, Vec2 b, double step, float pressure) {
  int n = std::max(1, int(std::ceil(glm::distance(a, b) / step)));
  std::vector<Sample> out;
  for (int i = 0; i <= n; ++i) {
    Vec2 p = glm::mix(a, b, double(i) / n);
    Sample s;
    s.x = p.x, s.y = p.y;
    s.pressure = pressure;
    s.time = 4.0 * i;
    out.push_back(s);
  }
  return out;
}

void tap(Editor& ed, Vec2 p, Device device) {
  send(ed, {{pointer_record::Down, device, 0, p.x, p.y, 0.5, 0, 0, 0},
            {pointer_record::Up, device, 0, p.x, p.y, 0.5, 0, 0, 8}});
}

void drag(Editor& ed, Vec2 a, Vec2 b, Device device) {
  std::vector<Sample> s = line(a, b, 3.0);
  send(ed, strokeRecords(s, device));
}

}  // namespace ink::test
