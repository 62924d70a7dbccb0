#pragma once
// The posed objects' triangles that face the viewer, binned by their boxes on a uniform grid
// over the view: "is this point behind any surface?" then looks at a cell's few triangles
// instead of all of them (a closed surface's nearest layer always faces the viewer).
#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace ink {

class ViewGrid {
 public:
  struct Triangle {
    glm::dvec3 a, b, c;  // view space
    std::uint32_t object;
  };
  /// `triangles` in view space; about `perCell` triangle boxes per cell on average.
  void build(std::vector<Triangle> triangles, double perCell = 2);
  /// True when a triangle covering point p lies nearer the viewer than depth `than` by more
  /// than a margin: `selfMargin` for `object`'s own triangles, `otherMargin` for the others'.
  bool covered(glm::dvec2 p, double than, std::uint32_t object, double selfMargin, double otherMargin) const;
  std::size_t size() const { return triangles_.size(); }

 private:
  std::vector<Triangle> triangles_;
  std::vector<std::uint32_t> start_, items_;  // cell c holds items_[start_[c] .. start_[c + 1])
  glm::dvec2 lo_{0}, cell_{1};
  int nx_ = 0, ny_ = 0;
};

}  // namespace ink
