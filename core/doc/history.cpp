#include "core/doc/history.hpp"

#include <algorithm>

namespace ink {

History::History(std::size_t depth) : depth_(std::max<std::size_t>(depth, 1)) {}

void History::commit(Document& doc, Edit edit) {
  if (edit.empty() && edit.nextIdBefore == edit.nextIdAfter) return;
  applyEdit(doc, edit);
  recordApplied(std::move(edit));
}

void History::record(Edit edit) {
  journal_.recorded(++revision_, edit);
  push(std::move(edit));
}

void History::recordApplied(Edit edit) {
  journal_.edit(++revision_, edit, false);
  push(std::move(edit));
}

void History::push(Edit edit) {
  if (observer_) observer_(edit);
  redo_.clear();
  undo_.push_back(std::move(edit));
  while (undo_.size() > depth_) undo_.pop_front();
}

bool History::undo(Document& doc) {
  if (undo_.empty()) return false;
  revertEdit(doc, undo_.back());
  if (observer_) observer_(undo_.back());
  redo_.push_back(std::move(undo_.back()));
  undo_.pop_back();
  journal_.edit(++revision_, redo_.back(), true);
  return true;
}

bool History::redo(Document& doc) {
  if (redo_.empty()) return false;
  applyEdit(doc, redo_.back());
  if (observer_) observer_(redo_.back());
  undo_.push_back(std::move(redo_.back()));
  redo_.pop_back();
  journal_.edit(++revision_, undo_.back(), false);
  return true;
}

std::string History::undoLabel() const { return undo_.empty() ? std::string() : undo_.back().label; }
std::string History::redoLabel() const { return redo_.empty() ? std::string() : redo_.back().label; }

std::size_t History::bytes() const {
  std::size_t n = 0;
  for (const Edit& e : undo_) n += e.bytes();
  for (const Edit& e : redo_) n += e.bytes();
  return n;
}

void History::clear() {
  undo_.clear();
  redo_.clear();
  journal_.unknown(++revision_);
}

}  // namespace ink
