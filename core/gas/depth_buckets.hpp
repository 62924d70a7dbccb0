#pragma once
// The dissertation's O(n) partial depth sort (9.3.3): particles whose depths lie within one
// user-definable range share a bucket; buckets are counted and laid out back to front (a
// counting sort), particles within a bucket keep their given order. Linear in the particles
// and the buckets; the bucket count is bounded by the particle count.
#include <cstdint>
#include <vector>

namespace ink {

class DepthBuckets {
 public:
  /// Sorts indices 0..depth.size()-1 deepest bucket first into `order`; `bucketOf[i]` of the
  /// result's k-th entry is its bucket (0 the deepest). `range` <= 0 or not finite: one bucket.
  void sort(const std::vector<double>& depth, double range, std::vector<std::uint32_t>& order);
  /// The bucket of order[k] after the last sort (non-decreasing along the order).
  const std::vector<std::uint32_t>& bucketOf() const { return bucketOf_; }

 private:
  std::vector<std::uint32_t> counts_, bucketOf_, scratch_;
};

}  // namespace ink
