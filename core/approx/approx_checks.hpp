#pragma once
// The one rule set for a model's approximate 3D objects (docs/file-format.md, "Approximate 3D
// models"): the range of every number and what every reference must name, read by the file
// reader (which reports the JSON path of a bad field) and by the commands that edit a spec, so
// a spec the studio accepts is one the file keeps and a file the reader accepts holds nothing
// the studio would refuse. Ranges are inclusive.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/approx/approx_spec.hpp"
#include "core/model/model.hpp"

namespace ink {

/// An accepted range of one kind of number, the decimals the file keeps, its name for messages.
struct ApproxRule {
  double lo, hi;
  int decimals;
  std::string_view what;
};

inline constexpr ApproxRule kApproxPivot{-1e6, 1e6, 3, "the pivot (model px)"};
inline constexpr ApproxRule kApproxDepth{0.05, 4, 4, "the depth (share of the profile's)"};
inline constexpr ApproxRule kApproxTranslate{-1e6, 1e6, 3, "a translation (model px)"};
inline constexpr ApproxRule kApproxRotate{-1e6, 1e6, 3, "a rotation (degrees)"};
inline constexpr ApproxRule kApproxScale{0.01, 100, 4, "a scale"};
inline constexpr ApproxRule kApproxPosition{-1e6, 1e6, 3, "a particle's position (object px)"};
inline constexpr ApproxRule kApproxNormal{-1e6, 1e6, 4, "a particle's normal"};
inline constexpr ApproxRule kApproxRadius{0, 1000, 3, "a particle's radius (object px)"};
inline constexpr ApproxRule kApproxOpacity{0, 1, 4, "a particle's opacity"};
inline constexpr ApproxRule kApproxAngle{-1e6, 1e6, 4, "a particle's angle (radians)"};

/// A normal this close to unit length is unit as far as the file is concerned (its four
/// decimals round it so): read and written as it is, so a save of what was read is the same.
inline constexpr double kUnitNormalSlack = 1e-3;

inline constexpr std::size_t kMaxApproxObjects = 64;
inline constexpr std::size_t kMaxApproxParticles = 200'000;  // every paint stroke's, per model
inline constexpr std::size_t kMaxPaintStrokes = 10'000;
inline constexpr std::size_t kMaxSilhouetteCurves = 4'096;
/// The fewest control points of a source outline (one closed piece has 4).
inline constexpr std::size_t kMinSourcePoints = 3;

/// One step of a problem's path below "approx": a field (`key`) or an index into a list.
struct ApproxPathStep {
  std::string_view key;  // empty for an index
  std::size_t index = 0;
};

/// A problem with a spec: where (below the model's "approx") and why.
struct ApproxProblem {
  std::vector<ApproxPathStep> at;
  std::string why;
  /// "objects[2].depth", "paint[0].particles.normal[5]".
  std::string path() const;
};

/// "" when v lies in the rule's range, else why not.
std::string outsideApproxRule(double v, const ApproxRule& rule);

/// The first problem of `spec` as a part of `model` (its extremes and curves), or none: limits,
/// ids, every number, every reference (poses' extremes, primitives, silhouette curves, particle
/// objects), the source outlines closed. An empty spec (no objects) must hold nothing else.
std::optional<ApproxProblem> checkApprox(const ApproxSpec& spec, const Model& model);
/// The numbers of one transform alone (the commands' typed values), at `at`.
std::optional<ApproxProblem> checkTransform(const Transform3& t, std::vector<ApproxPathStep> at = {});

/// The file's names of the shapes: "auto", "ellipsoid", "inflated".
std::string_view toName(ApproxShape shape);
std::optional<ApproxShape> approxShapeNamed(std::string_view name);

}  // namespace ink
