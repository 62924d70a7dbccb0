#include "core/stroke/online_fitter.hpp"

#include <algorithm>
#include <utility>

#include "core/stroke/fit/scales.hpp"
#include "core/stroke/fit/tangents.hpp"

namespace ink {

using namespace fit;

OnlineFitter::OnlineFitter(FitSettings settings, PressureCurve pressure, Device device)
    : settings_(usableSettings(settings)),
      pressure_(effectivePressure(pressure, device)),
      device_(device),
      stabiliser_(settings_.stabiliser),
      corners_(cornerScale(settings_.tolerance), settings_.cornerAngle) {}

bool OnlineFitter::add(const Sample& raw) {
  if (finished_) return false;
  Sample s = raw;
  if (!sanitise(s)) return false;
  lastRaw_ = s;
  Vec2 pos = stabiliser_.next(Vec2{s.x, s.y});
  s.x = pos.x;
  s.y = pos.y;
  accept(s);
  return true;
}

void OnlineFitter::accept(const Sample& s) {
  samples_.push_back(s);
  if (!pts_.push(Vec2{s.x, s.y}, s.pressure, pressure_)) return;
  corners_.update(pts_, finished_);
  advance();
}

void OnlineFitter::finish() {
  if (finished_) return;
  if (stabiliser_.active() && !samples_.empty() &&
      (samples_.back().x != lastRaw_.x || samples_.back().y != lastRaw_.y))
    accept(lastRaw_);
  finished_ = true;
  corners_.update(pts_, true);
  advance();
  if (pts_.size() == 1) {
    committed_.points = {pts_.origin};
    committed_.widths = {pts_.width[0]};
    committed_.alphas = {pts_.alpha[0]};
  } else if (hasGood_) {
    commitGood(false);
  }
}

void OnlineFitter::advance() {
  std::size_t settled = corners_.settled();
  while (advanced_ + 1 < settled) advanced_ = extendTo(advanced_ + 1);
}

Vec2 OnlineFitter::tailStartTangent() const {
  return tailFree_ ? rightTangent(pts_, tailStart_, tangentScale(settings_.tolerance))
                   : tailTangent_;
}

bool OnlineFitter::oneSidedAt(std::size_t e) const {
  return corners_.isCorner(e) || (finished_ && e == pts_.last());
}

bool OnlineFitter::fitTail(std::size_t e, Vec2 startTangent, Vec2 endTangent) {
  if (e - tailStart_ + 1 > kMaxSegmentPoints) return false;
  fitSegment(pts_, tailStart_, e, startTangent, endTangent, settings_.tolerance, trial_);
  if (!trial_.within(settings_.tolerance)) return false;
  std::swap(good_, trial_);
  goodEndTangent_ = endTangent;
  hasGood_ = true;
  return true;
}

bool OnlineFitter::fitTailTo(std::size_t e) {
  double h = tangentScale(settings_.tolerance);
  Vec2 start = tailStartTangent();
  if (oneSidedAt(e)) return fitTail(e, start, leftTangent(pts_, e, h));
  if (fitTail(e, start, centralTangent(pts_, e, h))) return true;
  // Within a tangent scale before a corner the central tangent already sees the line after it
  // and tilts: a straight leg cannot end along it, and committing before it leaves a stub to the
  // corner. The line that arrives at e is then the better estimate.
  return fitTail(e, start, leftTangent(pts_, e, h));
}

std::size_t OnlineFitter::extendTo(std::size_t e) {
  // A long tail is tried only every few samples (a fixed fraction of its length): refitting it
  // at each one costs its length per sample, and a segment ends at most that fraction short.
  std::size_t stride = std::max<std::size_t>(1, (e - tailStart_) / kTriesPerTail);
  if (!oneSidedAt(e) && e - lastTried_ < stride) return e;
  lastTried_ = e;
  bool ok = fitTailTo(e);
  bool tinyTail = e - tailStart_ <= 2 ||
                  pts_.arc[e] - pts_.arc[tailStart_] < cornerScale(settings_.tolerance);
  if (!ok && !tailFree_ && tinyTail) {
    // Not even three samples or a few px of line can leave the join along the G1 tangent: the
    // join is a corner that the turn-angle scale did not resolve. Free the tangent rather than
    // commit a run of tiny segments.
    tailFree_ = true;
    ok = fitTailTo(e);
    if (!ok) tailFree_ = false;
  }
  if (ok) {
    if (corners_.isCorner(e)) commitGood(true);
    return e;
  }
  // A tangent estimated from a few px of noisy line can miss where the next one does not: the
  // tail is given up only when it has failed for a corner scale of line past its last good fit
  // (or must end here, at a corner or the end of the stroke).
  std::size_t g = good_.last;
  bool mustEnd = oneSidedAt(e);
  bool lookedFarEnough = e - g >= kWindowPoints ||
                         pts_.arc[e] - pts_.arc[g] >= 3.0 * cornerScale(settings_.tolerance);
  if (!mustEnd && !lookedFarEnough) return e;
  if (mustEnd && splitBefore(e)) return tailStart_;
  // The tail [tailStart_, g] was good (two samples always fit): commit it and go on from there.
  commitGood(false);
  return g;
}

bool OnlineFitter::splitBefore(std::size_t e) {
  // The last good fit ends just before e: committing it would leave a stub from there to the
  // corner (or the end). Split where the tail [tailStart_, e] is worst instead, as the batch fit
  // does, when the piece up to there is within tolerance; the rest then starts from it.
  std::size_t w = trial_.error.worst;
  double corner = cornerScale(settings_.tolerance);
  // Measured as chords: what is seen as a stub is a short curve, however the pen wobbled on it.
  if (w <= tailStart_ || w >= e || glm::distance(pts_.p[e], pts_.p[good_.last]) >= corner ||
      glm::distance(pts_.p[e], pts_.p[w]) < corner)
    return false;
  if (!fitTailTo(w)) return false;
  commitGood(false);
  return true;
}

void OnlineFitter::commitGood(bool cornerAtEnd) {
  if (!committed_.empty()) cornerJoins_.push_back(tailFree_);
  appendFit(committed_, good_);
  tailStart_ = good_.last;
  lastTried_ = tailStart_;
  tailFree_ = cornerAtEnd;
  tailTangent_ = goodEndTangent_;
  hasGood_ = false;
}

void OnlineFitter::appendFit(StrokePath& path, const SegmentFit& f) const {
  float widths[4], alphas[4];
  fitAttributes(pts_, f, widths, alphas);
  Cubic c = f.curve;
  for (Vec2& q : c.p) q = pts_.absolute(q);
  path.append(c, widths, alphas);
}

StrokePath OnlineFitter::current() const {
  StrokePath out;
  current(out);
  return out;
}

void OnlineFitter::current(StrokePath& out) const {
  out = committed_;
  if (finished_ || pts_.empty()) return;
  if (pts_.size() == 1) {
    out.points = {pts_.origin};
    out.widths = {pts_.width[0]};
    out.alphas = {pts_.alpha[0]};
    return;
  }
  std::size_t last = pts_.last();
  if (tailStart_ == last) return;
  double tol = settings_.tolerance, h = tangentScale(tol);
  Vec2 endTangent = leftTangent(pts_, last, h);
  SegmentFit tail;
  fitSegment(pts_, tailStart_, last, tailStartTangent(), endTangent, tol, tail);
  if (tail.within(tol) || (hasGood_ && good_.last >= last)) {
    appendFit(out, tail);
    return;
  }
  // The samples run beyond what one segment can follow: show the last good fit and provisional
  // segments for the rest.
  if (!hasGood_) {
    appendProvisional(out, tailStart_, last, tailStartTangent(), endTangent);
    return;
  }
  appendFit(out, good_);
  appendProvisional(out, good_.last, last, goodEndTangent_, endTangent);
}

void OnlineFitter::appendProvisional(StrokePath& out, std::size_t first, std::size_t last,
                                     Vec2 t0, Vec2 t1) const {
  // Split where the fit is worst, as the batch fit does, until every sample is within
  // tolerance: what is shown never strays further from the pen than what is committed.
  double tol = settings_.tolerance;
  SegmentFit f;
  fitSegment(pts_, first, last, t0, t1, tol, f);
  if (f.within(tol) || last - first < 2) {
    appendFit(out, f);
    return;
  }
  std::size_t w = f.error.worst;
  if (w <= first || w >= last) w = first + (last - first) / 2;
  Vec2 mid = centralTangent(pts_, w, tangentScale(tol));
  appendProvisional(out, first, w, t0, mid);
  appendProvisional(out, w, last, mid, t1);
}

}  // namespace ink
