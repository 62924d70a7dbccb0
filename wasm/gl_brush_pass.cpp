#include "wasm/gl_brush_pass.hpp"

#include <GLES3/gl3.h>

#include <algorithm>
#include <cmath>

#include "core/render/buffer_capacity.hpp"
#include "core/render/device_transform.hpp"
#include "wasm/gl_program.hpp"
#include "wasm/gl_shaders.hpp"

namespace ink {

static_assert(sizeof(Dab) == 6 * sizeof(float), "dab instances are six floats");

GlBrushPass::~GlBrushPass() {
  for (Tip& t : tips_) glDeleteTextures(1, &t.texture);
  if (vao_) glDeleteVertexArrays(1, &vao_);
  if (sweepVao_) glDeleteVertexArrays(1, &sweepVao_);
  if (sweepProgram_) glDeleteProgram(sweepProgram_);
  if (instances_) glDeleteBuffers(1, &instances_);
  if (dabProgram_) glDeleteProgram(dabProgram_);
  if (compositeProgram_) glDeleteProgram(compositeProgram_);
}

bool GlBrushPass::init(std::string& error) {
  dabProgram_ = makeProgram(glsl::kDabVertex, glsl::kDabFragment, error);
  sweepProgram_ = dabProgram_ ? makeProgram(glsl::kSweepVertex, glsl::kSweepFragment, error) : 0;
  compositeProgram_ = sweepProgram_ ? makeProgram(glsl::kCompositeVertex, glsl::kCompositeFragment, error) : 0;
  if (!compositeProgram_) return false;
  sweep_ = {glGetUniformLocation(sweepProgram_, "uSceneToClip"), glGetUniformLocation(sweepProgram_, "uScenePxToTarget"),
            glGetUniformLocation(sweepProgram_, "uSoftness"), glGetUniformLocation(sweepProgram_, "uTargetSize")};
  dab_ = {glGetUniformLocation(dabProgram_, "uSceneToClip"), glGetUniformLocation(dabProgram_, "uScenePxToTarget"),
          glGetUniformLocation(dabProgram_, "uTargetSize"),  glGetUniformLocation(dabProgram_, "uTipExtent"),
          glGetUniformLocation(dabProgram_, "uSoftness"),    glGetUniformLocation(dabProgram_, "uTextured"),
          glGetUniformLocation(dabProgram_, "uTip")};
  composite_ = {glGetUniformLocation(compositeProgram_, "uSceneToClip"),
                glGetUniformLocation(compositeProgram_, "uBounds"),
                glGetUniformLocation(compositeProgram_, "uCoverage"),
                glGetUniformLocation(compositeProgram_, "uFrameSize"),
                glGetUniformLocation(compositeProgram_, "uColour"),
                glGetUniformLocation(compositeProgram_, "uSameSize")};
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &instances_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, instances_);
  glEnableVertexAttribArray(0);
  glVertexAttribDivisor(0, 1);
  glEnableVertexAttribArray(1);
  glVertexAttribDivisor(1, 1);
  glGenVertexArrays(1, &sweepVao_);
  glBindVertexArray(sweepVao_);
  for (GLuint a = 0; a < 4; ++a) {
    glEnableVertexAttribArray(a);
    glVertexAttribDivisor(a, 1);
  }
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

namespace {

// Points attributes `at` (x, y, radius, opacity) and `at + 1` (angle, stretch) at the dabs from
// byte `offset` of the instance buffer.
void pointAtDabs(GLuint at, std::size_t offset) {
  glVertexAttribPointer(at, 4, GL_FLOAT, GL_FALSE, sizeof(Dab), reinterpret_cast<void*>(offset + offsetof(Dab, x)));
  glVertexAttribPointer(at + 1, 2, GL_FLOAT, GL_FALSE, sizeof(Dab), reinterpret_cast<void*>(offset + offsetof(Dab, angle)));
}

}  // namespace

// A paint stroke's round tip: each instance joins a dab to the next (a lone dab to itself).
void GlBrushPass::drawSwept(const BrushDraw& b, const ClipTransform& clip, float targetPerScenePx,
                            const GlTarget& cover) {
  glUseProgram(sweepProgram_);
  setSceneToClip(sweep_.sceneToClip, clip);
  glUniform1f(sweep_.scenePxToTarget, targetPerScenePx);
  glUniform1f(sweep_.softness, b.softness);
  glUniform2f(sweep_.targetSize, float(cover.width), float(cover.height));
  glBindVertexArray(sweepVao_);
  glBindBuffer(GL_ARRAY_BUFFER, instances_);
  const std::size_t base = std::size_t(b.firstDab) * sizeof(Dab);
  pointAtDabs(0, base);
  pointAtDabs(2, b.dabCount > 1 ? base + sizeof(Dab) : base);
  glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, GLsizei(std::max<std::uint32_t>(b.dabCount - 1, 1)));
}

// Air strokes and textured tips: one stamp per dab.
void GlBrushPass::drawStamped(const RenderFrame& frame, const BrushDraw& b, const ClipTransform& clip,
                              float targetPerScenePx, const GlTarget& cover, bool textured) {
  glUseProgram(dabProgram_);
  setSceneToClip(dab_.sceneToClip, clip);
  glUniform1f(dab_.scenePxToTarget, targetPerScenePx);
  glUniform2f(dab_.targetSize, float(cover.width), float(cover.height));
  glUniform1f(dab_.softness, b.softness);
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
  pointAtDabs(0, std::size_t(b.firstDab) * sizeof(Dab));
  glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, GLsizei(b.dabCount));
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
  const bool textured = b.tip >= 0 && std::size_t(b.tip) < tips_.size() && frame.tips[std::size_t(b.tip)].width > 0;
  const float targetPerScenePx = float(clip.devicePxPerScenePx * scale);
  if (b.kind == BrushKind::Paint && !textured) drawSwept(b, clip, targetPerScenePx, cover);
  else drawStamped(frame, b, clip, targetPerScenePx, cover, textured);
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
  glUniform1i(composite_.sameSize, cover.width == out.width && cover.height == out.height ? 1 : 0);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, cover.texture);
  glUniform1i(composite_.coverage, 0);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  glBindTexture(GL_TEXTURE_2D, 0);
  glDisable(GL_SCISSOR_TEST);
  return 2;
}

}  // namespace ink
