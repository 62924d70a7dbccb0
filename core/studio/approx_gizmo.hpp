#pragma once
// The gizmo of the 3D "transform" mode on the canvas (docs/approximate-3d.md, "In the studio"):
// for the selected object (or the whole model) in the extreme edited, a move handle at its
// centre, a ring to turn it in the picture (roll; with Alt held at pen-down, dragging turns it
// in depth: yaw across, pitch up and down) and a corner handle to scale it. A drag is one
// transform, committed at pen-up as one undo step.
#include <glm/mat3x3.hpp>

#include "core/approx/approx_spec.hpp"
#include "core/geom/vec2.hpp"
#include "core/render/overlay.hpp"

namespace ink {

enum class GizmoPart { None, Move, Roll, YawPitch, Scale };

/// Degrees of yaw (pitch) per scene px dragged across (up and down) with Alt on the ring.
inline constexpr double kGizmoDegreesPerPx = 0.5;

struct ApproxGizmo {
  Vec2 centre{0, 0};   // scene px: the object's (or the pivot's) place in the extreme
  double radius = 60;  // scene px: the ring

  /// Which part a pen-down at `p` takes (`alt`: the ring turns in depth); within a few CSS px
  /// (`cssToScene` scene px per CSS px).
  GizmoPart hit(Vec2 p, double cssToScene, bool alt) const;
  /// The handles and ring, lit while `dragging`.
  void draw(Overlay& out, double cssToScene, GizmoPart dragging) const;
};

/// `start` after dragging `part` from `from` to `to` (scene px) about the gizmo's centre.
/// `viewOfTranslate` maps a change of the transform's translate to its move in the picture
/// (the identity for the whole model; the model's linear map for an object), so a move follows
/// the pen.
Transform3 draggedTransform(const Transform3& start, GizmoPart part, Vec2 centre, Vec2 from, Vec2 to,
                            const glm::dmat3& viewOfTranslate);

}  // namespace ink
