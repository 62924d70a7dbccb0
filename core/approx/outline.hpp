#pragma once
// The closed outline an object is built from: its source stroke as a simple polygon (model px),
// checked once so that everything built on it can trust it (finite, bounded, with area, not
// crossing itself), then spaced evenly for meshing.
#include <vector>

#include <glm/vec2.hpp>

#include "core/base/result.hpp"
#include "core/stroke/stroke.hpp"

namespace ink {

/// Outlines beyond this (|coordinate| or extent, model px) are refused: the file's ranges.
inline constexpr double kOutlineLimit = 1e6;

/// The stroke's outline as drawn: its fitted curve traced finely (its samples when it has no
/// curve), without the repeated closing point, counter-clockwise in model axes (positive
/// signed area with y down, see signedArea). Refused, saying what to draw, when the stroke is
/// open, holds a non-number, has fewer than 3 distinct points, encloses no area, is too large
/// or crosses itself.
Result<std::vector<glm::dvec2>> outlineOf(const Stroke& source);

/// Shoelace area, positive for the orientation outlineOf returns.
double signedArea(const std::vector<glm::dvec2>& polygon);
double perimeter(const std::vector<glm::dvec2>& polygon);

/// `count` points evenly spaced by arc length along the closed polygon, starting at its first.
std::vector<glm::dvec2> evenlySpaced(const std::vector<glm::dvec2>& polygon, std::size_t count);

/// True when two non-adjacent edges of the closed polygon cross.
bool crossesItself(const std::vector<glm::dvec2>& polygon);

bool insideOutline(const std::vector<glm::dvec2>& polygon, glm::dvec2 p);
/// Distance from p to the nearest edge of the closed polygon.
double distanceToOutline(const std::vector<glm::dvec2>& polygon, glm::dvec2 p);
/// The point of the closed polygon's edges nearest to p.
glm::dvec2 nearestOnOutline(const std::vector<glm::dvec2>& polygon, glm::dvec2 p);

}  // namespace ink
