#include "core/render/present_damage.hpp"

#include <algorithm>
#include <cmath>

#include "core/render/view_transform.hpp"

namespace ink {

void MeshBounds::add(const InkVertex* v, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    lo[0] = std::min(lo[0], v[i].x);
    lo[1] = std::min(lo[1], v[i].y);
    hi[0] = std::max(hi[0], v[i].x);
    hi[1] = std::max(hi[1], v[i].y);
    extrude = std::max(extrude, std::max(std::fabs(v[i].extrudeX), std::fabs(v[i].extrudeY)));
  }
}

namespace {

DeviceBox unite(const DeviceBox& a, const DeviceBox& b) {
  if (a.empty()) return b;
  if (b.empty()) return a;
  return {std::min(a.x0, b.x0), std::min(a.y0, b.y0), std::max(a.x1, b.x1), std::max(a.y1, b.y1)};
}

}  // namespace

void PresentDamage::begin(const View& view, const float paper[4], int w, int h) {
  everything_ = !(view == view_) || w != w_ || h != h_ || !std::equal(paper, paper + 4, paper_);
  view_ = view;
  std::copy(paper, paper + 4, paper_);
  w_ = w;
  h_ = h;
  now_ = {};
}

void PresentDamage::add(const float lo[2], const float hi[2], float marginDevicePx) {
  if (!(lo[0] <= hi[0] && lo[1] <= hi[1])) return;
  const double dpr = view_.devicePixelRatio > 0 ? view_.devicePixelRatio : 1.0;
  // A turned view: the bound of the turned box. The margin is a square of extrusions turned
  // with the scene, so it reaches (|cos| + |sin|) as far along the screen's axes; one more
  // device px for anti-aliasing ramps.
  const ScreenBox s = screenBoundsOf(lo, hi, view_, dpr);
  const ViewTurn t = turnOf(view_);
  const double m = double(marginDevicePx) * (std::abs(t.c) + std::abs(t.s)) + 2.0;
  const double x0 = s.x0 - m, x1 = s.x1 + m, y0 = s.y0 - m, y1 = s.y1 + m;
  auto clampTo = [](double v, int n) { return int(std::clamp(v, 0.0, double(n))); };
  DeviceBox b{clampTo(std::floor(x0), w_), clampTo(std::floor(double(h_) - y1), h_), clampTo(std::ceil(x1), w_),
              clampTo(std::ceil(double(h_) - y0), h_)};
  now_ = unite(now_, b);
}

DeviceBox PresentDamage::finish() {
  DeviceBox out = everything_ ? DeviceBox{0, 0, w_, h_} : unite(now_, before_);
  before_ = now_;
  return out;
}

}  // namespace ink
