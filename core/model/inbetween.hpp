#pragma once
// In-betweening: the drawing of a model at any point of its channel space, blended from the
// surrounding extremes.
#include <string>
#include <vector>

#include "core/model/model.hpp"

namespace ink {

/// Which extremes contribute to a query, with their weights (summing to 1).
struct ExtremeWeight {
  std::size_t extreme;  // index into Model::extremes
  double weight;
};

struct Blend {
  std::vector<ExtremeWeight> weights;  // 1 (on an extreme or clamped), 2, 3 (triangle) or up to 2^k (grid of k axes)
  std::size_t nearest = 0;             // extreme whose drawing order is used
};

/// Finds the surrounding extremes of `coords` (one value per channel) and their weights: along
/// one axis the 2 neighbours; on a full grid of two axes the 4 corners (bilinear); on an
/// irregular set the 3 corners of the enclosing Delaunay triangle (barycentric); grids with
/// custom channels dimension by dimension. Outside the covered range, clamps to the nearest
/// covered point; yaw wraps at 360.
Blend surroundingExtremes(const Model& model, const std::vector<double>& coords);

/// The in-between drawing: every curve visible in any contributing extreme, with control points,
/// widths, colours and opacity interpolated (after refining the curves to a common segment
/// structure), curves hidden in some extremes fading, in the nearest extreme's drawing order.
/// Curves fully transparent are left out. Builds an InbetweenCache (inbetween_cache.hpp) each
/// call: keep one per model when evaluating many frames. Rules: docs/inbetweening.md.
std::vector<Stroke> inbetween(const Model& model, const std::vector<double>& coords);

}  // namespace ink
