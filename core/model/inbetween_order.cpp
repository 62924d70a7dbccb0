#include "core/model/inbetween_order.hpp"

#include <algorithm>
#include <cstdint>
#include <queue>

namespace ink {

namespace {

constexpr std::uint32_t kNone = UINT32_MAX;

// "c behind x" constraints over the curves, and the order they leave.
struct Constraints {
  std::size_t n = 0;
  std::vector<std::uint32_t> fadingIndex;        // per curve: its row among the fading ones, or kNone
  std::vector<char> behind;                      // fading rows × n: row c must be drawn behind x
  std::vector<std::vector<std::uint32_t>> ahead;  // per fading row: the curves it must be behind
  std::vector<std::vector<std::uint32_t>> backs;  // per curve: the curves that must be behind it
  std::vector<std::uint32_t> fadingCurve;         // per fading row: the curve

  // Whether `to` can be reached from `from` by following "must be behind" links: only fading
  // curves have any, so the search stays among them.
  bool reaches(std::uint32_t from, std::uint32_t to, std::vector<char>& seen) const {
    std::fill(seen.begin(), seen.end(), 0);
    std::vector<std::uint32_t> stack{from};
    while (!stack.empty()) {
      const std::uint32_t c = stack.back();
      stack.pop_back();
      if (c == to) return true;
      const std::uint32_t row = fadingIndex[c];
      if (row == kNone || seen[row]) continue;
      seen[row] = 1;
      for (std::uint32_t x : ahead[row]) stack.push_back(x);
    }
    return false;
  }

  void add(std::uint32_t c, std::uint32_t x, std::vector<char>& seen) {
    const std::uint32_t row = fadingIndex[c];
    char& bit = behind[std::size_t(row) * n + x];
    if (bit) return;
    if (fadingIndex[x] != kNone && reaches(x, c, seen)) return;  // x must already be behind c
    bit = 1;
    ahead[row].push_back(x);
    backs[x].push_back(c);
  }
};

}  // namespace

void inbetweenOrder(const std::vector<std::vector<std::size_t>>& orders,
                    const std::function<bool(std::size_t curve, std::size_t extreme)>& visible,
                    const std::vector<ExtremeWeight>& weights, std::size_t nearest, std::vector<std::size_t>& out) {
  const std::vector<std::size_t>& base = orders[nearest];
  out.assign(base.begin(), base.end());
  const std::size_t n = base.size();

  // The contributing extremes, heaviest first (ties: the lower index), and the fading curves:
  // hidden in one of them, visible in another.
  std::vector<ExtremeWeight> by;
  for (const ExtremeWeight& w : weights)
    if (w.weight > 0) by.push_back(w);
  if (by.size() < 2) return;
  std::sort(by.begin(), by.end(), [](const ExtremeWeight& a, const ExtremeWeight& b) {
    return a.weight != b.weight ? a.weight > b.weight : a.extreme < b.extreme;
  });
  Constraints k;
  k.n = n;
  k.fadingIndex.assign(n, kNone);
  for (std::size_t c = 0; c < n; ++c) {
    bool shown = false, hidden = false;
    for (const ExtremeWeight& w : by) (visible(c, w.extreme) ? shown : hidden) = true;
    if (shown && hidden) k.fadingIndex[c] = std::uint32_t(k.fadingCurve.size()), k.fadingCurve.push_back(std::uint32_t(c));
  }
  if (k.fadingCurve.empty()) return;
  const std::size_t f = k.fadingCurve.size();
  k.behind.assign(f * n, 0);
  k.ahead.assign(f, {});
  k.backs.assign(n, {});
  std::vector<char> seen(f);

  // Where a curve is hidden, what is visible in front of it covers it: it stays behind that.
  std::vector<std::uint32_t> hiddenHere;
  for (const ExtremeWeight& w : by) {
    hiddenHere.clear();
    for (std::size_t c : orders[w.extreme]) {
      const bool shows = visible(c, w.extreme);
      if (shows)
        for (std::uint32_t h : hiddenHere) k.add(h, std::uint32_t(c), seen);
      else if (k.fadingIndex[c] != kNone)
        hiddenHere.push_back(std::uint32_t(c));
    }
  }

  // Placed from the front: of the curves whose every "must be behind" curve is placed, the one
  // latest in the nearest order goes next, so only the constrained curves move (backwards).
  std::vector<std::uint32_t> place(n);  // per curve: its index in the nearest order
  for (std::size_t i = 0; i < n; ++i) place[base[i]] = std::uint32_t(i);
  std::vector<std::uint32_t> waiting(n, 0);  // per curve: curves it must be behind, not yet placed
  for (std::size_t r = 0; r < f; ++r) waiting[k.fadingCurve[r]] = std::uint32_t(k.ahead[r].size());
  auto later = [&](std::uint32_t a, std::uint32_t b) { return place[a] < place[b]; };
  std::priority_queue<std::uint32_t, std::vector<std::uint32_t>, decltype(later)> ready(later);
  for (std::size_t c = 0; c < n; ++c)
    if (waiting[c] == 0) ready.push(std::uint32_t(c));
  std::size_t at = n;
  while (!ready.empty()) {
    const std::uint32_t c = ready.top();
    ready.pop();
    out[--at] = c;
    for (std::uint32_t b : k.backs[c])
      if (--waiting[b] == 0) ready.push(b);
  }
}

}  // namespace ink
