#include "core/anim/onion_skin.hpp"

#include <algorithm>

namespace ink {

std::vector<double> onionFrames(double frame, int before, int after, int step) {
  step = std::max(step, 1);
  std::vector<double> out;
  for (int k = std::max(before, 0); k >= 1; --k) {
    const double f = frame - double(k) * step;
    if (f >= 0) out.push_back(f);
  }
  for (int k = 1; k <= after; ++k) out.push_back(frame + double(k) * step);
  return out;
}

float onionOpacity(const OnionSkin& skin, int distance, int count) {
  if (count <= 0 || distance < 1 || distance > count) return 0;
  return skin.opacity * float(count - distance + 1) / float(count);
}

namespace {

Rgba tinted(Rgba c, Rgba tint, float amount, float opacity) {
  auto mix = [&](float a, float b) { return a + (b - a) * amount; };
  return {mix(c.r, tint.r), mix(c.g, tint.g), mix(c.b, tint.b), c.a * opacity};
}

}  // namespace

void tintDrawing(std::vector<Stroke>& drawing, Rgba tint, float amount, float opacity) {
  amount = std::clamp(amount, 0.0f, 1.0f);
  opacity = std::clamp(opacity, 0.0f, 1.0f);
  for (Stroke& s : drawing) {
    s.style.color = tinted(s.style.color, tint, amount, opacity);
    if (s.style.fill) s.style.fill = tinted(*s.style.fill, tint, amount, opacity);
    // Paint on approximate 3D objects holds its opacity in its dabs, not in the colour.
    for (PaintDab& d : s.paintDabs) d.opacity *= opacity;
  }
}

}  // namespace ink
