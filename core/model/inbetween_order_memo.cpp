#include "core/model/inbetween_order_memo.hpp"

#include <algorithm>
#include <cstring>

namespace ink {

namespace {

constexpr std::size_t kMaxExtremes = 16;     // votes are bit sets of the contributing extremes
constexpr std::size_t kMaxClasses = 4096;    // beyond, a cell is not worth remembering
constexpr std::size_t kMaxCells = 256;
constexpr std::size_t kMaxKept = 1u << 20;   // curve indices kept, over all orders (4-8 MB)

std::uint64_t codeOf(const PairVotes& v) {
  return std::uint64_t(v.behind) | std::uint64_t(v.front) << 16 | std::uint64_t(v.coversC) << 32 |
         std::uint64_t(v.coversX) << 33;
}

void append(std::string& key, std::size_t v, std::size_t bytes) {
  for (std::size_t b = 0; b < bytes; ++b) key.push_back(char(v >> (8 * b) & 0xff));
}

}  // namespace

void InbetweenOrderMemo::clear() {
  cells_.clear();
  kept_ = 0;
}

InbetweenOrderMemo::Cell& InbetweenOrderMemo::cellOf(const OrderFacts& facts) {
  for (Cell& cell : cells_)
    if (cell.extremes.size() == by_.size() &&
        std::equal(by_.begin(), by_.end(), cell.extremes.begin(),
                   [](const ExtremeWeight& w, std::size_t e) { return w.extreme == e; }))
      return cell;
  if (cells_.size() == kMaxCells) clear();
  Cell& cell = cells_.emplace_back();
  for (const ExtremeWeight& w : by_) cell.extremes.push_back(w.extreme);
  std::vector<char> fading;
  std::vector<std::uint32_t> fadingList;
  fadingCurves(facts, by_, fading, fadingList);
  cell.fading = !fadingList.empty();
  std::vector<std::uint64_t> codes;
  forEachPair(facts, by_, fading, fadingList, [&](const PairVoter& voter, std::uint32_t, std::uint32_t x) {
    const PairVotes v = voter.votes(x);
    if (v.behind | v.front) codes.push_back(codeOf(v));  // no vote and nothing hidden: no constraint
  });
  std::sort(codes.begin(), codes.end());
  codes.erase(std::unique(codes.begin(), codes.end()), codes.end());
  for (std::uint64_t code : codes)
    cell.classes.push_back({std::uint32_t(code & 0xffff), std::uint32_t(code >> 16 & 0xffff), bool(code >> 32 & 1),
                            bool(code >> 33 & 1)});
  return cell;
}

void InbetweenOrderMemo::keep(std::vector<std::size_t>& slot, const std::vector<std::size_t>& order) {
  slot = order;
  kept_ += order.size();
}

void InbetweenOrderMemo::order(const OrderFacts& facts, const std::vector<ExtremeWeight>& weights,
                               std::size_t nearest, std::vector<std::size_t>& out) {
  by_.clear();
  for (const ExtremeWeight& w : weights)
    if (w.weight > 0) by_.push_back(w);
  if (by_.size() < 2) {
    const std::vector<std::size_t>& base = facts.orders[nearest];
    out.assign(base.begin(), base.end());
    return;
  }
  if (by_.size() > kMaxExtremes) {
    inbetweenOrder(facts, weights, nearest, out);
    return;
  }
  if (kept_ > kMaxKept) clear();
  Cell& cell = cellOf(facts);
  if (!cell.fading) {
    const std::vector<std::size_t>& base = facts.orders[nearest];
    out.assign(base.begin(), base.end());
    return;
  }
  if (cell.classes.size() > kMaxClasses) {
    inbetweenOrder(facts, weights, nearest, out);
    return;
  }

  // The key: the nearest extreme and which way each class points.
  constraints_.resize(cell.classes.size());
  key_.clear();
  append(key_, nearest, sizeof(std::size_t));
  for (std::size_t k = 0; k < cell.classes.size(); ++k) {
    constraints_[k] = constraintOf(cell.classes[k], by_);
    key_.push_back(constraints_[k].strength > 0 ? (constraints_[k].cBehind ? 'b' : 'f') : '-');
  }
  auto [it, added] = cell.found.try_emplace(key_);
  Found& found = it->second;
  if (!added && !found.byStrength) {
    out = found.order;
    return;
  }

  // The ranking: the classes that constrain, strongest first, ties (equal strengths: their
  // pairs are taken in the order of the pairs) as one group of ascending classes.
  ranking_.clear();
  for (std::size_t k = 0; k < constraints_.size(); ++k)
    if (constraints_[k].strength > 0) ranking_.push_back(std::uint32_t(k));
  auto stronger = [&](std::uint32_t a, std::uint32_t b) {
    return constraints_[a].strength != constraints_[b].strength ? constraints_[a].strength > constraints_[b].strength
                                                                : a < b;
  };
  if (added) {
    const bool free = inbetweenOrder(facts, weights, nearest, out);
    found.byStrength = !free;
    if (free) return keep(found.order, out);
  }
  std::sort(ranking_.begin(), ranking_.end(), stronger);
  rankKey_.clear();
  for (std::size_t i = 0; i < ranking_.size(); ++i) {
    const bool tie = i > 0 && constraints_[ranking_[i]].strength == constraints_[ranking_[i - 1]].strength;
    append(rankKey_, ranking_[i] | (tie ? 0u : 0x8000u), 2);  // classes < kMaxClasses: the top bit is free
  }
  auto [r, rankAdded] = found.ranked.try_emplace(rankKey_);
  if (!rankAdded) {
    out = r->second;
    return;
  }
  if (!added) inbetweenOrder(facts, weights, nearest, out);
  keep(r->second, out);
}

}  // namespace ink
