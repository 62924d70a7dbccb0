// The remembered in-between order is the order the rule gives (inbetween_order.hpp), whatever
// the extremes say and however the weights move: random orders, hidden curves and overlaps,
// queries repeated, weights tied, and contradicting extremes (where constraints are dropped and
// the order depends on how strong each is).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "core/model/inbetween_cache.hpp"
#include "core/model/inbetween_order_memo.hpp"
#include "native_tests/model/model_fixtures.hpp"

namespace ink {
namespace {

// Facts of `extremes` extremes of `n` curves: each extreme's order shuffled (or kept), curves
// hidden with probability `hide`, pairs overlapping (the same either way) with probability `over`.
struct RandomFacts {
  std::vector<std::vector<std::size_t>> orders;
  std::vector<std::vector<std::uint32_t>> place;
  std::vector<std::vector<char>> seen;
  std::vector<std::uint32_t> rows;
  std::vector<std::vector<char>> overlaps;

  RandomFacts(std::mt19937& rng, std::size_t n, std::size_t extremes, double hide, double over)
      : orders(extremes), place(extremes, std::vector<std::uint32_t>(n)), seen(extremes, std::vector<char>(n)),
        rows(n, kNoOverlapRow), overlaps(extremes) {
    std::uniform_real_distribution<double> unit(0, 1);
    for (std::size_t e = 0; e < extremes; ++e) {
      for (std::size_t c = 0; c < n; ++c) orders[e].push_back(c);
      if (rng() % 3) std::shuffle(orders[e].begin(), orders[e].end(), rng);
      for (std::size_t i = 0; i < n; ++i) place[e][orders[e][i]] = std::uint32_t(i);
      for (std::size_t c = 0; c < n; ++c) seen[e][c] = unit(rng) > hide;
    }
    std::uint32_t hiddenSomewhere = 0;
    for (std::size_t c = 0; c < n; ++c)
      for (std::size_t e = 0; e < extremes; ++e)
        if (!seen[e][c]) {
          rows[c] = hiddenSomewhere++;
          break;
        }
    if (hiddenSomewhere == 0) return;
    std::vector<char> pairs(n * n * extremes);
    for (std::size_t e = 0; e < extremes; ++e)
      for (std::size_t a = 0; a < n; ++a)
        for (std::size_t b = a + 1; b < n; ++b)
          pairs[(e * n + a) * n + b] = pairs[(e * n + b) * n + a] = seen[e][a] && seen[e][b] && unit(rng) < over;
    for (std::size_t e = 0; e < extremes; ++e) {
      overlaps[e].assign(std::size_t(hiddenSomewhere) * n, 0);
      for (std::size_t a = 0; a < n; ++a)
        if (rows[a] != kNoOverlapRow)
          for (std::size_t b = 0; b < n; ++b) overlaps[e][rows[a] * n + b] = pairs[(e * n + a) * n + b];
    }
  }
  OrderFacts facts() const { return {orders, place, seen, rows, overlaps}; }
};

TEST(InbetweenOrderMemo, gives_the_order_the_rule_gives_for_random_extremes_and_weights) {
  std::mt19937 rng(19);
  std::uniform_real_distribution<double> unit(0, 1);
  int queries = 0, remembered = 0, dropped = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const std::size_t n = 2 + rng() % 40, extremes = 2 + rng() % 6;
    const RandomFacts facts(rng, n, extremes, 0.05 + 0.5 * unit(rng), unit(rng));
    InbetweenOrderMemo memo;
    std::vector<std::vector<ExtremeWeight>> asked;
    for (int q = 0; q < 60; ++q) {
      std::vector<ExtremeWeight> w;
      if (q >= 20 && rng() % 2) {
        w = asked[rng() % asked.size()];  // the same query again, or the same cell reweighted
        if (rng() % 2)
          for (ExtremeWeight& x : w) x.weight *= 0.5 + unit(rng);
      } else {
        std::vector<std::size_t> which(extremes);
        for (std::size_t e = 0; e < extremes; ++e) which[e] = e;
        std::shuffle(which.begin(), which.end(), rng);
        const std::size_t m = 2 + rng() % std::min<std::size_t>(3, extremes - 1);
        const int kind = int(rng() % 4);  // ties, small integers (ties and zeros), any
        for (std::size_t j = 0; j < m; ++j)
          w.push_back({which[j], kind == 0 ? 1.0 : kind == 1 ? double(rng() % 4) : unit(rng)});
      }
      double sum = 0;
      for (const ExtremeWeight& x : w) sum += x.weight;
      if (!(sum > 0)) continue;
      for (ExtremeWeight& x : w) x.weight /= sum;
      asked.push_back(w);
      const std::size_t nearest = w[rng() % w.size()].extreme;
      std::vector<std::size_t> rule, kept, again;
      dropped += !inbetweenOrder(facts.facts(), w, nearest, rule);
      memo.order(facts.facts(), w, nearest, kept);
      memo.order(facts.facts(), w, nearest, again);  // now certainly from memory
      ASSERT_EQ(kept, rule) << "trial " << trial << ", query " << q;
      ASSERT_EQ(again, rule) << "trial " << trial << ", query " << q;
      ++queries;
      remembered += q >= 20;
    }
  }
  EXPECT_GT(dropped, queries / 10);  // the contradicting case is well covered
  EXPECT_GT(remembered, 1000);
}

Stroke square(std::string id, double x, double y, bool visible = true) {
  Stroke s = test::strokeThrough(std::move(id), {{x, y}, {x + 40, y}, {x + 40, y + 40}, {x, y + 40}, {x, y}}, 0.0);
  s.closed = true;
  s.style.fill = Rgba{0.8f, 0.7f, 0.5f, 1.0f};
  s.visible = visible;
  return s;
}

std::string orderOf(const std::vector<Stroke>& d) {
  std::string out;
  for (const Stroke& s : d) out += (out.empty() ? "" : ",") + s.id;
  return out;
}

TEST(InbetweenOrderMemo, a_cache_built_again_forgets_the_orders_of_the_model_before) {
  // The same cells and weights in both models, the side's hiding extreme sorted differently:
  // the rebuilt cache must not give the first model's order back from memory.
  auto model = [](bool sideInFrontWhereHidden) {
    Model m = makeModel("m", "M");
    m.extremes.push_back(test::extremeAt("a", {0, 0}, {square("front", 0, 0), square("side", 30, 0)}));
    std::vector<Stroke> turned = {square("front", 0, 0), square("side", 10, 0, false)};
    if (!sideInFrontWhereHidden) std::swap(turned[0], turned[1]);
    m.extremes.push_back(test::extremeAt("b", {90, 0}, turned));
    return m;
  };
  InbetweenCache cache;
  std::vector<Stroke> d;
  cache.build(model(false));
  cache.evaluate({30, 0}, d);
  EXPECT_EQ(orderOf(d), "side,front");  // hidden under the front at yaw 90: behind it
  cache.build(model(true));
  cache.evaluate({30, 0}, d);
  EXPECT_EQ(orderOf(d), "front,side");  // left in front where hidden: fades in front
}

}  // namespace
}  // namespace ink
