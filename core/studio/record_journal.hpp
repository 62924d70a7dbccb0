#pragma once
// When each of the project's records (core/io/project_records.hpp) last changed, on a stamp
// that moves by one per change: the autosave asks for the records changed since the stamp it
// last stored, so a pen-up in a 10,000-stroke sheet writes a few records, not the sheet. A
// whole new document (New, Open) changes everything: asked from before that, the answer is
// every record, to replace what is stored.
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace ink {

class RecordJournal {
 public:
  /// The stamp of the latest change (0 before any; the journal starts as replaced at stamp 1).
  std::uint64_t stamp() const { return stamp_; }
  /// The record `key` changed (or is gone) now.
  void touch(std::string key);
  /// Every record changed: the document was replaced.
  void replaceAll();
  /// Whether asking from `since` must rewrite everything (it is from before the last replaceAll).
  bool replacedSince(std::uint64_t since) const { return since < replacedAt_; }
  /// The keys touched after `since`, oldest first (meaningful when !replacedSince(since)).
  std::vector<std::string_view> touchedSince(std::uint64_t since) const;

 private:
  std::uint64_t stamp_ = 1;
  std::uint64_t replacedAt_ = 1;
  std::unordered_map<std::string, std::uint64_t> stampOf_;
  std::map<std::uint64_t, std::string_view> keyAt_;  // each key at its latest stamp (views into stampOf_'s keys)
};

}  // namespace ink
