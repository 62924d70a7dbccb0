#pragma once
// One frame of the gaseous phenomena drawn together (dissertation Listing 9.2 bottom, 9.3.3;
// docs/gas.md, "Drawing a frame"): every particle of a block of phenomenon instances sorted by
// depth into buckets, back to front; each drawn as its component's in-between at its view
// (the instance's view angles plus its own deviations) and age, placed by translation, scale
// and rotation about Z at its picture point. With common outlines, within one bucket first
// every particle's outline and then every interior, so outlines vanish where puffs overlap.
// Speedline particles come last, on top. In-betweens are memoised by a quantised (component,
// yaw, pitch, age) key, so 10,000 particles cost a few hundred in-betweens at most.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/anim/projection.hpp"
#include "core/gas/depth_buckets.hpp"
#include "core/gas/gas_particles.hpp"
#include "core/gas/gas_spec.hpp"
#include "core/gas/inbetween_memo.hpp"
#include "core/gas/stroke_slot.hpp"
#include "core/model/inbetween_cache.hpp"
#include "core/model/model.hpp"

namespace ink {

/// A component model (9.3.2) as particles are drawn with it: its in-between cache (the
/// caller's, e.g. the frame evaluation's per-model caches) and where its view and age channels are.
struct GasComponent {
  const InbetweenCache* cache = nullptr;
  std::vector<double> rest;  // every channel at its default
  /// Channel indices, -1 when the model has none or its extremes all lie at one value of it
  /// (the in-between is then the same all along it).
  int yaw = -1, pitch = -1, age = -1;
  double pitchMin = -90, pitchMax = 90;
  double ageMin = 0, ageMax = 100;
};

/// `model`'s component drawn from `cache` (built from that model). Its age channel is the
/// custom channel with id "age".
GasComponent gasComponent(const Model& model, const InbetweenCache& cache);

/// The project's components, by index.
using GasRepository = std::vector<GasComponent>;

/// One phenomenon instance's share of a block: its particles at this frame and how the
/// instance is placed.
struct GasInstanceToDraw {
  const GasSpec* spec = nullptr;
  std::span<const GasParticle> particles;
  /// Per entry of the spec's lists (components, speedlines, afterPhysics), the repository
  /// index of the model it names, or -1 when it names none (its particles draw nothing).
  std::span<const std::int32_t> components, speedlines, afterPhysics;
  Placement placement;        // the instance's: picture origin, perspective scale, roll, depth
  double yaw = 0, pitch = 0;  // the instance's view angles (its yaw and pitch coords)
};

/// What the last drawInto did, for tests, the bench and the panels.
struct GasDrawCounts {
  std::size_t regular = 0, speedlines = 0;  // particles drawn
  std::size_t skipped = 0;     // particles without a component to draw, or not finite
  std::size_t inbetweens = 0;  // component in-betweens computed (memo misses)
};

class GasDrawing {
 public:
  /// Quantisation of the memo's key: in-betweens are evaluated at these steps.
  static constexpr double kYawStep = 2, kPitchStep = 2;  // degrees
  static constexpr double kAgeStep = 1;                  // of the age channel's 0..100
  /// The memo is emptied at the start of a frame once it holds more in-betweens than this.
  static constexpr std::size_t kMemoLimit = 8192;

  /// Draws `block` into out[at ..] (grown as needed, never shrunk; the strokes there are
  /// overwritten, their memory reused); returns how many strokes.
  std::size_t drawInto(std::span<const GasInstanceToDraw> block, const GasRepository& repository,
                       std::vector<Stroke>& out, std::size_t at);
  /// Forgets every memoised in-between: call whenever the repository's caches are rebuilt.
  void forgetInbetweens();
  const GasDrawCounts& counts() const { return counts_; }
  std::size_t memoised() const { return drawings_.size(); }

 private:
  // A memoised in-between, unplaced (component px), with what placing each stroke needs.
  struct Memoised {
    std::vector<Stroke> strokes;
    std::vector<StrokeLook> looks;
    std::uint32_t splitting = 0;  // strokes with an outline and an interior to draw apart
  };
  // One particle ready to draw: its in-between (index into drawings_) and its placement.
  struct Placed {
    std::uint32_t drawing = 0;
    bool common = false;  // its phenomenon draws common outlines
    DrawingTransform place;
  };
  bool prepare(const GasInstanceToDraw& instance, const DrawingTransform& whole, const GasParticle& p,
               const GasRepository& repository, Placed& out, double& depth);
  std::uint32_t inbetween(std::int32_t component, double yaw, double pitch, double age,
                          const GasRepository& repository);
  std::size_t emitSorted(const std::vector<Placed>& placed, const std::vector<double>& depth, double range,
                         bool outlines, std::vector<Stroke>& out, std::size_t at);

  InbetweenMemo memo_;
  std::vector<Memoised> drawings_;
  std::vector<double> coords_;
  std::vector<Placed> regular_, speedline_;
  std::vector<double> regularDepth_, speedlineDepth_;
  std::vector<std::uint32_t> order_;
  DepthBuckets buckets_;
  GasDrawCounts counts_;
};

}  // namespace ink
