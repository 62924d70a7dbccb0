#pragma once
// A tree as the project holds it (dissertation chapter 8): its rules and how they are grown,
// how it is drawn (foliage level, widths by age, level of detail), its wind at rest, and the
// assignment of the animator's drawings to its branches, saved so every frame and every
// session draws each branch with the same drawings. Plain values: the document holds them on a
// model (a tree model), the file format saves them, the frame evaluation reads them.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/tree/branch_widths.hpp"
#include "core/tree/tree_assignment.hpp"

namespace ink {

/// What a model is to the trees of the project: an ordinary model, or an element of the
/// project's tree repository (dissertation 8.3.2): a branch drawn upright, or a piece of
/// foliage. The repository is every model with a role, in the project's model order, shared by
/// all trees.
enum class TreeRole { None, Branch, Foliage };

/// Levels of detail (dissertation 8.4.1, 8.5): only the outline of all the foliage together
/// (the "cartoon-ish" tree), the outline of each branch's foliage (the "savannah" tree), or
/// every foliage element outlined.
enum class FoliageDetail { GlobalOutline = 0, BranchOutlines = 1, EveryElement = 2 };

/// Wind (beyond the dissertation, which names vegetation in wind as future work, 10.4).
struct TreeWind {
  double strength = 0;   // sway of a branch tip, degrees, for the outermost branches
  double direction = 0;  // where it blows to, degrees about the vertical axis (0: +x, 90: +z)
  double gusts = 0.5;    // gust frequency, per second
  bool operator==(const TreeWind&) const = default;
};

struct TreeSpec {
  bool isTree = false;      // the model is a tree: its extremes and parts are not drawn
  std::string preset;       // the preset it was made from ("" when none), for the panel
  std::string rules;        // rule text (core/tree/lsystem_reader.hpp), always one that reads
  std::uint64_t seed = 1;   // stochastic rules, random(), and the assignment
  int depth = -1;           // derivation steps; -1: the rules' own `depth:`
  std::vector<std::pair<std::string, double>> open;  // open values given by the animator
  int foliageOrder = 2;     // the lowest order carrying foliage (the dissertation's FOLIAGE)
  AgeWidths widths{2, 24, 1};
  double foliageScale = 1;  // foliage height in branch lengths
  FoliageDetail detail = FoliageDetail::EveryElement;  // at rest; "tree:detail" keys it
  TreeWind wind;            // at rest; "tree:wind.strength" etc. key it
  /// The drawings of each branch, for the repository's sizes it was made with; made again from
  /// the seed when the tree or the repository's sizes change (so adding foliage keeps branches).
  TreeAssignment assignment;
  std::uint32_t assignedBranches = 0, assignedFoliage = 0;  // repository sizes of `assignment`

  // Out of line (tree_spec.cpp): every model of the document holds a TreeSpec, and a copy or
  // comparison of a model inlined wherever models are copied would otherwise inline all of it
  // (about 45 KB of the wasm module, gzipped).
  TreeSpec();
  TreeSpec(const TreeSpec&);
  TreeSpec(TreeSpec&&) noexcept;
  TreeSpec& operator=(const TreeSpec&);
  TreeSpec& operator=(TreeSpec&&) noexcept;
  ~TreeSpec();
  bool operator==(const TreeSpec&) const;
};

}  // namespace ink
