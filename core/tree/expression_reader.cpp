#include "core/tree/expression_reader.hpp"

#include <cmath>
#include <cstdlib>

namespace ink {

namespace {

// Parenthesised nesting deeper than this is refused (hostile text must not exhaust the stack).
constexpr int kNestingLimit = 100;

struct Reader {
  RuleTextCursor& c;
  const ExprNames& names;
  Expression out;
  int nesting = 0;

  void emit(ExprOp op, std::uint16_t index = 0, double value = 0) { out.steps.push_back({op, index, value}); }

  bool orExpr() {
    if (!andExpr()) return false;
    while (c.take("||")) {
      if (!andExpr()) return false;
      emit(ExprOp::Or);
    }
    return true;
  }
  bool andExpr() {
    if (!compare()) return false;
    while (c.take("&&")) {
      if (!compare()) return false;
      emit(ExprOp::And);
    }
    return true;
  }
  bool compare() {
    if (!sum()) return false;
    c.skipSpace();
    static const struct { const char* token; ExprOp op; } ops[] = {
        {"<=", ExprOp::LessEq}, {">=", ExprOp::GreaterEq}, {"==", ExprOp::Equal}, {"!=", ExprOp::NotEqual},
        {"<", ExprOp::Less},    {">", ExprOp::Greater}};
    for (const auto& o : ops) {
      if (c.rest().starts_with(o.token)) {
        c.advance(std::string_view(o.token).size());
        if (!sum()) return false;
        emit(o.op);
        return true;
      }
    }
    if (c.peek() == '=') return c.fail("compare with ==, not =");
    return true;
  }
  bool sum() {
    if (!product()) return false;
    for (;;) {
      c.skipSpace();
      const char ch = c.peek();
      if ((ch != '+' && ch != '-') || c.rest().starts_with("->")) return true;
      c.advance();
      if (!product()) return false;
      emit(ch == '+' ? ExprOp::Add : ExprOp::Sub);
    }
  }
  bool product() {
    if (!unary()) return false;
    for (;;) {
      c.skipSpace();
      const char ch = c.peek();
      if (ch != '*' && ch != '/' && ch != '%') return true;
      c.advance();
      if (!unary()) return false;
      emit(ch == '*' ? ExprOp::Mul : ch == '/' ? ExprOp::Div : ExprOp::Mod);
    }
  }
  bool unary() {
    c.skipSpace();
    const char ch = c.peek();
    if ((ch == '-' && !c.rest().starts_with("->")) || ch == '+' || (ch == '!' && c.peek(1) != '=')) {
      c.advance();
      if (++nesting > kNestingLimit) return c.fail("the expression is nested too deeply");
      const bool ok = unary();
      --nesting;
      if (!ok) return false;
      if (ch == '-') emit(ExprOp::Negate);
      if (ch == '!') emit(ExprOp::Not);
      return true;
    }
    return power();
  }
  bool power() {
    if (!primary()) return false;
    if (!c.take("^")) return true;
    if (++nesting > kNestingLimit) return c.fail("the expression is nested too deeply");
    const bool ok = unary();  // right-associative: 2^3^2 = 2^9
    --nesting;
    if (!ok) return false;
    emit(ExprOp::Pow);
    return true;
  }
  bool number() {
    const std::size_t start = c.pos();
    while (isDigit(c.peek())) c.advance();
    if (c.peek() == '.') {
      c.advance();
      while (isDigit(c.peek())) c.advance();
    }
    if (c.pos() == start + 1 && c.slice(start, c.pos()) == ".") return c.failAt(start, "a number needs digits");
    if (c.peek() == 'e' || c.peek() == 'E') {
      std::size_t e = 1;
      if (c.peek(1) == '+' || c.peek(1) == '-') ++e;
      if (isDigit(c.peek(e))) {
        c.advance(e);
        while (isDigit(c.peek())) c.advance();
      }
    }
    const std::string text(c.slice(start, c.pos()));
    const double v = std::strtod(text.c_str(), nullptr);  // the "C" locale: all the wasm build has
    if (!std::isfinite(v)) return c.failAt(start, "the number " + text + " is too large");
    emit(ExprOp::Number, 0, v);
    return true;
  }
  bool call(std::string_view name, std::size_t at) {
    for (int f = 0; f <= int(ExprFunction::Random); ++f) {
      if (name != functionName(ExprFunction(f))) continue;
      if (ExprFunction(f) == ExprFunction::Random && !names.allowRandom)
        return c.failAt(at, std::string("random() is not allowed ") + names.where);
      const int arity = functionArity(ExprFunction(f));
      c.advance();  // (
      for (int k = 0; k < arity; ++k) {
        if (k > 0 && !c.take(",")) return c.fail(std::string(name) + "() takes " + std::to_string(arity) + " values");
        if (!nested()) return false;
      }
      if (!c.take(")")) return c.fail(std::string(name) + "() takes " + std::to_string(arity) + (arity == 1 ? " value" : " values") + ": expected )");
      emit(ExprOp::Call, std::uint16_t(f));
      return true;
    }
    return c.failAt(at, "unknown function " + std::string(name) + "()");
  }
  bool nested() {
    if (++nesting > kNestingLimit) return c.fail("the expression is nested too deeply");
    const bool ok = orExpr();
    --nesting;
    return ok;
  }
  bool name() {
    const std::size_t start = c.pos();
    while (isNameChar(c.peek())) c.advance();
    const std::string_view n = c.slice(start, c.pos());
    if (c.peek() == '(') return call(n, start);
    if (names.params)
      for (std::size_t i = 0; i < names.params->size(); ++i)
        if ((*names.params)[i] == n) return emit(ExprOp::Param, std::uint16_t(i)), true;
    if (names.constants)
      for (const NamedConstant& k : *names.constants)
        if (k.name == n) {
          out.steps.insert(out.steps.end(), k.value.steps.begin(), k.value.steps.end());
          return true;
        }
    if (names.open)
      for (std::size_t i = 0; i < names.open->size(); ++i)
        if ((*names.open)[i].name == n) return emit(ExprOp::Open, std::uint16_t(i)), true;
    std::string message = "unknown name " + std::string(n);
    if (names.params && !names.params->empty()) {
      message += " (the parameters here: ";
      for (std::size_t i = 0; i < names.params->size(); ++i) message += (i ? ", " : "") + (*names.params)[i];
      message += ")";
    } else if (!names.params) {
      message += std::string(" (no parameters ") + names.where + ")";
    }
    return c.failAt(start, message);
  }
  bool primary() {
    c.skipSpace();
    const char ch = c.peek();
    if (isDigit(ch) || ch == '.') return number();
    if (isNameStart(ch)) return name();
    if (ch == '(') {
      c.advance();
      if (!nested()) return false;
      if (!c.take(")")) return c.fail("expected )");
      return true;
    }
    if (c.atEnd()) return c.fail("expected a value at the end of the line");
    return c.fail(std::string("expected a value, found ") + ch);
  }
};

// The deepest stack the program reaches.
int stackDepth(const Expression& e) {
  int depth = 0, deepest = 0;
  for (const ExprStep& s : e.steps) {
    switch (s.op) {
      case ExprOp::Number:
      case ExprOp::Param:
      case ExprOp::Open: ++depth; break;
      case ExprOp::Negate:
      case ExprOp::Not: break;
      case ExprOp::Call: depth -= functionArity(ExprFunction(s.index)) - 1; break;
      default: --depth; break;
    }
    deepest = depth > deepest ? depth : deepest;
  }
  return deepest;
}

}  // namespace

std::optional<Expression> readExpression(RuleTextCursor& cursor, const ExprNames& names) {
  const std::size_t start = cursor.pos();
  Reader r{cursor, names, {}};
  if (!r.orExpr()) return std::nullopt;
  if (stackDepth(r.out) > kExprStackLimit) {
    cursor.failAt(start, "the expression is too long to evaluate (it needs more than " +
                             std::to_string(kExprStackLimit) + " values at once)");
    return std::nullopt;
  }
  // Constant parts fold to their value, so constants cost nothing per module.
  if (r.out.steps.size() > 1 && r.out.isConstant()) {
    const double v = evaluate(r.out, {});
    r.out.steps = {{ExprOp::Number, 0, v}};
  }
  return std::move(r.out);
}

}  // namespace ink
