#include "wasm/gl_backend.hpp"

#include <GLES3/gl3.h>
#include <emscripten/html5.h>

#include <algorithm>
#include <cstddef>

namespace ink {

namespace {

static_assert(offsetof(InkVertex, side) == offsetof(InkVertex, halfWidth) + sizeof(float), "aEdge reads both");

// Scene px -> clip space: device = (scene * zoom + pan) * dpr, clip = device / size * 2 - 1
// (y flipped). The extrusion is in device px and scaled into scene px here, so anti-aliasing
// ramps and overlay widths stay the same on screen at any zoom. Strokes are anti-aliased per
// fragment (core/render/render_data.hpp, InkVertex): `edge` is the distance in device px from
// the centre line to the outer end of the one-pixel ramp, `across` where the fragment sits.
const char* kVertexShader = R"(#version 300 es
uniform vec4 uSceneToClip;     // xy: scale, zw: offset
uniform float uDevicePxToScene;
layout(location = 0) in vec2 aPosition;
layout(location = 1) in vec2 aExtrude;
layout(location = 2) in vec2 aEdge;    // x: half-width in scene px (< 0: no edge), y: side -1..1
layout(location = 3) in vec4 aColour;  // premultiplied
out vec4 vColour;
out float vEdge, vAcross;
void main() {
  vec2 scene = aPosition + aExtrude * uDevicePxToScene;
  gl_Position = vec4(scene * uSceneToClip.xy + uSceneToClip.zw, 0.0, 1.0);
  vColour = aColour;
  vEdge = aEdge.x < 0.0 ? 1.0 : aEdge.x / uDevicePxToScene + 0.5;
  vAcross = aEdge.y * vEdge;
}
)";

// highp: a wide stroke seen up close has an edge of thousands of device px, and the coverage
// is a small difference of two such numbers.
const char* kFragmentShader = R"(#version 300 es
precision highp float;
in vec4 vColour;
in float vEdge, vAcross;
out vec4 outColour;
void main() { outColour = vColour * clamp(vEdge - abs(vAcross), 0.0, 1.0); }
)";

unsigned compile(GLenum type, const char* source, std::string& error) {
  unsigned shader = glCreateShader(type);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[1024] = {};
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    error = std::string("shader: ") + log;
    glDeleteShader(shader);
    return 0;
  }
  return shader;
}

}  // namespace

GlBackend::~GlBackend() {
  if (!context_) return;
  emscripten_webgl_make_context_current(context_);
  for (GpuMesh& m : meshes_) {
    glDeleteVertexArrays(1, &m.vao);
    glDeleteBuffers(1, &m.vbo);
    glDeleteBuffers(1, &m.ibo);
  }
  glDeleteProgram(program_);
  emscripten_webgl_destroy_context(context_);
}

bool GlBackend::init(const char* canvasSelector) {
  selector_ = canvasSelector ? canvasSelector : "";
  EmscriptenWebGLContextAttributes attrs;
  emscripten_webgl_init_context_attributes(&attrs);
  attrs.majorVersion = 2;
  attrs.minorVersion = 0;
  attrs.alpha = false;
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

  unsigned vs = compile(GL_VERTEX_SHADER, kVertexShader, error_);
  unsigned fs = vs ? compile(GL_FRAGMENT_SHADER, kFragmentShader, error_) : 0;
  if (!vs || !fs) return false;
  program_ = glCreateProgram();
  glAttachShader(program_, vs);
  glAttachShader(program_, fs);
  glLinkProgram(program_);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint linked = 0;
  glGetProgramiv(program_, GL_LINK_STATUS, &linked);
  if (!linked) {
    error_ = "shader program failed to link";
    return false;
  }
  uSceneToClip_ = glGetUniformLocation(program_, "uSceneToClip");
  uDevicePxToScene_ = glGetUniformLocation(program_, "uDevicePxToScene");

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
  glBindVertexArray(0);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);  // strips and fans wind both ways
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);  // premultiplied colours
  return true;
}

void GlBackend::resize(int devicePxW, int devicePxH) {
  width_ = std::max(devicePxW, 1);
  height_ = std::max(devicePxH, 1);
  if (!context_) return;
  emscripten_set_canvas_element_size(selector_.c_str(), width_, height_);
  emscripten_webgl_make_context_current(context_);
  glViewport(0, 0, width_, height_);
}

// Mesh::dirty*From say where the mesh changed since its previous generation: when exactly one
// generation passed and the buffer is big enough, only the tail from there is sent.
void GlBackend::upload(const Mesh& mesh, GpuMesh& gpu) {
  if (gpu.uploaded && gpu.generation == mesh.generation) return;
  bool partial = gpu.uploaded && mesh.generation == gpu.generation + 1;
  std::size_t vFrom = partial ? std::min(mesh.dirtyVertexFrom, gpu.vertexCount) : 0;
  std::size_t iFrom = partial ? std::min(mesh.dirtyIndexFrom, gpu.indexCount) : 0;
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, gpu.vbo);
  const std::size_t nv = mesh.vertices.size(), ni = mesh.indices.size();
  if (nv > gpu.vertexCapacity) {
    // Grow by half again, then send everything: reallocation loses the old contents.
    gpu.vertexCapacity = std::max<std::size_t>(nv + nv / 2, 1024);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(gpu.vertexCapacity * sizeof(InkVertex)), nullptr, GL_DYNAMIC_DRAW);
    vFrom = 0;
  }
  if (nv > vFrom)
    glBufferSubData(GL_ARRAY_BUFFER, GLintptr(vFrom * sizeof(InkVertex)), GLsizeiptr((nv - vFrom) * sizeof(InkVertex)),
                    mesh.vertices.data() + vFrom);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gpu.ibo);
  if (ni > gpu.indexCapacity) {
    gpu.indexCapacity = std::max<std::size_t>(ni + ni / 2, 4096);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(gpu.indexCapacity * sizeof(std::uint32_t)), nullptr, GL_DYNAMIC_DRAW);
    iFrom = 0;
  }
  if (ni > iFrom)
    glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, GLintptr(iFrom * sizeof(std::uint32_t)),
                    GLsizeiptr((ni - iFrom) * sizeof(std::uint32_t)), mesh.indices.data() + iFrom);
  gpu.vertexCount = nv;
  gpu.indexCount = ni;
  gpu.generation = mesh.generation;
  gpu.uploaded = true;
}

void GlBackend::draw(const RenderFrame& frame) {
  drawCalls_ = 0;
  if (!context_) return;
  emscripten_webgl_make_context_current(context_);
  const View& v = frame.view;
  if (width_ <= 0 || height_ <= 0)
    resize(int(v.widthCss * v.devicePixelRatio + 0.5), int(v.heightCss * v.devicePixelRatio + 0.5));

  // The paper is opaque: clear to it, premultiplied (alpha false on the canvas).
  glClearColor(frame.paper[0], frame.paper[1], frame.paper[2], 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);

  upload(frame.document, meshes_[std::size_t(MeshId::Document)]);
  upload(frame.live, meshes_[std::size_t(MeshId::Live)]);
  upload(frame.overlay, meshes_[std::size_t(MeshId::Overlay)]);

  double dpr = v.devicePixelRatio > 0 ? v.devicePixelRatio : 1.0;
  double zoom = v.zoom > 0 ? v.zoom : 1.0;
  double sx = 2.0 * zoom * dpr / width_, sy = -2.0 * zoom * dpr / height_;
  double ox = 2.0 * v.panX * dpr / width_ - 1.0, oy = 1.0 - 2.0 * v.panY * dpr / height_;
  glUseProgram(program_);
  glUniform4f(uSceneToClip_, float(sx), float(sy), float(ox), float(oy));
  glUniform1f(uDevicePxToScene_, float(1.0 / (zoom * dpr)));
  for (const DrawCommand& c : frame.commands) {
    const GpuMesh& m = meshes_[std::size_t(c.mesh)];
    if (std::size_t(c.firstIndex) + c.indexCount > m.indexCount || c.indexCount == 0) continue;
    glBindVertexArray(m.vao);
    glDrawElements(GL_TRIANGLES, GLsizei(c.indexCount), GL_UNSIGNED_INT,
                   reinterpret_cast<void*>(std::size_t(c.firstIndex) * sizeof(std::uint32_t)));
    ++drawCalls_;
  }
  glBindVertexArray(0);
}

}  // namespace ink
