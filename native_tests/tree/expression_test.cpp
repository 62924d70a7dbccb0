// Expressions of the rule text: precedence, parameters, constants, open values, functions in
// degrees, and the reader's refusals.
#include <gtest/gtest.h>

#include <cmath>

#include "core/tree/expression_reader.hpp"

namespace ink {
namespace {

struct Read {
  std::optional<Expression> e;
  std::optional<RuleTextError> error;
};

Read read(std::string_view text, const std::vector<std::string>& params = {},
          const std::vector<NamedConstant>& constants = {}, const std::vector<OpenValue>& open = {}) {
  RuleTextCursor c(text, 1);
  const ExprNames names{&params, &constants, &open, true, "in this rule"};
  Read r{readExpression(c, names), c.error()};
  if (r.e && !c.atEnd()) {
    c.skipSpace();
    if (!c.atEnd()) r.error = RuleTextError{1, c.columnOf(c.pos()), "left over"};
  }
  return r;
}

double value(std::string_view text, std::vector<double> params = {}, const std::vector<std::string>& names = {}) {
  const Read r = read(text, names);
  EXPECT_TRUE(r.e.has_value()) << text << ": " << (r.error ? r.error->message : "");
  if (!r.e) return NAN;
  return evaluate(*r.e, {params, {}, nullptr});
}

TEST(TreeExpression, precedence_follows_arithmetic) {
  EXPECT_DOUBLE_EQ(value("1 + 2 * 3"), 7);
  EXPECT_DOUBLE_EQ(value("(1 + 2) * 3"), 9);
  EXPECT_DOUBLE_EQ(value("2 ^ 3 ^ 2"), 512);  // right-associative
  EXPECT_DOUBLE_EQ(value("-2 ^ 2"), -4);
  EXPECT_DOUBLE_EQ(value("10 - 4 - 3"), 3);
  EXPECT_DOUBLE_EQ(value("7 % 4"), 3);
  EXPECT_DOUBLE_EQ(value("1 + 2 < 4 && 3 >= 3"), 1);
  EXPECT_DOUBLE_EQ(value("1 > 2 || !(2 == 2)"), 0);
  EXPECT_DOUBLE_EQ(value("1.5e2 / 3"), 50);
}

TEST(TreeExpression, parameters_are_read_by_name_in_their_order) {
  EXPECT_DOUBLE_EQ(value("l * r + w", {10, 0.5, 2}, {"l", "r", "w"}), 7);
}

TEST(TreeExpression, trigonometry_is_in_degrees) {
  EXPECT_NEAR(value("sin(30)"), 0.5, 1e-15);
  EXPECT_NEAR(value("cos(60)"), 0.5, 1e-15);
  EXPECT_NEAR(value("atan2(1, 1)"), 45, 1e-12);
  EXPECT_NEAR(value("min(3, max(1, 2))"), 2, 0);
  EXPECT_NEAR(value("sqrt(16) + abs(-1) + floor(1.7) + ceil(1.2)"), 8, 0);
}

TEST(TreeExpression, constants_fold_and_open_values_stay_open) {
  const std::vector<NamedConstant> constants = {{"r", {{{ExprOp::Number, 0, 0.5}}}}};
  const std::vector<OpenValue> open = {{"len", 100}};
  const Read folded = read("r * 4 + 1", {}, constants, open);
  ASSERT_TRUE(folded.e);
  ASSERT_EQ(folded.e->steps.size(), 1u);
  EXPECT_DOUBLE_EQ(folded.e->steps[0].value, 3);
  const Read withOpen = read("len * r", {}, constants, open);
  ASSERT_TRUE(withOpen.e);
  EXPECT_FALSE(withOpen.e->isConstant());
  const std::vector<double> openValues = {40};
  EXPECT_DOUBLE_EQ(evaluate(*withOpen.e, {{}, openValues, nullptr}), 20);
}

TEST(TreeExpression, random_is_seeded_and_within_its_range) {
  const Read r = read("random(10, 20)");
  ASSERT_TRUE(r.e);
  TreeRandom a(7), b(7);
  for (int k = 0; k < 100; ++k) {
    const double x = evaluate(*r.e, {{}, {}, &a});
    EXPECT_GE(x, 10);
    EXPECT_LT(x, 20);
    EXPECT_EQ(x, evaluate(*r.e, {{}, {}, &b}));
  }
}

TEST(TreeExpression, mistakes_are_refused_where_they_are) {
  struct Case {
    const char* text;
    int column;
    const char* says;
  } cases[] = {
      {"1 + ", 5, "expected a value"},
      {"2 * (3 + 4", 11, "expected )"},
      {"x + q", 5, "unknown name q"},
      {"foo(1)", 1, "unknown function foo()"},
      {"min(1)", 6, "min() takes 2 values"},
      {"1 = 2", 3, "compare with =="},
      {"1e999", 1, "too large"},
      {"3 $ 4", 3, "left over"},
  };
  for (const Case& c : cases) {
    const Read r = read(c.text, {"x"});
    ASSERT_TRUE(r.error.has_value()) << c.text;
    EXPECT_EQ(r.error->column, c.column) << c.text << ": " << r.error->message;
    EXPECT_NE(r.error->message.find(c.says), std::string::npos) << c.text << ": " << r.error->message;
  }
}

TEST(TreeExpression, hostile_nesting_is_refused_not_a_crash) {
  const std::string deep = std::string(5000, '(') + "1" + std::string(5000, ')');
  const Read r = read(deep);
  ASSERT_TRUE(r.error.has_value());
  EXPECT_NE(r.error->message.find("nested too deeply"), std::string::npos);
  std::string wide = "1";
  for (int k = 0; k < 80; ++k) wide = "x+(" + wide + ")";  // deep stack without deep nesting limits
  const Read w = read(wide, {"x"});
  ASSERT_TRUE(w.error.has_value());
}

}  // namespace
}  // namespace ink
