#include "core/tree/foliage_detail.hpp"

#include <utility>

namespace ink {

namespace {

constexpr std::uint32_t kNone = 0xFFFFFFFFu;

// Hands a stroke over to `to`, reusing the memory of both: the buffers are swapped (the
// branch's stroke gets `to`'s, which the next frame's in-between writes into whole), the small
// fields copied one way (10,000 strokes a frame: a full swap moved every field three times).
void handOver(Stroke& from, Stroke& to) {
  if (to.id != from.id) to.id = from.id;
  to.device = from.device;
  to.samples.swap(from.samples);
  to.fit = from.fit;
  to.path.points.swap(from.path.points);
  to.path.widths.swap(from.path.widths);
  to.path.alphas.swap(from.path.alphas);
  to.style.color = from.style.color;
  to.style.fill = from.style.fill;
  to.style.pressure = from.style.pressure;
  BrushStyle& b = to.style.brush;
  const BrushStyle& a = from.style.brush;
  b.kind = a.kind, b.softness = a.softness, b.spacing = a.spacing, b.flowRate = a.flowRate, b.jitter = a.jitter;
  b.seed = a.seed, b.tiltTurns = a.tiltTurns, b.tiltStretch = a.tiltStretch;
  if (b.tipId != a.tipId) b.tipId = a.tipId;
  to.closed = from.closed;
  to.visible = from.visible;
  to.flow.swap(from.flow);
  to.flowWeights.swap(from.flowWeights);
  to.flowRuns.swap(from.flowRuns);
  to.lean.swap(from.lean);
}

class Writer {
 public:
  Writer(std::vector<Stroke>& out, std::size_t at) : out_(out), at_(at) {
    if (out_.size() < at_) out_.resize(at_);
  }
  Stroke& next() {
    if (at_ + n_ == out_.size()) out_.emplace_back();
    return out_[at_ + n_++];
  }
  void take(Stroke& s) { handOver(s, next()); }
  std::size_t count() const { return n_; }

 private:
  std::vector<Stroke>& out_;
  std::size_t at_, n_ = 0;
};

bool hasSilhouette(const DrawnBranch& b) {
  for (std::size_t k = 0; k < b.foliageCount; ++k)
    if (inSilhouette(b.foliage[k])) return true;
  return false;
}

void emitBranch(DrawnBranch& b, Writer& w) {
  for (std::size_t k = 0; k < b.strokeCount; ++k) w.take(b.strokes[k]);
}

void emitWhole(DrawnBranch& b, Writer& w) {
  for (std::size_t k = 0; k < b.foliageCount; ++k) w.take(b.foliage[k]);
}

void emitOutlines(const DrawnBranch& b, Writer& w) {
  for (std::size_t k = 0; k < b.foliageCount; ++k) {
    const Stroke& s = b.foliage[k];
    if (!inSilhouette(s)) continue;
    Stroke& o = w.next();
    o = s;  // a copy: the interior pass takes the element's own stroke
    o.style.fill.reset();
    // An open line round the ring (its path already ends where it starts): an unfilled closed
    // stroke would cut a hole in every interior it lies in (docs/rendering.md, "Fills").
    o.closed = false;
    for (float& x : o.path.widths) x *= 2;
  }
}

void emitInteriors(DrawnBranch& b, Writer& w) {
  if (!hasSilhouette(b)) return emitWhole(b, w);
  for (std::size_t k = 0; k < b.foliageCount; ++k) {
    Stroke& s = b.foliage[k];
    if (!inSilhouette(s)) continue;
    for (float& x : s.path.widths) x = 0;
    w.take(s);
  }
}

}  // namespace

bool inSilhouette(const Stroke& s) { return s.closed && s.style.fill.has_value(); }

void localFoliage(const TreeSkeleton& tree, int foliageOrder, std::vector<std::uint32_t>& group) {
  group.resize(tree.branches.size());
  for (std::size_t i = 0; i < tree.branches.size(); ++i) {
    const Branch& b = tree.branches[i];
    const bool joins = b.parent >= 0 && tree.branches[std::size_t(b.parent)].order >= foliageOrder;
    group[i] = joins ? group[std::size_t(b.parent)] : std::uint32_t(i);
  }
}

std::size_t FoliageEmitter::emit(std::vector<DrawnBranch>& branches, const std::vector<std::size_t>& order,
                                 const std::vector<std::uint32_t>& group, FoliageDetail detail,
                                 std::vector<Stroke>& out, std::size_t at) {
  Writer w(out, at);
  const auto leafy = [&](std::size_t b) { return branches[b].drawn && branches[b].foliageCount > 0; };
  if (detail == FoliageDetail::EveryElement) {
    for (std::size_t b : order) {
      if (!branches[b].drawn) continue;
      emitBranch(branches[b], w);
      emitWhole(branches[b], w);
    }
    return w.count();
  }
  if (detail == FoliageDetail::GlobalOutline) {
    for (std::size_t b : order)
      if (branches[b].drawn) emitBranch(branches[b], w);
    for (std::size_t b : order)
      if (leafy(b)) emitOutlines(branches[b], w);
    for (std::size_t b : order)
      if (leafy(b)) emitInteriors(branches[b], w);
    return w.count();
  }
  // Per local foliage: its members back to front, gathered by group.
  const std::size_t n = branches.size();
  last_.assign(n, kNone);
  start_.assign(n + 1, 0);
  members_.resize(n);
  for (std::size_t p = 0; p < order.size(); ++p)
    if (leafy(order[p])) last_[group[order[p]]] = std::uint32_t(p), ++start_[group[order[p]] + 1];
  for (std::size_t g = 0; g < n; ++g) start_[g + 1] += start_[g];
  for (std::size_t p = 0; p < order.size(); ++p)
    if (leafy(order[p])) members_[start_[group[order[p]]]++] = std::uint32_t(order[p]);
  for (std::size_t g = n; g > 0; --g) start_[g] = start_[g - 1];  // back to each group's first member
  start_[0] = 0;
  for (std::size_t p = 0; p < order.size(); ++p) {
    const std::size_t b = order[p];
    if (!branches[b].drawn) continue;
    emitBranch(branches[b], w);
    if (!leafy(b) || last_[group[b]] != p) continue;
    const std::uint32_t g = group[b];
    for (std::uint32_t k = start_[g]; k < start_[g + 1]; ++k) emitOutlines(branches[members_[k]], w);
    for (std::uint32_t k = start_[g]; k < start_[g + 1]; ++k) emitInteriors(branches[members_[k]], w);
  }
  return w.count();
}

}  // namespace ink
