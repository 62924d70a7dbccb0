#include "wasm/gl_targets.hpp"

#include <GLES3/gl3.h>

#include <algorithm>
#include <cmath>

namespace ink {

GlTargets::~GlTargets() {
  release(frame_);
  release(document_);
  release(coverage_);
}

void GlTargets::release(GlTarget& t) {
  if (t.framebuffer) glDeleteFramebuffers(1, &t.framebuffer);
  if (t.texture) glDeleteTextures(1, &t.texture);
  t = GlTarget{};
}

bool GlTargets::init(bool floatTargetsAvailable) {
  halfFloat_ = floatTargetsAvailable;
  if (!halfFloat_) return false;
  // Check once that a half-float target really is complete here.
  GlTarget probe;
  make(probe, 4, 4, false);
  glBindFramebuffer(GL_FRAMEBUFFER, probe.framebuffer);
  halfFloat_ = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  release(probe);
  return halfFloat_;
}

void GlTargets::make(GlTarget& t, int w, int h, bool coverage) {
  t.width = w;
  t.height = h;
  glGenTextures(1, &t.texture);
  glBindTexture(GL_TEXTURE_2D, t.texture);
  if (coverage) {
    glTexImage2D(GL_TEXTURE_2D, 0, halfFloat_ ? GL_R16F : GL_R8, w, h, 0, GL_RED,
                 halfFloat_ ? GL_HALF_FLOAT : GL_UNSIGNED_BYTE, nullptr);
  } else {
    glTexImage2D(GL_TEXTURE_2D, 0, halfFloat_ ? GL_RGBA16F : GL_SRGB8_ALPHA8, w, h, 0, GL_RGBA,
                 halfFloat_ ? GL_HALF_FLOAT : GL_UNSIGNED_BYTE, nullptr);
  }
  // The coverage is read where the frame is, smoothly when it is smaller than the frame.
  const GLint filter = coverage ? GL_LINEAR : GL_NEAREST;
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glGenFramebuffers(1, &t.framebuffer);
  glBindFramebuffer(GL_FRAMEBUFFER, t.framebuffer);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t.texture, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glBindTexture(GL_TEXTURE_2D, 0);
}

void GlTargets::ensure(int frameWidth, int frameHeight, float coverageScale) {
  frameWidth = std::max(frameWidth, 1);
  frameHeight = std::max(frameHeight, 1);
  if (frame_.width != frameWidth || frame_.height != frameHeight) {
    release(frame_);
    release(document_);
    make(frame_, frameWidth, frameHeight, false);
    make(document_, frameWidth, frameHeight, false);
    scale_ = 0;  // the coverage follows the frame
  }
  if (scale_ != coverageScale) {
    release(coverage_);
    make(coverage_, std::max(1, int(std::lround(frameWidth * coverageScale))),
         std::max(1, int(std::lround(frameHeight * coverageScale))), true);
    scale_ = coverageScale;
  }
}

}  // namespace ink
