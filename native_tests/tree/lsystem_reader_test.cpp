// Reading rule text: every part of `label : lc < pred > rc : cond -> succ : prob`, the
// directives, and mistakes refused with their line and column.
#include <gtest/gtest.h>

#include "native_tests/tree/tree_fixtures.hpp"

namespace ink {
namespace {

using tree_test::rules;

TEST(LSystemReader, a_rule_with_every_part) {
  const LSystem s = rules(
      "axiom: A(1)\n"
      "p1 : B(a) < A(x) > C(y) : x < y -> F(x * 2) [ +(a) A(x + 1) ] : 0.25\n");
  ASSERT_EQ(s.rules.size(), 1u);
  const Rule& r = s.rules[0];
  EXPECT_EQ(r.label, "p1");
  ASSERT_EQ(r.left.size(), 1u);
  EXPECT_EQ(r.left[0].symbol, 'B');
  EXPECT_EQ(r.left[0].paramCount, 1);
  EXPECT_EQ(r.predecessor.symbol, 'A');
  ASSERT_EQ(r.right.size(), 1u);
  EXPECT_EQ(r.right[0].symbol, 'C');
  ASSERT_TRUE(r.condition.has_value());
  ASSERT_EQ(r.successor.size(), 5u);  // F [ + A ]
  EXPECT_EQ(r.successor[0].symbol, 'F');
  EXPECT_EQ(r.successor[2].symbol, '+');
  ASSERT_TRUE(r.probability.has_value());
  EXPECT_DOUBLE_EQ(evaluate(*r.probability, {}), 0.25);
  EXPECT_EQ(r.line, 2);
}

TEST(LSystemReader, label_context_condition_and_probability_are_each_optional) {
  const LSystem s = rules(
      "axiom: A\n"
      "A -> B\n"
      "A(x) : x > 1 -> B\n"
      "p3 : A -> B : 2\n"
      "B < A -> C\n"
      "A > B -> C\n"
      "A : * -> C\n");
  ASSERT_EQ(s.rules.size(), 6u);
  EXPECT_EQ(s.rules[0].label, "");
  EXPECT_FALSE(s.rules[0].condition);
  EXPECT_FALSE(s.rules[0].probability);
  EXPECT_TRUE(s.rules[1].condition);
  EXPECT_EQ(s.rules[2].label, "p3");
  EXPECT_TRUE(s.rules[2].probability);
  EXPECT_EQ(s.rules[3].left.size(), 1u);
  EXPECT_EQ(s.rules[4].right.size(), 1u);
  EXPECT_FALSE(s.rules[5].condition);  // "*" is "always"
}

TEST(LSystemReader, directives_set_the_depth_and_the_turtles_defaults) {
  const LSystem s = rules(
      "# Honda's monopodial tree, ABOP fig. 2.6\n"
      "define r1 = 0.9\n"
      "define a0 = 45 / 2\n"
      "open len = 100\n"
      "depth: 6\n"
      "angle: a0\n"
      "step: 5\n"
      "width: 3\n"
      "taper: 0.5\n"
      "tropism: 0, 1, 0, 0.2\n"
      "ignore: + - /\n"
      "axiom: A(len * r1)   # the trunk\n");
  EXPECT_EQ(s.depth, 6);
  EXPECT_DOUBLE_EQ(s.turtle.angle, 22.5);
  EXPECT_DOUBLE_EQ(s.turtle.step, 5);
  EXPECT_DOUBLE_EQ(s.turtle.width, 3);
  EXPECT_DOUBLE_EQ(s.turtle.taper, 0.5);
  EXPECT_DOUBLE_EQ(s.turtle.tropism.strength, 0.2);
  EXPECT_DOUBLE_EQ(s.turtle.tropism.direction[1], 1);
  EXPECT_EQ(s.ignored, (std::vector<Symbol>{'+', '-', '/'}));
  ASSERT_EQ(s.open.size(), 1u);
  EXPECT_EQ(s.open[0].name, "len");
  ASSERT_EQ(s.axiom.size(), 1u);
  EXPECT_FALSE(s.axiom[0].args[0].isConstant());  // reads the open value
}

TEST(LSystemReader, the_arrow_abop_prints_and_communication_modules_are_read) {
  const LSystem s = rules("axiom: A ?E(0)\n?E(r) < A → F ?E(r)\n");
  ASSERT_EQ(s.rules.size(), 1u);
  EXPECT_EQ(s.rules[0].left[0].symbol, Symbol(kOpenSymbol + 'E'));
  EXPECT_EQ(s.axiom[1].symbol, Symbol(kOpenSymbol + 'E'));
}

struct Mistake {
  const char* text;
  int line, column;
  const char* says;
};

TEST(LSystemReader, mistakes_are_refused_with_line_and_column) {
  const Mistake mistakes[] = {
      {"axiom: A\nA(x) -> F(y)\n", 2, 11, "unknown name y (the parameters here: x)"},
      {"axiom: A\nA(x -> F\n", 2, 5, "expected , or ) after a parameter's name"},
      {"axiom: A\nAB -> F\n", 2, 1, "a rule rewrites one module"},
      {"axiom: A\nA < -> F\n", 2, 5, "expected the module the rule rewrites"},
      {"axiom: A\nA(x,x) -> F\n", 2, 5, "x is already a parameter"},
      {"axiom: A\nA -> F(1,2,3)\n", 2, 6, "F, F(length) or F(length, width)"},
      {"axiom: A\nA -> +(1,2)\n", 2, 6, "a turn takes one angle"},
      {"axiom: A\nA : x > 1 -> F\n", 2, 5, "unknown name x"},
      {"axiom: A\nA -> F : -1\n", 2, 10, "a probability is a number of 0 or more"},
      {"axiom: A\nA -> F -> G\n", 2, 8, "a rule has one ->"},
      {"axiom: A\nA -> F2\n", 2, 7, "a digit is not a module"},
      {"axiom: A\n[ < A -> F\n", 2, 1, "[ and ] may only be in a right context"},
      {"axiom: A\n[ -> F\n", 2, 1, "[ and ] cannot be rewritten"},
      {"axiom: A\nA(x) : x = 1 -> F\n", 2, 10, "compare with =="},
      {"axiom: A\ndepth: 2.5\n", 2, 8, "the depth is a whole number from 0 to 100"},
      {"axiom: A\ndepth: 1000\n", 2, 8, "the depth is a whole number"},
      {"axiom: A\ncolour: 3\n", 2, 1, "unknown directive colour"},
      {"axiom: A\naxiom: B\n", 2, 1, "a second axiom (the first is on line 1)"},
      {"define r = 1\ndefine r = 2\naxiom: A\n", 2, 8, "r is already defined"},
      {"axiom: A\nstep: -4\n", 2, 7, "step is 0 or more"},
      {"axiom: A\n\nA -> F(é)\n", 3, 8, "expected a value"},
      {"A -> F\n", 1, 1, "no axiom"},
      {"axiom: A\nA -> ?1\n", 2, 6, "? starts a communication module"},
      {"axiom: A\nA\n", 2, 1, "expected -> (a rule) or : (a directive"},
      {"axiom: A\nopen x = y\n", 2, 10, "unknown name y"},
      {"axiom: A\nA -> F(random(1, 2))\ndefine k = random(1, 2)\n", 3, 12, "random() is not allowed in a define"},
  };
  for (const Mistake& m : mistakes) {
    const LSystemReading r = readLSystem(m.text);
    ASSERT_FALSE(r.system.ok()) << m.text;
    ASSERT_TRUE(r.error.has_value()) << m.text;
    EXPECT_EQ(r.error->line, m.line) << m.text << "\n" << r.system.error();
    EXPECT_EQ(r.error->column, m.column) << m.text << "\n" << r.system.error();
    EXPECT_NE(r.error->message.find(m.says), std::string::npos) << m.text << "\n" << r.system.error();
    const std::string prefix = "line " + std::to_string(m.line) + ", column " + std::to_string(m.column) + ": ";
    EXPECT_EQ(r.system.error().rfind(prefix, 0), 0u) << r.system.error();
  }
}

TEST(LSystemReader, columns_count_characters_not_bytes) {
  // "é" is two bytes of UTF-8 but one column.
  const LSystemReading r = readLSystem("axiom: A # é\nA -> F # ü\nB(é) -> F\n");
  ASSERT_TRUE(r.error);
  EXPECT_EQ(r.error->line, 3);
  EXPECT_EQ(r.error->column, 3);
  const LSystemReading r2 = readLSystem("axiom: A\nA -> Fé\n");
  ASSERT_TRUE(r2.error);
  EXPECT_EQ(r2.error->column, 7);
}

TEST(LSystemReader, hostile_text_is_refused_with_a_message) {
  EXPECT_FALSE(readLSystem(std::string(kRuleTextLimit + 1, 'A')).system.ok());
  EXPECT_FALSE(readLSystem("").system.ok());
  EXPECT_FALSE(readLSystem(std::string("axiom: A\0B\n", 11)).system.ok());
  std::string many = "axiom: A\nA -> F(";
  for (int k = 0; k < 17; ++k) many += (k ? ",1" : "1");
  EXPECT_NE(readLSystem(many + ")\n").system.error().find("at most 16"), std::string::npos);
}

}  // namespace
}  // namespace ink
