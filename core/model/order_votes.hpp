#pragma once
// How the contributing extremes vote on the drawing order of a fading curve and another curve
// (the rules: inbetween_order.hpp). A pair's votes depend only on which extremes contribute, not
// on their weights; the weights only turn them into a constraint and its strength. So the
// in-between order is remembered per set of contributing extremes (inbetween_order_memo.hpp).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/model/inbetween.hpp"

namespace ink {

/// What the extremes say about the order of their curves (InbetweenCache builds it).
struct OrderFacts {
  const std::vector<std::vector<std::size_t>>& orders;  // per extreme: every curve index once, back to front
  const std::vector<std::vector<std::uint32_t>>& place;  // per extreme, per curve: its index in orders
  const std::vector<std::vector<char>>& seen;             // per extreme, per curve: present and visible there
  /// Per curve hidden in some extreme: its row in `overlaps`; kNoOverlapRow for the others.
  const std::vector<std::uint32_t>& overlapRow;
  /// Per extreme, overlaps[e][row * curves + other] != 0: both seen there and lying over each
  /// other (curve_overlap.hpp).
  const std::vector<std::vector<char>>& overlaps;
};

inline constexpr std::uint32_t kNoOverlapRow = UINT32_MAX;

/// The votes on a pair (c, x), c a fading curve: bit j of `behind` (`front`) where the j-th
/// contributing extreme draws c behind (in front of) x and that order counts there; whether some
/// contributing extreme shows c hidden under x, seen there (coversC), or x under c (coversX).
struct PairVotes {
  std::uint32_t behind = 0, front = 0;
  bool coversC = false, coversX = false;
};

/// The constraint votes make under weights: `cBehind` (c drawn behind x) or not, strength > 0;
/// no constraint where strength == 0.
struct PairConstraint {
  bool cBehind = false;
  double strength = 0;
};

/// Above any margin of weights: a curve hidden under one seen goes behind it whatever they are.
inline constexpr double kCoveredStrength = 2;

/// `behind` (`front`): the weights of the extremes voting c behind (in front of) x, summed in
/// the blend's order.
inline PairConstraint constraintOf(double behind, double front, bool coversC, bool coversX) {
  // Hidden under a curve seen there: behind it whatever the weights, unless each of the two is
  // hidden under the other somewhere; then the weights decide.
  if (coversC && !coversX) return {true, kCoveredStrength + behind - front};
  if (coversX && !coversC) return {false, kCoveredStrength + front - behind};
  if (behind > front) return {true, behind - front};
  if (front > behind) return {false, front - behind};
  return {};
}

/// The same from votes (at most 32 extremes), `by` the contributing extremes in the blend's order.
inline PairConstraint constraintOf(const PairVotes& v, const std::vector<ExtremeWeight>& by) {
  double behind = 0, front = 0;
  for (std::size_t j = 0; j < by.size(); ++j) {
    if (v.behind >> j & 1u) behind += by[j].weight;
    else if (v.front >> j & 1u) front += by[j].weight;
  }
  return constraintOf(behind, front, v.coversC, v.coversX);
}

/// Reads the votes on the pairs of one fading curve c with every other curve from the facts of
/// the contributing extremes `by` (weights > 0, the blend's order), without a call per pair.
class PairVoter {
 public:
  PairVoter(const OrderFacts& facts, const std::vector<ExtremeWeight>& by)
      : by_(by), rows_(facts.overlapRow), seen_(by.size()), place_(by.size()), overlaps_(by.size()),
        cSeen_(by.size()), cPlace_(by.size()), cOverlaps_(by.size()) {
    for (std::size_t j = 0; j < by.size(); ++j) {
      const std::size_t e = by[j].extreme;
      seen_[j] = facts.seen[e].data();
      place_[j] = facts.place[e].data();
      overlaps_[j] = facts.overlaps[e].empty() ? nullptr : facts.overlaps[e].data();
    }
    n_ = facts.place.empty() ? 0 : facts.place[0].size();
  }

  /// c must be hidden in some extreme (so it has an overlap row).
  void setCurve(std::size_t c) {
    const std::size_t row = std::size_t(rows_[c]) * n_;
    for (std::size_t j = 0; j < by_.size(); ++j) {
      cSeen_[j] = seen_[j][c] != 0;
      cPlace_[j] = place_[j][c];
      cOverlaps_[j] = overlaps_[j] ? overlaps_[j] + row : nullptr;
    }
  }

  /// The votes as bits (at most 32 contributing extremes).
  PairVotes votes(std::size_t x) const {
    PairVotes v;
    visit(x, v.coversC, v.coversX, [&](std::size_t j, bool cFirst) { (cFirst ? v.behind : v.front) |= 1u << j; });
    return v;
  }

  /// The constraint on (c, x) under the weights of `by`, for any number of extremes.
  PairConstraint constraint(std::size_t x) const {
    double behind = 0, front = 0;
    bool coversC = false, coversX = false;
    visit(x, coversC, coversX, [&](std::size_t j, bool cFirst) { (cFirst ? behind : front) += by_[j].weight; });
    return constraintOf(behind, front, coversC, coversX);
  }

 private:
  // vote(j, cFirst) for each extreme where the order of c and x counts: one of the two seen, or
  // both seen and overlapping.
  template <class Vote>
  void visit(std::size_t x, bool& coversC, bool& coversX, Vote vote) const {
    for (std::size_t j = 0; j < by_.size(); ++j) {
      const bool vc = cSeen_[j], vx = seen_[j][x] != 0;
      if (!vc && !vx) continue;
      if (vc && vx && !cOverlaps_[j][x]) continue;
      const bool cFirst = cPlace_[j] < place_[j][x];
      coversC |= !vc && cFirst, coversX |= !vx && !cFirst;
      vote(j, cFirst);
    }
  }

  const std::vector<ExtremeWeight>& by_;
  const std::vector<std::uint32_t>& rows_;
  std::size_t n_ = 0;
  std::vector<const char*> seen_;
  std::vector<const std::uint32_t*> place_;
  std::vector<const char*> overlaps_;
  std::vector<char> cSeen_;
  std::vector<std::uint32_t> cPlace_;
  std::vector<const char*> cOverlaps_;
};

/// The fading curves: seen in one contributing extreme, hidden in another (ascending), and a
/// flag per curve.
inline void fadingCurves(const OrderFacts& facts, const std::vector<ExtremeWeight>& by, std::vector<char>& fading,
                         std::vector<std::uint32_t>& list) {
  const std::size_t n = facts.orders.empty() ? 0 : facts.orders[0].size();
  fading.assign(n, 0);
  list.clear();
  for (std::size_t c = 0; c < n; ++c) {
    bool shown = false, hidden = false;
    for (const ExtremeWeight& w : by) (facts.seen[w.extreme][c] ? shown : hidden) = true;
    if (shown && hidden) fading[c] = 1, list.push_back(std::uint32_t(c));
  }
}

/// Calls pair(voter, c, x) for each pair with a fading curve once, in the order the rules take
/// ties in: by fading curve c ascending, then x ascending (a pair of two fading curves under
/// the smaller).
template <class Pair>
void forEachPair(const OrderFacts& facts, const std::vector<ExtremeWeight>& by, const std::vector<char>& fading,
                 const std::vector<std::uint32_t>& fadingList, Pair pair) {
  PairVoter voter(facts, by);
  const std::size_t n = fading.size();
  for (std::uint32_t c : fadingList) {
    voter.setCurve(c);
    for (std::size_t x = 0; x < n; ++x) {
      if (x == c || (fading[x] && x < c)) continue;
      pair(voter, c, std::uint32_t(x));
    }
  }
}

}  // namespace ink
