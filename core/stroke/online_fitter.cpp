#include "core/stroke/online_fitter.hpp"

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
  while (advanced_ + 1 < settled) {
    extendTo(advanced_ + 1);
    ++advanced_;
  }
}

Vec2 OnlineFitter::tailStartTangent() const {
  return tailFree_ ? rightTangent(pts_, tailStart_, tangentScale(settings_.tolerance))
                   : tailTangent_;
}

Vec2 OnlineFitter::endTangentAt(std::size_t e) const {
  double h = tangentScale(settings_.tolerance);
  bool end = finished_ && e == pts_.last();
  return corners_.isCorner(e) || end ? leftTangent(pts_, e, h) : centralTangent(pts_, e, h);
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

void OnlineFitter::extendTo(std::size_t e) {
  Vec2 endTangent = endTangentAt(e);
  bool ok = fitTail(e, tailStartTangent(), endTangent);
  bool tinyTail = e - tailStart_ <= 2 ||
                  pts_.arc[e] - pts_.arc[tailStart_] < cornerScale(settings_.tolerance);
  if (!ok && !tailFree_ && tinyTail) {
    // Not even three samples or a few px of line can leave the join along the G1 tangent: the
    // join is a corner that the turn-angle scale did not resolve. Free the tangent rather than
    // commit a run of tiny segments.
    tailFree_ = true;
    ok = fitTail(e, tailStartTangent(), endTangent);
    if (!ok) tailFree_ = false;
  }
  if (!ok) {
    // The tail [tailStart_, e-1] was good (two samples always fit): commit it, retry from there.
    commitGood(false);
    ok = fitTail(e, tailStartTangent(), endTangent);
  }
  if (ok && corners_.isCorner(e)) commitGood(true);
}

void OnlineFitter::commitGood(bool cornerAtEnd) {
  if (!committed_.empty()) cornerJoins_.push_back(tailFree_);
  appendFit(committed_, good_);
  tailStart_ = good_.last;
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
  if (finished_) return committed_;
  StrokePath out = committed_;
  if (pts_.empty()) return out;
  if (pts_.size() == 1) {
    out.points = {pts_.origin};
    out.widths = {pts_.width[0]};
    out.alphas = {pts_.alpha[0]};
    return out;
  }
  std::size_t last = pts_.last();
  if (tailStart_ == last) return out;
  double tol = settings_.tolerance, h = tangentScale(tol);
  Vec2 endTangent = leftTangent(pts_, last, h);
  SegmentFit tail;
  fitSegment(pts_, tailStart_, last, tailStartTangent(), endTangent, tol, tail);
  if (tail.within(tol) || !hasGood_ || good_.last >= last) {
    appendFit(out, tail);
    return out;
  }
  // The unsettled samples run beyond what one segment can follow: show the last good fit and a
  // provisional segment for the rest.
  appendFit(out, good_);
  fitSegment(pts_, good_.last, last, goodEndTangent_, endTangent, tol, tail);
  appendFit(out, tail);
  return out;
}

}  // namespace ink
