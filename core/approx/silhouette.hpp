#pragma once
// What an animator sees of the objects (dissertation 5.3.1-5.3.2): only their outlines from the
// current view, never shading. Contour edges (between a face turned to the viewer and one
// turned away) chained into runs, the parts hidden by any object in front removed, each run
// fitted to curves with the project's own fitter so that it looks like a drawing.
#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>

#include "core/approx/surface_ray.hpp"
#include "core/stroke/stroke_path.hpp"

namespace ink {

/// One visible run of an object's outline, in view x, y (model px).
struct SilhouetteRun {
  std::uint32_t object = 0;  // index into the posed objects
  std::uint32_t rank = 0;    // 0: the object's longest run, then by decreasing length
  bool closed = false;       // the whole loop is visible
  std::vector<glm::dvec2> points;
};

/// Every visible run of every object, runs shorter than `minLength` px left out.
std::vector<SilhouetteRun> silhouettes(const std::vector<PosedObject>& objects, double minLength = 4);

/// A run as a curve: the run's points fitted with the project's fitter (core/stroke) at
/// `tolerance` px, of constant width `width`.
StrokePath fitSilhouette(const SilhouetteRun& run, double tolerance, float width);

}  // namespace ink
