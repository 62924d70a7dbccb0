#include "core/studio/record_journal.hpp"

namespace ink {

void RecordJournal::touch(std::string key) {
  const std::uint64_t now = ++stamp_;
  auto [it, fresh] = stampOf_.try_emplace(std::move(key), now);
  if (!fresh) {
    keyAt_.erase(it->second);
    it->second = now;
  }
  keyAt_.emplace(now, it->first);
}

void RecordJournal::replaceAll() {
  replacedAt_ = ++stamp_;
  // Asked from before this the answer is everything, and from after only later touches.
  stampOf_.clear();
  keyAt_.clear();
}

std::vector<std::string_view> RecordJournal::touchedSince(std::uint64_t since) const {
  std::vector<std::string_view> keys;
  for (auto it = keyAt_.upper_bound(since); it != keyAt_.end(); ++it) keys.push_back(it->second);
  return keys;
}

}  // namespace ink
