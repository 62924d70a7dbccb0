#include "core/tree/lsystem_reader.hpp"

#include <algorithm>
#include <cmath>

#include "core/tree/expression_reader.hpp"
#include "core/tree/turtle_symbols.hpp"

namespace ink {

namespace {

// A module binds at most this many parameters (the classic systems use two or three).
constexpr std::size_t kParamLimit = 16;
// Deeper derivations are refused when read: the module limit stops growing strings, this one
// a string that stays small but would be rewritten without end.
constexpr int kDepthLimit = 100;

constexpr const char* kLeftBrackets = "[ and ] may only be in a right context (a left context skips branches by itself)";

std::string quoted(char c) { return std::string("'") + c + "'"; }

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

struct Reader {
  LSystem sys;
  std::vector<NamedConstant> constants;
  std::optional<RuleTextError> error;
  int axiomLine = 0, depthLine = 0;

  bool nameTaken(RuleTextCursor& c, std::size_t at, std::string_view name) {
    for (const NamedConstant& k : constants)
      if (k.name == name) return c.failAt(at, std::string(name) + " is already defined"), true;
    for (const OpenValue& o : sys.open)
      if (o.name == name) return c.failAt(at, std::string(name) + " is already an open value"), true;
    for (int f = 0; f <= int(ExprFunction::Random); ++f)
      if (name == functionName(ExprFunction(f))) return c.failAt(at, std::string(name) + " is a function's name"), true;
    return false;
  }

  bool readName(RuleTextCursor& c, std::string& name, const char* what) {
    c.skipSpace();
    if (!isNameStart(c.peek())) return c.fail(std::string("expected ") + what);
    const std::size_t start = c.pos();
    while (isNameChar(c.peek())) c.advance();
    name = std::string(c.slice(start, c.pos()));
    return true;
  }

  // A number of the turtle's defaults, the depth or tropism: constants only.
  bool readConstant(RuleTextCursor& c, double& out, const char* what) {
    c.skipSpace();
    const std::size_t at = c.pos();
    const ExprNames names{nullptr, &constants, nullptr, false, "in a directive"};
    const auto e = readExpression(c, names);
    if (!e) return false;
    out = evaluate(*e, {});
    if (!std::isfinite(out)) return c.failAt(at, std::string(what) + " is not a finite number");
    return true;
  }

  bool expectEnd(RuleTextCursor& c) {
    c.skipSpace();
    if (!c.atEnd()) return c.fail("unexpected " + quoted(c.peek()));
    return true;
  }

  // define NAME = expr, open NAME = expr
  bool definition(RuleTextCursor& c, bool open) {
    std::string name;
    if (!readName(c, name, open ? "the open value's name: open length = 10" : "the constant's name: define r = 0.9")) return false;
    const std::size_t at = c.pos() - name.size();
    if (nameTaken(c, at, name)) return false;
    if (!c.take("=")) return c.fail("expected = and the " + std::string(open ? "default value" : "value"));
    const ExprNames names{nullptr, &constants, open ? nullptr : &sys.open, false,
                          open ? "in an open value's default" : "in a define"};
    const std::size_t valueAt = c.pos();
    auto e = readExpression(c, names);
    if (!e || !expectEnd(c)) return false;
    if (open) {
      const double v = evaluate(*e, {});
      if (!std::isfinite(v)) return c.failAt(valueAt, "the default of " + name + " is not a finite number");
      sys.open.push_back({name, v});
    } else {
      constants.push_back({name, std::move(*e)});
    }
    return true;
  }

  // Modules with arguments (a successor or the axiom), up to ':' or the end of the line.
  bool successor(RuleTextCursor& c, const ExprNames& names, std::vector<SuccessorModule>& out) {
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
          if (m.args.size() > kParamLimit)
            return c.fail("a module takes at most " + std::to_string(kParamLimit) + " parameters");
        } while (c.take(","));
        if (!c.take(")")) return c.fail("expected , or ) after a parameter");
      }
      const int limit = turtleParamLimit(m.symbol);
      if (limit >= 0 && int(m.args.size()) > limit) return c.failAt(at, turtleUsage(m.symbol));
      out.push_back(std::move(m));
    }
  }

  // Modules of a rule's left side, each with its parameters' names.
  // `bracketAt`, when given, takes where the first [ or ] was (brackets are then let through).
  bool pattern(RuleTextCursor& c, std::vector<PatternModule>& out, std::vector<std::string>& params, bool brackets,
               std::size_t* bracketAt = nullptr) {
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
          if (++m.paramCount > kParamLimit)
            return c.fail("a module takes at most " + std::to_string(kParamLimit) + " parameters");
        } while (c.take(","));
        if (!c.take(")")) return c.fail("expected , or ) after a parameter's name");
      }
      out.push_back(m);
    }
  }

  bool rule(RuleTextCursor& c) {
    Rule r;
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
    if (!pattern(c, first, params, false, &bracketAt)) return false;
    std::size_t predAt = firstAt;
    std::vector<PatternModule> pred;
    if (c.take("<")) {
      if (bracketAt != std::string_view::npos) return c.failAt(bracketAt, kLeftBrackets);
      r.left = std::move(first);
      c.skipSpace();
      predAt = c.pos();
      std::size_t predBracket = std::string_view::npos;  // refused below, as the predecessor
      if (!pattern(c, pred, params, false, &predBracket)) return false;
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
      if (!pattern(c, r.right, params, true)) return false;
      if (r.right.empty()) return c.failAt(rightAt, "expected the right context after >");
    }
    const ExprNames names{&params, &constants, &sys.open, true, "in this rule"};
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
    if (!successor(c, names, r.successor)) return false;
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
    if (!expectEnd(c)) return false;
    sys.rules.push_back(std::move(r));
    return true;
  }

  bool directive(RuleTextCursor& c) {
    c.skipSpace();
    const std::size_t at = c.pos();
    std::string word;
    if (!readName(c, word, "a rule (pred -> succ) or a directive (axiom: ...)")) return false;
    if (word == "define" || word == "open") return definition(c, word == "open");
    if (!c.take(":")) {
      c.skipSpace();
      if (c.atEnd()) return c.failAt(at, "expected -> (a rule) or : (a directive such as axiom:)");
      return c.fail("expected : after " + word);
    }
    if (word == "axiom") {
      if (axiomLine) return c.failAt(at, "a second axiom (the first is on line " + std::to_string(axiomLine) + ")");
      axiomLine = c.line();
      const ExprNames names{nullptr, &constants, &sys.open, true, "in the axiom"};
      c.skipSpace();
      if (c.atEnd()) return c.fail("the axiom is empty");
      if (!successor(c, names, sys.axiom)) return false;
      return expectEnd(c);
    }
    if (word == "ignore") {
      for (c.skipSpace(); !c.atEnd(); c.skipSpace()) {
        Symbol s;
        if (!readSymbol(c, s)) return false;
        sys.ignored.push_back(s);
      }
      return true;
    }
    double v = 0;
    if (word == "tropism") {
      double xyz[3];
      for (int k = 0; k < 3; ++k) {
        if (k > 0 && !c.take(",")) return c.fail("tropism: x, y, z, strength");
        if (!readConstant(c, xyz[k], "the tropism's direction")) return false;
      }
      if (!c.take(",")) return c.fail("tropism: x, y, z, strength");
      if (!readConstant(c, v, "the tropism's strength")) return false;
      if (xyz[0] == 0 && xyz[1] == 0 && xyz[2] == 0 && v != 0) return c.failAt(at, "the tropism's direction is 0, 0, 0");
      sys.turtle.tropism = {{xyz[0], xyz[1], xyz[2]}, v};
      return expectEnd(c);
    }
    c.skipSpace();
    const std::size_t valueAt = c.pos();
    if (word == "depth") {
      if (depthLine) return c.failAt(at, "a second depth (the first is on line " + std::to_string(depthLine) + ")");
      depthLine = c.line();
      if (!readConstant(c, v, "the depth")) return false;
      if (v != std::floor(v) || v < 0 || v > kDepthLimit)
        return c.failAt(valueAt, "the depth is a whole number from 0 to " + std::to_string(kDepthLimit));
      sys.depth = int(v);
      return expectEnd(c);
    }
    double* target = word == "angle" ? &sys.turtle.angle
                     : word == "step"  ? &sys.turtle.step
                     : word == "width" ? &sys.turtle.width
                     : word == "taper" ? &sys.turtle.taper
                                       : nullptr;
    if (!target)
      return c.failAt(at, "unknown directive " + word +
                              " (axiom, depth, angle, step, width, taper, tropism, ignore, define, open)");
    if (!readConstant(c, v, word.c_str())) return false;
    if (word != "angle" && v < 0) return c.failAt(valueAt, word + " is 0 or more");
    *target = v;
    return expectEnd(c);
  }

  bool line(std::string_view text, int number) {
    const std::size_t hash = text.find('#');
    if (hash != std::string_view::npos) text = text.substr(0, hash);
    RuleTextCursor c(text, number);
    c.skipSpace();
    bool ok = true;
    if (!c.atEnd()) {
      const bool isRule = text.find("->") != std::string_view::npos || text.find("\xE2\x86\x92") != std::string_view::npos;
      ok = isRule ? rule(c) : directive(c);
    }
    if (!ok) error = c.error();
    return ok;
  }
};

LSystemReading refused(RuleTextError e) {
  std::string message = "line " + std::to_string(e.line) + ", column " + std::to_string(e.column) + ": " + e.message;
  return {refuse(std::move(message)), std::move(e)};
}

}  // namespace

LSystemReading readLSystem(std::string_view text) {
  if (text.size() > kRuleTextLimit)
    return refused({1, 1, "the rule text is longer than " + std::to_string(kRuleTextLimit) + " characters"});
  Reader reader;
  int number = 0;
  for (std::size_t from = 0; from <= text.size();) {
    std::size_t to = text.find('\n', from);
    if (to == std::string_view::npos) to = text.size();
    if (!reader.line(text.substr(from, to - from), ++number)) return refused(*reader.error);
    from = to + 1;
  }
  if (reader.sys.axiom.empty()) return refused({1, 1, "no axiom: write axiom: and the modules the tree starts from"});
  return {std::move(reader.sys), std::nullopt};
}

}  // namespace ink
