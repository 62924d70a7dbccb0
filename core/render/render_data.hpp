#pragma once
// What one frame draws, as plain data: vertex and index arrays plus a short list of draw
// commands. No GL here: the WebGL2 backend in wasm/ uploads and issues it, and tests compare it
// with golden files.
#include <cstdint>
#include <vector>

namespace ink {

/// One vertex of ink: a position in scene px, an extrusion in device px (the shader draws at
/// position + extrude * devicePxToScene, so what must keep its size on screen stays so at any
/// zoom), the stroke's edge for anti-aliasing, and a premultiplied RGBA8 colour packed as
/// 0xAABBGGRR (byte order r,g,b,a in memory).
///
/// Anti-aliasing is computed per fragment: a stroke vertex knows the half-width of the stroke
/// at its cross-section (`halfWidth`, scene px) and where it sits across it (`side`: +-1 on the
/// outer rim, half a device px beyond the true edge; 0 on the centre line). The shader turns
/// that into `edge` = halfWidth * devicePxPerScenePx + 0.5 and `across` = side * edge (device
/// px, both interpolated) and multiplies the colour by the coverage clamp(edge - |across|, 0, 1):
/// a one-device-pixel ramp centred on the true edge. Vertices with `halfWidth` = kNoEdge (fills,
/// overlay) are fully covered and anti-alias, if at all, through their colours.
struct InkVertex {
  float x, y;
  float extrudeX, extrudeY;
  float halfWidth;
  float side;
  std::uint32_t rgba;
};
static_assert(sizeof(InkVertex) == 28);
inline constexpr float kNoEdge = -1.0f;

/// A growable mesh with a change counter, so the backend re-uploads only what changed.
struct Mesh {
  std::vector<InkVertex> vertices;
  std::vector<std::uint32_t> indices;  // triangles
  std::uint64_t generation = 0;        // bumped on every change
  std::size_t dirtyVertexFrom = 0;     // first vertex / index changed since the last upload
  std::size_t dirtyIndexFrom = 0;
  void clear() { vertices.clear(); indices.clear(); }
};

enum class MeshId : std::uint8_t { Document = 0, Live = 1, Overlay = 2 };

struct DrawCommand {
  MeshId mesh;
  std::uint32_t firstIndex;
  std::uint32_t indexCount;
};

/// View of the scene: screen (CSS px of the canvas) = scene * zoom + pan.
struct View {
  double panX = 0, panY = 0;
  double zoom = 1;
  double devicePixelRatio = 1;
  double widthCss = 800, heightCss = 600;  // canvas size in CSS px
  bool operator==(const View&) const = default;
};

struct RenderFrame {
  float paper[4] = {1, 1, 1, 1};  // straight sRGB
  View view;
  Mesh document;  // committed strokes and fills, in drawing order
  Mesh live;      // the stroke being drawn (re-tessellated every frame)
  Mesh overlay;   // selection, lasso, handles, curve structure
  std::vector<DrawCommand> commands;
};

}  // namespace ink
