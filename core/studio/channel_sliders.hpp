#pragma once
// The channel sliders: where each model's channels stand in the Pose panel (its yaw, pitch and
// custom channels), kept per model while the animator moves between models. A slider is
// clamped to its channel's range and yaw wraps round (0..360), so the values are always a point
// where the model can be looked at.
#include <map>
#include <string>
#include <vector>

#include "core/base/result.hpp"
#include "core/model/model.hpp"

namespace ink {

class ChannelSliders {
 public:
  /// The values of `model`'s sliders, one per channel (its defaults until moved).
  const std::vector<double>& valuesOf(const Model& model);
  /// The same without remembering defaults (for const readers).
  std::vector<double> peek(const Model& model) const;
  /// Moves one slider; refused for an unknown channel or a value that is not a number.
  /// Returns the value it was set to (clamped, or wrapped for yaw).
  Result<double> set(const Model& model, const std::string& channelId, double value);
  /// All sliders of the model onto `coords` (an extreme's place).
  void moveTo(const Model& model, const std::vector<double>& coords);
  /// Forgets every model's sliders (New, Open).
  void clear() { values_.clear(); }
  void forget(const std::string& modelId) { values_.erase(modelId); }

 private:
  std::map<std::string, std::vector<double>> values_;
};

/// `value` as a slider of `channel` holds it: yaw wrapped into 0..360, others clamped.
double onSlider(const Channel& channel, double value);

}  // namespace ink
