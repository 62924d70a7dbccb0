#include "native_tests/editor/oversketch_script.hpp"

#include <algorithm>
#include <cmath>

#include "core/editor/pointer_event.hpp"
#include "native_tests/editor/pointer_script.hpp"

namespace ink::test {

namespace {
constexpr double kPi = 3.14159265358979323846;

std::vector<Record> records(Editor& ed, const std::vector<Sample>& scene, int flags) {
  std::vector<Record> out = strokeRecords(scene);
  for (Record& r : out) {
    Vec2 css = sceneToCss({r.x, r.y}, ed.view());
    r.x = css.x, r.y = css.y, r.flags = flags;
  }
  return out;
}
}  // namespace

void drawScene(Editor& ed, const std::vector<Sample>& scene, int flags, bool lift) {
  std::vector<Record> r = records(ed, scene, flags);
  if (!lift) r.pop_back();
  send(ed, r);
}

void liftScene(Editor& ed, const Sample& last) {
  Vec2 css = sceneToCss({last.x, last.y}, ed.view());
  send(ed, {{pointer_record::Up, Device::Pen, 0, css.x, css.y, last.pressure, 0, 0, last.time}});
}

std::vector<Sample> arcSamples(Vec2 c, double radius, double fromDeg, double toDeg, double wobble) {
  double sweep = (toDeg - fromDeg) * kPi / 180.0;
  int n = std::max(8, int(std::abs(sweep) * radius / 2.0));
  std::vector<Sample> out;
  for (int i = 0; i <= n; ++i) {
    double a = fromDeg * kPi / 180.0 + sweep * i / n;
    double r = radius + wobble * std::sin(7.0 * a);
    Sample s;
    s.x = c.x + r * std::cos(a), s.y = c.y + r * std::sin(a);
    s.pressure = 0.5f;
    s.time = 4.0 * i;
    out.push_back(s);
  }
  return out;
}

std::vector<Sample> handLine(Vec2 a, Vec2 b, double bow) {
  int n = std::max(2, int(std::ceil(glm::distance(a, b) / 2.0)));
  Vec2 d = b - a, normal = Vec2(-d.y, d.x) / glm::length(d);
  std::vector<Sample> out;
  for (int i = 0; i <= n; ++i) {
    double t = double(i) / n;
    Vec2 p = a + t * d + normal * (bow * 4.0 * t * (1.0 - t));
    Sample s;
    s.x = p.x, s.y = p.y;
    s.pressure = 0.5f;
    s.time = 4.0 * i;
    out.push_back(s);
  }
  return out;
}

std::vector<Sample> shifted(std::vector<Sample> s, Vec2 d) {
  for (Sample& x : s) x.x += d.x, x.y += d.y;
  return s;
}

void setZoom(Editor& ed, double zoom) {
  View v = ed.view();
  v.zoom = zoom;
  v.panX = v.panY = 0;
  ed.setView(v);
}

}  // namespace ink::test
