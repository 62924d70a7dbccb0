#include "core/deform/two_stroke.hpp"
// Placeholder until the owner's implementation lands: refused.
namespace ink {
GridDeformResult deformGrid(const FfdGrid& rest, std::span<const Vec2>, std::span<const Vec2>, const DeformSettings&) {
  return {false, "deformation is not supported yet", rest};
}
}  // namespace ink
