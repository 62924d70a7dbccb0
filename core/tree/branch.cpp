#include "core/tree/branch.hpp"

#include <algorithm>

namespace ink {

int TreeSkeleton::oldestAge() const {
  int oldest = 0;
  for (const Branch& b : branches) oldest = std::max(oldest, b.age);
  return oldest;
}

int TreeSkeleton::highestOrder() const {
  int highest = 0;
  for (const Branch& b : branches) highest = std::max(highest, b.order);
  return highest;
}

}  // namespace ink
