#pragma once
// The edits of a model's approximate 3D objects (docs/approximate-3d.md, "In the studio";
// dissertation 5.3): a new object from a closed stroke, its outline redrawn, its shape, depth
// and name, its or the whole model's transform in one extreme, its deletion, the silhouettes
// copied into an extreme as curves, a new extreme from the current pose, paint laid on the
// objects and a paint stroke deleted. Each is one undo step (a SetApprox step, with the curves'
// steps where curves change), checked by the one rule set (core/approx/approx_checks.hpp).
// `meshes` are the model's object meshes as they stand (buildObjectMeshes), index for index.
#include <optional>
#include <string>
#include <vector>

#include "core/approx/approx_checks.hpp"
#include "core/approx/approx_mesh.hpp"
#include "core/commands/edit_plan.hpp"

namespace ink {

/// Silhouette curves copied into an extreme: their fit tolerance and width (model px), colour.
inline constexpr double kSilhouetteTolerance = 0.75;
inline constexpr float kSilhouetteWidth = 2.0f;

/// `drawn` (a closed stroke, model px of extreme `extremeId`) becomes the source of a new
/// object "Object n", shaped Auto at depth 1, shown where it was drawn in that extreme (its
/// centre, when the extreme turns the model) and at rest in the others; the first object
/// sets the model's pivot to its centre. Refused when the stroke is open or does not build.
/// The plan's id is the object's.
EditPlan planNewApproxObject(const Document& doc, const std::string& modelId, const std::string& extremeId,
                             Stroke drawn);
/// The object's source replaced by `drawn`; its particles re-projected onto the new surface
/// (same x, y at rest, same sheet), its silhouette records kept. `drawnIn`: the extreme the
/// outline was drawn in; refused where that extreme turns, moves or scales the object (the
/// outline is its form at rest), so a redraw never lands somewhere else than it was drawn.
EditPlan planRedrawApproxObject(const Document& doc, const std::string& modelId, const std::string& objectId,
                                Stroke drawn, const std::vector<ApproxMesh>& meshes, const std::string& drawnIn = "");

/// What to change of an object (unset: kept).
struct ApproxObjectChange {
  std::optional<std::string> name;
  std::optional<ApproxShape> shape;
  std::optional<double> depth;
};
/// A new shape or depth re-projects the object's particles onto its new surface.
EditPlan planSetApproxObject(const Document& doc, const std::string& modelId, const std::string& objectId,
                             const ApproxObjectChange& change, const std::vector<ApproxMesh>& meshes);

/// In extreme `extremeId`: object `objectId`'s transform ("" = the whole model's) becomes `t`.
/// An extreme without a pose gets one first, copied from the nearest extreme that has one (in
/// channel space), else at rest.
EditPlan planSetApproxTransform(const Document& doc, const std::string& modelId, const std::string& extremeId,
                                const std::string& objectId, const Transform3& t);

/// The object goes with its pose transforms, its particles (paint strokes left with none go
/// too) and its silhouette records (the curves stay, ordinary curves now). The last object
/// takes the whole spec with it.
EditPlan planDeleteApproxObject(const Document& doc, const std::string& modelId, const std::string& objectId);

/// The posed objects' visible outline runs in extreme `extremeId`, fitted, become curves of the
/// model: the same curve per (object, rank) in every extreme (recorded in `silhouettes`), new
/// ones joining a part named after their object and added hidden to the other extremes; a
/// recorded curve with no run in this view is hidden here. Closed runs are closed curves.
EditPlan planCopySilhouettes(const Document& doc, const std::string& modelId, const std::string& extremeId,
                             const std::vector<ApproxMesh>& meshes);

/// "Silhouette copy and re-edit": a new extreme at `coords` holding extreme `fromExtremeId`'s
/// curves and pose, to turn the objects in and copy the silhouettes again. The plan's id is
/// the new extreme's.
EditPlan planNewExtremeFromPose(const Document& doc, const std::string& modelId, const std::string& fromExtremeId,
                                std::vector<double> coords);

/// Paint (Listing 5.1, top): the dabs of `painted` (a finished pen stroke in extreme
/// `extremeId`, its brush Paint, Air or a tip; Solid paints as Paint) become particles on the
/// objects as that extreme poses them (only the primitive's object when `primitive` is one of
/// its silhouette curves), one paint stroke drawn after `primitive` ("" = on top). The plan's id
/// is the paint stroke's.
EditPlan planPaintOnObjects(const Document& doc, const std::string& modelId, const std::string& extremeId,
                            Stroke painted, const std::string& primitive, const std::vector<ApproxMesh>& meshes);
EditPlan planDeletePaintStroke(const Document& doc, const std::string& modelId, const std::string& paintId);

/// The spec `m` should hold once its curves or extremes changed: poses of extremes it no longer
/// has dropped, primitives naming no curve set to "" (on top), silhouette records of gone curves
/// dropped. None when nothing names what is gone.
std::optional<ApproxSpec> approxWithoutDangling(const DocumentModel& m);
/// After `edit`'s model steps: a SetApprox step appended for each model whose spec names what the
/// edit took away (deleting a curve or an extreme cleans the spec in the same undo step).
void keepApproxReferences(const Document& doc, Edit& edit);

}  // namespace ink
