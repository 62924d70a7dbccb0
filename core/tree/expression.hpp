#pragma once
// Arithmetic over a rule's parameters, compiled once when the rules are read and evaluated for
// every module rewritten: a short program for a stack machine (no allocation when evaluated).
// Trigonometry is in degrees, as the turtle's angles are.
#include <cstdint>
#include <span>
#include <vector>

#include "core/tree/tree_random.hpp"

namespace ink {

enum class ExprOp : std::uint8_t {
  Number,  // push value
  Param,   // push the matched module's parameter `index` (lc, pred, rc parameters in order)
  Open,    // push the open value `index` (supplied by the caller, else its default)
  Add, Sub, Mul, Div, Mod, Pow,
  Less, LessEq, Greater, GreaterEq, Equal, NotEqual, And, Or,
  Negate, Not,
  Call,    // function `index` (ExprFunction) on its arguments, popped
};

enum class ExprFunction : std::uint8_t { Sin, Cos, Tan, Asin, Acos, Atan, Atan2, Sqrt, Abs, Floor, Ceil, Exp, Log, Min, Max, Random };

struct ExprStep {
  ExprOp op = ExprOp::Number;
  std::uint16_t index = 0;
  double value = 0;
  bool operator==(const ExprStep&) const = default;
};

/// Deepest stack an expression may need; the reader refuses deeper ones.
inline constexpr int kExprStackLimit = 64;

struct Expression {
  std::vector<ExprStep> steps;  // postfix
  bool operator==(const Expression&) const = default;
  /// True when it reads no parameter, open value or random number (its value is fixed).
  bool isConstant() const;
};

/// What an expression may read while evaluated.
struct ExprInputs {
  std::span<const double> params;
  std::span<const double> open;
  TreeRandom* random = nullptr;  // random(lo, hi); 0 without one
};

double evaluate(const Expression& e, const ExprInputs& in);

/// How many arguments a function takes; its name as written.
int functionArity(ExprFunction f);
const char* functionName(ExprFunction f);

}  // namespace ink
