#pragma once
// Every real number in a project file is a quantity with a range and a decimal grid. The writer
// clamps into the range and rounds to the grid, so it needs only integer formatting (the same on
// wasm, whose libc++ has no floating-point to_chars) and never writes what the reader refuses;
// the reader accepts any number inside the range. docs/file-format.md lists them.
#include <cstdint>
#include <string>
#include <utility>

#include "core/model/channel_values.hpp"

#include <vector>

#include "core/deform/deform_settings.hpp"
#include "core/group/point_group.hpp"
#include "core/model/extreme.hpp"
#include "core/rig/bone.hpp"
#include "core/stroke/brush_style.hpp"
#include "core/gas/gas_spec.hpp"
#include "core/tree/tree_spec.hpp"
#include "core/stroke/stroke.hpp"
#include "core/stroke/stroke_limits.hpp"

namespace ink {
struct Document;
}

namespace ink::io {

struct Quantity {
  double lo, hi;  // accepted range, inclusive
  int decimals;   // grid step 10^-decimals
};

// Measured in scene px, ms or degrees: three decimals. Unitless fractions: four decimals.
inline constexpr Quantity kPosition{-kPositionLimit, kPositionLimit, 3};  // scene px
inline constexpr Quantity kTime{-1e9, 1e9, 3};        // ms since the stroke began
inline constexpr Quantity kWidth{0, kMaxStrokeWidth, 3};  // scene px, full width
inline constexpr Quantity kTilt{-90, 90, 3};          // degrees
inline constexpr Quantity kFraction{0, 1, 4};         // colour channels, opacity, pressure
inline constexpr Quantity kGamma{0.1, 10, 4};         // pressure curve exponent
inline constexpr Quantity kTolerance{0.001, 1000, 3}; // scene px
inline constexpr Quantity kAngle{0, 180, 3};          // degrees
// Format 2: models, scene and timeline.
// Channel values: the model's own grid (core/model/channel_values.hpp), which edits snap to.
inline constexpr Quantity kChannelValue{-kChannelLimit, kChannelLimit, kChannelDecimals};
inline constexpr Quantity kDegrees{-1e6, 1e6, 3};       // instance and camera orientation
inline constexpr Quantity kZoom{0.01, 100, 4};          // camera screen scale
inline constexpr Quantity kFrame{-1e6, 1e6, 3};         // key frame number
inline constexpr Quantity kKeyValue{-1e9, 1e9, 4};      // the animated property's unit
inline constexpr Quantity kTcb{-1, 1, 4};               // tension, continuity, bias
// Format 3: brushes, point groups and the deformation settings.
// The brush ranges are core/stroke/brush_style.hpp's, which the App checks against.
inline constexpr Quantity kSpacing{kSpacingRange.lo, kSpacingRange.hi, 4};  // fraction of the diameter
inline constexpr Quantity kFlowRate{kFlowRateRange.lo, kFlowRateRange.hi, 3};  // airbrush dabs/s held still
inline constexpr Quantity kSoftness{kSoftnessRange.lo, kSoftnessRange.hi, 4};
inline constexpr Quantity kJitter{kJitterRange.lo, kJitterRange.hi, 4};
// Places along a curve (flow dabs, group spans): six decimals keep 0.01 px on a 10,000 px curve.
inline constexpr Quantity kArcPlace{0, 1, 6};
inline constexpr Quantity kReach{0, 1e9, 3};            // deformation reach D, scene px
// Format 4: skeletons. Rest rotations are unit quaternions written at full double precision
// (skeleton_writer.cpp), not on a grid: composing them must give back exactly what was saved.
inline constexpr Quantity kBoneLength{1, 1e5, 3};       // scene px
inline constexpr Quantity kWeight{0, 1, 6};             // a bone's share of a point
inline constexpr Quantity kBonePlace{0, 1, 6};          // a weight knot along the bone, head 0 .. tail 1
inline constexpr Quantity kOverrideRange{-1e6, 1e6, 4}; // frames, or a channel's value
// Format 6: the pen's tilt on brush tips.
inline constexpr Quantity kTiltStretch{kTiltStretchRange.lo, kTiltStretchRange.hi, 4};
inline constexpr Quantity kLean{-1, 1, 4};              // a lean component (unit vector's part in the paper)
// Format 7: joint limits of point groups, degrees relative to the parent (kMaxGroupLimitDegrees).
inline constexpr Quantity kGroupLimit{-kMaxGroupLimitDegrees, kMaxGroupLimitDegrees, 3};
// Format 8: trees (core/doc/tree_in_project.hpp's ranges; wind as its keys, tree_keyable.hpp).
inline constexpr Quantity kTreeWidth{0, 10'000, 3};       // tree px
inline constexpr Quantity kWidthExponent{0.1, 10, 4};
inline constexpr Quantity kFoliageScale{0.01, 100, 4};    // branch lengths
inline constexpr Quantity kOpenValue{-1e9, 1e9, 4};       // the rules' unit (a length, an angle)
inline constexpr Quantity kWindStrength{0, 90, 3};        // degrees
inline constexpr Quantity kWindGusts{0, 10, 4};           // per second
// Format 9: an emotion group's degrees, % of the emotion channel (on the channels' grid).
inline constexpr Quantity kEmotionDegree{0, 100, kChannelDecimals};

/// 10^decimals as a double, for decimals 0..8.
inline double gridScale(int decimals) {
  constexpr double kPow10[] = {1, 10, 100, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8};
  return kPow10[decimals];
}

/// The value clamped into range (NaN becomes 0, or lo if 0 is outside) in grid steps, halves
/// rounded away from zero. Inline: the writer calls it for every number it writes.
inline std::int64_t gridSteps(double v, Quantity q) {
  if (!(v >= q.lo)) v = (v != v && q.lo <= 0 && 0 <= q.hi) ? 0.0 : q.lo;  // below, or NaN
  if (v > q.hi) v = q.hi;
  double x = v * gridScale(q.decimals);  // |x| <= 1e13 < 2^52, so x + 0.5 is exact
  return std::int64_t(x + (x >= 0 ? 0.5 : -0.5));
}

/// The value a saved file gives back: the nearest double (or float) to steps / 10^decimals,
/// computed exactly as the reader converts the written decimal.
double onGrid(double v, Quantity q);
float onGrid(float v, Quantity q);

/// Format 3's values as the file holds them: quantities on their grids, flow places in order,
/// a span's ends in order, the deformation's counts within their ranges.
BrushStyle onGrid(const BrushStyle& b);
std::vector<float> flowOnGrid(const std::vector<float>& flow);
/// Format 6's lean track as the file holds it (components on their grid; an odd count loses its last).
std::vector<float> leanOnGrid(const std::vector<float>& lean);
PointGroup onGrid(const PointGroup& g);
/// A drawing's groups as the file holds them: on the grid, and without the spans on a curve the
/// drawing no longer has (deleted, erased or moved into a model): the reader refuses those, and
/// they select nothing, so the group keeps its other spans.
std::vector<PointGroup> groupsOnFile(const std::vector<PointGroup>& groups, const std::vector<Stroke>& curves);
DeformSettings onGrid(const DeformSettings& d);
/// Format 4's values as the file holds them (skeleton_quantities.cpp): heads, lengths, limits,
/// weights and ranges on their grids (a knot's second weight is 1 - first on the grid, so the
/// pair sums to 1 exactly; knots in order; none without a second bone), a rest rotation that is
/// not a finite unit quaternion normalised (the identity if it cannot be), a range or limit
/// pair the wrong way round swapped; no skeleton at all without bones. Bones keep their order.
Skeleton onGrid(const Skeleton& s, const std::vector<Channel>& channels);
glm::dquat restOnFile(const glm::dquat& q);
JointLimits limitsOnFile(const JointLimits& l);
std::vector<WeightKnot> weightsOnFile(const std::vector<WeightKnot>& knots);
/// An override's [from, to] on the grid, in order unless its channel is the yaw channel.
std::pair<double, double> rangeOnFile(const OrderOverride& o, const std::vector<Channel>& channels);
/// True when a range of this channel may wrap through 360 (from > to): the yaw channel.
bool rangeMayWrap(const std::vector<Channel>& channels, const std::string& channelId);
std::vector<PartCoords> partCoordsOnGrid(const std::vector<PartCoords>& parts);
std::vector<BonePose> bonePosesOnGrid(const std::vector<BonePose>& poses);
/// Format 8's tree as the file holds it (tree_writer.cpp): numbers on their grids, depth and
/// foliage level clamped to their ranges; a model that is no tree holds the default spec.
TreeSpec treeOnFile(const TreeSpec& tree);
/// Format 10's phenomenon as the file holds it (gas_writer.cpp): numbers on their rules' grids
/// (a stop before the start moved to the start); a model that is no phenomenon holds the default.
GasSpec gasOnFile(const GasSpec& gas);

/// The document as save-then-load returns it: every quantity on its grid and the name made
/// valid UTF-8 of at most kMaxNameBytes. loadProject(saveProject(d)).value() == onFileGrid(d).
Document onFileGrid(const Document& doc);

}  // namespace ink::io
