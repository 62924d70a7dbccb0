#include "core/approx/approx_checks.hpp"

#include <cmath>
#include <set>
#include <unordered_set>

#include "core/base/number_text.hpp"

namespace ink {

namespace {

using Path = std::vector<ApproxPathStep>;

Path with(Path at, std::string_view key) {
  at.push_back({key, 0});
  return at;
}
Path with(Path at, std::size_t index) {
  at.push_back({{}, index});
  return at;
}

std::optional<ApproxProblem> rule(double v, const ApproxRule& r, Path at) {
  if (std::string why = outsideApproxRule(v, r); !why.empty()) return ApproxProblem{std::move(at), std::move(why)};
  return std::nullopt;
}

std::optional<ApproxProblem> vec3(const glm::dvec3& v, const ApproxRule& r, Path at) {
  for (int k = 0; k < 3; ++k)
    if (auto p = rule(v[k], r, with(at, std::size_t(k)))) return p;
  return std::nullopt;
}

std::unordered_set<std::string> curveIdsOf(const Model& m) {
  std::unordered_set<std::string> ids;
  for (const Extreme& e : m.extremes)
    for (const Stroke& c : e.curves) ids.insert(c.id);
  return ids;
}

std::optional<ApproxProblem> checkObjects(const ApproxSpec& s) {
  std::unordered_set<std::string> ids;
  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    const ApproxObject& o = s.objects[i];
    const Path at = with(with({}, "objects"), i);
    if (o.id.empty()) return ApproxProblem{with(at, "id"), "an object id must not be empty"};
    if (!ids.insert(o.id).second) return ApproxProblem{with(at, "id"), "duplicate object id \"" + o.id + "\""};
    if (auto p = rule(o.depth, kApproxDepth, with(at, "depth"))) return p;
    if (int(o.shape) < 0 || int(o.shape) > 2) return ApproxProblem{with(at, "shape"), "an unknown shape"};
    const Stroke& src = o.source;
    if (!src.closed) return ApproxProblem{with(at, "source"), "the outline must be closed: draw a round form whose end meets its start"};
    if (src.path.points.size() < kMinSourcePoints)
      return ApproxProblem{with(at, "source"), "the outline needs at least " + std::to_string(kMinSourcePoints) + " points"};
    for (const Vec2& q : src.path.points)
      if (!std::isfinite(q.x) || !std::isfinite(q.y) || std::abs(q.x) > 1e6 || std::abs(q.y) > 1e6)
        return ApproxProblem{with(at, "source"), "the outline holds a point that is not a number or beyond 1e6 px"};
  }
  return std::nullopt;
}

std::optional<ApproxProblem> checkPoses(const ApproxSpec& s, const Model& m) {
  std::set<std::string> seen;
  for (std::size_t i = 0; i < s.poses.size(); ++i) {
    const ApproxPose& pose = s.poses[i];
    const Path at = with(with({}, "poses"), i);
    if (!m.extremeIndex(pose.extremeId))
      return ApproxProblem{with(at, "extreme"), "the model has no extreme \"" + pose.extremeId + "\""};
    if (!seen.insert(pose.extremeId).second)
      return ApproxProblem{with(at, "extreme"), "extreme " + pose.extremeId + " has two poses"};
    if (auto p = checkTransform(pose.model, with(at, "model"))) return p;
    if (pose.objects.size() != s.objects.size())
      return ApproxProblem{with(at, "objects"), "expected one transform per object (" + std::to_string(s.objects.size()) +
                                                    "), got " + std::to_string(pose.objects.size())};
    for (std::size_t k = 0; k < pose.objects.size(); ++k)
      if (auto p = checkTransform(pose.objects[k], with(with(at, "objects"), k))) return p;
  }
  return std::nullopt;
}

std::optional<ApproxProblem> checkParticles(const std::vector<SurfaceParticle>& ps, std::size_t objects, const Path& at) {
  const Path p = with(at, "particles");
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const SurfaceParticle& x = ps[i];
    if (x.object >= objects)
      return ApproxProblem{with(with(p, "object"), i), "particle " + std::to_string(i) + " names object " +
                                                           std::to_string(x.object) + "; the model has " +
                                                           std::to_string(objects)};
    for (int k = 0; k < 3; ++k)
      if (auto q = rule(x.position[k], kApproxPosition, with(with(p, "position"), i * 3 + k))) return q;
    double length = 0;
    for (int k = 0; k < 3; ++k) {
      if (auto q = rule(x.normal[k], kApproxNormal, with(with(p, "normal"), i * 3 + k))) return q;
      length += double(x.normal[k]) * x.normal[k];
    }
    if (!(length > 1e-12)) return ApproxProblem{with(with(p, "normal"), i * 3), "particle " + std::to_string(i) + "'s normal is zero"};
    if (auto q = rule(x.radius, kApproxRadius, with(with(p, "radius"), i))) return q;
    if (auto q = rule(x.opacity, kApproxOpacity, with(with(p, "opacity"), i))) return q;
    if (auto q = rule(x.angle, kApproxAngle, with(with(p, "angle"), i))) return q;
  }
  return std::nullopt;
}

std::optional<ApproxProblem> checkPaint(const ApproxSpec& s, const std::unordered_set<std::string>& curves) {
  if (s.paint.size() > kMaxPaintStrokes)
    return ApproxProblem{{{"paint", 0}}, "more than " + std::to_string(kMaxPaintStrokes) + " paint strokes (the limit)"};
  std::unordered_set<std::string> ids;
  std::size_t particles = 0;
  for (std::size_t i = 0; i < s.paint.size(); ++i) {
    const PaintStroke& ps = s.paint[i];
    const Path at = with(with({}, "paint"), i);
    if (ps.id.empty()) return ApproxProblem{with(at, "id"), "a paint stroke id must not be empty"};
    if (!ids.insert(ps.id).second) return ApproxProblem{with(at, "id"), "duplicate paint stroke id \"" + ps.id + "\""};
    if (curves.count(ps.id)) return ApproxProblem{with(at, "id"), "\"" + ps.id + "\" is a curve of the model too"};
    if (!ps.primitive.empty() && !curves.count(ps.primitive))
      return ApproxProblem{with(at, "primitive"), "the model has no curve \"" + ps.primitive + "\""};
    particles += ps.particles.size();
    if (particles > kMaxApproxParticles)
      return ApproxProblem{with(at, "particles"), "more than " + std::to_string(kMaxApproxParticles) +
                                                      " particles in the model (the limit)"};
    if (auto p = checkParticles(ps.particles, s.objects.size(), at)) return p;
  }
  return std::nullopt;
}

std::optional<ApproxProblem> checkSilhouettes(const ApproxSpec& s, const std::unordered_set<std::string>& curves) {
  if (s.silhouettes.size() > kMaxSilhouetteCurves)
    return ApproxProblem{{{"silhouettes", 0}}, "more than " + std::to_string(kMaxSilhouetteCurves) + " silhouette curves (the limit)"};
  std::set<std::pair<std::string, std::uint32_t>> ranks;
  std::unordered_set<std::string> used;
  for (std::size_t i = 0; i < s.silhouettes.size(); ++i) {
    const SilhouetteCurve& c = s.silhouettes[i];
    const Path at = with(with({}, "silhouettes"), i);
    bool found = false;
    for (const ApproxObject& o : s.objects) found |= o.id == c.objectId;
    if (!found) return ApproxProblem{with(at, "object"), "no object \"" + c.objectId + "\""};
    if (!curves.count(c.curveId)) return ApproxProblem{with(at, "curve"), "the model has no curve \"" + c.curveId + "\""};
    if (!ranks.insert({c.objectId, c.rank}).second)
      return ApproxProblem{with(at, "rank"), "object " + c.objectId + "'s rank " + std::to_string(c.rank) + " has two curves"};
    if (!used.insert(c.curveId).second) return ApproxProblem{with(at, "curve"), "curve " + c.curveId + " is recorded twice"};
  }
  return std::nullopt;
}

}  // namespace

std::string ApproxProblem::path() const {
  std::string out;
  for (const ApproxPathStep& s : at) {
    if (s.key.empty()) out += "[" + std::to_string(s.index) + "]";
    else out += (out.empty() ? "" : ".") + std::string(s.key);
  }
  return out;
}

std::string outsideApproxRule(double v, const ApproxRule& r) {
  if (!std::isfinite(v)) return std::string(r.what) + " must be a finite number";
  if (v < r.lo || v > r.hi)
    return std::string(r.what) + " must be from " + numberText(r.lo) + " to " + numberText(r.hi) + ", not " + numberText(v);
  return {};
}

std::optional<ApproxProblem> checkTransform(const Transform3& t, std::vector<ApproxPathStep> at) {
  if (auto p = vec3(t.translate, kApproxTranslate, with(at, "translate"))) return p;
  if (auto p = vec3(t.rotate, kApproxRotate, with(at, "rotate"))) return p;
  return vec3(t.scale, kApproxScale, with(at, "scale"));
}

std::optional<ApproxProblem> checkApprox(const ApproxSpec& spec, const Model& model) {
  if (spec.objects.empty()) {
    if (!spec.poses.empty() || !spec.paint.empty() || !spec.silhouettes.empty())
      return ApproxProblem{{{"objects", 0}}, "poses, paint or silhouettes without any object"};
    return std::nullopt;
  }
  if (spec.objects.size() > kMaxApproxObjects)
    return ApproxProblem{{{"objects", 0}}, "more than " + std::to_string(kMaxApproxObjects) + " objects (the limit)"};
  if (auto p = vec3(spec.pivot, kApproxPivot, {{"pivot", 0}})) return p;
  if (auto p = checkObjects(spec)) return p;
  if (auto p = checkPoses(spec, model)) return p;
  const std::unordered_set<std::string> curves = curveIdsOf(model);
  if (auto p = checkPaint(spec, curves)) return p;
  return checkSilhouettes(spec, curves);
}

std::string_view toName(ApproxShape shape) {
  switch (shape) {
    case ApproxShape::Ellipsoid: return "ellipsoid";
    case ApproxShape::Inflated: return "inflated";
    default: return "auto";
  }
}

std::optional<ApproxShape> approxShapeNamed(std::string_view name) {
  for (ApproxShape s : {ApproxShape::Auto, ApproxShape::Ellipsoid, ApproxShape::Inflated})
    if (toName(s) == name) return s;
  return std::nullopt;
}

}  // namespace ink
