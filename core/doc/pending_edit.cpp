#include "core/doc/pending_edit.hpp"

namespace ink {

PendingEdit::PendingEdit(const Document& doc, std::string label)
    : PendingEdit(doc, DrawingRef{}, std::move(label)) {}

PendingEdit::PendingEdit(const Document& doc, DrawingRef target, std::string label)
    : label_(std::move(label)), target_(std::move(target)), startNextId_(doc.nextId) {
  if (const std::vector<Stroke>* d = drawingOf(doc, target_)) {
    startOrder_.reserve(d->size());
    for (const auto& s : *d) startOrder_.push_back(s.id);
  }
}

void PendingEdit::replace(Document& doc, std::size_t index, std::vector<Stroke> replacement) {
  std::vector<Stroke>* d = drawingOf(doc, target_);
  if (!d || index >= d->size()) return;
  std::vector<Stroke>& strokes = *d;
  Stroke& old = strokes[index];
  // A stroke this gesture put in is simply dropped; an untouched one is remembered first.
  if (!fresh_.erase(old.id)) originals_.emplace(old.id, old);
  strokes.erase(strokes.begin() + std::ptrdiff_t(index));
  for (auto& s : replacement) fresh_.insert(s.id);
  strokes.insert(strokes.begin() + std::ptrdiff_t(index),
                     std::make_move_iterator(replacement.begin()),
                     std::make_move_iterator(replacement.end()));
}

const Stroke* PendingEdit::original(const std::string& id) const {
  auto it = originals_.find(id);
  return it == originals_.end() ? nullptr : &it->second;
}

Edit PendingEdit::finish(const Document& doc) const {
  Edit e;
  e.label = label_;
  e.target = target_;
  e.nextIdBefore = startNextId_;
  e.nextIdAfter = doc.nextId;
  for (std::size_t i = 0; i < startOrder_.size() && e.removed.size() < originals_.size(); ++i) {
    auto it = originals_.find(startOrder_[i]);
    if (it != originals_.end()) e.removed.push_back({i, it->second});
  }
  const std::vector<Stroke>* d = drawingOf(doc, target_);
  if (!d) return e;
  for (std::size_t i = 0; i < d->size() && e.added.size() < fresh_.size(); ++i)
    if (fresh_.count((*d)[i].id)) e.added.push_back({i, (*d)[i]});
  return e;
}

void PendingEdit::revert(Document& doc) const { revertEdit(doc, finish(doc)); }

}  // namespace ink
