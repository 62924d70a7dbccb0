#pragma once
// Colour blending in linear light (docs/brushes.md). Stroke colours are straight sRGB; paint
// is mixed after converting to linear light, premultiplied, and converted back for display,
// so cyan over red at 50% is a light grey (188,188,188) rather than the muddy (128,128,128)
// that mixing the sRGB numbers gives. The GPU shaders use these same formulas.
#include "core/stroke/stroke_style.hpp"

namespace ink {

/// The sRGB transfer function (IEC 61966-2-1), per channel, 0..1.
float srgbToLinear(float c);
float linearToSrgb(float c);

/// Linear-light colour, premultiplied by its alpha: what the blending arithmetic works on.
struct LinearPremul {
  float r = 0, g = 0, b = 0, a = 0;
  bool operator==(const LinearPremul&) const = default;
};

/// Straight sRGB -> premultiplied linear, with `opacity` multiplied into the colour's alpha.
LinearPremul toLinearPremul(Rgba c, float opacity = 1.0f);
/// Back to straight sRGB (a fully transparent colour gives transparent black).
Rgba toStraightSrgb(LinearPremul c);

/// Porter-Duff "over": src laid on dst (both premultiplied linear).
LinearPremul over(LinearPremul src, LinearPremul dst);

/// `colour` (straight sRGB, its alpha counted) at `opacity` over `background` (straight sRGB),
/// blended in linear light; the result is straight sRGB. For opaque colours this is
/// linear mix: srgb(lerp(linear(background), linear(colour), opacity)).
Rgba compositeOver(Rgba colour, float opacity, Rgba background);

}  // namespace ink
