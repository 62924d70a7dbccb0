#include "core/model/inbetween_order.hpp"

#include <algorithm>
#include <cstdint>
#include <queue>

namespace ink {

namespace {

// "back is drawn behind front", with how strongly the extremes said so.
struct Constraint {
  std::uint32_t back, front;
  double strength;
};

// Placed from the front: of the curves whose every "must be behind" curve is placed, the one
// latest in the nearest order goes next, so only the constrained curves move. Returns false if
// the constraints make a cycle (then not every curve is placed). The result depends only on
// what the constraints imply together, not on which of them say it.
bool placeFromFront(const std::vector<std::size_t>& base, const std::vector<Constraint>& taken,
                    std::vector<std::size_t>& out) {
  const std::size_t n = base.size();
  std::vector<std::uint32_t> place(n);  // per curve: its index in the nearest order
  for (std::size_t i = 0; i < n; ++i) place[base[i]] = std::uint32_t(i);
  // Per curve: the curves that must be behind it (one array, a stretch each), and how many
  // curves it must be behind are not placed yet.
  std::vector<std::uint32_t> start(n + 1, 0), backs(taken.size()), waiting(n, 0);
  for (const Constraint& k : taken) ++start[k.front + 1], ++waiting[k.back];
  for (std::size_t c = 0; c < n; ++c) start[c + 1] += start[c];
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for (const Constraint& k : taken) backs[fill[k.front]++] = k.back;

  auto later = [&](std::uint32_t a, std::uint32_t b) { return place[a] < place[b]; };
  std::priority_queue<std::uint32_t, std::vector<std::uint32_t>, decltype(later)> ready(later);
  for (std::size_t c = 0; c < n; ++c)
    if (waiting[c] == 0) ready.push(std::uint32_t(c));
  std::size_t at = n;
  while (!ready.empty()) {
    const std::uint32_t c = ready.top();
    ready.pop();
    out[--at] = c;
    for (std::uint32_t i = start[c]; i < start[c + 1]; ++i)
      if (--waiting[backs[i]] == 0) ready.push(backs[i]);
  }
  return at == 0;
}

// What the constraints taken so far imply, as bit rows: which curves each must be behind
// (directly or through others) and which must be behind it.
class Implied {
 public:
  explicit Implied(std::size_t n) : words_((n + 63) / 64), ahead_(n * words_, 0), behind_(n * words_, 0) {}

  // Takes back-behind-front unless it contradicts what is taken (front must already be behind
  // back); returns whether it adds to it.
  bool take(std::uint32_t back, std::uint32_t front) {
    if (has(behind_, back, front) || has(ahead_, back, front)) return false;
    // Everything behind back (and back) is now behind everything ahead of front (and front).
    std::vector<std::uint64_t> a(row(behind_, back), row(behind_, back) + words_);
    std::vector<std::uint64_t> d(row(ahead_, front), row(ahead_, front) + words_);
    a[back / 64] |= 1ull << (back % 64);
    d[front / 64] |= 1ull << (front % 64);
    forEach(a, [&](std::size_t u) { orInto(row(ahead_, u), d); });
    forEach(d, [&](std::size_t v) { orInto(row(behind_, v), a); });
    return true;
  }

 private:
  std::uint64_t* row(std::vector<std::uint64_t>& m, std::size_t c) { return m.data() + c * words_; }
  bool has(const std::vector<std::uint64_t>& m, std::size_t c, std::size_t other) const {
    return m[c * words_ + other / 64] >> (other % 64) & 1u;
  }
  void orInto(std::uint64_t* to, const std::vector<std::uint64_t>& from) const {
    for (std::size_t w = 0; w < words_; ++w) to[w] |= from[w];
  }
  template <class Each>
  void forEach(const std::vector<std::uint64_t>& bits, Each each) const {
    for (std::size_t w = 0; w < words_; ++w)
      for (std::uint64_t b = bits[w]; b; b &= b - 1) each(w * 64 + std::size_t(__builtin_ctzll(b)));
  }

  std::size_t words_;
  std::vector<std::uint64_t> ahead_, behind_;
};

}  // namespace

bool inbetweenOrder(const OrderFacts& facts, const std::vector<ExtremeWeight>& weights, std::size_t nearest,
                    std::vector<std::size_t>& out) {
  const std::vector<std::size_t>& base = facts.orders[nearest];
  out.assign(base.begin(), base.end());

  std::vector<ExtremeWeight> by;
  for (const ExtremeWeight& w : weights)
    if (w.weight > 0) by.push_back(w);
  if (by.size() < 2) return true;

  std::vector<char> fading;
  std::vector<std::uint32_t> fadingList;
  fadingCurves(facts, by, fading, fadingList);
  if (fadingList.empty()) return true;

  // Each pair with a fading curve once: the extremes' votes.
  std::vector<Constraint> constraints;
  forEachPair(facts, by, fading, fadingList, [&](const PairVoter& voter, std::uint32_t c, std::uint32_t x) {
    const PairConstraint k = voter.constraint(x);
    if (k.strength > 0) constraints.push_back(k.cBehind ? Constraint{c, x, k.strength} : Constraint{x, c, k.strength});
  });
  if (constraints.empty()) return true;
  // Together without a cycle: every one is taken, whatever the order they are taken in.
  if (placeFromFront(base, constraints, out)) return true;

  std::stable_sort(constraints.begin(), constraints.end(),
                   [](const Constraint& a, const Constraint& b) { return a.strength > b.strength; });
  Implied implied(base.size());
  std::vector<Constraint> taken;
  for (const Constraint& k : constraints)
    if (implied.take(k.back, k.front)) taken.push_back(k);
  placeFromFront(base, taken, out);
  return false;
}

}  // namespace ink
