#pragma once
// Painting on approximate 3D objects (dissertation Listing 5.1, top): every dab of a stroke the
// animator painted in one extreme becomes a particle on an object's surface, in the object's
// own space at rest, so that every other extreme can place it (core/approx/paint_views.hpp).
#include <cstdint>
#include <optional>
#include <vector>

#include "core/approx/approx_mesh.hpp"
#include "core/approx/approx_spec.hpp"
#include "core/approx/surface_ray.hpp"
#include "core/base/result.hpp"
#include "core/stroke/paint_dab.hpp"

namespace ink {

/// A particle tied to an object's rim (a dab that missed every object: the furry edge) faces
/// the viewer this much where it was painted (its view normal's z is -kRimFacing): fully shown
/// there, fading as its rim turns away (paint_views.hpp, kFadeBand).
inline constexpr double kRimFacing = 0.5;

/// The particles of `dabs` (model px of the extreme painted in, as appendDabs placed them on
/// the fitted stroke) on `objects` as that extreme poses them: for each dab the nearest surface
/// under it (castRay; `only`: that object alone, when the primitive painted on is one of its
/// silhouettes), else the nearest rim (nearestRim). Position and normal in object space, the
/// radius divided by the object's scale there, the opacity as it is, the angle relative to the
/// object's turn in the picture (angleOfTurn). Dabs of no size or no opacity give no particle.
/// Refused when there is no object to paint on, when `only` names none, or when a dab is not a
/// number or absurdly large (the file's ranges: |x|, |y| <= 1e6, radius <= 1000).
Result<std::vector<SurfaceParticle>> particlesFromDabs(const std::vector<PaintDab>& dabs,
                                                       const std::vector<PosedObject>& objects,
                                                       std::optional<std::uint32_t> only = std::nullopt);

/// After an object's outline was redrawn (`before` its mesh, `after` the new one), each of
/// `particles` whose `object` is `object` lands on the new surface at the same x, y at rest, on
/// the same sheet (front for z <= 0, back for z > 0), with the new surface's normal; one that
/// falls outside the new outline is tied to its nearest rim (a furry edge). The others are left
/// as they are.
void reprojectParticles(const ApproxMesh& before, const ApproxMesh& after, std::uint32_t object,
                        std::vector<SurfaceParticle>& particles);

/// The turn of an object in the picture under `place` (radians): the rotation nearest to the
/// projected x, y part of its linear map (the turn of its projected x axis when it only rolls,
/// still defined when that axis points at the viewer). A particle's angle is kept relative to it.
double angleOfTurn(const ObjectToView& place);
/// The mean scale of the map (cbrt |det|): a particle's radius scales with it.
double meanScale(const ObjectToView& place);

}  // namespace ink
