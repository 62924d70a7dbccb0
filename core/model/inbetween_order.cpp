#include "core/model/inbetween_order.hpp"

#include <algorithm>
#include <queue>

namespace ink {

namespace {

// "back is drawn behind front", with how strongly the extremes said so.
struct Constraint {
  std::uint32_t back, front;
  double strength;
};

struct Graph {
  std::vector<std::vector<std::uint32_t>> ahead;  // per curve: the curves it must be behind
  std::vector<std::vector<std::uint32_t>> backs;  // per curve: the curves that must be behind it
  std::vector<char> seen;

  // Whether following "must be behind" links from `from` reaches `to`.
  bool reaches(std::uint32_t from, std::uint32_t to) {
    if (ahead[from].empty()) return false;
    std::fill(seen.begin(), seen.end(), 0);
    std::vector<std::uint32_t> stack{from};
    while (!stack.empty()) {
      const std::uint32_t c = stack.back();
      stack.pop_back();
      if (c == to) return true;
      if (seen[c]) continue;
      seen[c] = 1;
      for (std::uint32_t x : ahead[c]) stack.push_back(x);
    }
    return false;
  }

  void add(const Constraint& k) {
    if (reaches(k.front, k.back)) return;  // contradicts a stronger one
    ahead[k.back].push_back(k.front);
    backs[k.front].push_back(k.back);
  }
};

}  // namespace

void inbetweenOrder(const OrderFacts& facts, const std::vector<ExtremeWeight>& weights, std::size_t nearest,
                    std::vector<std::size_t>& out) {
  const std::vector<std::size_t>& base = facts.orders[nearest];
  out.assign(base.begin(), base.end());
  const std::size_t n = base.size();

  std::vector<ExtremeWeight> by;
  for (const ExtremeWeight& w : weights)
    if (w.weight > 0) by.push_back(w);
  if (by.size() < 2) return;

  // The fading curves: hidden in one contributing extreme, visible in another.
  std::vector<char> fading(n, 0);
  std::vector<std::uint32_t> fadingList;
  for (std::size_t c = 0; c < n; ++c) {
    bool shown = false, hidden = false;
    for (const ExtremeWeight& w : by) (facts.visible(c, w.extreme) ? shown : hidden) = true;
    if (shown && hidden) fading[c] = 1, fadingList.push_back(std::uint32_t(c));
  }
  if (fadingList.empty()) return;

  // Each pair with a fading curve once: the extremes' votes.
  std::vector<Constraint> constraints;
  for (std::uint32_t c : fadingList) {
    for (std::size_t x = 0; x < n; ++x) {
      if (x == c || (fading[x] && x < c)) continue;
      double behind = 0, front = 0;          // c behind x, c in front of x
      bool coversC = false, coversX = false;  // somewhere one is hidden under the other, seen
      for (const ExtremeWeight& w : by) {
        const std::size_t e = w.extreme;
        const bool vc = facts.visible(c, e), vx = facts.visible(x, e);
        if (!vc && !vx) continue;
        if (vc && vx && !facts.overlap(c, x, e)) continue;
        const bool cFirst = facts.place[e][c] < facts.place[e][x];
        coversC |= !vc && cFirst, coversX |= !vx && !cFirst;
        (cFirst ? behind : front) += w.weight;
      }
      // Hidden under a curve seen there: behind it whatever the weights, unless each of the two
      // is hidden under the other somewhere; then the weights decide.
      constexpr double kCovered = 2;  // above any margin of weights
      if (coversC && !coversX) constraints.push_back({c, std::uint32_t(x), kCovered + behind - front});
      else if (coversX && !coversC) constraints.push_back({std::uint32_t(x), c, kCovered + front - behind});
      else if (behind > front) constraints.push_back({c, std::uint32_t(x), behind - front});
      else if (front > behind) constraints.push_back({std::uint32_t(x), c, front - behind});
    }
  }
  if (constraints.empty()) return;
  std::stable_sort(constraints.begin(), constraints.end(),
                   [](const Constraint& a, const Constraint& b) { return a.strength > b.strength; });
  Graph g{std::vector<std::vector<std::uint32_t>>(n), std::vector<std::vector<std::uint32_t>>(n), std::vector<char>(n)};
  for (const Constraint& k : constraints) g.add(k);

  // Placed from the front: of the curves whose every "must be behind" curve is placed, the one
  // latest in the nearest order goes next, so only the constrained curves move.
  std::vector<std::uint32_t> place(n);  // per curve: its index in the nearest order
  for (std::size_t i = 0; i < n; ++i) place[base[i]] = std::uint32_t(i);
  std::vector<std::uint32_t> waiting(n);  // per curve: curves it must be behind, not yet placed
  auto later = [&](std::uint32_t a, std::uint32_t b) { return place[a] < place[b]; };
  std::priority_queue<std::uint32_t, std::vector<std::uint32_t>, decltype(later)> ready(later);
  for (std::size_t c = 0; c < n; ++c)
    if ((waiting[c] = std::uint32_t(g.ahead[c].size())) == 0) ready.push(std::uint32_t(c));
  std::size_t at = n;
  while (!ready.empty()) {
    const std::uint32_t c = ready.top();
    ready.pop();
    out[--at] = c;
    for (std::uint32_t b : g.backs[c])
      if (--waiting[b] == 0) ready.push(b);
  }
}

}  // namespace ink
