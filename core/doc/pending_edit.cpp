#include "core/doc/pending_edit.hpp"

#include <algorithm>
#include <iterator>

namespace ink {

namespace {

auto byPlace = [](const std::pair<std::uint32_t, std::string>& a, std::uint32_t place) { return a.first < place; };

}  // namespace

PendingEdit::PendingEdit(const Document& doc, std::string label)
    : PendingEdit(doc, DrawingRef{}, std::move(label)) {}

PendingEdit::PendingEdit(const Document& doc, DrawingRef target, std::string label)
    : label_(std::move(label)), target_(std::move(target)), startNextId_(doc.nextId) {}

std::uint32_t PendingEdit::startIndexOf(std::size_t index) const {
  // Before it now: the untouched strokes before it at the start, and strokes put in. Before it
  // at the start: those untouched ones and the originals taken out.
  const auto freshBefore = std::lower_bound(fresh_.begin(), fresh_.end(), std::uint32_t(index), byPlace) - fresh_.begin();
  std::uint32_t place = std::uint32_t(index - std::size_t(freshBefore));
  for (const auto& t : taken_) {
    if (t.first > place) break;
    ++place;
  }
  return place;
}

void PendingEdit::replace(Document& doc, std::size_t index, std::vector<Stroke> replacement) {
  std::vector<Stroke>* d = drawingOf(doc, target_);
  if (!d || index >= d->size()) return;
  std::vector<Stroke>& strokes = *d;
  Stroke& old = strokes[index];
  const std::uint32_t at = std::uint32_t(index), count = std::uint32_t(replacement.size());
  // A stroke this gesture put in is simply dropped; an untouched one is remembered first.
  auto f = std::lower_bound(fresh_.begin(), fresh_.end(), at, byPlace);
  if (f != fresh_.end() && f->first == at) {
    f = fresh_.erase(f);
  } else {
    const std::uint32_t start = startIndexOf(index);
    taken_.insert(std::lower_bound(taken_.begin(), taken_.end(), start, byPlace), {start, old.id});
    originals_.emplace(old.id, old);
  }
  for (auto k = f; k != fresh_.end(); ++k) k->first = k->first + count - 1;
  std::vector<std::pair<std::uint32_t, std::string>> put;
  for (std::uint32_t k = 0; k < count; ++k) put.push_back({at + k, replacement[k].id});
  fresh_.insert(f, std::make_move_iterator(put.begin()), std::make_move_iterator(put.end()));
  // One shift of the strokes above at most (a big drawing has thousands), none for one stroke.
  if (count == 0) {
    strokes.erase(strokes.begin() + std::ptrdiff_t(index));
  } else {
    old = std::move(replacement[0]);
    strokes.insert(strokes.begin() + std::ptrdiff_t(index) + 1, std::make_move_iterator(replacement.begin() + 1),
                   std::make_move_iterator(replacement.end()));
  }
  steps_.push_back(replacedAt(at, count));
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
  for (const auto& [place, id] : taken_) e.removed.push_back({place, originals_.at(id)});
  const std::vector<Stroke>* d = drawingOf(doc, target_);
  if (!d) return e;
  for (const auto& [place, id] : fresh_) {
    if (place < d->size() && (*d)[place].id == id) {
      e.added.push_back({place, (*d)[place]});
      continue;
    }
    // Something moved the strokes behind the gesture's back: find its strokes by id.
    e.added.clear();
    for (std::size_t i = 0; i < d->size() && e.added.size() < fresh_.size(); ++i)
      for (const auto& fr : fresh_)
        if (fr.second == (*d)[i].id) e.added.push_back({i, (*d)[i]});
    break;
  }
  return e;
}

void PendingEdit::revert(Document& doc) const { revertEdit(doc, finish(doc)); }

}  // namespace ink
