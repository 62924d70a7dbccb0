#pragma once
// A tree's skeleton as the turtle draws it: one branch per F, each knowing the branch it grows
// from. Order counts axes (the trunk 0, a lateral axis one more than the axis it grows from);
// age counts generations to the farthest tip (1 at a tip, 1 + its oldest child's age): the
// widths of branches go by age, so a tree narrows towards its tips (core/tree/branch_widths.hpp,
// docs/trees.md). Plain values, so a document can hold them.
#include <cstdint>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

namespace ink {

struct Branch {
  int parent = -1;  // the branch this one grows from (an index below this one's); -1 for a root
  /// Base and tip in the tree's frame (tree px; the scene's axes: +x right, +y down, +z away).
  glm::dvec3 base{0.0}, tip{0.0};
  /// The turtle's frame along the branch, columns heading H (base to tip), left L and up U.
  glm::dmat3 world{1.0};
  /// The same frame seen from the parent's: transpose(parent.world) * world (a root's: world).
  glm::dmat3 relative{1.0};
  /// Where the base is from the parent's tip, in the parent's frame (0 when attached; an f
  /// between them moves it away). A root's: its base in the tree's frame.
  glm::dvec3 baseInParent{0.0};
  double length = 0;  // tree px
  double width = 0;   // the turtle's width when it drew the branch (! and F's second parameter)
  int order = 0;
  int age = 1;
  std::uint32_t module = 0;  // the F in the derived string
  bool operator==(const Branch&) const = default;
};

struct TreeSkeleton {
  std::vector<Branch> branches;  // parents before their children, in the order drawn
  int oldestAge() const;
  int highestOrder() const;
  bool operator==(const TreeSkeleton&) const = default;
};

}  // namespace ink
