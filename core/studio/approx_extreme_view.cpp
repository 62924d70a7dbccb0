#include "core/studio/approx_extreme_view.hpp"

#include <algorithm>
#include <unordered_map>

#include "core/approx/posed_objects.hpp"
#include "core/approx/silhouette.hpp"
#include "core/model/inbetween.hpp"
#include "core/stroke/closing.hpp"

namespace ink {

namespace {

bool sameBuild(const ApproxObject& a, const ApproxObject& b) {
  return a.id == b.id && a.shape == b.shape && a.depth == b.depth && a.source == b.source;
}

/// A guide line along the run's points (straight pieces; the guide is no drawing to fit).
Stroke guideOf(const SilhouetteRun& run, std::size_t k) {
  Stroke s;
  s.id = std::string(kGuideIdPrefix) + std::to_string(k);
  s.style.color = kSilhouetteGuideColour;
  s.style.fill.reset();
  s.style.pressure.enabled = false;
  s.style.pressure.minWidth = s.style.pressure.maxWidth = kSilhouetteGuideWidth;
  const float w[4] = {kSilhouetteGuideWidth, kSilhouetteGuideWidth, kSilhouetteGuideWidth, kSilhouetteGuideWidth};
  const float a[4] = {1, 1, 1, 1};
  std::vector<glm::dvec2> pts = run.points;
  if (run.closed && pts.size() > 2) pts.push_back(pts.front());
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const Vec2 p{pts[i - 1].x, pts[i - 1].y}, q{pts[i].x, pts[i].y};
    s.path.append(Cubic{{p, glm::mix(p, q, 1.0 / 3), glm::mix(p, q, 2.0 / 3), q}}, w, a);
  }
  s.closed = run.closed && pts.size() > 3;
  return s;
}

}  // namespace

const std::vector<ApproxMesh>& ApproxExtremeView::meshes(const ApproxSpec& spec) {
  bool same = meshes_.size() == spec.objects.size() && cache_.size() == spec.objects.size();
  for (std::size_t i = 0; same && i < spec.objects.size(); ++i) same = sameBuild(cache_[i].object, spec.objects[i]);
  if (same) return meshes_;
  std::vector<Cached> next;
  next.reserve(spec.objects.size());
  for (const ApproxObject& o : spec.objects) {
    auto old = std::find_if(cache_.begin(), cache_.end(), [&](const Cached& c) { return sameBuild(c.object, o); });
    if (old != cache_.end()) {
      next.push_back(std::move(*old));
      cache_.erase(old);
      continue;
    }
    Result<ApproxMesh> m = buildApproxObject(o);
    next.push_back({o, m ? std::move(m).value() : ApproxMesh{}});
  }
  cache_ = std::move(next);
  meshes_.clear();
  for (const Cached& c : cache_) meshes_.push_back(c.mesh);
  documentRevision_ = 0;  // the views are built again from these
  return meshes_;
}

void ApproxExtremeView::update(const DocumentModel& m, const std::string& extremeId, std::uint64_t revision,
                               bool showSilhouettes) {
  if (shown_ && model_ == m.id && extreme_ == extremeId && documentRevision_ == revision && silhouettes_ == showSilhouettes)
    return;
  const bool rebuild = !shown_ || model_ != m.id || documentRevision_ != revision;
  const std::vector<ApproxMesh>& ms = meshes(m.approx);
  shown_ = true;
  model_ = m.id;
  extreme_ = extremeId;
  documentRevision_ = revision;
  silhouettes_ = showSilhouettes;
  ++revision_;
  paint_.clear();
  guides_.clear();
  auto e = m.extremeIndex(extremeId);
  if (m.approx.empty() || !e) return;
  if (rebuild) views_.build(m, m.approx, ms);
  Blend only;
  only.weights = {{*e, 1.0}};
  only.nearest = *e;
  paint_.resize(views_.strokeCount());
  for (std::size_t i = 0; i < paint_.size(); ++i) views_.evaluate(i, only, DrawingTransform{}, paint_[i]);
  if (!showSilhouettes) return;
  const std::vector<SilhouetteRun> runs = silhouettes(posedObjects(m.approx, ms, extremeId));
  for (std::size_t k = 0; k < runs.size(); ++k)
    if (runs[k].points.size() >= 2) guides_.push_back(guideOf(runs[k], k));
}

void ApproxExtremeView::updateInbetween(const DocumentModel& m, const std::vector<double>& coords,
                                        std::uint64_t revision) {
  if (shown_ && model_ == m.id && extreme_.empty() && coords_ == coords && documentRevision_ == revision) return;
  const bool rebuild = !shown_ || model_ != m.id || documentRevision_ != revision;
  const std::vector<ApproxMesh>& ms = meshes(m.approx);
  shown_ = true;
  model_ = m.id;
  extreme_.clear();
  coords_ = coords;
  documentRevision_ = revision;
  ++revision_;
  paint_.clear();
  guides_.clear();
  if (m.approx.empty()) return;
  if (rebuild) views_.build(m, m.approx, ms);
  const Blend blend = surroundingExtremes(m, coords);
  if (blend.weights.empty()) return;
  paint_.resize(views_.strokeCount());
  for (std::size_t i = 0; i < paint_.size(); ++i) views_.evaluate(i, blend, DrawingTransform{}, paint_[i]);
}

void ApproxExtremeView::compose(std::span<const Stroke> curves, std::vector<Stroke>& out) const {
  out.clear();
  out.reserve(curves.size() + paint_.size() + guides_.size());
  std::unordered_map<std::string, std::vector<const Stroke*>> after;
  std::vector<const Stroke*> onTop;
  std::unordered_map<std::string, bool> present;
  for (const Stroke& c : curves) present[c.id] = true;
  for (std::size_t i = 0; i < paint_.size(); ++i) {
    const std::string& primitive = views_.primitive(i);
    if (!primitive.empty() && present.count(primitive)) after[primitive].push_back(&paint_[i]);
    else onTop.push_back(&paint_[i]);
  }
  for (const Stroke& c : curves) {
    out.push_back(c);
    if (auto it = after.find(c.id); it != after.end())
      for (const Stroke* p : it->second) out.push_back(*p);
  }
  for (const Stroke* p : onTop) out.push_back(*p);
  out.insert(out.end(), guides_.begin(), guides_.end());
}

void ApproxExtremeView::reset() {
  cache_.clear();
  meshes_.clear();
  paint_.clear();
  guides_.clear();
  views_ = PaintViews{};
  shown_ = false;
  ++revision_;
}

}  // namespace ink
