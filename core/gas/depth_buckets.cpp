#include "core/gas/depth_buckets.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace ink {
namespace {

constexpr double kLastBucket = 4294967294.0;  // bucket numbers fit 32 bits

}  // namespace

void DepthBuckets::sort(const std::vector<double>& depth, double range, std::vector<std::uint32_t>& order) {
  const std::size_t n = depth.size();
  order.resize(n);
  bucketOf_.assign(n, 0);
  work_ = n;
  std::iota(order.begin(), order.end(), 0u);
  if (n == 0 || !(range > 0) || !std::isfinite(range)) return;

  double deepest = -INFINITY, nearest = INFINITY;
  for (double d : depth)
    if (std::isfinite(d)) deepest = std::max(deepest, d), nearest = std::min(nearest, d);
  if (!std::isfinite(deepest)) return;

  // Bucket 0 holds the deepest; not-a-number and +infinity go to the back, -infinity to the front.
  auto bucket = [&](double d) -> std::uint32_t {
    return std::uint32_t(std::clamp(std::floor((deepest - d) / range), 0.0, kLastBucket));
  };
  const std::uint32_t last = bucket(nearest);
  keys_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double d = depth[i];
    keys_[i] = std::isfinite(d) ? bucket(d) : (d < 0 ? last : 0u);
  }

  scratch_.resize(n);
  if (std::size_t(last) < 2 * n + 256) {
    // One counting pass over the buckets of the span.
    counts_.assign(std::size_t(last) + 2, 0);
    for (std::uint32_t k : keys_) ++counts_[k + 1];
    for (std::size_t b = 1; b < counts_.size(); ++b) counts_[b] += counts_[b - 1];
    for (std::uint32_t i = 0; i < n; ++i) order[counts_[keys_[i]]++] = i;
    work_ += n + 2 * counts_.size();
  } else {
    // Sparse: least significant digit first, each pass stable, as many passes as the digits of
    // the last bucket number.
    for (unsigned shift = 0; shift < 32 && (std::uint64_t(last) >> shift) != 0; shift += 8) {
      counts_.assign(257, 0);
      for (std::uint32_t i : order) ++counts_[((keys_[i] >> shift) & 255u) + 1];
      for (std::size_t b = 1; b < counts_.size(); ++b) counts_[b] += counts_[b - 1];
      for (std::uint32_t i : order) scratch_[counts_[(keys_[i] >> shift) & 255u]++] = i;
      order.swap(scratch_);
      work_ += 2 * n + 2 * counts_.size();
    }
  }
  for (std::size_t k = 0; k < n; ++k) bucketOf_[k] = keys_[order[k]];
  work_ += n;
}

}  // namespace ink
