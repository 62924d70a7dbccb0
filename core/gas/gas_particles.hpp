#pragma once
// A phenomenon's particles at one moment (dissertation Listing 9.2, top), as a pure function of
// its spec, its path at this frame and the time: no state is carried from one frame to the
// next, so scrubbing to a frame gives what playing to it gives. Every particle is numbered by
// its emission (Rate: the k-th emitted; Count: slot i in its g-th life) and draws all its random
// values (fraction across, depth, deviations, component) from a counter-based hash of the seed
// and that number, so particles do not reshuffle when the time or the path changes.
#include <cstdint>
#include <vector>

#include "core/gas/gas_path.hpp"
#include "core/gas/gas_spec.hpp"

namespace ink {

enum class GasPhase : std::uint8_t { OnPath = 0, Physics = 1 };

struct GasParticle {
  std::uint64_t number = 0;   // emission number (stable for the particle's life)
  GasPhase phase = GasPhase::OnPath;
  GasPoint3 position;         // model px, the drawing's axes, z toward the viewer
  GasPoint3 direction;        // of travel, unit (or zero)
  double age = 0;             // 0..1 over its life (the component's age channel, as a share)
  double roll = 0;            // degrees: its orientation deviation in the picture plane
  double yaw = 0, pitch = 0;  // degrees: its deviation of the view its component is seen from
  bool speedline = false;     // drawn on top of the regular particles
  std::uint32_t component = 0;  // index into the spec's components (or speedlines, or afterPhysics in Physics)
  bool afterPhysics = false;  // `component` indexes afterPhysics (in Physics, when that list is not empty)
  bool operator==(const GasParticle&) const = default;
};

/// The particles alive `seconds` into the timeline, in emission order, into `out` (its memory
/// reused). Components are chosen among `componentCount` regular ones, `speedlineCount`
/// speedlines and `afterPhysicsCount` after-physics ones (a count of 0: index 0). A particle is
/// a speedline only when there are speedline components; in Physics it swaps to an
/// after-physics component (and is no longer a speedline) only when there are some.
/// `alive`, when given, receives how many are alive before the cut at kGasMaxParticles
/// (core/gas/gas_emission.hpp): the panel's "more than the bound" count.
void particlesAt(const GasSpec& spec, const GasPath& path, double seconds, std::uint32_t componentCount,
                 std::uint32_t speedlineCount, std::uint32_t afterPhysicsCount, std::vector<GasParticle>& out,
                 std::uint64_t* alive = nullptr);

}  // namespace ink
