#pragma once
// The memo of a frame's component in-betweens by their quantised key (docs/gas.md, "Memoised
// in-betweens"): every particle looks its key up, 10,000 times a frame, so an open-addressed
// table of a power-of-two size with a multiplicative hash (no division, no node per entry).
#include <cstdint>
#include <vector>

namespace ink {

class InbetweenMemo {
 public:
  /// The index stored under `key`, or stores `next` there; `fresh` tells which.
  std::uint32_t find(std::uint64_t key, std::uint32_t next, bool& fresh) {
    if (2 * (size_ + 1) > slots_.size()) grow();
    const std::uint64_t stored = key + 1;  // 0 marks an empty slot
    for (std::size_t i = home(stored);; i = (i + 1) & mask()) {
      Slot& s = slots_[i];
      if (s.key == stored) {
        fresh = false;
        return s.index;
      }
      if (s.key == 0) {
        s = {stored, next};
        ++size_;
        fresh = true;
        return next;
      }
    }
  }
  void clear() {
    slots_.assign(slots_.size(), Slot{});
    size_ = 0;
  }

 private:
  struct Slot {
    std::uint64_t key = 0;
    std::uint32_t index = 0;
  };
  std::size_t mask() const { return slots_.size() - 1; }
  std::size_t home(std::uint64_t stored) const { return std::size_t((stored * 0x9E3779B97F4A7C15ull) >> shift_) & mask(); }
  void grow() {
    std::vector<Slot> old = std::move(slots_);
    slots_.assign(old.empty() ? 256 : 2 * old.size(), Slot{});
    shift_ = 64;
    for (std::size_t n = slots_.size(); n > 1; n >>= 1) --shift_;
    size_ = 0;
    bool fresh = false;
    for (const Slot& s : old)
      if (s.key) find(s.key - 1, s.index, fresh);
  }

  std::vector<Slot> slots_;
  std::size_t size_ = 0;
  unsigned shift_ = 64;
};

}  // namespace ink
