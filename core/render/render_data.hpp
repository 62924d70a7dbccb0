#pragma once
// What one frame draws, as plain data: vertex and index arrays plus a short list of draw
// commands. No GL here: the WebGL2 backend in wasm/ uploads and issues it, and tests compare it
// with golden files.
#include <cstdint>
#include <string>
#include <vector>

#include "core/brush/dab.hpp"
#include "core/stroke/brush_style.hpp"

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

/// A run of elements of a mesh's vertex or index array: [first, first + count).
struct MeshRange {
  std::size_t first = 0, count = 0;
  std::size_t end() const { return first + count; }
  bool operator==(const MeshRange&) const = default;
};

/// A growable mesh with a change counter, so the backend re-uploads only what changed.
///
/// Not every index need draw: the document mesh keeps room after each stroke's triangles for it
/// to change into, filled with degenerate triangles (all three indices 0, which cover nothing),
/// and vertices no index refers to (core/render/mesh_layout.hpp).
struct Mesh {
  std::vector<InkVertex> vertices;
  std::vector<std::uint32_t> indices;  // triangles
  std::uint64_t generation = 0;        // bumped on every change
  /// Where the arrays differ from the previous generation (ascending, apart): a backend holding
  /// that generation sends only these. Elements past the previous generation's sizes that no
  /// range covers are referred to by no index.
  std::vector<MeshRange> dirtyVertices, dirtyIndices;
  void clear() { vertices.clear(); indices.clear(); }
  /// A new generation that differs everywhere.
  void markAllDirty() {
    ++generation;
    dirtyVertices.assign(1, {0, vertices.size()});
    dirtyIndices.assign(1, {0, indices.size()});
  }
};

enum class MeshId : std::uint8_t { Document = 0, Live = 1, Overlay = 2 };

/// One step of the frame, in drawing order: a run of a mesh's triangles, or (when `brush` >= 0)
/// the paint or air brush stroke RenderFrame::brushes[brush], drawn through its offscreen mask
/// or accumulation target and laid onto the frame before the next step.
struct DrawCommand {
  MeshId mesh;
  std::uint32_t firstIndex;
  std::uint32_t indexCount;
  std::int32_t brush = -1;
  bool isBrush() const { return brush >= 0; }
};

/// The dab instances of every brush stroke of the frame, one array (document strokes in drawing
/// order, then the live stroke), with a change counter like Mesh's.
struct DabBuffer {
  std::vector<Dab> dabs;
  std::uint64_t generation = 0;
  std::size_t dirtyFrom = 0;  // first dab changed since the last upload
};

/// A paint or air brush stroke: dabs[firstDab, firstDab + dabCount) of RenderFrame::dabs, drawn
/// as one instanced call into a mask (Paint: max blending) or an accumulation target (Air:
/// over-blending in half float), then `colour` laid through it.
struct BrushDraw {
  BrushKind kind = BrushKind::Paint;
  std::uint32_t firstDab = 0, dabCount = 0;
  float colour[3] = {0, 0, 0};  // straight sRGB (the dabs carry the opacity)
  float softness = 0;           // 0 hard .. 1 soft to the centre (round tip)
  std::int32_t tip = -1;        // index into RenderFrame::tips, -1 = round tip
  float boundsLo[2] = {0, 0}, boundsHi[2] = {0, 0};  // scene px, every dab's square inside
};

/// A textured tip as the GPU samples it: coverage 0..255 per pixel, rows top to bottom
/// (core/render/brush_tips.hpp says how it is made from the tip's RGBA).
struct TipImage {
  std::string id;
  int width = 0, height = 0;
  std::vector<std::uint8_t> coverage;
  std::uint64_t generation = 0;  // bumped when the tip's pixels change: upload again
};

/// Speed against quality of brush rendering: masks and accumulation targets at a fraction of the
/// frame's resolution, and whether textured tips are sampled smoothly (mipmapped, linear).
struct RenderQuality {
  float maskScale = 1.0f;  // 0.25 .. 1
  bool smoothTips = true;
  bool operator==(const RenderQuality&) const = default;
};

/// View of the scene: screen (CSS px of the canvas) = R(rotation) * scene * zoom + pan
/// (core/render/view_transform.hpp). The rotation turns the paper clockwise on screen, in
/// degrees within [-180, 180); it is the animator's view only, never part of the picture.
struct View {
  double panX = 0, panY = 0;
  double zoom = 1;
  double rotation = 0;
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
  DabBuffer dabs;                  // brush strokes' dab instances
  std::vector<BrushDraw> brushes;  // brush strokes of the frame, referenced by commands
  std::vector<TipImage> tips;      // textured tips the brushes use
  RenderQuality quality;
  std::vector<DrawCommand> commands;
  /// Counts changes of what the leading Document commands draw (the document mesh, its brush
  /// strokes, the tips, the paper, the quality), not of the view: while it holds, a backend may
  /// keep that layer's pixels for an unchanged view and draw only the live stroke and overlay
  /// over them (a pen frame in a big drawing then costs what the pen touched).
  std::uint64_t documentLayer = 0;
  /// When this frame's layer is layer `layerBase` with strokes laid on top of it and nothing
  /// else changed (a pen-up, a paste): the commands drawing just those strokes, so a backend that
  /// kept layer `layerBase` draws only them over it. Empty (and `layerBase` 0) otherwise.
  std::uint64_t layerBase = 0;
  std::vector<DrawCommand> layerAppend;
};

}  // namespace ink
