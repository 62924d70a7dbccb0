#include "core/tree/module_text.hpp"

#include <algorithm>

#include "core/tree/turtle_symbols.hpp"

namespace ink {

namespace {
std::string quoted(char c) { return std::string("'") + c + "'"; }
}  // namespace

bool readSymbol(RuleTextCursor& c, Symbol& s) {
  c.skipSpace();
  const char ch = c.peek();
  if (ch == '?') {
    if (!isNameStart(c.peek(1)) || c.peek(1) == '_')
      return c.fail("? starts a communication module and needs a letter: ?E or ?E(x)");
    s = Symbol(kOpenSymbol + Symbol(c.peek(1)));
    c.advance(2);
    return true;
  }
  if (static_cast<unsigned char>(ch) >= 128 || ch <= ' ' || ch == 127) return c.fail("unexpected character");
  if (isDigit(ch)) return c.fail("a digit is not a module; parameters go in parentheses, as in F(2)");
  if (std::string_view("(),:<>=;").find(ch) != std::string_view::npos) return c.fail("unexpected " + quoted(ch));
  s = Symbol(static_cast<unsigned char>(ch));
  c.advance();
  return true;
}

bool readName(RuleTextCursor& c, std::string& name, const char* what) {
  c.skipSpace();
  if (!isNameStart(c.peek())) return c.fail(std::string("expected ") + what);
  const std::size_t start = c.pos();
  while (isNameChar(c.peek())) c.advance();
  name = std::string(c.slice(start, c.pos()));
  return true;
}

bool expectLineEnd(RuleTextCursor& c) {
  c.skipSpace();
  if (!c.atEnd()) return c.fail("unexpected " + quoted(c.peek()));
  return true;
}

bool readSuccessor(RuleTextCursor& c, const ExprNames& names, std::vector<SuccessorModule>& out) {
  for (;;) {
    c.skipSpace();
    if (c.atEnd() || c.peek() == ':') return true;
    if (c.atArrow()) return c.fail("a rule has one ->");
    const std::size_t at = c.pos();
    SuccessorModule m;
    if (!readSymbol(c, m.symbol)) return false;
    if (c.take("(")) {
      do {
        auto e = readExpression(c, names);
        if (!e) return false;
        m.args.push_back(std::move(*e));
        if (m.args.size() > kModuleParamLimit)
          return c.fail("a module takes at most " + std::to_string(kModuleParamLimit) + " parameters");
      } while (c.take(","));
      if (!c.take(")")) return c.fail("expected , or ) after a parameter");
    }
    const int limit = turtleParamLimit(m.symbol);
    if (limit >= 0 && int(m.args.size()) > limit) return c.failAt(at, turtleUsage(m.symbol));
    out.push_back(std::move(m));
  }
}

bool readPattern(RuleTextCursor& c, std::vector<PatternModule>& out, std::vector<std::string>& params, bool brackets,
                 std::size_t* bracketAt) {
  for (;;) {
    c.skipSpace();
    const char ch = c.peek();
    if (c.atEnd() || ch == '<' || ch == '>' || ch == ':' || c.atArrow()) return true;
    const std::size_t at = c.pos();
    PatternModule m;
    if (!readSymbol(c, m.symbol)) return false;
    const bool bracket = m.symbol == '[' || m.symbol == ']';
    if (bracket && bracketAt && *bracketAt == std::string_view::npos) *bracketAt = at;
    if (bracket && !brackets && !bracketAt) return c.failAt(at, kLeftBrackets);
    if (c.take("(")) {
      if (bracket) return c.failAt(at, "[ and ] take no parameters");
      do {
        std::string name;
        if (!readName(c, name, "a parameter's name")) return false;
        const std::size_t nameAt = c.pos() - name.size();
        if (std::find(params.begin(), params.end(), name) != params.end())
          return c.failAt(nameAt, name + " is already a parameter of this rule");
        params.push_back(name);
        if (++m.paramCount > kModuleParamLimit)
          return c.fail("a module takes at most " + std::to_string(kModuleParamLimit) + " parameters");
      } while (c.take(","));
      if (!c.take(")")) return c.fail("expected , or ) after a parameter's name");
    }
    out.push_back(m);
  }
}

}  // namespace ink
