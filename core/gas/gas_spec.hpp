#pragma once
// A gaseous phenomenon as the project holds it (dissertation chapter 9): how particles are
// emitted into the volume inflated from the two drawn boundaries of its animation path, how
// fast they travel it (the drawn acceleration curve scaled), their random deviations, the
// animator's components they are drawn with, how they are sorted and outlined, and the simple
// physics that may take a particle over at the end of its path. Plain values: the document holds
// them on a model (a phenomenon model), the file format saves them, the frame evaluation reads
// them. The path and the acceleration curve themselves are curves of the phenomenon model's
// extremes (its parts named in `boundaryA`, `boundaryB`, `acceleration`), in-betweened over the
// model's channels (view and age) as any model is (docs/gas.md).
#include <cstdint>
#include <string>
#include <vector>

namespace ink {

/// Particles per second emitted continuously, or a count kept alive (spread evenly over a
/// life; a finished particle's place is taken by a new one when `replaceFinished`).
enum class GasEmission { Rate = 0, Count = 1 };

/// How outlines are drawn (dissertation 9.3.3): each particle whole in depth order, or within
/// one depth bucket all outlines first and then all interiors, so a cloud of overlapping puffs
/// reads as one shape with one common outline.
enum class GasOutlines { Each = 0, Common = 1 };

struct GasPhysics {
  bool enabled = false;     // at the end of its path a particle falls and bounces (9.4)
  double gravity = 980;     // px / s^2, along the drawing's +y (down)
  double groundY = 0;       // the ground line, model px (the drawing's y)
  double bounce = 0.4;      // restitution: share of the vertical speed kept at a bounce
  double friction = 0.8;    // share of the horizontal speed kept at a bounce
  double seconds = 1;       // how long a particle lives after it leaves its path
  bool operator==(const GasPhysics&) const = default;
};

struct GasSpec {
  bool isGas = false;  // the model is a phenomenon: its extremes are its path, not drawn

  // The phenomenon model's parts holding, in every extreme, the two boundary strokes of the
  // animation path and the acceleration curve (the first curve of each part is used).
  std::string boundaryA, boundaryB, acceleration;

  GasEmission emission = GasEmission::Rate;
  double rate = 20;            // particles per second (Rate)
  int count = 50;              // particles alive (Count)
  bool replaceFinished = true; // Count: a finished particle is replaced by a new one
  double startSeconds = 0;     // emission starts, seconds of the timeline
  double stopSeconds = -1;     // emission stops; < 0: never

  double speed = 200;          // px / s along the path where the acceleration curve is at its start height
  double accelerationHeight = 100;  // px: the curve this far above its start doubles the speed
  double depthScale = 1;       // inflation: the volume's depth as a share of the path's half width

  // Deviations (dissertation 9.3.1), each particle drawing uniformly within +- the value.
  double speedDeviation = 0.2;        // share of the speed
  double orientationDeviation = 15;   // degrees, of the component's roll (and yaw and pitch)
  double massDeviation = 0;           // share of mass about 1
  double massInfluence = 0;           // px / s^2 a mass 1 off the mean drifts down (heavier) or up

  double size = 1;             // components are drawn at this scale of their drawing
  bool alignToFlow = false;    // components turn with the direction of travel (drops), else upright

  // The animator's components (9.3.2): model ids, each particle keeps one for its whole life.
  std::vector<std::string> components;     // regular particles
  std::vector<std::string> speedlines;     // particles drawn on top of the regular ones (9.4)
  double speedlineShare = 0;               // share of particles that are speedlines (0..1)
  std::vector<std::string> afterPhysics;   // the component a particle swaps to when physics takes over (foam)

  GasOutlines outlines = GasOutlines::Common;
  double bucketDepth = 20;     // px of depth a bucket spans (the partial sort's user-definable range)
  std::uint64_t seed = 1;      // every random choice: the same project gives the same particles
  GasPhysics physics;

  // Out of line (gas_spec.cpp), as TreeSpec's: every model of the document holds a GasSpec,
  // and its copies inlined wherever models are copied would grow the wasm module.
  GasSpec();
  GasSpec(const GasSpec&);
  GasSpec(GasSpec&&) noexcept;
  GasSpec& operator=(const GasSpec&);
  GasSpec& operator=(GasSpec&&) noexcept;
  ~GasSpec();
  bool operator==(const GasSpec&) const;
};

}  // namespace ink
