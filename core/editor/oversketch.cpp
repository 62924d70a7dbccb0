#include "core/editor/oversketch.hpp"

#include <algorithm>
#include <cmath>

#include "core/editor/polyline.hpp"
#include "core/editor/segment_grid.hpp"

namespace ink {

namespace {

constexpr int kProbes = 64;
constexpr double kAlongShare = 0.9;              // of the probes within reach
constexpr double kAgreeShare = 0.8;              // of the probes agreeing in direction
constexpr double kAgreeCos = 0.86602540378;      // 30 degrees
constexpr double kLeaveCos = 0.5;                // 60 degrees
constexpr double kReachCss = 3, kMinReachCss = 4;
constexpr double kMinOverlapCss = 16;
constexpr double kMinExtensionCss = 6, kEndStretchCss = 8;
constexpr double kSmallClosedCss = 150;

Vec2 unit(Vec2 d) {
  double l = glm::length(d);
  return l > 0 ? d / l : Vec2(0);
}

// Direction of the polyline about `arc`, over a window of +-w.
Vec2 tangentAt(const Polyline& p, double arc, double w) {
  return unit(p.pointAt(arc + w) - p.pointAt(arc - w));
}

struct Probe {
  Vec2 at;
  double arc;  // along N
};

std::vector<Probe> probesAlong(const Polyline& n) {
  std::vector<Probe> out;
  out.reserve(kProbes + 1);
  for (int i = 0; i <= kProbes; ++i) {
    double arc = n.length() * i / kProbes;
    out.push_back({n.pointAt(arc), arc});
  }
  return out;
}

// A pupil in an eye: S closed and small on screen, N inside it and off its ink.
bool liesInside(const Stroke& s, const Polyline& line, const StrokeExtent& x,
                const std::vector<Probe>& probes, double k) {
  if (!s.closed || glm::length(x.box.size()) > kSmallClosedCss * k) return false;
  double sum = 0;
  for (const Probe& p : probes) {
    if (!line.encloses(p.at)) return false;
    sum += line.project(p.at).distance;
  }
  return sum / double(probes.size()) > 0.5 * x.maxWidth;
}

std::optional<OversketchMatch> replaceMatch(const Stroke& s, const Polyline& line, const SegmentGrid& grid,
                                            const Polyline& n, const std::vector<Probe>& probes,
                                            double reach, double k) {
  const double L = line.length(), lenN = n.length();
  const double minOverlap = std::max(kMinOverlapCss * k, 2.0 * reach);
  if (lenN < minOverlap || L <= 0) return std::nullopt;
  std::vector<Polyline::Projection> proj;
  proj.reserve(probes.size());
  std::size_t within = 0;
  for (const Probe& p : probes) {
    proj.push_back(grid.nearestWithin(line, p.at, reach));
    if (proj.back().distance <= reach) ++within;
  }
  const double count = double(probes.size());
  if (proj.front().distance > reach || proj.back().distance > reach) return std::nullopt;
  if (double(within) < kAlongShare * count) return std::nullopt;
  // Directions agree up to one sign for the whole stroke.
  const double w = std::max(reach, 2.0 * k);
  std::size_t forward = 0, backward = 0;
  for (std::size_t i = 0; i < probes.size(); ++i) {
    if (proj[i].distance > reach) continue;
    double c = glm::dot(tangentAt(n, probes[i].arc, w), tangentAt(line, proj[i].arc, w));
    if (c >= kAgreeCos) ++forward;
    if (c <= -kAgreeCos) ++backward;
  }
  bool reversed = backward > forward;
  if (double(std::max(forward, backward)) < kAgreeShare * count) return std::nullopt;
  double from = (reversed ? proj.back() : proj.front()).arc;
  double to = (reversed ? proj.front() : proj.back()).arc;
  double span = to >= from ? to - from : s.closed ? L - from + to : -1.0;
  if (span < minOverlap || span < 0.5 * lenN || span > 2.0 * lenN) return std::nullopt;
  if (L - span < std::max(4.0 * reach, 0.15 * L)) return std::nullopt;  // hatching, not a redraw
  OversketchMatch m;
  m.kind = OversketchKind::Replace;
  m.reversed = reversed;
  m.fromArc = from, m.toArc = to;
  return m;
}

std::optional<OversketchMatch> extendMatch(const Stroke& s, const Polyline& line, const Polyline& n,
                                           double reach, double k) {
  const double L = line.length(), lenN = n.length();
  if (s.closed || lenN < kMinExtensionCss * k) return std::nullopt;
  const double stretch = std::max(kEndStretchCss * k, 3.0 * reach);
  Vec2 first = n.pointAt(0);
  Vec2 leave = unit(n.pointAt(std::min(stretch, lenN)) - first);
  Vec2 end = line.pointAt(L), start = line.pointAt(0);
  Vec2 outOfEnd = unit(end - line.pointAt(L - stretch));
  Vec2 outOfStart = unit(start - line.pointAt(stretch));
  double toEnd = glm::distance(first, end), toStart = glm::distance(first, start);
  bool atEnd = toEnd <= reach && glm::dot(leave, outOfEnd) >= kLeaveCos;
  bool atStart = toStart <= reach && glm::dot(leave, outOfStart) >= kLeaveCos;
  OversketchMatch m;
  if (atEnd && (!atStart || toEnd <= toStart)) {
    m.kind = OversketchKind::ExtendEnd;
    m.fromArc = m.toArc = L;
    return m;
  }
  if (!atStart) return std::nullopt;
  m.kind = OversketchKind::ExtendStart;
  m.reversed = true;
  return m;
}

}  // namespace

double oversketchReach(double maxWidth, double scenePerCss) {
  double w = std::isfinite(maxWidth) && maxWidth > 0 ? maxWidth : 0.0;
  return std::max(0.5 * w + kReachCss * scenePerCss, kMinReachCss * scenePerCss);
}

bool sameInk(const StrokeStyle& a, const StrokeStyle& b) {
  auto near = [](float x, float y) { return std::abs(x - y) <= 1.0f / 255.0f; };
  return near(a.color.r, b.color.r) && near(a.color.g, b.color.g) && near(a.color.b, b.color.b) &&
         near(a.color.a, b.color.a) && a.brush.kind == b.brush.kind && a.brush.tipId == b.brush.tipId;
}

struct OversketchSearch::Candidate {
  const Stroke* stroke;
  std::size_t index;
  StrokeExtent extent;
  double reach;
  Polyline line;
  SegmentGrid grid;
};

OversketchSearch::OversketchSearch(const std::vector<Stroke>& strokes, const std::vector<StrokeExtent>& extents,
                                   Vec2 penDown, const StrokeStyle& style, double scenePerCss)
    : scenePerCss_(std::isfinite(scenePerCss) && scenePerCss > 0 ? scenePerCss : 1.0) {
  for (std::size_t i = std::min(strokes.size(), extents.size()); i-- > 0;) {
    const StrokeExtent& x = extents[i];
    const double reach = oversketchReach(x.maxWidth, scenePerCss_);
    if (!x.box.grown(reach).contains(penDown)) continue;
    const Stroke& s = strokes[i];
    if (!s.visible || s.samples.size() < 2 || !sameInk(s.style, style)) continue;
    Candidate c{&s, i, x, reach, Polyline(s.samples), SegmentGrid(s.samples, 2.0 * reach)};
    // Both kinds need N's first sample, the pen-down, within reach of S (an extension within
    // reach of an end, which is on S): a stroke farther off never matches this stroke, so it is
    // not looked at again while it is drawn.
    if (c.grid.nearestWithin(c.line, penDown, reach).distance > reach) continue;
    candidates_.push_back(std::move(c));
  }
}

OversketchSearch::~OversketchSearch() = default;
OversketchSearch::OversketchSearch(OversketchSearch&&) noexcept = default;
OversketchSearch& OversketchSearch::operator=(OversketchSearch&&) noexcept = default;

std::optional<OversketchMatch> OversketchSearch::match(const std::vector<Sample>& drawn) const {
  if (drawn.size() < 2 || candidates_.empty()) return std::nullopt;
  const double k = scenePerCss_;
  // The stroke being drawn grows by a few samples a batch: its polyline is measured on from
  // where the last batch left it, when it is the same stroke (same vector, same samples so far).
  const bool grown = drawn_ && &drawn_->samples() == &drawn && drawn_->size() <= drawn.size() && drawn_->size() > 0 &&
                     drawn[drawn_->size() - 1].x == drawnLast_.x && drawn[drawn_->size() - 1].y == drawnLast_.y;
  if (grown) drawn_->extend();
  else drawn_ = std::make_unique<Polyline>(drawn);
  drawnLast_ = Vec2{drawn.back().x, drawn.back().y};
  const Polyline& n = *drawn_;
  if (!(n.length() > 0) || !std::isfinite(n.length())) return std::nullopt;
  // Probed only when a rule needs them: replacing needs N's last sample within reach too (the
  // last probe), so most strokes near the pen-down are passed over on that alone.
  std::vector<Probe> probes;
  auto probed = [&]() -> const std::vector<Probe>& {
    if (probes.empty()) probes = probesAlong(n);
    return probes;
  };
  const Vec2 last{drawn.back().x, drawn.back().y};
  for (const Candidate& c : candidates_) {
    const Stroke& s = *c.stroke;
    if (s.closed && glm::length(c.extent.box.size()) <= kSmallClosedCss * k && liesInside(s, c.line, c.extent, probed(), k))
      continue;
    std::optional<OversketchMatch> m;
    if (c.grid.nearestWithin(c.line, last, c.reach).distance <= c.reach)
      m = replaceMatch(s, c.line, c.grid, n, probed(), c.reach, k);
    if (!m) m = extendMatch(s, c.line, n, c.reach, k);
    if (!m) continue;
    m->strokeIndex = c.index;
    m->strokeId = s.id;
    m->reach = c.reach;
    return m;
  }
  return std::nullopt;
}

std::optional<OversketchMatch> findOversketch(const std::vector<Stroke>& strokes,
                                              const std::vector<StrokeExtent>& extents,
                                              const DrawnStroke& drawn) {
  if (drawn.samples.empty()) return std::nullopt;
  Vec2 first{drawn.samples.front().x, drawn.samples.front().y};
  return OversketchSearch(strokes, extents, first, drawn.style, drawn.scenePerCss).match(drawn.samples);
}

}  // namespace ink
