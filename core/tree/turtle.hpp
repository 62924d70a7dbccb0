#pragma once
// The 3D turtle (ABOP 1.5): reads a derived string and draws the tree's skeleton. Its state is
// a position p and a frame of heading H, left L and up U; it starts at the origin heading up
// the screen (H = -y, the scene's +y being down), L = -x, U = -z (towards the camera), so a
// tree drawn with + and - alone lies in the picture plane as the classic 2D figures do.
// Symbols and their parameters: core/tree/turtle_symbols.hpp and docs/trees.md.
#include <functional>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "core/base/result.hpp"
#include "core/tree/branch.hpp"
#include "core/tree/lsystem.hpp"
#include "core/tree/module_string.hpp"

namespace ink {

struct TurtlePose {
  glm::dvec3 position{0.0};
  glm::dmat3 frame{1.0};  // columns H, L, U
  double width = 0;
};

/// The turtle's frame before the first module.
glm::dmat3 turtleStartFrame();

/// Called at each communication module ?X with its index and the turtle's pose there.
using OpenModuleVisit = std::function<void(std::size_t module, const TurtlePose& pose)>;

/// The skeleton of `s` (ages filled in), or why not: a length, angle or width that is not a
/// finite number, a negative width, "]" with no "[" open. `visit` sees every ?X module.
Result<TreeSkeleton> interpret(const ModuleString& s, const TurtleDefaults& defaults,
                               const OpenModuleVisit& visit = {});

/// Fills in every branch's age from the hierarchy (1 at tips, 1 + the oldest child's).
void fillAges(TreeSkeleton& skeleton);

}  // namespace ink
