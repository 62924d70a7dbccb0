#pragma once
// A model's in-betweens with its facial emotion channels (dissertation 6.3.1; docs/faces.md,
// "Blend and mixing"), computed as InbetweenCache computes a model's: built once per edit,
// then only blended.
//
// The base drawing is every curve blended over the model-wide channels (yaw, pitch, custom
// channels without parts) from the extremes where every emotion channel is neutral; it gives the
// drawing order. Each part with emotion channels has its own cache of its curves only, over the
// model-wide channels and its own emotion channels, from the extremes that show it
// (extremeShowsPart), so every blend of the part shares one segment structure; each of its
// emotion channels blends over the extremes where the part's other emotion channels are neutral
// (so a drawn 40 % version takes priority at 40 %, and no incomplete grid of emotions is ever
// needed). Where one of its emotion channels is active (degree > 0), the part's curves replace its
// curves in the base drawing (by curve id, base order kept): with one active channel they are that
// blend at the degree; with several, the neutral N at the same viewpoint plus each channel's
// displacement from it, N + sum_c (E_c - N), for control points, widths, opacities and colours
// (clamped). A model without emotion channels takes the plain InbetweenCache, unchanged.
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/model/inbetween_cache.hpp"

namespace ink {

class ExpressionCache {
 public:
  void build(const Model& model);
  /// The drawing at `coords` (one value per channel of the model; missing or NaN values are the
  /// channel's default), back to front, written into `out` reusing its memory.
  void evaluate(const std::vector<double>& coords, std::vector<Stroke>& out) const;
  /// The same drawing moved by `place`, into out[at ..] (InbetweenCache::evaluateInto's contract).
  std::size_t evaluateInto(const std::vector<double>& coords, const DrawingTransform& place,
                           std::vector<Stroke>& out, std::size_t at) const;
  /// The drawing at `coords` as an extreme there holds it (InbetweenCache::evaluateExtreme's
  /// rules), the parts' curves mixed as evaluate() mixes them.
  void evaluateExtreme(const std::vector<double>& coords, std::vector<Stroke>& out) const;
  /// The base drawing's blend, its extremes named by their index in the model.
  Blend blend(const std::vector<double>& coords) const;
  std::size_t curveCount() const { return base_.curveCount(); }
  /// The base drawing's cache: the whole model's when it has no emotion channels (tree
  /// repository elements are drawn from it).
  const InbetweenCache& base() const { return base_; }
  /// Whether the model has emotion channels (else everything is the plain InbetweenCache's).
  bool mixesEmotions() const { return !parts_.empty(); }

 private:
  // The part's blend along one of its emotion channels (or, for `neutral`, with none): the
  // surroundings of the extremes where the part's other emotion channels are 0.
  struct Axis {
    Surroundings surroundings;          // over `channels`
    std::vector<std::size_t> channels;  // positions in the part's sub-model coords
    std::vector<std::size_t> extremes;  // per surroundings extreme: the part cache's extreme
  };
  struct PartBlend {
    InbetweenCache cache;               // over the part's sub-model
    std::vector<std::size_t> channels;  // per sub-model channel: its index in the model
    std::vector<std::size_t> emotions;  // positions in `channels` of the part's emotion channels
    Axis neutral;
    std::vector<Axis> axes;             // one per emotion channel, as `emotions`
  };
  /// The part's curves along `axis` at the part's coords sub_, into `into`.
  void drawAxis(const PartBlend& part, const Axis& axis, const DrawingTransform& place, bool asExtreme,
                std::vector<Stroke>& into) const;
  void project(const std::vector<double>& coords, const std::vector<std::size_t>& channels,
               std::vector<double>& out) const;
  /// The part's curves at `coords` into mixed_, false when none of its emotion channels is
  /// active (the base drawing's curves stay).
  bool mixPart(const PartBlend& part, const std::vector<double>& coords, const DrawingTransform& place,
               bool asExtreme) const;
  /// Puts mixed_ in place of part `p`'s curves among out[at, at + n); returns the new n.
  std::size_t replacePart(std::uint32_t p, std::vector<Stroke>& out, std::size_t at, std::size_t n) const;
  std::size_t mixInto(const std::vector<double>& coords, const DrawingTransform& place, std::vector<Stroke>& out,
                      std::size_t at, std::size_t n, bool asExtreme) const;

  InbetweenCache base_;
  std::vector<std::size_t> baseChannels_;  // the model-wide channels (only with emotions)
  std::vector<std::size_t> baseExtremes_;  // per base extreme: its index in the model
  std::vector<PartBlend> parts_;
  std::unordered_map<std::string, std::uint32_t> curvePart_;  // curve id -> index in parts_
  // Scratch kept between calls so that a frame allocates nothing once drawn.
  mutable std::vector<double> baseCoords_, sub_, degrees_, axisCoords_;
  mutable std::vector<ExtremeWeight> smooth_;
  mutable std::vector<Stroke> neutral_, version_, mixed_;
  mutable std::vector<std::uint32_t> partOf_;
  mutable std::vector<char> used_;
};

/// Adds `version - neutral` to `mixed`, curve by curve (matched by id; the same control-point
/// counts, as one cache's blends have): points, widths (>= 0), opacities and colours (0..1). A
/// curve only the version shows is added as it is; one the version leaves out loses the
/// neutral's opacity. `asExtreme`: a visibility the version changes is taken from it.
void addEmotionDisplacement(const std::vector<Stroke>& neutral, const std::vector<Stroke>& version,
                            std::vector<Stroke>& mixed, bool asExtreme);

}  // namespace ink
