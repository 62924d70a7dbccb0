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
layout(location = 1) in vec2 aTurn;   // angle (radians), stretch along it (the pen's tilt)
out vec2 vLocal;       // -1..1 across the dab's square, in the tip's own (unstretched) frame
out float vRadiusPx, vOpacity;
void main() {
  vec2 corner = vec2(float(gl_VertexID & 1), float((gl_VertexID >> 1) & 1)) * 2.0 - 1.0;
  float radiusPx = aDab.z * uScenePxToTarget;
  float drawn = max(radiusPx, 1.0);
  vec2 local = corner * uTipExtent * vec2(max(aTurn.y, 1.0), 1.0);
  float c = cos(aTurn.x), s = sin(aTurn.x);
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

// A paint stroke's round dabs swept: one instance per pair of consecutive dabs, covering what
// the tip covers as it slides from one to the next (radius, opacity, angle and stretch
// interpolated). Max-blended, this is the limit of stamping ever closer dabs: the profile
// across the stroke is the dab's own at every place along it, so a soft stroke has no bands
// and a hard one no scalloped edge, at any spacing or zoom. Sizes are in target px. The
// fragment measures from gl_FragCoord, not from an interpolated position: the rasteriser snaps
// each quad's corners to its subpixel grid (1/256 px), which moved the rim of every sweep
// differently by a few thousandths of a pixel, visible as 2-3 levels on a hard edge.
inline constexpr const char* kSweepVertex = R"(#version 300 es
uniform mat3x2 uSceneToClip;
uniform float uScenePxToTarget;
uniform vec2 uTargetSize;
layout(location = 0) in vec4 aFrom;      // x, y, radius (scene px), opacity
layout(location = 1) in vec2 aFromTurn;  // angle, stretch
layout(location = 2) in vec4 aTo;        // the next dab
layout(location = 3) in vec2 aToTurn;
flat out vec2 vFrom;          // the first dab's centre, window px of the target
flat out vec2 vTo;            // the second dab's centre, from the first
flat out vec2 vRadius, vOpacity, vAxis;  // per end; vAxis: cos, sin of the tip's angle
flat out float vStretch;
const float PI = 3.14159265;
vec2 toWindow(vec2 scene) {
  return ((uSceneToClip * vec3(scene, 1.0)) * 0.5 + 0.5) * uTargetSize;
}
void main() {
  vec2 corner = vec2(float(gl_VertexID & 1), float((gl_VertexID >> 1) & 1));
  float k = uScenePxToTarget;
  vec2 r = vec2(aFrom.z, aTo.z) * k;
  vec2 drawn = max(r, vec2(1.0));
  vRadius = drawn;
  vOpacity = vec2(aFrom.w, aTo.w) * min(vec2(1.0), (r * r) / (drawn * drawn));
  // A tip is the same turned by half a turn: the mean angle of the shorter way round.
  float turn = aToTurn.x - aFromTurn.x;
  turn -= PI * floor(turn / PI + 0.5);
  float angle = aFromTurn.x + 0.5 * turn;
  // The tip's axis on the target: through the view's turn and y flip (window y runs up).
  vAxis = normalize(mat2(uSceneToClip) * vec2(cos(angle), sin(angle)) * uTargetSize);
  vStretch = max(0.5 * (aFromTurn.y + aToTurn.y), 1.0);
  vec2 from = aFrom.xy * k, to = aTo.xy * k;
  vec2 along = to - from;
  float span = length(along);
  vec2 dir = span > 1e-4 ? along / span : vec2(1.0, 0.0);
  vec2 side = vec2(-dir.y, dir.x);
  float reach = max(drawn.x, drawn.y) * max(max(aFromTurn.y, aToTurn.y), 1.0) + 1.0;
  vec2 at = dir * mix(-reach, span + reach, corner.x) + side * mix(-reach, reach, corner.y);
  vFrom = toWindow(aFrom.xy);
  vTo = toWindow(aTo.xy) - vFrom;
  vec2 scene = (from + at) / k;
  gl_Position = vec4(uSceneToClip * vec3(scene, 1.0), 0.0, 1.0);
}
)";

inline constexpr const char* kSweepFragment = R"(#version 300 es
precision highp float;
uniform float uSoftness;
flat in vec2 vFrom;
flat in vec2 vTo;
flat in vec2 vRadius, vOpacity, vAxis;
flat in float vStretch;
out vec4 outCoverage;
void main() {
  // Into the tip's own frame (turned back, the stretch undone): there it is round, and the
  // nearest place of the slide is a projection onto the segment.
  vec2 at = gl_FragCoord.xy - vFrom;
  vec2 p = vec2(dot(at, vAxis), dot(at, vec2(-vAxis.y, vAxis.x)));
  vec2 b = vec2(dot(vTo, vAxis), dot(vTo, vec2(-vAxis.y, vAxis.x)));
  p.x /= vStretch;
  b.x /= vStretch;
  float bb = dot(b, b);
  float t = bb > 1e-8 ? clamp(dot(p, b) / bb, 0.0, 1.0) : 0.0;
  float d = length(p - t * b);
  float radius = mix(vRadius.x, vRadius.y, t);
  // d's change per target px: 1 for a round tip (exactly: a derivative's noise would show on a
  // hard rim), down to 1 / stretch along a stretched one, so the rim stays one target px wide.
  float g = vStretch > 1.0001 ? clamp(length(vec2(dFdx(d), dFdy(d))), 1.0 / vStretch, 1.0) : 1.0;
  float ramp = max(radius * uSoftness, g);
  float cover = clamp((radius + 0.5 * g - d) / ramp, 0.0, 1.0);
  if (uSoftness > 0.0) cover = cover * cover * (3.0 - 2.0 * cover);
  outCoverage = vec4(cover * mix(vOpacity.x, vOpacity.y, t));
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

// A coverage target of the frame's size is read texel for texel: filtered sampling quantises
// the coordinate (per 2x2 pixels on a software rasteriser) and mixed a little of the next row
// in, a few levels of 255 along a hard rim.
inline constexpr const char* kCompositeFragment = R"(
uniform sampler2D uCoverage;
uniform vec2 uFrameSize;  // device px
uniform vec3 uColour;     // straight sRGB
uniform int uSameSize;    // 1: the coverage target is the frame's size
out vec4 outColour;
void main() {
  float c = uSameSize == 1 ? texelFetch(uCoverage, ivec2(gl_FragCoord.xy), 0).r
                           : texture(uCoverage, gl_FragCoord.xy / uFrameSize).r;
  float a = clamp(c, 0.0, 1.0);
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
