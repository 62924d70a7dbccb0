#pragma once
// GLSL ES 3.0 sources of the WebGL2 backend's passes (docs/rendering.md).
//
// Colour is composed in linear light: every colour from the core is straight or premultiplied
// sRGB and is decoded in the shaders; the frame target holds premultiplied linear RGB; the
// present pass encodes it back to sRGB for the canvas.

namespace ink::glsl {

/// sRGB <-> linear (IEC 61966-2-1), shared by the shaders that need it.
inline constexpr const char* kColourSpace = R"(
vec3 srgbToLinear(vec3 c) {
  return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), step(0.04045, c));
}
vec3 linearToSrgb(vec3 c) {
  return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(0.0031308, c));
}
)";

// Scene px -> clip space: device = (R(rotation) * scene * zoom + pan) * dpr, clip = device /
// size * 2 - 1 (y flipped), as one affine uniform: clip = uSceneToClip * vec3(scene, 1)
// (core/render/device_transform.hpp). The extrusion is in device px and scaled into scene px here, so anti-aliasing
// ramps and overlay widths stay the same on screen at any zoom. Strokes are anti-aliased per
// fragment (core/render/render_data.hpp, InkVertex): `edge` is the distance in device px from
// the centre line to the outer end of the one-pixel ramp, `across` where the fragment sits.
inline constexpr const char* kInkVertex = R"(#version 300 es
uniform mat3x2 uSceneToClip;
uniform float uDevicePxToScene;
layout(location = 0) in vec2 aPosition;
layout(location = 1) in vec2 aExtrude;
layout(location = 2) in vec2 aEdge;    // x: half-width in scene px (< 0: no edge), y: side -1..1
layout(location = 3) in vec4 aColour;  // premultiplied sRGB
out vec4 vColour;
out float vEdge, vAcross;
void main() {
  vec2 scene = aPosition + aExtrude * uDevicePxToScene;
  gl_Position = vec4(uSceneToClip * vec3(scene, 1.0), 0.0, 1.0);
  vColour = aColour;
  vEdge = aEdge.x < 0.0 ? 1.0 : aEdge.x / uDevicePxToScene + 0.5;
  vAcross = aEdge.y * vEdge;
}
)";

// Fragment shaders without a #version line get the header and kColourSpace prepended.
// highp: a wide stroke seen up close has an edge of thousands of device px, and the coverage
// is a small difference of two such numbers.
inline constexpr const char* kInkFragment = R"(
in vec4 vColour;
in float vEdge, vAcross;
out vec4 outColour;
void main() {
  float a = vColour.a;
  vec3 straight = a > 0.0 ? vColour.rgb / a : vec3(0.0);
  outColour = vec4(srgbToLinear(straight) * a, a) * clamp(vEdge - abs(vAcross), 0.0, 1.0);
}
)";

// One instance per dab, a quad from gl_VertexID (triangle strip). Sizes are in target px (the
// mask may be smaller than the frame): a dab smaller than a pixel is drawn one pixel wide with
// its opacity scaled by the area it really has, so thin brushes fade instead of flickering.
inline constexpr const char* kDabVertex = R"(#version 300 es
uniform mat3x2 uSceneToClip;
uniform float uScenePxToTarget;  // target px per scene px
uniform vec2 uTargetSize;        // px
uniform vec2 uTipExtent;         // half extents of a textured tip (longer side 1); round: (1, 1)
layout(location = 0) in vec4 aDab;    // x, y (scene px), radius (scene px), opacity
layout(location = 1) in float aAngle; // radians (textured tips turn)
out vec2 vLocal;       // -1..1 across the dab's square
out float vRadiusPx, vOpacity;
void main() {
  vec2 corner = vec2(float(gl_VertexID & 1), float((gl_VertexID >> 1) & 1)) * 2.0 - 1.0;
  float radiusPx = aDab.z * uScenePxToTarget;
  float drawn = max(radiusPx, 1.0);
  vec2 local = corner * uTipExtent;
  float c = cos(aAngle), s = sin(aAngle);
  vec2 turned = vec2(c * local.x - s * local.y, s * local.x + c * local.y);
  // Grown by one target px so the anti-aliased rim is inside the quad.
  vec2 scene = aDab.xy + turned * (drawn + 1.0) / uScenePxToTarget;
  gl_Position = vec4(uSceneToClip * vec3(scene, 1.0), 0.0, 1.0);
  vLocal = corner * (drawn + 1.0) / drawn;
  vRadiusPx = drawn;
  vOpacity = aDab.w * min(1.0, (radiusPx * radiusPx) / (drawn * drawn));
}
)";

// Coverage of one dab: a round tip with an anti-aliased rim one target px wide, softened over
// `softness` of the radius; or a textured tip's coverage. Paint writes it for MAX blending, air
// for over-blending (dst = src + dst * (1 - src)) in the half-float target.
inline constexpr const char* kDabFragment = R"(#version 300 es
precision highp float;
uniform float uSoftness;
uniform int uTextured;
uniform sampler2D uTip;
in vec2 vLocal;
in float vRadiusPx, vOpacity;
out vec4 outCoverage;
void main() {
  float cover;
  if (uTextured == 1) {
    // Scene y points down, and the tip's rows run top to bottom: row 0 at v = 0.
    vec2 uv = vLocal * 0.5 + 0.5;
    cover = all(greaterThanEqual(uv, vec2(0.0))) && all(lessThanEqual(uv, vec2(1.0)))
        ? texture(uTip, uv).r : 0.0;
  } else {
    float d = length(vLocal) * vRadiusPx;
    float ramp = max(vRadiusPx * uSoftness, 1.0);
    cover = clamp((vRadiusPx + 0.5 - d) / ramp, 0.0, 1.0);
    if (uSoftness > 0.0) cover = cover * cover * (3.0 - 2.0 * cover);
  }
  float a = cover * vOpacity;
  outCoverage = vec4(a);
}
)";

// The stroke's colour through its mask or accumulated coverage, over the frame: a quad over
// the stroke's bounds, the coverage read at the same place of the (maybe smaller) target.
inline constexpr const char* kCompositeVertex = R"(#version 300 es
uniform mat3x2 uSceneToClip;
uniform vec4 uBounds;  // scene px: lo.xy, hi.xy
void main() {
  vec2 corner = vec2(float(gl_VertexID & 1), float((gl_VertexID >> 1) & 1));
  vec2 scene = mix(uBounds.xy, uBounds.zw, corner);
  gl_Position = vec4(uSceneToClip * vec3(scene, 1.0), 0.0, 1.0);
}
)";

inline constexpr const char* kCompositeFragment = R"(
uniform sampler2D uCoverage;
uniform vec2 uFrameSize;  // device px
uniform vec3 uColour;     // straight sRGB
out vec4 outColour;
void main() {
  float a = clamp(texture(uCoverage, gl_FragCoord.xy / uFrameSize).r, 0.0, 1.0);
  outColour = vec4(srgbToLinear(uColour) * a, a);
}
)";

// The frame (premultiplied linear, over opaque paper) to the canvas, encoded as sRGB.
inline constexpr const char* kPresentVertex = R"(#version 300 es
void main() {
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
)";

inline constexpr const char* kPresentFragment = R"(
uniform sampler2D uFrame;  // an SRGB8_ALPHA8 fallback target decodes to linear when read
out vec4 outColour;
void main() {
  vec4 c = texelFetch(uFrame, ivec2(gl_FragCoord.xy), 0);
  // Premultiplied linear -> premultiplied sRGB (the canvas composites premultiplied); on the
  // opaque paper a is 1 and this is the plain encoding.
  float a = clamp(c.a, 0.0, 1.0);
  vec3 straight = a > 0.0 ? clamp(c.rgb / a, 0.0, 1.0) : vec3(0.0);
  outColour = vec4(linearToSrgb(straight) * a, a);
}
)";

}  // namespace ink::glsl
