#pragma once
// Everything about a model that does not depend on the query, computed once: the surrounding
// extremes' structure (grid or triangulation) and every curve refined to a common segment
// structure across the extremes. The caller rebuilds it when the model changes (e.g. on a new
// document revision); evaluate() then only blends.
//
// The refined control points, widths and opacities of every curve in every extreme live in
// three flat arrays, so a blend is a few multiply-add loops over contiguous memory, written
// straight into the output strokes (whose memory is reused) with no allocation per curve.
#include <cstdint>
#include <cstddef>
#include <string>
#include <vector>

#include "core/model/drawing_transform.hpp"
#include "core/model/inbetween_order_memo.hpp"
#include "core/model/surrounding.hpp"

namespace ink {

class InbetweenCache {
 public:
  void build(const Model& model);
  /// The in-between drawing at `coords` (one value per channel; missing or NaN values are the
  /// channel's default), back to front, written into `out` reusing its memory.
  void evaluate(const std::vector<double>& coords, std::vector<Stroke>& out) const;
  /// The same drawing moved by `place` as it is written, into out[at ..] (grown as needed,
  /// never shrunk; the strokes there are overwritten, reusing their memory). Returns how many
  /// strokes were written.
  std::size_t evaluateInto(const std::vector<double>& coords, const DrawingTransform& place,
                           std::vector<Stroke>& out, std::size_t at) const;
  /// The same, but the control points of curve `redrawn` (curveIndex: a curve the caller draws
  /// anew from the others, as a tree's branch body) are not blended: its stroke's points are
  /// left as they were, their count set; everything else about it is as evaluateInto gives it.
  std::size_t evaluateInto(const std::vector<double>& coords, const DrawingTransform& place,
                           std::vector<Stroke>& out, std::size_t at, std::size_t redrawn) const;
  /// The index of the curve with `id`, or curveCount() when there is none.
  std::size_t curveIndex(const std::string& id) const;
  /// The drawing at `coords` as an extreme there holds it (docs/inbetweening.md, "An
  /// in-between made an extreme"): every curve of the model once, in the in-between's drawing
  /// order, shaped and coloured as evaluate() blends it but not faded, visible where the
  /// in-between shows it at least half (its visibility >= 0.5), hidden otherwise; the airbrush
  /// flow of its reference version. A curve no contributing extreme gives a shape keeps the
  /// reference version's style with an empty path.
  void evaluateExtreme(const std::vector<double>& coords, std::vector<Stroke>& out) const;
  /// evaluateInto and evaluateExtreme with the blend given, its weights naming this cache's
  /// extremes (`smooth`: the Smooth mode's shape weights, or null for the linear ones), for a
  /// caller that blends over a subset of the extremes on a structure common to all of them
  /// (core/face: one emotion channel of a part among several).
  std::size_t evaluateInto(const Blend& blend, const std::vector<ExtremeWeight>* smooth, const DrawingTransform& place,
                           std::vector<Stroke>& out, std::size_t at, std::size_t redrawn = SIZE_MAX) const;
  void evaluateExtreme(const Blend& blend, const std::vector<ExtremeWeight>* smooth, std::vector<Stroke>& out) const;
  Blend blend(const std::vector<double>& coords) const { return surroundings_.linear(coords); }
  bool smooth() const { return smooth_; }
  const Surroundings& surroundings() const { return surroundings_; }
  std::size_t curveCount() const { return curves_.size(); }

 private:
  struct Version {
    bool present = false;  // the curve exists in this extreme (always, in a valid model)
    bool visible = false;
    bool closed = false;
    Device device = Device::Pen;
    FitSettings fit;
    StrokeStyle style;
    std::uint32_t first = 0, count = 0;  // its refined control points in points_/widths_/alphas_
    std::vector<float> flow;             // airbrush flow ticks (arc-length fractions, ascending)
    std::vector<float> lean;             // the pen's lean along the curve (Stroke::lean)
    bool shaped() const { return present && count > 0; }
  };
  struct Curve {
    std::string id;
    std::vector<Version> versions;  // one per extreme
    bool allShaped = false;         // every version has a shape: the blend's weights apply as they are
    // Every version has the same colour, fill and brush numbers, the colours within 0..1 and
    // the numbers finite: a weighted mean (weights >= 0) gives them back exactly, so the blend
    // copies them (sameLook in inbetween_cache_build.cpp).
    bool oneLook = false;
    // Every version present and shaped with the same count, side by side from `first`: the
    // blend's sources are first + extreme x count, found once per in-between for all such curves.
    bool uniform = false;
    bool alwaysSeen = false;  // every version present and visible: its visibility is the blend's sum
    std::uint32_t first = 0, count = 0;
  };
  struct Weights;  // the blend's weights restricted to shaped versions (inbetween_cache.cpp)
  /// `asExtreme`: evaluateExtreme's rules (nothing left out, visibility a flag, no fading).
  /// `withPoints` false: the control points are left as they are (evaluateInto's `redrawn`).
  bool fill(const Curve& curve, const Weights& weights, std::size_t nearest, const DrawingTransform& place,
            Stroke& out, bool asExtreme = false, bool withPoints = true) const;
  bool blendFused(const std::vector<Version>& versions, const std::vector<ExtremeWeight>& w, std::size_t count,
                  const DrawingTransform& place, StrokePath& path, bool withPoints) const;
  void buildOrderFacts(const std::vector<std::vector<const StrokePath*>>& paths);
  void blendEach(const std::vector<Version>& versions, const std::vector<ExtremeWeight>& w, std::size_t count,
                 const DrawingTransform& place, StrokePath& path, bool withPoints) const;

  Surroundings surroundings_;
  bool smooth_ = false;
  std::vector<Curve> curves_;
  std::vector<std::vector<std::size_t>> order_;  // per extreme: curve indices, back to front
  std::vector<std::vector<std::uint32_t>> place_;  // per extreme, per curve: its index in order_
  // Curves hidden in some extreme (the only ones whose order can differ from the nearest's) get
  // a row: hiddenRow_[curve], or kNoOverlapRow. overlaps_[extreme][row * curves + other]: both
  // visible there and lying over each other (curve_overlap.hpp). seen_[extreme][curve]: present
  // and visible there.
  std::vector<std::uint32_t> hiddenRow_;
  std::vector<std::vector<char>> overlaps_;
  std::vector<std::vector<char>> seen_;
  mutable InbetweenOrderMemo orders_;  // the orders found, per key (cleared by build)
  // Reused per evaluateInto (a tree asks thousands of times a frame): no allocation once grown.
  struct Scratch {
    Blend blend;
    std::vector<ExtremeWeight> smooth, shapeAll, linearAll, shapeSome, linearSome;
    std::vector<std::size_t> order;
  };
  mutable Scratch scratch_;
  std::vector<Vec2> points_;                     // every version's refined control points
  std::vector<float> widths_, alphas_;           // one per control point, as points_
};

}  // namespace ink
