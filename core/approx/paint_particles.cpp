// Dabs to particles (Listing 5.1: "transform screen position to 3D object space, create
// particle") and particles kept on an object whose outline was redrawn.
#include "core/approx/paint_particles.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "core/approx/surface_sheets.hpp"

namespace ink {

namespace {

constexpr double kMaxCoordinate = 1e6, kMaxRadius = 1000;
constexpr double kTwoPi = 6.283185307179586;

bool finite(const PaintDab& d) {
  return std::isfinite(d.x) && std::isfinite(d.y) && std::isfinite(d.radius) && std::isfinite(d.opacity) &&
         std::isfinite(d.angle);
}

// A rim's normal (edge-on to the viewer) turned to face the viewer kRimFacing (away from it
// for the back sheet), in object space.
glm::dvec3 facingRimNormal(const ObjectToView& place, const glm::dvec3& rimNormal, bool back = false) {
  glm::dvec3 view = place.normals * rimNormal;
  glm::dvec2 side(view.x, view.y);
  const double length = glm::length(side);
  side = length > 1e-9 ? side / length : glm::dvec2(0, 0);
  const double across = length > 1e-9 ? std::sqrt(1 - kRimFacing * kRimFacing) : 0;
  const double z = length > 1e-9 ? kRimFacing : 1.0;
  const glm::dvec3 facing(side.x * across, side.y * across, back ? z : -z);
  // normals = inverse transpose of linear, so linear^T brings a view normal back.
  const glm::dvec3 turned = glm::transpose(place.linear) * facing;
  const double l = glm::length(turned);
  return l > 1e-12 && std::isfinite(l) ? turned / l : glm::dvec3(0, 0, -1);
}

SurfaceParticle particleAt(const SurfaceHit& hit, const ObjectToView& place, const PaintDab& dab) {
  const double scale = meanScale(place);
  SurfaceParticle p;
  p.object = hit.object;
  p.position = glm::vec3(hit.position);
  p.normal = glm::vec3(hit.normal);
  p.radius = float(std::clamp(dab.radius / (scale > 1e-9 ? scale : 1.0), 0.0, kMaxRadius));
  p.opacity = std::clamp(dab.opacity, 0.0f, 1.0f);
  p.angle = float(std::remainder(double(dab.angle) - angleOfTurn(place), kTwoPi));
  return p;
}

}  // namespace

double angleOfTurn(const ObjectToView& place) {
  const glm::dmat3& m = place.linear;  // column-major: m[column][row]
  const double c = m[0][0] + m[1][1], s = m[0][1] - m[1][0];
  return std::abs(c) + std::abs(s) > 1e-12 ? std::atan2(s, c) : 0.0;
}

double meanScale(const ObjectToView& place) {
  const double d = std::abs(glm::determinant(place.linear));
  return std::isfinite(d) ? std::cbrt(d) : 0.0;
}

Result<std::vector<SurfaceParticle>> particlesFromDabs(const std::vector<PaintDab>& dabs,
                                                       const std::vector<PosedObject>& objects,
                                                       std::optional<std::uint32_t> only) {
  const bool any = std::any_of(objects.begin(), objects.end(), [](const PosedObject& o) { return o.mesh; });
  if (!any) return refuse("Paint lands on objects: make one first");
  if (only && (*only >= objects.size() || !objects[*only].mesh))
    return refuse("there is no object " + std::to_string(*only) + " to paint on");
  for (const PaintDab& d : dabs) {
    if (!finite(d)) return refuse("a dab of the stroke is not a number");
    if (std::abs(d.x) > kMaxCoordinate || std::abs(d.y) > kMaxCoordinate || d.radius > kMaxRadius)
      return refuse("a dab of the stroke is beyond the paper (|x|, |y| <= 1e6 px, radius <= 1000 px)");
  }
  std::vector<SurfaceParticle> out;
  out.reserve(dabs.size());
  for (const PaintDab& d : dabs) {
    if (!(d.radius > 0) || !(d.opacity > 0)) continue;
    const glm::dvec2 at(d.x, d.y);
    if (const std::optional<SurfaceHit> hit = castRay(objects, at, only)) {
      out.push_back(particleAt(*hit, objects[hit->object].place, d));
      continue;
    }
    std::optional<SurfaceHit> rim = nearestRim(objects, at, only);
    if (!rim || rim->object >= objects.size()) continue;
    rim->normal = facingRimNormal(objects[rim->object].place, rim->normal);
    out.push_back(particleAt(*rim, objects[rim->object].place, d));
  }
  return out;
}

void reprojectParticles(const ApproxMesh& before, const ApproxMesh& after, std::uint32_t object,
                        std::vector<SurfaceParticle>& particles) {
  const SurfaceSheets sheets(after);
  const std::vector<PosedObject> atRest{PosedObject{&after, restToView()}};
  for (SurfaceParticle& p : particles) {
    if (p.object != object) continue;
    // The sheet is read from where the particle lay: in front of the old outline's plane or behind.
    const bool back = double(p.position.z) > before.centre.z;
    const glm::dvec2 at(p.position.x, p.position.y);
    if (const std::optional<SheetHit> hit = sheets.at(at, back)) {
      p.position = glm::vec3(hit->position);
      p.normal = glm::vec3(hit->normal);
      continue;
    }
    if (std::optional<SurfaceHit> rim = nearestRim(atRest, at)) {
      p.position = glm::vec3(rim->position);
      p.normal = glm::vec3(facingRimNormal(atRest[0].place, rim->normal, back));
    }
  }
}

}  // namespace ink
