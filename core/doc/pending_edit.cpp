#include "core/doc/pending_edit.hpp"

namespace ink {

PendingEdit::PendingEdit(const Document& doc, std::string label)
    : label_(std::move(label)), startNextId_(doc.nextId) {
  startOrder_.reserve(doc.strokes.size());
  for (const auto& s : doc.strokes) startOrder_.push_back(s.id);
}

void PendingEdit::replace(Document& doc, std::size_t index, std::vector<Stroke> replacement) {
  if (index >= doc.strokes.size()) return;
  Stroke& old = doc.strokes[index];
  // A stroke this gesture put in is simply dropped; an untouched one is remembered first.
  if (!fresh_.erase(old.id)) originals_.emplace(old.id, old);
  doc.strokes.erase(doc.strokes.begin() + std::ptrdiff_t(index));
  for (auto& s : replacement) fresh_.insert(s.id);
  doc.strokes.insert(doc.strokes.begin() + std::ptrdiff_t(index),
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
  e.nextIdBefore = startNextId_;
  e.nextIdAfter = doc.nextId;
  for (std::size_t i = 0; i < startOrder_.size() && e.removed.size() < originals_.size(); ++i) {
    auto it = originals_.find(startOrder_[i]);
    if (it != originals_.end()) e.removed.push_back({i, it->second});
  }
  for (std::size_t i = 0; i < doc.strokes.size() && e.added.size() < fresh_.size(); ++i)
    if (fresh_.count(doc.strokes[i].id)) e.added.push_back({i, doc.strokes[i]});
  return e;
}

void PendingEdit::revert(Document& doc) const { revertEdit(doc, finish(doc)); }

}  // namespace ink
