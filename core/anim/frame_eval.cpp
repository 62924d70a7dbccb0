#include "core/anim/frame_eval.hpp"

#include "core/anim/frame_evaluator.hpp"

namespace ink {

EvaluatedFrame evaluateFrame(const std::vector<Model>& models, const Scene& scene,
                             const Timeline& timeline, double frame) {
  FrameEvaluator evaluator;
  evaluator.setModels(models);
  return evaluator.evaluate(scene, timeline, frame);
}

}  // namespace ink
