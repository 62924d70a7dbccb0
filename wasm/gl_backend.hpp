#pragma once
// WebGL2 backend: uploads a RenderFrame's meshes and issues its draw commands. The only file
// that talks GL; the core hands it plain data (core/render/render_data.hpp).
//
// Use from the app: init("#canvas") once; resize(w, h) whenever the canvas's device-pixel size
// changes (it also sets the canvas's drawing-buffer size); draw(frame) once per animation frame.
// The context is WebGL2 with antialias off (ink is anti-aliased by the fragment shader), an opaque
// drawing buffer cleared to the paper colour, premultiplied alpha blending, and
// preserveDrawingBuffer on so tests can read pixels back after the frame.
#include <array>
#include <cstdint>
#include <string>

#include "core/render/render_data.hpp"

namespace ink {

class GlBackend {
 public:
  GlBackend() = default;
  ~GlBackend();
  GlBackend(const GlBackend&) = delete;
  GlBackend& operator=(const GlBackend&) = delete;

  /// Creates the context on the canvas matching `canvasSelector` (a CSS selector, e.g.
  /// "#ink-canvas"), compiles the shaders and makes the buffers. False if WebGL2 is unavailable
  /// or a shader fails (see lastError()).
  bool init(const char* canvasSelector);
  /// Sets the drawing-buffer size in device px (CSS size * devicePixelRatio).
  void resize(int devicePxW, int devicePxH);
  /// Uploads what changed since the last draw and draws the frame's commands in order.
  void draw(const RenderFrame& frame);

  /// Why init() failed, if it did.
  const std::string& lastError() const { return error_; }
  /// Draw calls issued by the last draw() (for the automation surface's stats()).
  int lastDrawCalls() const { return drawCalls_; }

 private:
  struct GpuMesh {
    unsigned vao = 0, vbo = 0, ibo = 0;
    std::size_t vertexCapacity = 0, indexCapacity = 0;  // in elements
    std::size_t vertexCount = 0, indexCount = 0;         // uploaded
    std::uint64_t generation = 0;
    bool uploaded = false;
  };
  void upload(const Mesh& mesh, GpuMesh& gpu);

  std::string selector_;
  std::intptr_t context_ = 0;
  unsigned program_ = 0;
  int uSceneToClip_ = -1, uDevicePxToScene_ = -1;
  int width_ = 0, height_ = 0;
  int drawCalls_ = 0;
  std::array<GpuMesh, 3> meshes_{};
  std::string error_;
};

}  // namespace ink
