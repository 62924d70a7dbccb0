#pragma once
// Draws paint and air brush strokes (core/render/render_data.hpp BrushDraw): for each stroke,
// clear the coverage target inside the stroke's bounds, draw all its dabs in one instanced
// call (Paint: MAX blending, so a stroke never covers more than its opacity, a round tip swept
// from dab to dab; Air: dabs build up by over-blending in half float), then lay the colour
// through the coverage onto the frame.
// Two draw calls per stroke, whatever its number of dabs.
#include <cstdint>
#include <string>
#include <vector>

#include "core/render/device_transform.hpp"
#include "core/render/render_data.hpp"
#include "wasm/gl_targets.hpp"

namespace ink {

class GlBrushPass {
 public:
  ~GlBrushPass();
  bool init(std::string& error);
  /// Uploads what changed of the frame's dabs and tips (once per frame, before draw()).
  void upload(const RenderFrame& frame);
  /// Draws brushes[index] onto the frame target (bound on return). Returns the draw calls issued.
  int draw(const RenderFrame& frame, std::size_t index, const GlTargets& targets);

 private:
  struct Tip {
    unsigned texture = 0;
    std::uint64_t generation = 0;
    bool smooth = true;
  };
  void uploadTips(const RenderFrame& frame);
  void drawSwept(const BrushDraw& b, const ClipTransform& clip, float targetPerScenePx, const GlTarget& cover);
  void drawStamped(const RenderFrame& frame, const BrushDraw& b, const ClipTransform& clip, float targetPerScenePx,
                   const GlTarget& cover, bool textured);

  unsigned dabProgram_ = 0, sweepProgram_ = 0, compositeProgram_ = 0;
  unsigned vao_ = 0, sweepVao_ = 0, instances_ = 0;
  std::size_t capacity_ = 0, uploaded_ = 0;  // dabs
  std::uint64_t generation_ = 0;
  bool haveDabs_ = false;
  std::vector<Tip> tips_;
  struct {
    int sceneToClip = -1, scenePxToTarget = -1, targetSize = -1, tipExtent = -1, softness = -1, textured = -1,
        tip = -1;
  } dab_;
  struct {
    int sceneToClip = -1, scenePxToTarget = -1, softness = -1, targetSize = -1;
  } sweep_;
  struct {
    int sceneToClip = -1, bounds = -1, coverage = -1, frameSize = -1, colour = -1, sameSize = -1;
  } composite_;
};

}  // namespace ink
