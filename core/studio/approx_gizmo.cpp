#include "core/studio/approx_gizmo.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace ink {

namespace {
constexpr double kGrabCss = 9;  // how near a handle or the ring a pen-down takes it
constexpr Rgba kGizmoColour{0.29f, 0.56f, 0.85f, 1};
constexpr Rgba kDragColour{0.95f, 0.55f, 0.1f, 1};

Vec2 corner(const ApproxGizmo& g) { return g.centre + Vec2{g.radius, g.radius} * (1 / std::sqrt(2.0)); }
}  // namespace

GizmoPart ApproxGizmo::hit(Vec2 p, double cssToScene, bool alt) const {
  const double grab = kGrabCss * cssToScene;
  if (glm::length(p - centre) <= grab) return GizmoPart::Move;
  if (glm::length(p - corner(*this)) <= grab) return GizmoPart::Scale;
  if (std::abs(glm::length(p - centre) - radius) <= grab) return alt ? GizmoPart::YawPitch : GizmoPart::Roll;
  return GizmoPart::None;
}

void ApproxGizmo::draw(Overlay& out, double, GizmoPart dragging) const {
  auto colour = [&](GizmoPart part) { return dragging == part ? kDragColour : kGizmoColour; };
  OverlayLine ring;
  for (int i = 0; i < 64; ++i) {
    const double a = 2 * M_PI * i / 64;
    ring.points.push_back(centre + Vec2{std::cos(a), std::sin(a)} * radius);
  }
  ring.closed = true;
  ring.widthPx = 1.5f;
  ring.color = dragging == GizmoPart::YawPitch ? kDragColour : colour(GizmoPart::Roll);
  out.lines.push_back(std::move(ring));
  OverlayLine arm;
  arm.points = {centre, corner(*this)};
  arm.widthPx = 1;
  arm.dashed = true;
  arm.color = kGizmoColour;
  out.lines.push_back(std::move(arm));
  out.handles.push_back({centre, 11, HandleShape::Square, colour(GizmoPart::Move)});
  out.handles.push_back({corner(*this), 10, HandleShape::Diamond, colour(GizmoPart::Scale)});
}

Transform3 draggedTransform(const Transform3& start, GizmoPart part, Vec2 centre, Vec2 from, Vec2 to,
                            const glm::dmat3& viewOfTranslate) {
  Transform3 t = start;
  switch (part) {
    case GizmoPart::Move: {
      const glm::dvec3 d{to.x - from.x, to.y - from.y, 0};
      const double det = glm::determinant(viewOfTranslate);
      t.translate += std::abs(det) > 1e-12 ? glm::inverse(viewOfTranslate) * d : d;
      break;
    }
    case GizmoPart::Roll: {
      const Vec2 a = from - centre, b = to - centre;
      if (glm::length(a) < 1e-9 || glm::length(b) < 1e-9) break;
      // y down: the angle from a to b as the picture shows it turning (clockwise positive).
      t.rotate.z += std::atan2(a.x * b.y - a.y * b.x, a.x * b.x + a.y * b.y) * 180 / M_PI;
      break;
    }
    case GizmoPart::YawPitch:
      t.rotate.x += (to.x - from.x) * kGizmoDegreesPerPx;
      t.rotate.y -= (to.y - from.y) * kGizmoDegreesPerPx;
      break;
    case GizmoPart::Scale: {
      const double a = glm::length(from - centre), b = glm::length(to - centre);
      if (a < 1e-9) break;
      const double f = std::clamp(b / a, 0.05, 20.0);
      t.scale = glm::clamp(t.scale * f, glm::dvec3(0.01), glm::dvec3(100));
      break;
    }
    case GizmoPart::None: break;
  }
  return t;
}

}  // namespace ink
