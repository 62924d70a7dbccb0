#pragma once
// Reads an arithmetic expression of the rule text into an Expression: numbers, the rule's
// parameter names, constants (their expressions inlined), open values, + - * / % ^, comparisons,
// && || !, and the functions of expression.hpp. Stops before the first character that cannot
// continue it (",", ")", "->", ":", the end).
#include <string>
#include <vector>

#include "core/tree/expression.hpp"
#include "core/tree/lsystem.hpp"
#include "core/tree/rule_text_cursor.hpp"

namespace ink {

struct NamedConstant {
  std::string name;
  Expression value;
};

/// The names an expression may use where it is written.
struct ExprNames {
  const std::vector<std::string>* params = nullptr;  // the rule's parameter names; null: none here
  const std::vector<NamedConstant>* constants = nullptr;
  const std::vector<OpenValue>* open = nullptr;
  bool allowRandom = true;
  const char* where = "here";  // for messages: "in a rule", "in the axiom"
};

/// The expression at the cursor, or nullopt with the cursor's error set.
std::optional<Expression> readExpression(RuleTextCursor& cursor, const ExprNames& names);

}  // namespace ink
