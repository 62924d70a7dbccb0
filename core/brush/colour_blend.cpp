#include "core/brush/colour_blend.hpp"

#include <algorithm>
#include <cmath>

namespace ink {

namespace {
float unit(float c) { return std::isfinite(c) ? std::clamp(c, 0.0f, 1.0f) : 0.0f; }
}  // namespace

float srgbToLinear(float c) {
  c = unit(c);
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

float linearToSrgb(float c) {
  c = unit(c);
  return c <= 0.0031308f ? c * 12.92f : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

LinearPremul toLinearPremul(Rgba c, float opacity) {
  float a = unit(c.a) * unit(opacity);
  return {srgbToLinear(c.r) * a, srgbToLinear(c.g) * a, srgbToLinear(c.b) * a, a};
}

Rgba toStraightSrgb(LinearPremul c) {
  if (!(c.a > 0)) return {0, 0, 0, 0};
  float k = 1.0f / c.a;
  return {linearToSrgb(c.r * k), linearToSrgb(c.g * k), linearToSrgb(c.b * k), unit(c.a)};
}

LinearPremul over(LinearPremul src, LinearPremul dst) {
  float k = 1.0f - src.a;
  return {src.r + dst.r * k, src.g + dst.g * k, src.b + dst.b * k, src.a + dst.a * k};
}

Rgba compositeOver(Rgba colour, float opacity, Rgba background) {
  return toStraightSrgb(over(toLinearPremul(colour, opacity), toLinearPremul(background)));
}

}  // namespace ink
