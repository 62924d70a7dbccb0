#pragma once
// WebGL2 backend: uploads a RenderFrame's meshes and dabs and issues its draw commands. The
// GL side of the app (with gl_targets, gl_brush_pass, gl_program and gl_shaders); the core
// hands it plain data (core/render/render_data.hpp).
//
// Use from the app: init("#canvas") once; resize(w, h) whenever the canvas's device-pixel size
// changes (it also sets the canvas's drawing-buffer size); draw(frame) once per animation frame.
// The context is WebGL2 with antialias off (ink is anti-aliased by the fragment shader), an opaque
// drawing buffer, and preserveDrawingBuffer on so tests can read pixels back after the frame.
// The frame is composed offscreen in linear light (premultiplied alpha blending into a
// half-float target) and encoded to sRGB on the canvas by a final pass (docs/rendering.md).
#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include "core/render/render_data.hpp"
#include "core/render/present_damage.hpp"

namespace ink {

class GlBrushPass;
class GlTargets;
struct GlTarget;

class GlBackend {
 public:
  GlBackend();
  ~GlBackend();
  GlBackend(const GlBackend&) = delete;
  GlBackend& operator=(const GlBackend&) = delete;

  /// Creates the context on the canvas matching `canvasSelector` (a CSS selector, e.g.
  /// "#ink-canvas"), compiles the shaders and makes the buffers. False if WebGL2 is unavailable
  /// or a shader fails (see lastError()).
  /// `transparent`: a canvas with alpha (premultiplied), for output frames whose background is
  /// transparent; the studio's canvas is opaque.
  bool init(const char* canvasSelector, bool transparent = false);
  /// Sets the drawing-buffer size in device px (CSS size * devicePixelRatio).
  void resize(int devicePxW, int devicePxH);
  /// Uploads what changed since the last draw and draws the frame's commands in order.
  void draw(const RenderFrame& frame);

  /// Why init() failed, if it did.
  const std::string& lastError() const { return error_; }
  /// Draw calls issued by the last draw(): one per mesh run, two per brush stroke, one to
  /// present the frame (for the automation surface's stats()).
  int lastDrawCalls() const { return drawCalls_; }
  /// How the last draw() came by the document layer: "kept" (as it was: only the live stroke
  /// and the overlay drawn over it), "laid-on-top" (the kept one with new strokes drawn over
  /// it) or "drawn" (whole).
  const char* lastLayer() const { return lastLayer_; }
  /// Whether the offscreen targets are half float (else the 8-bit fallback).
  bool halfFloatTargets() const;

 private:
  struct GpuMesh {
    unsigned vao = 0, vbo = 0, ibo = 0;
    std::size_t vertexCapacity = 0, indexCapacity = 0;  // in elements
    std::size_t vertexCount = 0, indexCount = 0;         // uploaded
    std::uint64_t generation = 0;
    bool uploaded = false;
    MeshBounds bounds;  // of the uploaded vertices
  };
  /// What the document layer's pixels depend on besides the commands drawing it.
  struct LayerKey {
    std::uint64_t layer = 0;
    View view;
    std::array<float, 4> paper{};
    int width = 0, height = 0;
    float maskScale = 0;
    bool operator==(const LayerKey&) const = default;
  };
  /// The document layer's pixels, kept (in GlTargets::document) while its key holds.
  struct KeptLayer {
    bool kept = false;
    LayerKey key;
  };
  void upload(const Mesh& mesh, GpuMesh& gpu);
  void useInkProgram(const RenderFrame& frame);
  void drawCommands(const RenderFrame& frame, std::size_t from, std::size_t to);
  void drawList(const RenderFrame& frame, std::span<const DrawCommand> commands);
  DeviceBox liveDamage(const RenderFrame& frame, std::size_t layerEnd);
  void copyLayer(const GlTarget& from, const GlTarget& to, const DeviceBox& box);
  void present(const RenderFrame& frame, const DeviceBox* only);

  std::string selector_;
  bool transparent_ = false;
  std::intptr_t context_ = 0;
  unsigned program_ = 0, presentProgram_ = 0, emptyVao_ = 0;
  int uSceneToClip_ = -1, uDevicePxToScene_ = -1, uPresentFrame_ = -1;
  int width_ = 0, height_ = 0;
  int drawCalls_ = 0;
  const char* lastLayer_ = "drawn";
  std::array<GpuMesh, 3> meshes_{};
  std::unique_ptr<GlTargets> targets_;
  std::unique_ptr<GlBrushPass> brushes_;
  PresentDamage damage_, liveDamage_;
  KeptLayer layer_;
  std::string error_;
};

}  // namespace ink
