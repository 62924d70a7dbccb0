#include "core/doc/edit.hpp"

#include <cassert>

namespace ink {

namespace {

void removeAt(std::vector<Stroke>& strokes, const std::vector<IndexedStroke>& list) {
  for (auto it = list.rbegin(); it != list.rend(); ++it) {
    assert(it->index < strokes.size() && strokes[it->index].id == it->stroke.id);
    if (it->index < strokes.size()) strokes.erase(strokes.begin() + std::ptrdiff_t(it->index));
  }
}

void insertAt(std::vector<Stroke>& strokes, const std::vector<IndexedStroke>& list) {
  for (const auto& item : list) {
    assert(item.index <= strokes.size());
    strokes.insert(strokes.begin() + std::ptrdiff_t(std::min(item.index, strokes.size())), item.stroke);
  }
}

// Takes `out` out and puts `in` in, as removeAt then insertAt would; strokes replaced at their own
// places (a recolour, a move) are assigned there, without shifting the strokes above them.
void exchange(std::vector<Stroke>& strokes, const std::vector<IndexedStroke>& out, const std::vector<IndexedStroke>& in) {
  bool inPlace = out.size() == in.size();
  for (std::size_t k = 0; inPlace && k < out.size(); ++k) inPlace = out[k].index == in[k].index && out[k].index < strokes.size();
  if (!inPlace) {
    removeAt(strokes, out);
    insertAt(strokes, in);
    return;
  }
  for (std::size_t k = 0; k < in.size(); ++k) {
    assert(strokes[in[k].index].id == out[k].stroke.id);
    strokes[in[k].index] = in[k].stroke;
  }
}

void setProps(Document& doc, const std::optional<DocumentProps>& props) {
  if (!props) return;
  doc.name = props->name;
  doc.paper = props->paper;
}

std::size_t strokeBytes(const Stroke& s) {
  return sizeof(IndexedStroke) + s.id.capacity() + s.samples.capacity() * sizeof(Sample) +
         s.path.points.capacity() * sizeof(Vec2) +
         (s.path.widths.capacity() + s.path.alphas.capacity()) * sizeof(float);
}

}  // namespace

void applyEdit(Document& doc, const Edit& edit) {
  bool madeOk = applySteps(doc.models, edit.stepsBefore);
  assert(madeOk);
  (void)madeOk;
  if (std::vector<Stroke>* d = drawingOf(doc, edit.target)) exchange(*d, edit.removed, edit.added);
  bool stepsOk = applySteps(doc.models, edit.modelSteps);
  assert(stepsOk);
  (void)stepsOk;
  if (edit.sceneAfter) doc.scene = *edit.sceneAfter;
  if (edit.timelineAfter) doc.timeline = *edit.timelineAfter;
  setProps(doc, edit.propsAfter);
  if (edit.groupsAfter) doc.groups = *edit.groupsAfter;
  if (edit.deformAfter) doc.deform = *edit.deformAfter;
  if (edit.tipsAfter) doc.tips = *edit.tipsAfter;
  doc.nextId = edit.nextIdAfter;
}

void revertEdit(Document& doc, const Edit& edit) {
  if (edit.tipsBefore) doc.tips = *edit.tipsBefore;
  if (edit.deformBefore) doc.deform = *edit.deformBefore;
  if (edit.groupsBefore) doc.groups = *edit.groupsBefore;
  setProps(doc, edit.propsBefore);
  if (edit.timelineBefore) doc.timeline = *edit.timelineBefore;
  if (edit.sceneBefore) doc.scene = *edit.sceneBefore;
  revertSteps(doc.models, edit.modelSteps);
  if (std::vector<Stroke>* d = drawingOf(doc, edit.target)) exchange(*d, edit.added, edit.removed);
  revertSteps(doc.models, edit.stepsBefore);
  doc.nextId = edit.nextIdBefore;
}

std::size_t Edit::bytes() const {
  std::size_t n = sizeof(Edit) + label.capacity() + target.modelId.capacity() + target.extremeId.capacity();
  for (const auto& r : removed) n += strokeBytes(r.stroke);
  for (const auto& a : added) n += strokeBytes(a.stroke);
  for (const auto& s : modelSteps) n += stepBytes(s);
  for (const auto& s : stepsBefore) n += stepBytes(s);
  if (sceneBefore) n += 2 * sceneBefore->instances.capacity() * sizeof(Instance);
  if (timelineBefore)
    for (const Track& t : timelineBefore->tracks) n += 2 * (sizeof(Track) + t.keys.capacity() * sizeof(Key));
  for (const auto* groups : {&groupsBefore, &groupsAfter})
    if (*groups)
      for (const PointGroup& g : **groups) n += sizeof(PointGroup) + g.spans.capacity() * sizeof(GroupSpan);
  for (const auto* tips : {&tipsBefore, &tipsAfter})
    if (*tips)
      for (const BrushTip& t : **tips) n += sizeof(BrushTip) + t.png.capacity() + t.rgba.capacity();
  return n;
}

Edit addStrokeEdit(const Document& doc, Stroke stroke, std::string label) {
  return addStrokeEdit(doc, DrawingRef{}, std::move(stroke), std::move(label));
}

Edit addStrokeEdit(const Document& doc, const DrawingRef& target, Stroke stroke, std::string label) {
  Edit e;
  e.label = std::move(label);
  e.target = target;
  e.nextIdBefore = e.nextIdAfter = doc.nextId;
  const std::vector<Stroke>* d = drawingOf(doc, target);
  e.added.push_back({d ? d->size() : 0, std::move(stroke)});
  return e;
}

Edit replaceStrokesEdit(const Document& doc, const std::vector<std::size_t>& indices,
                        std::vector<Stroke> replacements, std::string label) {
  return replaceStrokesEdit(doc, DrawingRef{}, indices, std::move(replacements), std::move(label));
}

Edit replaceStrokesEdit(const Document& doc, const DrawingRef& target,
                        const std::vector<std::size_t>& indices, std::vector<Stroke> replacements,
                        std::string label) {
  assert(indices.size() == replacements.size());
  Edit e;
  e.label = std::move(label);
  e.target = target;
  e.nextIdBefore = e.nextIdAfter = doc.nextId;
  const std::vector<Stroke>* d = drawingOf(doc, target);
  if (!d) return e;
  for (std::size_t k = 0; k < indices.size() && k < replacements.size(); ++k) {
    e.removed.push_back({indices[k], (*d)[indices[k]]});
    e.added.push_back({indices[k], std::move(replacements[k])});
  }
  return e;
}

Edit modelEdit(const Document& doc, std::vector<ModelStep> steps, std::string label) {
  Edit e;
  e.label = std::move(label);
  e.nextIdBefore = e.nextIdAfter = doc.nextId;
  e.modelSteps = std::move(steps);
  return e;
}

}  // namespace ink
