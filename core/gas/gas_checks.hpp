#pragma once
// The one rule set for a phenomenon's spec (docs/file-format.md, "Gaseous phenomena"): the
// range of every number, read by the file reader (which reports the JSON path of a bad field)
// and by the commands that edit a spec, so a spec the studio accepts is one the file keeps and
// a file the reader accepts holds nothing the studio would refuse. Ranges are inclusive; where
// a value must be above 0 its lower end is the smallest step the file writes.
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/gas/gas_spec.hpp"

namespace ink {

/// An accepted range of one number of the spec: its field as the file names it (within
/// "physics" when `physics`), the decimals the file keeps, and its name for messages.
struct GasRule {
  std::string_view field;
  bool physics;
  double lo, hi;
  int decimals;
  std::string_view what;
};

inline constexpr GasRule kGasRate{"rate", false, 0, 1000, 4, "the rate (particles per second)"};
inline constexpr GasRule kGasCount{"count", false, 0, 100000, 0, "the count (particles)"};
inline constexpr GasRule kGasStart{"startSeconds", false, -600, 1e6, 4, "the start (seconds)"};
inline constexpr GasRule kGasStop{"stopSeconds", false, -1, 1e6, 4, "the stop (seconds; -1: never)"};
inline constexpr GasRule kGasSpeed{"speed", false, 0, 100000, 3, "the speed (px per second)"};
inline constexpr GasRule kGasAccelerationHeight{"accelerationHeight", false, 0.001, 100000, 3,
                                                "the acceleration height (px)"};
inline constexpr GasRule kGasDepthScale{"depthScale", false, 0, 100, 4, "the depth scale (of the half width)"};
inline constexpr GasRule kGasSpeedDeviation{"speedDeviation", false, 0, 1, 4, "the speed deviation (share)"};
inline constexpr GasRule kGasOrientationDeviation{"orientationDeviation", false, 0, 180, 3,
                                                  "the orientation deviation (degrees)"};
inline constexpr GasRule kGasMassDeviation{"massDeviation", false, 0, 1, 4, "the mass deviation (share)"};
inline constexpr GasRule kGasMassInfluence{"massInfluence", false, 0, 100000, 3, "the influence of mass (px/s²)"};
inline constexpr GasRule kGasSize{"size", false, 0.001, 100, 4, "the size (of the component's drawing)"};
inline constexpr GasRule kGasSpeedlineShare{"speedlineShare", false, 0, 1, 4, "the share of speedlines"};
inline constexpr GasRule kGasBucketDepth{"bucketDepth", false, 0.001, 1e6, 3, "the bucket depth (px)"};
inline constexpr GasRule kGasGravity{"gravity", true, -100000, 100000, 3, "the gravity (px/s²)"};
inline constexpr GasRule kGasGroundY{"groundY", true, -1e6, 1e6, 3, "the ground line (model px)"};
inline constexpr GasRule kGasBounce{"bounce", true, 0, 1, 4, "the bounce (share of speed kept)"};
inline constexpr GasRule kGasFriction{"friction", true, 0, 1, 4, "the friction (share of speed kept)"};
inline constexpr GasRule kGasPhysicsSeconds{"seconds", true, 0, 600, 4, "the physics time (seconds)"};

/// The longest component list (each of components, speedlines, afterPhysics).
inline constexpr std::size_t kMaxGasComponents = 1000;

/// Every numeric rule, with the spec's value it governs.
struct GasNumber {
  const GasRule* rule;
  double value;
};
std::vector<GasNumber> gasNumbers(const GasSpec& spec);

/// A problem with a spec: the field as the file names it (`group` "physics" or empty, an index
/// into a list when there is one: "physics.bounce", "components[2]") and why.
struct GasProblem {
  std::string_view group, field;
  std::optional<std::size_t> index;
  std::string why;
  /// "physics.bounce", "components[2]".
  std::string path() const;
};

/// "" when v lies in the rule's range (and is a whole number for the count), else why not.
std::string outsideGasRule(double v, const GasRule& rule);

/// The first number out of its range, or the stop before the start.
std::optional<GasProblem> checkGasNumbers(const GasSpec& spec);

/// What a model id listed as a component is to the project.
enum class GasComponentStatus { Missing, Ordinary, Phenomenon, Tree, Itself };

/// The part ids ("" allowed: not drawn yet) naming parts of the phenomenon (`partIds`), and
/// each component id (no duplicates within a list) naming an ordinary model (`statusOf`).
std::optional<GasProblem> checkGasReferences(const GasSpec& spec, const std::vector<std::string>& partIds,
                                             const std::function<GasComponentStatus(const std::string&)>& statusOf);

/// The file's names of the enums.
std::string_view toName(GasEmission e);
std::string_view toName(GasOutlines o);

}  // namespace ink
