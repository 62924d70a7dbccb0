// The frame evaluation's paint on approximate 3D objects (dissertation Listing 5.1, bottom):
// "generate in-between frame; for each sorted primitive, draw primitive, then its particles".
// Each stroke of paint is one stroke of the frame, its dabs the particles' places in the
// extremes blended with the model's own weights (PaintViews), inserted right after its
// primitive in the in-between's drawing order, so paint follows its curve through changes of
// the order. Nothing is carried from frame to frame: a frame scrubbed to is the frame played to.
#include <algorithm>
#include <unordered_set>

#include "core/approx/approx_mesh.hpp"
#include "core/frame/frame_evaluator.hpp"

namespace ink {

namespace {

// The model the paint is drawn for: an ordinary one (level 1, with or without point groups).
bool paintedOrdinaryModel(const DocumentModel& m) {
  return !m.approx.empty() && !m.approx.paint.empty() && m.skeleton.empty() && !m.tree.isTree && !m.gas.isGas;
}

}  // namespace

void FrameEvaluator::setApprox(const std::vector<DocumentModel>& models) {
  std::unordered_set<std::string_view> kept;
  for (const DocumentModel& m : models) {
    auto index = modelIndex_.find(m.id);
    if (index == modelIndex_.end() || !paintedOrdinaryModel(m)) continue;
    ModelEntry& model = *models_[index->second];
    if (model.rigged || model.tree || model.gas || !kept.insert(m.id).second) continue;  // the first model with an id wins
    std::unique_ptr<ApproxEntry>& slot = approx_[m.id];
    if (!slot) slot = std::make_unique<ApproxEntry>();
    ApproxEntry& e = *slot;
    // Objects are built again only when what they are built from changed (20 ms each at most).
    const ApproxSpec& spec = m.approx;
    e.meshes.resize(spec.objects.size());
    e.objects.resize(spec.objects.size());
    for (std::size_t o = 0; o < spec.objects.size(); ++o) {
      const ApproxObject& object = spec.objects[o];
      const ApproxObject& was = e.objects[o];
      // (A fresh entry's objects have no source: every real one differs from them.)
      const bool same = was.source == object.source && was.shape == object.shape && was.depth == object.depth;
      if (same) continue;
      Result<ApproxMesh> mesh = buildApproxObject(object);
      e.meshes[o] = mesh.ok() ? std::move(mesh).value() : ApproxMesh{};
      e.objects[o] = object;
      ++objectsBuilt_;
    }
    e.paint.build(m, spec, e.meshes);

    // The drawing order of every extreme by curve number, for a primitive the in-between hides.
    e.curveNumber.clear();
    for (const Extreme& x : m.extremes)
      for (const Stroke& c : x.curves) e.curveNumber.try_emplace(c.id, std::uint32_t(e.curveNumber.size()));
    const std::size_t curves = e.curveNumber.size();
    e.order.assign(m.extremes.size(), {});
    e.placeIn.assign(m.extremes.size(), std::vector<std::uint32_t>(curves, std::uint32_t(-1)));
    for (std::size_t x = 0; x < m.extremes.size(); ++x)
      for (const Stroke& c : m.extremes[x].curves) {
        const std::uint32_t number = e.curveNumber.at(c.id);
        if (e.placeIn[x][number] != std::uint32_t(-1)) continue;  // a curve is in an extreme once
        e.placeIn[x][number] = std::uint32_t(e.order[x].size());
        e.order[x].push_back(number);
      }
    e.primitive.resize(spec.paint.size());
    for (std::size_t i = 0; i < spec.paint.size(); ++i) {
      auto c = e.curveNumber.find(spec.paint[i].primitive);
      e.primitive[i] = c == e.curveNumber.end() ? -1 : std::int32_t(c->second);
    }
    e.smooth = m.blend == BlendMode::Smooth && !model.cache.mixesEmotions() && model.cache.base().smooth();
    model.approx = &e;
  }
  for (auto it = approx_.begin(); it != approx_.end();) it = kept.count(it->first) ? std::next(it) : approx_.erase(it);
}

std::size_t FrameEvaluator::drawPaint(ApproxEntry& e, const ModelEntry& model, const EvaluatedInstance& one,
                                      std::size_t at, std::size_t n) {
  const std::size_t paint = e.paint.strokeCount();
  if (paint == 0) return 0;
  Blend blend = model.cache.blend(one.coords);
  if (blend.weights.empty()) return 0;
  // Paint moves as control points do: with the Smooth mode's shape weights where curves take them.
  if (e.smooth) blend.weights = model.cache.base().surroundings().smooth(one.coords);

  // Where each of the model's curves is among the in-between's strokes.
  e.drawnAt.assign(e.curveNumber.size(), -1);
  for (std::size_t k = 0; k < n; ++k) {
    auto c = e.curveNumber.find(frame_.drawing[at + k].id);
    if (c != e.curveNumber.end()) e.drawnAt[c->second] = std::int32_t(k);
  }
  // Each stroke of paint goes after its primitive (slot k: after the first k strokes); after
  // the nearest curve drawn before it in the nearest extreme's order when the in-between leaves
  // the primitive out (hidden there: it still gives its place); on top without a primitive
  // (slot n + 1: above the paint of the last curve).
  const std::vector<std::uint32_t>* order = blend.nearest < e.order.size() ? &e.order[blend.nearest] : nullptr;
  e.slot.resize(paint);
  e.rank.resize(paint);
  for (std::size_t i = 0; i < paint; ++i) {
    const std::int32_t p = e.primitive[i];
    // Within a slot, paint follows its primitive's place in the nearest extreme's order (a
    // hidden primitive's paint after that of the curve drawn before it), then the spec's order.
    e.rank[i] = p >= 0 && order ? e.placeIn[blend.nearest][std::size_t(p)] : std::uint32_t(-1);
    if (p < 0) {
      e.slot[i] = std::uint32_t(n + 1);  // on top: after the paint on the last curve too
      continue;
    }
    if (e.drawnAt[std::size_t(p)] >= 0) {
      e.slot[i] = std::uint32_t(e.drawnAt[std::size_t(p)] + 1);
      continue;
    }
    e.slot[i] = 0;
    const std::uint32_t place = order ? e.placeIn[blend.nearest][std::size_t(p)] : std::uint32_t(-1);
    for (std::uint32_t k = place == std::uint32_t(-1) ? 0 : place; k > 0; --k) {
      const std::int32_t before = e.drawnAt[(*order)[k - 1]];
      if (before >= 0) {
        e.slot[i] = std::uint32_t(before + 1);
        break;
      }
    }
  }
  // The paint in slot order, then rank, then the spec's order (a total order: std::sort, in
  // place, is deterministic).
  e.byslot.resize(paint);
  for (std::size_t i = 0; i < paint; ++i) e.byslot[i] = std::uint32_t(i);
  std::sort(e.byslot.begin(), e.byslot.end(), [&](std::uint32_t a, std::uint32_t b) {
    if (e.slot[a] != e.slot[b]) return e.slot[a] < e.slot[b];
    if (e.rank[a] != e.rank[b]) return e.rank[a] < e.rank[b];
    return a < b;
  });

  // Merged from the back: the in-between's strokes move up (memory swapped, not copied), the
  // paint is written into the places they leave.
  while (frame_.drawing.size() < at + n + paint) {
    if (!spare_.empty()) {
      frame_.drawing.push_back(std::move(spare_.back()));
      spare_.pop_back();
    } else {
      frame_.drawing.emplace_back();
    }
  }
  const DrawingTransform place = drawingTransform(one.placement);
  std::size_t from = n, to = n + paint, next = paint;
  while (to > 0) {
    if (next > 0 && e.slot[e.byslot[next - 1]] >= from) {
      e.paint.evaluate(e.byslot[--next], blend, place, frame_.drawing[at + --to]);
    } else {
      --from, --to;
      if (from != to) std::swap(frame_.drawing[at + from], frame_.drawing[at + to]);
    }
  }
  return paint;
}

}  // namespace ink
