#pragma once
// Extremes of a model: create (copy of the nearest, or the in-between there), move, delete.
#include "core/commands/edit_plan.hpp"
#include "core/face/expression_cache.hpp"

namespace ink {

/// Distance in channel space: each channel's difference as a share of its range (yaw taking the
/// short way round), combined Euclidean.
double channelDistance(const Model& m, const std::vector<double>& a, const std::vector<double>& b);
/// The extreme nearest to `coords`, if the model has any.
std::optional<std::size_t> nearestExtreme(const Model& m, const std::vector<double>& coords);

/// Checks coords (one per channel, finite, in range), snaps them to the file's grid
/// (core/model/channel_values.hpp) and brings yaw into 0..360; error or "".
std::string normaliseCoords(const Model& m, std::vector<double>& coords);

/// A new extreme `id` at `coords`: a copy of the nearest extreme (same curve ids), or empty if
/// the model has none. Refused when an extreme already sits at `coords`.
StepsPlan planCreateExtreme(const Model& m, std::string id, std::vector<double> coords);
/// A new extreme `id` at `coords` drawn as the in-between there looks (dissertation 3.4: editing
/// an in-between makes it an extreme): ExpressionCache::evaluateExtreme of `cache` (emotion
/// channels mixed as they are shown), which the
/// caller built from `m` as it is now (every curve, same ids and segment structure across the
/// extremes, so in-betweening goes on). Refused like planCreateExtreme, and for a model without
/// extremes (there is nothing to in-between).
StepsPlan planInbetweenExtreme(const Model& m, std::string id, std::vector<double> coords, const ExpressionCache& cache);
/// Refused when another extreme sits at `coords`.
StepsPlan planMoveExtreme(const Model& m, const std::string& extremeId, std::vector<double> coords);
/// Refused for the last extreme.
StepsPlan planDeleteExtreme(const Model& m, const std::string& extremeId);

}  // namespace ink
