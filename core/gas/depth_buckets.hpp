#pragma once
// The dissertation's O(n) partial depth sort (9.3.3): particles whose depths lie within one
// user-definable range share a bucket; buckets are counted and laid out back to front (a
// counting sort), particles within a bucket keep their given order. Linear in the particles:
// when the buckets in the depth span outnumber the particles (a tiny range, a few far-apart
// particles) the empty ones are skipped by a radix sort of the bucket numbers (8-bit digits),
// still linear and still exactly these buckets.
#include <cstddef>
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
  /// Steps the last sort took (entries placed + bucket counters touched): linear in the
  /// particles, what the tests check the O(n) claim with.
  std::size_t work() const { return work_; }

 private:
  std::vector<std::uint32_t> counts_, bucketOf_, scratch_, keys_;
  std::size_t work_ = 0;
};

}  // namespace ink
