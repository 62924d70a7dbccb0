#include "wasm/gl_brush_pass.hpp"

#include <GLES3/gl3.h>

#include <algorithm>
#include <cmath>

#include "core/render/buffer_capacity.hpp"
#include "core/render/device_transform.hpp"
#include "wasm/gl_program.hpp"
#include "wasm/gl_shaders.hpp"

namespace ink {

static_assert(sizeof(Dab) == 5 * sizeof(float), "dab instances are five floats");

GlBrushPass::~GlBrushPass() {
  for (Tip& t : tips_) glDeleteTextures(1, &t.texture);
  if (vao_) glDeleteVertexArrays(1, &vao_);
  if (instances_) glDeleteBuffers(1, &instances_);
  if (dabProgram_) glDeleteProgram(dabProgram_);
  if (compositeProgram_) glDeleteProgram(compositeProgram_);
}

bool GlBrushPass::init(std::string& error) {
  dabProgram_ = makeProgram(glsl::kDabVertex, glsl::kDabFragment, error);
  compositeProgram_ = dabProgram_ ? makeProgram(glsl::kCompositeVertex, glsl::kCompositeFragment, error) : 0;
  if (!compositeProgram_) return false;
  dab_ = {glGetUniformLocation(dabProgram_, "uSceneToClip"), glGetUniformLocation(dabProgram_, "uScenePxToTarget"),
          glGetUniformLocation(dabProgram_, "uTargetSize"),  glGetUniformLocation(dabProgram_, "uTipExtent"),
          glGetUniformLocation(dabProgram_, "uSoftness"),    glGetUniformLocation(dabProgram_, "uTextured"),
          glGetUniformLocation(dabProgram_, "uTip")};
  composite_ = {glGetUniformLocation(compositeProgram_, "uSceneToClip"),
                glGetUniformLocation(compositeProgram_, "uBounds"),
                glGetUniformLocation(compositeProgram_, "uCoverage"),
                glGetUniformLocation(compositeProgram_, "uFrameSize"),
                glGetUniformLocation(compositeProgram_, "uColour")};
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &instances_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, instances_);
  glEnableVertexAttribArray(0);
  glVertexAttribDivisor(0, 1);
  glEnableVertexAttribArray(1);
  glVertexAttribDivisor(1, 1);
  glBindVertexArray(0);
  return true;
}

void GlBrushPass::upload(const RenderFrame& frame) {
  uploadTips(frame);
  const DabBuffer& d = frame.dabs;
  if (haveDabs_ && generation_ == d.generation) return;
  // Only the tail from dirtyFrom changed when exactly one generation passed.
  std::size_t from = haveDabs_ && d.generation == generation_ + 1 ? std::min(d.dirtyFrom, uploaded_) : 0;
  const std::size_t n = d.dabs.size();
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, instances_);
  if (const BufferCapacity c = bufferCapacityFor(n, capacity_, 1024); c.reallocate) {
    capacity_ = c.capacity;
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(capacity_ * sizeof(Dab)), nullptr, GL_DYNAMIC_DRAW);
    from = 0;
  }
  if (n > from)
    glBufferSubData(GL_ARRAY_BUFFER, GLintptr(from * sizeof(Dab)), GLsizeiptr((n - from) * sizeof(Dab)),
                    d.dabs.data() + from);
  uploaded_ = n;
  generation_ = d.generation;
  haveDabs_ = true;
}

// A tip's texture is made once per tip revision; its filtering follows the quality setting.
void GlBrushPass::uploadTips(const RenderFrame& frame) {
  for (std::size_t i = frame.tips.size(); i < tips_.size(); ++i) glDeleteTextures(1, &tips_[i].texture);
  tips_.resize(frame.tips.size());
  const bool smooth = frame.quality.smoothTips;
  for (std::size_t i = 0; i < frame.tips.size(); ++i) {
    const TipImage& image = frame.tips[i];
    Tip& t = tips_[i];
    if (!t.texture) glGenTextures(1, &t.texture);
    const bool fresh = t.generation != image.generation;
    if (!fresh && t.smooth == smooth) continue;
    glBindTexture(GL_TEXTURE_2D, t.texture);
    if (fresh && image.width > 0 && image.height > 0) {
      glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
      glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, image.width, image.height, 0, GL_RED, GL_UNSIGNED_BYTE,
                   image.coverage.data());
      glGenerateMipmap(GL_TEXTURE_2D);
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, smooth ? GL_LINEAR_MIPMAP_LINEAR : GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, smooth ? GL_LINEAR : GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    t.generation = image.generation;
    t.smooth = smooth;
  }
  glBindTexture(GL_TEXTURE_2D, 0);
}

int GlBrushPass::draw(const RenderFrame& frame, std::size_t index, const GlTargets& targets) {
  const GlTarget &cover = targets.coverage(), &out = targets.frame();
  const ClipTransform clip = clipTransform(frame.view, out.width, out.height);
  const double scale = double(cover.width) / out.width;
  // A dab's anti-aliased rim reaches half a coverage px past its radius, and a dab smaller than
  // a coverage px is drawn one px wide: the bounds grow by 1.5 coverage px.
  BrushDraw b = frame.brushes[index];
  if (b.dabCount == 0 || std::size_t(b.firstDab) + b.dabCount > uploaded_) return 0;
  const float grow = float(1.5 / (scale * clip.devicePxPerScenePx));
  for (int k = 0; k < 2; ++k) {
    b.boundsLo[k] -= grow;
    b.boundsHi[k] += grow;
  }
  const std::optional<ScissorBox> box = scissorOf(b.boundsLo, b.boundsHi, frame.view, cover.width, cover.height, scale);
  // Inside the coverage target's box and the frame's: a stroke off either draws nothing.
  const std::optional<ScissorBox> frameBox = scissorOf(b.boundsLo, b.boundsHi, frame.view, out.width, out.height, 1.0);
  if (!box || !frameBox) return 0;

  // 1. The coverage target, cleared only inside the stroke's box, then every dab at once.
  glBindFramebuffer(GL_FRAMEBUFFER, cover.framebuffer);
  glViewport(0, 0, cover.width, cover.height);
  glEnable(GL_SCISSOR_TEST);
  glScissor(box->x, box->y, box->width, box->height);
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT);
  if (b.kind == BrushKind::Paint) {
    glBlendEquation(GL_MAX);
  } else {
    glBlendEquation(GL_FUNC_ADD);
    glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  }
  glUseProgram(dabProgram_);
  setSceneToClip(dab_.sceneToClip, clip);
  glUniform1f(dab_.scenePxToTarget, float(clip.devicePxPerScenePx * scale));
  glUniform2f(dab_.targetSize, float(cover.width), float(cover.height));
  glUniform1f(dab_.softness, b.softness);
  const bool textured = b.tip >= 0 && std::size_t(b.tip) < tips_.size() && frame.tips[std::size_t(b.tip)].width > 0;
  glUniform1i(dab_.textured, textured ? 1 : 0);
  float extent[2] = {1, 1};
  if (textured) {
    const TipImage& image = frame.tips[std::size_t(b.tip)];
    const float longer = float(std::max(image.width, image.height));
    extent[0] = float(image.width) / longer;
    extent[1] = float(image.height) / longer;
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, tips_[std::size_t(b.tip)].texture);
    glUniform1i(dab_.tip, 0);
  }
  glUniform2f(dab_.tipExtent, extent[0], extent[1]);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, instances_);
  const std::size_t base = std::size_t(b.firstDab) * sizeof(Dab);
  glVertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, sizeof(Dab), reinterpret_cast<void*>(base + offsetof(Dab, x)));
  glVertexAttribPointer(1, 1, GL_FLOAT, GL_FALSE, sizeof(Dab), reinterpret_cast<void*>(base + offsetof(Dab, angle)));
  glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, GLsizei(b.dabCount));
  glBindVertexArray(0);

  // 2. The colour through the coverage, over the frame.
  glBindFramebuffer(GL_FRAMEBUFFER, out.framebuffer);
  glViewport(0, 0, out.width, out.height);
  glScissor(frameBox->x, frameBox->y, frameBox->width, frameBox->height);
  glBlendEquation(GL_FUNC_ADD);
  glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glUseProgram(compositeProgram_);
  setSceneToClip(composite_.sceneToClip, clip);
  glUniform4f(composite_.bounds, b.boundsLo[0], b.boundsLo[1], b.boundsHi[0], b.boundsHi[1]);
  glUniform2f(composite_.frameSize, float(out.width), float(out.height));
  glUniform3f(composite_.colour, b.colour[0], b.colour[1], b.colour[2]);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, cover.texture);
  glUniform1i(composite_.coverage, 0);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  glBindTexture(GL_TEXTURE_2D, 0);
  glDisable(GL_SCISSOR_TEST);
  return 2;
}

}  // namespace ink
