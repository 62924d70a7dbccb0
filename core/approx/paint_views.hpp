#pragma once
// Paint on approximate 3D objects per frame (dissertation Listing 5.1): each particle's place
// and visibility in every extreme, computed once when the model changes; per frame, their
// in-between in 2D with the model's own blend weights, like control points, so nothing pops.
#include <cstdint>
#include <string>
#include <vector>

#include "core/approx/approx_mesh.hpp"
#include "core/approx/approx_spec.hpp"
#include "core/model/drawing_transform.hpp"
#include "core/model/inbetween.hpp"
#include "core/model/model.hpp"
#include "core/stroke/stroke.hpp"

namespace ink {

/// Visibility fades over this band of the normal's view component (|n.z| of the unit normal
/// in view space): fully visible from kFadeBand facing the viewer, invisible once edge-on or
/// turned away, so a particle turning away fades instead of switching off.
inline constexpr double kFadeBand = 0.25;

class PaintViews {
 public:
  /// For every extreme of `model` (in the model's extreme order) and every particle of every
  /// paint stroke of `spec`: its dab centre projected to the view, its radius there and its
  /// visibility (the surface normal's fade). An extreme without a pose shows the objects at
  /// rest. `meshes`: one per spec.objects, built (a missing or empty one: its particles are
  /// invisible).
  void build(const Model& model, const ApproxSpec& spec, const std::vector<ApproxMesh>& meshes);

  std::size_t strokeCount() const { return strokes_.size(); }
  std::size_t particleCount() const;
  /// Stroke i's paint as one stroke of the frame: id, style and primitive from the spec, its
  /// dabs (Stroke::paintDabs) in-betweened by `blend` (weights naming the model's extremes,
  /// as InbetweenCache::blend gives them) and placed by `place`. Written into `out`, reusing
  /// its memory. Dabs whose opacity is 0 are left out, except, for a brush drawn swept (Paint
  /// with the round tip), one next to a shown dab: the sweep then fades into a hidden run of
  /// particles instead of jumping across it.
  void evaluate(std::size_t i, const Blend& blend, const DrawingTransform& place, Stroke& out) const;
  const std::string& primitive(std::size_t i) const { return strokes_[i].primitive; }

 private:
  struct StrokeViews {
    std::string id, primitive;
    StrokeStyle style;
    std::size_t count = 0;
    // Per extreme e, per particle p at [e * count + p]: view x, y, radius, visibility x opacity.
    std::vector<float> x, y, radius, alpha, angle;
  };
  std::vector<StrokeViews> strokes_;
  std::size_t extremes_ = 0;
};

}  // namespace ink
