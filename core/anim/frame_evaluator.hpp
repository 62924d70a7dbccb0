#pragma once
// Frame evaluation for playback and scrubbing: the per-model in-between caches and the output
// memory are kept from frame to frame.
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/anim/frame_eval.hpp"
#include "core/model/inbetween_cache.hpp"

namespace ink {

class FrameEvaluator {
 public:
  /// Precomputes every model's in-between structure. Call again whenever a model changes.
  void setModels(const std::vector<Model>& models);
  /// The frame (see evaluateFrame); valid until the next call.
  const EvaluatedFrame& evaluate(const Scene& scene, const Timeline& timeline, double frame);

 private:
  struct ModelEntry {
    std::vector<Channel> channels;
    InbetweenCache cache;
  };
  std::vector<std::unique_ptr<ModelEntry>> models_;
  std::unordered_map<std::string, std::size_t> modelIndex_;
  std::vector<Stroke> scratch_;  // one instance's in-between before placement
  EvaluatedFrame frame_;
};

}  // namespace ink
