#include "core/tree/rule_reader.hpp"

#include <cmath>

#include "core/tree/module_text.hpp"

namespace ink {

bool readRule(RuleTextCursor& c, const std::vector<NamedConstant>& constants, const std::vector<OpenValue>& open,
              Rule& r) {
  r = Rule{};
  r.line = c.line();
  c.skipSpace();
  // A label is a name of two or more characters before ':' (one character is a module).
  const std::size_t start = c.pos();
  while (isNameChar(c.peek())) c.advance();
  const std::string_view word = c.slice(start, c.pos());
  if (word.size() >= 2 && isNameStart(word[0]) && c.take(":"))
    r.label = std::string(word);
  else
    c.seek(start);

  std::vector<std::string> params;
  std::vector<PatternModule> first;
  c.skipSpace();
  const std::size_t firstAt = c.pos();
  std::size_t bracketAt = std::string_view::npos;
  if (!readPattern(c, first, params, false, &bracketAt)) return false;
  std::size_t predAt = firstAt;
  std::vector<PatternModule> pred;
  if (c.take("<")) {
    if (bracketAt != std::string_view::npos) return c.failAt(bracketAt, kLeftBrackets);
    r.left = std::move(first);
    c.skipSpace();
    predAt = c.pos();
    std::size_t predBracket = std::string_view::npos;  // refused below, as the predecessor
    if (!readPattern(c, pred, params, false, &predBracket)) return false;
  } else {
    pred = std::move(first);
  }
  if (pred.size() != 1)
    return c.failAt(predAt, pred.empty() ? "expected the module the rule rewrites"
                                         : "a rule rewrites one module; put context in lc < pred > rc");
  if (pred[0].symbol == '[' || pred[0].symbol == ']') return c.failAt(predAt, "[ and ] cannot be rewritten");
  r.predecessor = pred[0];
  if (c.take(">")) {
    c.skipSpace();
    const std::size_t rightAt = c.pos();
    if (!readPattern(c, r.right, params, true)) return false;
    if (r.right.empty()) return c.failAt(rightAt, "expected the right context after >");
  }
  const ExprNames names{&params, &constants, &open, true, "in this rule"};
  if (c.take(":")) {
    c.skipSpace();
    if (c.take("*")) {
      // "*": no condition, as the classic texts write it
    } else {
      auto cond = readExpression(c, names);
      if (!cond) return false;
      r.condition = std::move(*cond);
    }
  }
  if (!c.atArrow()) {
    c.skipSpace();
    if (c.peek() == '<') return c.fail("a rule has one left context");
    return c.fail("expected -> after the rule's left side");
  }
  c.takeArrow();
  if (!readSuccessor(c, names, r.successor)) return false;
  if (c.take(":")) {
    c.skipSpace();
    const std::size_t at = c.pos();
    auto p = readExpression(c, names);
    if (!p) return false;
    if (p->isConstant()) {
      const double v = evaluate(*p, {});
      if (!(v >= 0) || !std::isfinite(v)) return c.failAt(at, "a probability is a number of 0 or more");
    }
    r.probability = std::move(*p);
  }
  return expectLineEnd(c);
}

}  // namespace ink
