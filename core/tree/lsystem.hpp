#pragma once
// An L-system as read from its rule text (docs/trees.md, "Rules"): the axiom, the production
// rules `label : lc < pred > rc : cond -> succ : prob`, constants folded in, the open values a
// caller may supply, and the turtle's defaults. Plain values, so a document can hold them.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/tree/expression.hpp"
#include "core/tree/module_string.hpp"

namespace ink {

/// A module of a rule's left side: its symbol and how many parameters it binds (their names
/// become parameter indices of the rule's expressions, lc first, then pred, then rc).
struct PatternModule {
  Symbol symbol = 0;
  std::uint16_t paramCount = 0;
  bool operator==(const PatternModule&) const = default;
};

/// A module of a successor (or the axiom): its symbol and one expression per parameter.
struct SuccessorModule {
  Symbol symbol = 0;
  std::vector<Expression> args;
  bool operator==(const SuccessorModule&) const = default;
};

struct Rule {
  std::string label;                     // "" when the rule has none
  std::vector<PatternModule> left;       // left context, may be empty
  PatternModule predecessor;
  std::vector<PatternModule> right;      // right context, may contain [ and ]
  std::optional<Expression> condition;   // none: always
  std::vector<SuccessorModule> successor;
  std::optional<Expression> probability;  // none: a deterministic rule
  int line = 0;                          // where the rule is in the text (1-based)
  bool operator==(const Rule&) const = default;
};

/// A value the caller may supply (an open L-system's external length or angle).
struct OpenValue {
  std::string name;
  double defaultValue = 0;
  bool operator==(const OpenValue&) const = default;
};

/// Tropism (ABOP 2.2): after each F the heading bends towards `direction` by
/// strength * |H x direction| radians.
struct Tropism {
  std::array<double, 3> direction{0, 1, 0};  // the tree's frame: +y is down, as the scene's
  double strength = 0;
  bool operator==(const Tropism&) const = default;
};

/// What the turtle uses where a module gives no value.
struct TurtleDefaults {
  double step = 10;     // F, f without a length (tree px)
  double angle = 22.5;  // + - & ^ \ / without an angle (degrees)
  double width = 1;     // the width the turtle starts with
  double taper = 0.7;   // ! without a width multiplies the width by this
  Tropism tropism;
  bool operator==(const TurtleDefaults&) const = default;
};

struct LSystem {
  std::vector<SuccessorModule> axiom;  // its arguments may read constants and open values only
  std::vector<Rule> rules;             // in the order written (the first matching rule wins)
  std::vector<OpenValue> open;
  std::vector<Symbol> ignored;         // skipped when contexts are matched
  int depth = 1;                       // derivation steps
  TurtleDefaults turtle;
  bool operator==(const LSystem&) const = default;
};

}  // namespace ink
