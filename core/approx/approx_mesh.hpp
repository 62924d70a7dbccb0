#pragma once
// The 3D polygonal object built from a sketched closed form (dissertation 5.3.1), "considerably
// more simplified" than Teddy: an ellipse becomes an ellipsoid, any other rounded form is
// inflated so that wide areas are fat and narrow ones thin (docs/approximate-3d.md, "Building
// an object"). Object space at rest: model px, the outline in the plane z = 0, the front sheet
// toward the viewer (z < 0), the back sheet mirrored.
#include <array>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "core/approx/approx_spec.hpp"
#include "core/approx/triangle_tree.hpp"
#include "core/base/result.hpp"

namespace ink {

struct ApproxMesh {
  std::vector<glm::vec3> vertices;
  std::vector<glm::vec3> normals;  // per vertex, outward, unit
  std::vector<std::array<std::uint32_t, 3>> triangles;  // counter-clockwise seen from outside
  glm::vec3 centre{0, 0, 0};  // the centre of the source outline's bounding box (z = 0)
  bool ellipsoid = false;     // built as an ellipsoid (Auto found an ellipse, or asked)
  // Lookups derived from the above (indexMesh; buildApproxObject fills them): per triangle,
  // the triangle across each edge (edge k runs from corner k to k + 1; kNoNeighbour on an
  // open edge), and the triangles' box tree for rays.
  std::vector<std::array<std::uint32_t, 3>> neighbours;
  TriangleTree tree;
};

inline constexpr std::uint32_t kNoNeighbour = 0xffffffffu;

/// Fills a mesh's lookups (neighbours, tree) from its vertices and triangles: for a mesh made
/// some other way than buildApproxObject (tests, tools). Rays and silhouettes index a mesh
/// whose lookups are missing or stale on the fly, more slowly.
void indexMesh(ApproxMesh& mesh);
/// The `neighbours` lookup alone, for triangles as a mesh holds them.
std::vector<std::array<std::uint32_t, 3>> neighboursOf(const std::vector<std::array<std::uint32_t, 3>>& triangles);

/// Builds the object from its source stroke. Refused, with a message that says what to draw,
/// when the stroke is not closed, has fewer than 3 distinct points or no area, crosses itself
/// badly, holds a value that is not a number, or is absurdly large (beyond the file's ranges).
/// `detail` bounds the work: about that many triangles (the 20 ms budget is for a 300-sample
/// sketch at the default).
Result<ApproxMesh> buildApproxObject(const ApproxObject& object, std::size_t detail = 2000);

/// How far the stroke is from the ellipse fitted to it, as a share of its smaller semi-axis
/// (Auto builds an ellipsoid below kEllipseTolerance), and that ellipse.
struct EllipseFit {
  bool ok = false;
  glm::dvec2 centre{0, 0};
  double a = 0, b = 0;  // semi-axes, a >= b
  double angle = 0;     // radians, of the a axis from +x
  double error = 0;     // max distance of the samples from the ellipse / b
};
inline constexpr double kEllipseTolerance = 0.08;
EllipseFit fitEllipse(const std::vector<glm::dvec2>& outline);

}  // namespace ink
