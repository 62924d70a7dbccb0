#pragma once
// The simple physics that may take a particle over at the end of its path (dissertation 9.4,
// the garden hose's water bouncing into foam; docs/gas.md, "Physics"): ballistic flight from
// the exit point with the exit velocity, gravity along the drawing's +y (down), bounces on the
// ground line y = groundY that keep `bounce` of the vertical speed and `friction` of the
// horizontal (x and z) speed. Closed form per bounce, and the bounces summed as geometric
// series, so any moment is evaluated directly: no time stepping, no state.
#include "core/gas/gas_path.hpp"
#include "core/gas/gas_spec.hpp"

namespace ink {

struct GasFlight {
  GasPoint3 position;  // model px, the drawing's axes
  GasPoint3 velocity;  // px / s
  int bounces = 0;     // ground contacts so far (capped at a large count once at rest)
  bool resting = false;  // no vertical motion left: lying (or sliding) on the ground
};

/// Where a particle that left its path at `exit` with `velocity` is `seconds` later. The ground
/// holds only under gravity towards it (> 0); a particle leaving its path below the ground
/// line starts on it.
GasFlight flightAfter(const GasPhysics& physics, GasPoint3 exit, GasPoint3 velocity, double seconds);

}  // namespace ink
