#include "core/doc/edit.hpp"

#include <cassert>

namespace ink {

namespace {

void removeAt(Document& doc, const std::vector<IndexedStroke>& list) {
  for (auto it = list.rbegin(); it != list.rend(); ++it) {
    assert(it->index < doc.strokes.size() && doc.strokes[it->index].id == it->stroke.id);
    doc.strokes.erase(doc.strokes.begin() + std::ptrdiff_t(it->index));
  }
}

void insertAt(Document& doc, const std::vector<IndexedStroke>& list) {
  for (const auto& item : list) {
    assert(item.index <= doc.strokes.size());
    doc.strokes.insert(doc.strokes.begin() + std::ptrdiff_t(item.index), item.stroke);
  }
}

void setProps(Document& doc, const std::optional<DocumentProps>& props) {
  if (!props) return;
  doc.name = props->name;
  doc.paper = props->paper;
}

}  // namespace

void applyEdit(Document& doc, const Edit& edit) {
  removeAt(doc, edit.removed);
  insertAt(doc, edit.added);
  setProps(doc, edit.propsAfter);
  doc.nextId = edit.nextIdAfter;
}

void revertEdit(Document& doc, const Edit& edit) {
  removeAt(doc, edit.added);
  insertAt(doc, edit.removed);
  setProps(doc, edit.propsBefore);
  doc.nextId = edit.nextIdBefore;
}

Edit addStrokeEdit(const Document& doc, Stroke stroke, std::string label) {
  Edit e;
  e.label = std::move(label);
  e.nextIdBefore = e.nextIdAfter = doc.nextId;
  e.added.push_back({doc.strokes.size(), std::move(stroke)});
  return e;
}

Edit replaceStrokesEdit(const Document& doc, const std::vector<std::size_t>& indices,
                        std::vector<Stroke> replacements, std::string label) {
  assert(indices.size() == replacements.size());
  Edit e;
  e.label = std::move(label);
  e.nextIdBefore = e.nextIdAfter = doc.nextId;
  for (std::size_t k = 0; k < indices.size(); ++k) {
    e.removed.push_back({indices[k], doc.strokes[indices[k]]});
    e.added.push_back({indices[k], std::move(replacements[k])});
  }
  return e;
}

}  // namespace ink
