#include "core/tree/lsystem_reader.hpp"

#include <algorithm>
#include <cmath>

#include "core/tree/expression_reader.hpp"
#include "core/tree/module_text.hpp"
#include "core/tree/rule_reader.hpp"

namespace ink {

namespace {

// Deeper derivations are refused when read: the module limit stops growing strings, this one
// a string that stays small but would be rewritten without end.
constexpr int kDepthLimit = 100;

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
    if (!e || !expectLineEnd(c)) return false;
    if (open) {
      const double v = evaluate(*e, {});
      if (!std::isfinite(v)) return c.failAt(valueAt, "the default of " + name + " is not a finite number");
      sys.open.push_back({name, v});
    } else {
      constants.push_back({name, std::move(*e)});
    }
    return true;
  }

  bool rule(RuleTextCursor& c) {
    Rule r;
    if (!readRule(c, constants, sys.open, r)) return false;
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
      if (!readSuccessor(c, names, sys.axiom)) return false;
      return expectLineEnd(c);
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
      return expectLineEnd(c);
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
      return expectLineEnd(c);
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
    return expectLineEnd(c);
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
