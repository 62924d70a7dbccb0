#include "core/deform/ffd.hpp"
// Placeholder until the owner's implementation lands: the identity.
namespace ink {
FfdGrid restGrid(Vec2 min, Vec2 max, int cellsX, int cellsY) { return {min, max, cellsX, cellsY, {}}; }
Vec2 deformPoint(const FfdGrid&, Vec2 p) { return p; }
void deformPoints(const FfdGrid&, std::span<Vec2>) {}
}  // namespace ink
