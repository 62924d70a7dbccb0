#pragma once
// A 2.5D model (level 1): an object drawn as a few extreme frames placed on channels, from
// which every in-between is computed. What higher levels attach to a model (a skeleton, point
// groups) lives with them and beside it in the document (core/doc/document_model.hpp).
#include <optional>
#include <string>
#include <vector>

#include "core/model/channel.hpp"
#include "core/model/extreme.hpp"
#include "core/model/part.hpp"

namespace ink {

enum class BlendMode {
  Linear,  // straight interpolation between the surrounding extremes
  Smooth,  // Catmull-Rom through neighbouring extremes along an axis (no kinks in the motion)
};

struct Model {
  std::string id;
  std::string name;
  std::vector<Channel> channels;  // channels[0] is yaw, channels[1] pitch, then custom ones
  std::vector<Part> parts;
  std::vector<Extreme> extremes;
  BlendMode blend = BlendMode::Linear;

  std::optional<std::size_t> channelIndex(const std::string& channelId) const;
  std::optional<std::size_t> extremeIndex(const std::string& extremeId) const;
  /// The part a curve belongs to, if any.
  const Part* partOf(const std::string& curveId) const;
  /// Channel values of the model's default pose (every channel at its default).
  std::vector<double> defaultCoords() const;
  bool operator==(const Model&) const = default;
};

/// A new model with the two built-in channels (yaw 0..360, pitch -90..90) and no extremes.
Model makeModel(std::string id, std::string name);

}  // namespace ink
