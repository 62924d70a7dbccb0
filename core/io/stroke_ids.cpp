#include "core/io/stroke_ids.hpp"

#include <algorithm>

namespace ink::io {

namespace {
// N of an id spelt exactly "s<N>" (decimal, no leading zero), as newStrokeId makes them.
bool freshIdNumber(const std::string& id, std::uint64_t& n) {
  if (id.size() < 2 || id.size() > 20 || id[0] != 's' || id[1] == '0') return false;
  n = 0;
  for (std::size_t i = 1; i < id.size(); ++i) {
    if (id[i] < '0' || id[i] > '9') return false;
    std::uint64_t d = std::uint64_t(id[i] - '0');
    if (n > (UINT64_MAX - d) / 10) return false;
    n = n * 10 + d;
  }
  return true;
}
}  // namespace

std::uint64_t safeNextId(const std::vector<Stroke>& strokes, std::uint64_t claimed) {
  std::uint64_t next = std::max<std::uint64_t>(claimed, 1);
  for (const Stroke& s : strokes) {
    std::uint64_t n;
    if (freshIdNumber(s.id, n) && n < kMaxNextId) next = std::max(next, n + 1);
  }
  return std::min(next, kMaxNextId);
}

}  // namespace ink::io
