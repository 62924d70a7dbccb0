#pragma once
// An extreme frame: the model drawn as it looks at one point of channel space.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/stroke/stroke.hpp"

namespace ink {

/// A part's own place in channel space in an extreme drawn for that part alone (level 2 draws
/// one when the animator orients the part's bone): the coords the part is seen at there.
struct PartCoords {
  std::string partId;
  std::vector<double> coords;  // one value per channel, like Extreme::coords
  bool operator==(const PartCoords&) const = default;
};

/// What the expression generator (core/face, dissertation 6.3.2) made an extreme from, so that
/// regenerating can tell its own work from an animator's edit of it.
struct GeneratedExpression {
  std::string channelId;         // the emotion channel whose version it is
  std::uint64_t fingerprint = 0;  // of the channel's parts' curves as generated (core/face)
  bool operator==(const GeneratedExpression&) const = default;
};

struct Extreme {
  std::string id;
  std::vector<double> coords;  // one value per channel of the model, in the model's channel order
  /// Every curve of the model, exactly once (matched across extremes by Stroke::id, never by
  /// position), in this extreme's drawing order (back to front). A curve the animator does not
  /// want in this view has visible == false. The curves of a part need not be contiguous, but
  /// the sorting-order tools keep them so.
  std::vector<Stroke> curves;
  /// Empty: an extreme of the whole model at `coords` (level 1). Else an extreme drawn for the
  /// listed bound parts only, each at its own coords; its other curves are not used by them,
  /// and level-1 in-betweening of the whole model leaves the extreme out.
  std::vector<PartCoords> partCoords;
  /// Set when the expression generator made this extreme; it is an ordinary extreme otherwise.
  std::optional<GeneratedExpression> generated;
  bool operator==(const Extreme&) const = default;
};

}  // namespace ink
