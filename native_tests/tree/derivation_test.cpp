// Deriving: parallel rewriting, parameters and conditions, contexts with branches and ignored
// symbols, stochastic choice by seed, open values, communication modules, depth and the limit.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "core/tree/environment.hpp"
#include "native_tests/tree/tree_fixtures.hpp"

namespace ink {
namespace {

using tree_test::derived;
using tree_test::rules;

TEST(Derivation, algae_rewrites_every_module_in_parallel) {
  // Lindenmayer's algae (ABOP 1.2): lengths follow the Fibonacci numbers.
  const char* algae = "axiom: A\ndepth: 5\nA -> AB\nB -> A\n";
  EXPECT_EQ(derived(algae), "ABAABABAABAAB");
  DeriveOptions zero;
  zero.depth = 0;
  EXPECT_EQ(derived(algae, zero), "A");
}

TEST(Derivation, the_koch_curve_and_symbols_without_rules_stay) {
  EXPECT_EQ(derived("axiom: F\ndepth: 2\nF -> F+F-F\n"), "F+F-F+F+F-F-F+F-F");
}

TEST(Derivation, parameters_and_conditions_choose_and_compute) {
  // ABOP 1.10's example: A(x,y) with conditions on the parameters.
  const char* text =
      "axiom: B(2) A(4, 4)\n"
      "depth: 1\n"
      "A(x, y) : y <= 3 -> A(x * 2, x + y)\n"
      "A(x, y) : y > 3 -> B(x) A(x / y, 0)\n"
      "B(x) : x < 1 -> C\n"
      "B(x) : x >= 1 -> B(x - 1)\n";
  EXPECT_EQ(derived(text), "B(1)B(4)A(1,0)");
  DeriveOptions two;
  two.depth = 2;
  EXPECT_EQ(derived(text, two), "B(0)B(3)A(2,1)");
}

TEST(Derivation, the_first_matching_rule_wins) {
  EXPECT_EQ(derived("axiom: A(5)\nA(x) : x > 1 -> B\nA(x) -> C\n"), "B");
  EXPECT_EQ(derived("axiom: A(0)\nA(x) : x > 1 -> B\nA(x) -> C\n"), "C");
  // A parameter count that differs never matches.
  EXPECT_EQ(derived("axiom: A(1, 2) A(3)\nA(x) -> C\n"), "A(1,2)C");
}

TEST(Derivation, an_empty_successor_deletes_the_module) {
  EXPECT_EQ(derived("axiom: ABA\nB ->\n"), "AA");
}

TEST(Derivation, contexts_match_neighbours_on_both_sides) {
  // A signal travelling right, one module a step (ABOP 1.8).
  const char* signal = "axiom: BAAAA\ndepth: 3\nB < A -> B\nB -> A\n";
  EXPECT_EQ(derived(signal), "AAABA");
  EXPECT_EQ(derived("axiom: ABC\nA < B > C -> X\n"), "AXC");
  EXPECT_EQ(derived("axiom: ABD\nA < B > C -> X\n"), "ABD");
  // Context parameters are bound before the predecessor's: lc, pred, rc.
  EXPECT_EQ(derived("axiom: A(1) B(10) C(100)\nA(a) < B(b) > C(c) -> X(a + 2 * b + 3 * c)\n"), "A(1)X(321)C(100)");
}

TEST(Derivation, a_left_context_skips_side_branches_back_to_the_axis) {
  // C's left neighbour on its axis is A: the branch [B] beside it is skipped.
  EXPECT_EQ(derived("axiom: A[B]C\nA < C -> X\n"), "A[B]X");
  // B in its branch sees A, where the branch starts.
  EXPECT_EQ(derived("axiom: A[B]C\nA < B -> Y\n"), "A[Y]C");
  // But C does not see B.
  EXPECT_EQ(derived("axiom: A[B]C\nB < C -> X\n"), "A[B]C");
}

TEST(Derivation, a_right_context_skips_branches_it_does_not_enter) {
  EXPECT_EQ(derived("axiom: A[B]C\nA > C -> X\n"), "X[B]C");
  EXPECT_EQ(derived("axiom: A[B]C\nA > [B]C -> X\n"), "X[B]C");
  EXPECT_EQ(derived("axiom: A[B]C\nA > [C] -> X\n"), "A[B]C");
  // A module at a branch's end has no right neighbour there.
  EXPECT_EQ(derived("axiom: A[B]C\nB > C -> X\n"), "A[B]C");
}

TEST(Derivation, ignored_symbols_are_transparent_to_contexts) {
  EXPECT_EQ(derived("axiom: A+-B\nA < B -> X\n"), "A+-B");
  EXPECT_EQ(derived("axiom: A+-B\nignore: + -\nA < B -> X\n"), "A+-X");
  EXPECT_EQ(derived("axiom: A+-B\nignore: + -\nA > B -> X\n"), "X+-B");
}

TEST(Derivation, the_same_seed_gives_the_same_string_another_seed_another) {
  // ABOP fig. 1.27's stochastic rules.
  const char* text =
      "axiom: F\ndepth: 4\n"
      "F -> F[+F]F[-F]F : 1\n"
      "F -> F[+F]F : 1\n"
      "F -> F[-F]F : 1\n";
  DeriveOptions a;
  a.seed = 1;
  const std::string first = derived(text, a);
  EXPECT_EQ(derived(text, a), first);
  std::set<std::string> seen;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    DeriveOptions o;
    o.seed = seed;
    seen.insert(derived(text, o));
  }
  EXPECT_GE(seen.size(), 6u) << "eight seeds give different plants";
}

TEST(Derivation, stochastic_rules_are_chosen_in_proportion_to_their_probability) {
  const LSystem s = rules("axiom: A\nA -> B : 1\nA -> C : 3\nA -> D : 0\n");
  std::map<std::string, int> counts;
  for (std::uint64_t seed = 0; seed < 4000; ++seed) {
    DeriveOptions o;
    o.seed = seed;
    ++counts[derive(s, o).value().text()];
  }
  EXPECT_EQ(counts.count("D"), 0u);
  EXPECT_NEAR(counts["B"] / 4000.0, 0.25, 0.03);
  EXPECT_NEAR(counts["C"] / 4000.0, 0.75, 0.03);
}

TEST(Derivation, the_random_stream_is_our_own_and_fixed) {
  // SplitMix64 of seed 0: the first outputs are published test values of the algorithm.
  TreeRandom r(0);
  EXPECT_EQ(r.next(), 0xE220A8397B1DCDAFull);
  EXPECT_EQ(r.next(), 0x6E789E6AA1B965F4ull);
  EXPECT_EQ(r.next(), 0x06C45D188009454Full);
  // So a stochastic derivation is the same on every platform. Both strings below were computed
  // apart from this code, by a Python SplitMix64 of a few lines: B when 2 * uniform < 1, else C;
  // 100 * (first output of seed 42 >> 11) / 2^53.
  DeriveOptions o;
  o.seed = 42;
  EXPECT_EQ(derived("axiom: AAAAAAAA\nA -> B : 1\nA -> C : 1\n", o), "CBBBBCBC");
  EXPECT_EQ(derived("axiom: A(0)\nA(x) -> A(random(0, 100))\n", o), "A(74.15648787718233)");
}

TEST(Derivation, a_deterministic_rule_before_a_stochastic_one_wins_always) {
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    DeriveOptions o;
    o.seed = seed;
    EXPECT_EQ(derived("axiom: A\nA -> X\nA -> B : 1\nA -> C : 1\n", o), "X");
    const std::string s = derived("axiom: A\nA -> B : 1\nA -> X\nA -> C : 1\n", o);
    EXPECT_TRUE(s == "B" || s == "C") << s;
  }
}

TEST(Derivation, open_values_take_the_callers_numbers_or_their_defaults) {
  const char* text = "open len = 10\nopen turn = 30\naxiom: A\nA -> F(len) +(turn)\n";
  EXPECT_EQ(derived(text), "F(10)+(30)");
  DeriveOptions o;
  o.open = {{"len", 55}};
  EXPECT_EQ(derived(text, o), "F(55)+(30)");
  o.open = {{"height", 1}};
  EXPECT_EQ(derived(text, o), "refused: the rules have no open value height (they have len, turn)");
  o.open = {{"len", NAN}};
  EXPECT_EQ(derived(text, o), "refused: the open value len is not a finite number");
}

TEST(Derivation, communication_modules_take_the_environments_answer_each_step) {
  // The environment answers ?E with how high the turtle is (-y is up): the apex grows while it
  // is below 25 px, then stops, as a plant under a ceiling (Mech & Prusinkiewicz 96).
  const LSystem s = rules("axiom: A ?E(0)\ndepth: 8\nstep: 10\nA > ?E(h) : h < 25 -> F A\n?E(h) -> ?E(h)\n");
  int asked = 0;
  DeriveOptions o;
  o.environment = turtleEnvironment(s.turtle, [&](char letter, const TurtlePose& pose, std::span<double> params) {
    EXPECT_EQ(letter, 'E');
    ++asked;
    params[0] = -pose.position.y;
  });
  const auto out = derive(s, o);
  ASSERT_TRUE(out.ok()) << out.error();
  EXPECT_EQ(out.value().text(), "FFFA?E(30)");
  EXPECT_EQ(asked, 9) << "before the first step and after each of the 8";
}

TEST(Derivation, a_string_past_the_module_limit_stops_with_a_message) {
  DeriveOptions o;
  o.depth = 40;
  const std::string r = derived("axiom: A\nA -> AA\n", o);
  EXPECT_EQ(r, "refused: the derivation stopped at step 18 of 40: the string would pass the limit of 250,000 modules "
               "(lower the depth, or raise the limit)");
  o.moduleLimit = 10;
  o.depth = 3;
  EXPECT_EQ(derived("axiom: A\nA -> AA\n", o), "AAAAAAAA");
  o.depth = 4;
  EXPECT_NE(derived("axiom: A\nA -> AA\n", o).find("step 4 of 4"), std::string::npos);
}

TEST(Derivation, an_absurd_module_limit_is_refused) {
  DeriveOptions o;
  o.moduleLimit = std::size_t(-1);
  EXPECT_EQ(derived("axiom: A\n", o), "refused: the module limit is from 1 to 5,000,000");
  o.moduleLimit = 0;
  EXPECT_EQ(derived("axiom: A\n", o), "refused: the module limit is from 1 to 5,000,000");
}

TEST(Derivation, a_depth_out_of_range_is_refused) {
  DeriveOptions o;
  o.depth = 101;
  EXPECT_EQ(derived("axiom: A\n", o), "refused: the depth is a whole number from 0 to 100");
  o.depth = -1;
  EXPECT_EQ(derived("axiom: A\n", o), "refused: the depth is a whole number from 0 to 100");
}

TEST(Derivation, not_a_number_in_a_condition_or_probability_never_breaks_the_choice) {
  EXPECT_EQ(derived("axiom: A(0)\nA(x) : 0 / x > 1 -> B\nA(x) -> C\n"), "C");
  EXPECT_EQ(derived("axiom: A(0)\nA(x) : 0 / x -> B\nA(x) -> C\n"), "C") << "a condition that is NaN is false";
  EXPECT_EQ(derived("axiom: A(0)\nA(x) : 1 / x -> B\nA(x) -> C\n"), "B") << "infinity is not 0: true";
  EXPECT_EQ(derived("axiom: A(0)\nA(x) -> B : 0 / x\nA(x) -> C : 1\n"), "C");
}

}  // namespace
}  // namespace ink
