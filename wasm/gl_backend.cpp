#include "wasm/gl_backend.hpp"

#include <GLES3/gl3.h>
#include <emscripten/html5.h>

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "core/render/buffer_capacity.hpp"
#include "core/render/device_transform.hpp"
#include "wasm/gl_brush_pass.hpp"
#include "wasm/gl_program.hpp"
#include "wasm/gl_shaders.hpp"
#include "wasm/gl_targets.hpp"

namespace ink {

namespace {

static_assert(offsetof(InkVertex, side) == offsetof(InkVertex, halfWidth) + sizeof(float), "aEdge reads both");

float srgbToLinear(float c) {
  c = std::clamp(c, 0.0f, 1.0f);
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

}  // namespace

GlBackend::GlBackend() = default;

GlBackend::~GlBackend() {
  if (!context_) return;
  emscripten_webgl_make_context_current(context_);
  for (GpuMesh& m : meshes_) {
    glDeleteVertexArrays(1, &m.vao);
    glDeleteBuffers(1, &m.vbo);
    glDeleteBuffers(1, &m.ibo);
  }
  glDeleteVertexArrays(1, &emptyVao_);
  glDeleteProgram(program_);
  glDeleteProgram(presentProgram_);
  brushes_.reset();
  targets_.reset();
  emscripten_webgl_destroy_context(context_);
}

bool GlBackend::init(const char* canvasSelector, bool transparent) {
  selector_ = canvasSelector ? canvasSelector : "";
  transparent_ = transparent;
  EmscriptenWebGLContextAttributes attrs;
  emscripten_webgl_init_context_attributes(&attrs);
  attrs.majorVersion = 2;
  attrs.minorVersion = 0;
  attrs.alpha = transparent;
  attrs.antialias = false;  // the fragment shader anti-aliases ink; MSAA would only cost
  attrs.depth = false;
  attrs.stencil = false;
  attrs.premultipliedAlpha = true;
  attrs.preserveDrawingBuffer = true;  // tests read pixels back
  context_ = emscripten_webgl_create_context(selector_.c_str(), &attrs);
  if (context_ <= 0) {
    error_ = "WebGL2 is not available on " + selector_;
    context_ = 0;
    return false;
  }
  emscripten_webgl_make_context_current(context_);
  // Half-float render targets (and blending into them) for the frame, masks and accumulation.
  const bool floats = emscripten_webgl_enable_extension(context_, "EXT_color_buffer_float");
  emscripten_webgl_enable_extension(context_, "EXT_float_blend");

  program_ = makeProgram(glsl::kInkVertex, glsl::kInkFragment, error_);
  presentProgram_ = program_ ? makeProgram(glsl::kPresentVertex, glsl::kPresentFragment, error_) : 0;
  if (!presentProgram_) return false;
  uSceneToClip_ = glGetUniformLocation(program_, "uSceneToClip");
  uDevicePxToScene_ = glGetUniformLocation(program_, "uDevicePxToScene");
  uPresentFrame_ = glGetUniformLocation(presentProgram_, "uFrame");
  brushes_ = std::make_unique<GlBrushPass>();
  if (!brushes_->init(error_)) return false;
  targets_ = std::make_unique<GlTargets>();
  targets_->init(floats);

  for (GpuMesh& m : meshes_) {
    glGenVertexArrays(1, &m.vao);
    glGenBuffers(1, &m.vbo);
    glGenBuffers(1, &m.ibo);
    glBindVertexArray(m.vao);
    glBindBuffer(GL_ARRAY_BUFFER, m.vbo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m.ibo);  // recorded in the VAO
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(InkVertex), reinterpret_cast<void*>(offsetof(InkVertex, x)));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, sizeof(InkVertex),
                          reinterpret_cast<void*>(offsetof(InkVertex, extrudeX)));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, sizeof(InkVertex),
                          reinterpret_cast<void*>(offsetof(InkVertex, halfWidth)));
    glEnableVertexAttribArray(3);
    glVertexAttribPointer(3, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(InkVertex), reinterpret_cast<void*>(offsetof(InkVertex, rgba)));
  }
  glGenVertexArrays(1, &emptyVao_);  // the present pass makes its triangle from gl_VertexID
  glBindVertexArray(0);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);  // strips and fans wind both ways
  return true;
}

bool GlBackend::halfFloatTargets() const { return targets_ && targets_->halfFloat(); }

void GlBackend::resize(int devicePxW, int devicePxH) {
  width_ = std::max(devicePxW, 1);
  height_ = std::max(devicePxH, 1);
  if (!context_) return;
  emscripten_set_canvas_element_size(selector_.c_str(), width_, height_);
}

// Mesh::dirtyVertices / dirtyIndices say where the mesh changed since its previous generation:
// when exactly one generation passed and the buffers are big enough, only those ranges are sent
// (one stroke's data after an edit of one stroke), else everything.
void GlBackend::upload(const Mesh& mesh, GpuMesh& gpu) {
  if (gpu.uploaded && gpu.generation == mesh.generation) return;
  const bool partial = gpu.uploaded && mesh.generation == gpu.generation + 1;
  const std::size_t nv = mesh.vertices.size(), ni = mesh.indices.size();
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, gpu.vbo);
  bool whole = !partial;
  // A buffer allocated anew is sent whole: reallocation loses the old contents.
  if (const BufferCapacity c = bufferCapacityFor(nv, gpu.vertexCapacity, 1024); c.reallocate) {
    gpu.vertexCapacity = c.capacity;
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(gpu.vertexCapacity * sizeof(InkVertex)), nullptr, GL_DYNAMIC_DRAW);
    whole = true;
  }
  auto sendVertices = [&](std::size_t first, std::size_t count) {
    count = first < nv ? std::min(count, nv - first) : 0;
    if (!count) return;
    glBufferSubData(GL_ARRAY_BUFFER, GLintptr(first * sizeof(InkVertex)), GLsizeiptr(count * sizeof(InkVertex)),
                    mesh.vertices.data() + first);
    gpu.bounds.add(mesh.vertices.data() + first, count);
  };
  // A generation that differs everywhere (the live stroke's, every frame) is measured afresh.
  if (mesh.dirtyVertices.size() == 1 && mesh.dirtyVertices[0].first == 0 && mesh.dirtyVertices[0].count >= nv)
    whole = true;
  if (whole) {
    gpu.bounds.reset();
    sendVertices(0, nv);
  } else {
    for (const MeshRange& r : mesh.dirtyVertices) sendVertices(r.first, r.count);
  }
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gpu.ibo);
  whole = !partial;
  if (const BufferCapacity c = bufferCapacityFor(ni, gpu.indexCapacity, 4096); c.reallocate) {
    gpu.indexCapacity = c.capacity;
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(gpu.indexCapacity * sizeof(std::uint32_t)), nullptr, GL_DYNAMIC_DRAW);
    whole = true;
  }
  auto sendIndices = [&](std::size_t first, std::size_t count) {
    count = first < ni ? std::min(count, ni - first) : 0;
    if (!count) return;
    glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, GLintptr(first * sizeof(std::uint32_t)),
                    GLsizeiptr(count * sizeof(std::uint32_t)), mesh.indices.data() + first);
  };
  if (whole) sendIndices(0, ni);
  else
    for (const MeshRange& r : mesh.dirtyIndices) sendIndices(r.first, r.count);
  gpu.vertexCount = nv;
  gpu.indexCount = ni;
  gpu.generation = mesh.generation;
  gpu.uploaded = true;
}

void GlBackend::useInkProgram(const RenderFrame& frame) {
  const ClipTransform clip = clipTransform(frame.view, width_, height_);
  glUseProgram(program_);
  setSceneToClip(uSceneToClip_, clip);
  glUniform1f(uDevicePxToScene_, float(1.0 / clip.devicePxPerScenePx));
  glBlendEquation(GL_FUNC_ADD);
  glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);  // premultiplied colours
}

void GlBackend::draw(const RenderFrame& frame) {
  drawCalls_ = 0;
  lastLayer_ = "drawn";
  if (!context_) return;
  emscripten_webgl_make_context_current(context_);
  const View& v = frame.view;
  if (width_ <= 0 || height_ <= 0)
    resize(int(v.widthCss * v.devicePixelRatio + 0.5), int(v.heightCss * v.devicePixelRatio + 0.5));
  targets_->ensure(width_, height_, frame.quality.maskScale);

  upload(frame.document, meshes_[std::size_t(MeshId::Document)]);
  upload(frame.live, meshes_[std::size_t(MeshId::Live)]);
  upload(frame.overlay, meshes_[std::size_t(MeshId::Overlay)]);
  brushes_->upload(frame);

  // The commands up to the first of the live stroke or the overlay draw the document layer.
  std::size_t layerEnd = 0;
  while (layerEnd < frame.commands.size() && frame.commands[layerEnd].mesh == MeshId::Document) ++layerEnd;
  const LayerKey key{frame.documentLayer, frame.view, {frame.paper[0], frame.paper[1], frame.paper[2], frame.paper[3]},
                     width_, height_, frame.quality.maskScale};
  const DeviceBox liveBox = liveDamage(frame, layerEnd);
  // The frame target still holds the last frame: this layer and the last live ink, which lies
  // inside liveBox. So only liveBox is put back from the kept layer and drawn again.
  const bool reuse = layer_.kept && layer_.key == key;
  LayerKey base = key;
  base.layer = frame.layerBase;
  // Strokes laid on top of the kept layer (a pen-up): drawn over it, the rest kept.
  const bool onTop = !reuse && layer_.kept && frame.layerBase != 0 && layer_.key == base;
  lastLayer_ = reuse ? "kept" : onTop ? "laid-on-top" : "drawn";
  glBindFramebuffer(GL_FRAMEBUFFER, targets_->frame().framebuffer);
  glViewport(0, 0, width_, height_);
  glDisable(GL_SCISSOR_TEST);
  glEnable(GL_BLEND);
  useInkProgram(frame);
  if (reuse) {
    if (!liveBox.empty()) copyLayer(targets_->document(), targets_->frame(), liveBox);
  } else if (onTop) {
    if (!liveBox.empty()) copyLayer(targets_->document(), targets_->frame(), liveBox);
    drawList(frame, frame.layerAppend);
    copyLayer(targets_->frame(), targets_->document(), DeviceBox{0, 0, width_, height_});
    layer_.key = key;
  } else {
    // The frame starts as the paper, in linear light, premultiplied: opaque in the studio,
    // clear (alpha 0) for an output frame on a transparent background.
    const float a = transparent_ ? std::clamp(frame.paper[3], 0.0f, 1.0f) : 1.0f;
    glClearColor(srgbToLinear(frame.paper[0]) * a, srgbToLinear(frame.paper[1]) * a, srgbToLinear(frame.paper[2]) * a, a);
    glClear(GL_COLOR_BUFFER_BIT);
    drawCommands(frame, 0, layerEnd);
    // Kept at once: waiting for a second frame with this layer would draw the whole document
    // twice after each pen-up (a second of software GL each in a 10,000-stroke sheet), while a
    // copy costs a small part of one drawing of it.
    copyLayer(targets_->frame(), targets_->document(), DeviceBox{0, 0, width_, height_});
    layer_.kept = true;
    layer_.key = key;
  }
  drawCommands(frame, layerEnd, frame.commands.size());
  // After strokes laid on top the whole frame is presented: a pen-up frame, once.
  present(frame, reuse ? &liveBox : nullptr);
}

void GlBackend::drawCommands(const RenderFrame& frame, std::size_t from, std::size_t to) {
  drawList(frame, std::span<const DrawCommand>(frame.commands).subspan(from, to - from));
}

void GlBackend::drawList(const RenderFrame& frame, std::span<const DrawCommand> commands) {
  glBindFramebuffer(GL_FRAMEBUFFER, targets_->frame().framebuffer);
  glViewport(0, 0, width_, height_);
  glEnable(GL_BLEND);
  useInkProgram(frame);
  for (const DrawCommand& c : commands) {
    if (c.isBrush()) {
      if (std::size_t(c.brush) >= frame.brushes.size()) continue;
      int calls = brushes_->draw(frame, std::size_t(c.brush), *targets_);
      drawCalls_ += calls;
      if (calls) useInkProgram(frame);
      continue;
    }
    const GpuMesh& m = meshes_[std::size_t(c.mesh)];
    if (std::size_t(c.firstIndex) + c.indexCount > m.indexCount || c.indexCount == 0) continue;
    glBindVertexArray(m.vao);
    glDrawElements(GL_TRIANGLES, GLsizei(c.indexCount), GL_UNSIGNED_INT,
                   reinterpret_cast<void*>(std::size_t(c.firstIndex) * sizeof(std::uint32_t)));
    ++drawCalls_;
  }
}

// What the live stroke and the overlay inked in the last frame and in this one.
DeviceBox GlBackend::liveDamage(const RenderFrame& frame, std::size_t layerEnd) {
  liveDamage_.begin(frame.view, frame.paper, width_, height_);
  for (MeshId id : {MeshId::Live, MeshId::Overlay}) {
    const GpuMesh& m = meshes_[std::size_t(id)];
    if (m.indexCount > 0) liveDamage_.add(m.bounds.lo, m.bounds.hi, m.bounds.extrude);
  }
  const float coveragePx = 1.5f / std::max(frame.quality.maskScale, 0.25f);
  for (std::size_t k = layerEnd; k < frame.commands.size(); ++k) {
    const DrawCommand& c = frame.commands[k];
    if (c.isBrush() && std::size_t(c.brush) < frame.brushes.size())
      liveDamage_.add(frame.brushes[std::size_t(c.brush)].boundsLo, frame.brushes[std::size_t(c.brush)].boundsHi,
                      coveragePx);
  }
  return liveDamage_.finish();
}

void GlBackend::copyLayer(const GlTarget& from, const GlTarget& to, const DeviceBox& box) {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, from.framebuffer);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, to.framebuffer);
  glDisable(GL_SCISSOR_TEST);
  glBlitFramebuffer(box.x0, box.y0, box.x1, box.y1, box.x0, box.y0, box.x1, box.y1, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
}

// The linear frame encoded to sRGB on the canvas, inside the part that can have changed.
// `only`: the frame differs from the last one only there (the document layer was kept).
void GlBackend::present(const RenderFrame& frame, const DeviceBox* only) {
  damage_.begin(frame.view, frame.paper, width_, height_);
  for (std::size_t k = 0; k < meshes_.size(); ++k)
    if (meshes_[k].indexCount > 0) damage_.add(meshes_[k].bounds.lo, meshes_[k].bounds.hi, meshes_[k].bounds.extrude);
  const float coveragePx = 1.5f / std::max(frame.quality.maskScale, 0.25f);
  for (const BrushDraw& b : frame.brushes) damage_.add(b.boundsLo, b.boundsHi, coveragePx);
  const DeviceBox all = damage_.finish();  // always measured: the next frame's damage starts from it
  const DeviceBox box = only ? *only : all;
  if (box.empty()) return;
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, width_, height_);
  glEnable(GL_SCISSOR_TEST);
  glScissor(box.x0, box.y0, box.x1 - box.x0, box.y1 - box.y0);
  glDisable(GL_BLEND);
  glUseProgram(presentProgram_);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, targets_->frame().texture);
  glUniform1i(uPresentFrame_, 0);
  glBindVertexArray(emptyVao_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  ++drawCalls_;
  glBindVertexArray(0);
  glBindTexture(GL_TEXTURE_2D, 0);
  glDisable(GL_SCISSOR_TEST);
}

}  // namespace ink
