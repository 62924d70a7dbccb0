#pragma once
// The offscreen targets of a frame: the frame itself (premultiplied linear colour), a copy of
// its document layer kept while only the live stroke and the overlay change, and one
// coverage target for brush strokes (a paint stroke's mask, an airbrush's accumulation), at a
// fraction of the frame's size set by the render quality.
//
// With EXT_color_buffer_float both are half float (RGBA16F, R16F). Without it the frame falls
// back to SRGB8_ALPHA8 (still blended in linear light: the hardware decodes and encodes) and
// the coverage to R8, where an airbrush's low-flow build-up rounds away.

namespace ink {

struct GlTarget {
  unsigned framebuffer = 0, texture = 0;
  int width = 0, height = 0;
};

class GlTargets {
 public:
  ~GlTargets();
  /// Asks for float render targets (call once the context is current). Returns whether they work.
  bool init(bool floatTargetsAvailable);
  /// (Re)makes the targets when the frame size or the coverage scale changed.
  void ensure(int frameWidth, int frameHeight, float coverageScale);
  const GlTarget& frame() const { return frame_; }
  /// The document layer kept between frames (GlBackend's layer cache), the frame's size and format.
  const GlTarget& document() const { return document_; }
  const GlTarget& coverage() const { return coverage_; }
  bool halfFloat() const { return halfFloat_; }

 private:
  void make(GlTarget& t, int w, int h, bool coverage);
  void release(GlTarget& t);

  GlTarget frame_, document_, coverage_;
  bool halfFloat_ = false;
  float scale_ = 0;
};

}  // namespace ink
