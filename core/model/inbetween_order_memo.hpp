#pragma once
// The in-between order (inbetween_order.hpp) remembered. Finding it compares every fading curve
// with every curve, too slow for a crowd of instances every frame; but what the order depends
// on changes rarely as the weights move:
// - which pairs vote how depends only on which extremes contribute (a cell of the grid or
//   triangulation): the pairs fall into a few classes of equal votes;
// - with the weights, each class points one way or gives no constraint; where none of the
//   constraints is dropped, the order follows from those directions alone;
// - where some are dropped, it follows from the directions and from how the classes' strengths
//   rank (a class's strength is the same number for each of its pairs).
// So an order found once is kept under that key and given back whenever the key recurs: the
// same order inbetweenOrder gives, at the cost of weighing the classes.
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/model/inbetween_order.hpp"

namespace ink {

class InbetweenOrderMemo {
 public:
  /// Forgets everything (the facts changed: the cache was built again).
  void clear();
  /// What inbetweenOrder(facts, weights, nearest, out) writes.
  void order(const OrderFacts& facts, const std::vector<ExtremeWeight>& weights, std::size_t nearest,
             std::vector<std::size_t>& out);

 private:
  struct Found {
    bool byStrength = false;          // a constraint was dropped: the order depends on the ranking
    std::vector<std::size_t> order;   // when not
    std::unordered_map<std::string, std::vector<std::size_t>> ranked;  // when so, by ranking
  };
  struct Cell {
    std::vector<std::size_t> extremes;  // the contributing extremes, in the blend's order
    bool fading = false;                // some curve fades here
    std::vector<PairVotes> classes;     // the distinct votes of its pairs that can constrain
    std::unordered_map<std::string, Found> found;  // by nearest extreme and the classes' directions
  };
  Cell& cellOf(const OrderFacts& facts);
  void keep(std::vector<std::size_t>& slot, const std::vector<std::size_t>& order);

  std::vector<Cell> cells_;
  std::size_t kept_ = 0;  // curve indices kept over all cells (bounded)
  // Reused per call.
  std::vector<ExtremeWeight> by_;
  std::vector<PairConstraint> constraints_;
  std::vector<std::uint32_t> ranking_;
  std::string key_, rankKey_;
};

}  // namespace ink
