#pragma once
// What the paper shows of a model's approximate 3D objects in the extreme being edited
// (dissertation 5.3.1-5.3.3): the paint as that extreme places it (each paint stroke one stroke,
// drawn right after its primitive) and, on top, the posed objects' silhouettes as guide lines
// (thin, light blue, not part of the document, never selectable; never any shading). The
// object meshes are kept per object and built again only when its outline, shape or depth
// changed, so the commands get them too.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/approx/approx_mesh.hpp"
#include "core/approx/paint_views.hpp"
#include "core/doc/document_model.hpp"

namespace ink {

/// The guide lines: #4a90d9 at alpha 0.6, 1.5 px wide.
inline constexpr Rgba kSilhouetteGuideColour{0x4a / 255.0f, 0x90 / 255.0f, 0xd9 / 255.0f, 0.6f};
inline constexpr float kSilhouetteGuideWidth = 1.5f;
/// Guide strokes' ids start so (no document id does: ids are a letter and a number).
inline constexpr const char* kGuideIdPrefix = "guide:";

class ApproxExtremeView {
 public:
  /// The meshes of `spec`'s objects, index for index (an object that does not build: empty).
  const std::vector<ApproxMesh>& meshes(const ApproxSpec& spec);
  /// Brought up to date for extreme `extremeId` of `m` at document revision `revision`.
  void update(const DocumentModel& m, const std::string& extremeId, std::uint64_t revision, bool showSilhouettes);
  /// Brought up to date for the in-between at `coords` (the sliders between extremes): the paint
  /// blended from the surrounding extremes as the frame blends it; no guides (no extreme poses
  /// the objects there).
  void updateInbetween(const DocumentModel& m, const std::vector<double>& coords, std::uint64_t revision);
  /// One stroke per paint stroke of the spec, in its order (empty path, its paintDabs).
  const std::vector<Stroke>& paint() const { return paint_; }
  const std::vector<Stroke>& guides() const { return guides_; }
  /// Moves whenever paint() or guides() changed.
  std::uint64_t revision() const { return revision_; }
  /// `curves` (the extreme's drawing order) with each paint stroke right after its primitive
  /// (on top of the model when it has none or it is not there), the guides over all.
  void compose(std::span<const Stroke> curves, std::vector<Stroke>& out) const;
  void reset();

 private:
  struct Cached {
    ApproxObject object;
    ApproxMesh mesh;
  };
  std::vector<Cached> cache_;
  std::vector<ApproxMesh> meshes_;
  PaintViews views_;
  std::vector<Stroke> paint_, guides_;
  std::string model_, extreme_;  // extreme_ "": the in-between at coords_
  std::vector<double> coords_;
  std::uint64_t documentRevision_ = 0, revision_ = 0;
  bool shown_ = false, silhouettes_ = true;
};

}  // namespace ink
