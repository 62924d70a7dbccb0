#include "core/doc/drawing_journal.hpp"

namespace ink {

namespace {

std::vector<std::uint32_t> positionsOf(const std::vector<IndexedStroke>& list) {
  std::vector<std::uint32_t> out;
  out.reserve(list.size());
  for (const IndexedStroke& s : list) out.push_back(std::uint32_t(s.index));
  return out;
}

std::size_t positionCount(const std::vector<DrawingStep>& steps) {
  std::size_t n = 0;
  for (const DrawingStep& s : steps) n += s.removed.size() + s.added.size();
  return n;
}

}  // namespace

void DrawingJournal::push(Entry e) {
  if (e.known && positionCount(e.steps) > kMaxPositions) {
    e.known = false;
    e.steps.clear();
  }
  entries_.push_back(std::move(e));
  while (entries_.size() > kDepth) entries_.pop_front();
}

void DrawingJournal::unknown(std::uint64_t revision) { push({revision, false, {}, {}, true}); }

void DrawingJournal::steps(std::uint64_t revision, const DrawingRef& drawing, std::vector<DrawingStep> steps) {
  push({revision, true, drawing, std::move(steps), false});
}

void DrawingJournal::edit(std::uint64_t revision, const Edit& e, bool reverted) {
  Entry entry{revision, true, e.target, {}, !e.modelSteps.empty() || !e.stepsBefore.empty()};
  if (e.drawsOnTarget()) {
    DrawingStep s;
    s.removed = positionsOf(reverted ? e.added : e.removed);
    s.added = positionsOf(reverted ? e.removed : e.added);
    entry.steps.push_back(std::move(s));
  }
  push(std::move(entry));
}

void DrawingJournal::recorded(std::uint64_t revision, const Edit& e) {
  Entry entry{revision, true, e.target, {}, !e.modelSteps.empty() || !e.stepsBefore.empty()};
  if (!e.added.empty()) {
    // Over-reported on purpose: a cache rekeys these strokes and finds them as it left them.
    DrawingStep s;
    s.added = positionsOf(e.added);
    s.removed = s.added;
    entry.steps.push_back(std::move(s));
  }
  push(std::move(entry));
}

std::optional<std::vector<DrawingStep>> DrawingJournal::between(const DrawingRef& drawing, std::uint64_t from,
                                                                std::uint64_t to) const {
  std::vector<DrawingStep> out;
  if (from == to) return out;
  // Every revision in (from, to] must be journalled; revisions are journalled one by one.
  if (from > to || entries_.empty() || entries_.front().revision > from + 1 || entries_.back().revision < to)
    return std::nullopt;
  std::uint64_t next = from + 1;
  for (const Entry& e : entries_) {
    if (e.revision <= from) continue;
    if (e.revision > to) break;
    // A revision bumped without a word in the journal: nothing is known.
    if (e.revision != next++ || !e.known) return std::nullopt;
    if (e.modelsChanged && !drawing.isSketch()) return std::nullopt;
    if (e.drawing == drawing) out.insert(out.end(), e.steps.begin(), e.steps.end());
  }
  if (next != to + 1) return std::nullopt;
  return out;
}

}  // namespace ink
