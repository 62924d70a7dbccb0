#include "core/io/file_quantities.hpp"

#include <algorithm>
#include <string_view>
#include <unordered_set>

#include "core/doc/document.hpp"
#include "core/io/instance_fields.hpp"
#include "core/io/load_limits.hpp"
#include "core/io/project_writer_parts.hpp"
#include "core/io/stroke_ids.hpp"
#include "core/io/utf8.hpp"

namespace ink::io {

double onGrid(double v, Quantity q) { return double(gridSteps(v, q)) / gridScale(q.decimals); }

float onGrid(float v, Quantity q) {
  // Both operands are exact floats (steps < 2^24 for every float quantity), so the division is
  // the correctly rounded float of the decimal, as the reader computes it.
  return float(gridSteps(double(v), q)) / float(gridScale(q.decimals));
}

BrushStyle onGrid(const BrushStyle& b) {
  BrushStyle out = b;
  out.softness = onGrid(b.softness, kSoftness);
  out.spacing = onGrid(b.spacing, kSpacing);
  out.flowRate = onGrid(b.flowRate, kFlowRate);
  out.jitter = onGrid(b.jitter, kJitter);
  out.tiltStretch = onGrid(b.tiltStretch, kTiltStretch);
  return out;
}

std::vector<PointGroup> groupsOnFile(const std::vector<PointGroup>& groups, const std::vector<Stroke>& curves) {
  std::unordered_set<std::string_view> ids;
  for (const Stroke& c : curves) ids.insert(c.id);
  std::vector<PointGroup> out;
  out.reserve(groups.size());
  for (const PointGroup& g : groups) {
    out.push_back(onGrid(g));
    std::erase_if(out.back().spans, [&](const GroupSpan& s) { return !ids.count(s.curveId); });
  }
  return out;
}

std::vector<float> leanOnGrid(const std::vector<float>& lean) {
  std::vector<float> out;
  out.reserve(lean.size());
  for (std::size_t i = 0; i + 1 < lean.size(); i += 2)
    out.push_back(onGrid(lean[i], kLean)), out.push_back(onGrid(lean[i + 1], kLean));
  return out;
}

std::vector<float> flowOnGrid(const std::vector<float>& flow) {
  std::vector<float> out;
  out.reserve(flow.size());
  for (float f : flow) out.push_back(onGrid(f, kArcPlace));  // NaN becomes 0 first, so it sorts
  if (!std::is_sorted(out.begin(), out.end())) std::sort(out.begin(), out.end());
  return out;
}

PointGroup onGrid(const PointGroup& g) {
  PointGroup out = g;
  out.name = validUtf8Prefix(g.name, kMaxNameBytes);
  for (GroupSpan& s : out.spans) {
    s.from = onGrid(s.from, kArcPlace);
    s.to = onGrid(s.to, kArcPlace);
    if (s.from > s.to) std::swap(s.from, s.to);
  }
  out.anchor = {onGrid(g.anchor.x, kPosition), onGrid(g.anchor.y, kPosition)};
  out.limits.min = onGrid(g.limits.min, kGroupLimit);
  out.limits.max = onGrid(g.limits.max, kGroupLimit);
  if (out.limits.min > out.limits.max) std::swap(out.limits.min, out.limits.max);
  return out;
}

DeformSettings onGrid(const DeformSettings& d) {
  DeformSettings out = d;
  out.cellsX = std::clamp(d.cellsX, 1, kMaxDeformCells);
  out.cellsY = std::clamp(d.cellsY, 1, kMaxDeformCells);
  out.segments = std::clamp(d.segments, 1, kMaxDeformSegments);
  out.reach = onGrid(d.reach, kReach);
  return out;
}

namespace {
Rgba onGrid(Rgba c) {
  return {onGrid(c.r, kFraction), onGrid(c.g, kFraction), onGrid(c.b, kFraction),
          onGrid(c.a, kFraction)};
}

Stroke onGrid(Stroke s) {
  for (Sample& p : s.samples) {
    p.x = onGrid(p.x, kPosition);
    p.y = onGrid(p.y, kPosition);
    p.pressure = onGrid(p.pressure, kFraction);
    p.tiltX = onGrid(p.tiltX, kTilt);
    p.tiltY = onGrid(p.tiltY, kTilt);
    p.time = onGrid(p.time, kTime);
  }
  s.fit.tolerance = onGrid(s.fit.tolerance, kTolerance);
  s.fit.cornerAngle = onGrid(s.fit.cornerAngle, kAngle);
  s.fit.stabiliser = onGrid(s.fit.stabiliser, kFraction);
  s.fit.fitterVersion = std::clamp(s.fit.fitterVersion, 0, kMaxFitterVersion);
  for (Vec2& p : s.path.points) p = {onGrid(p.x, kPosition), onGrid(p.y, kPosition)};
  for (float& w : s.path.widths) w = onGrid(w, kWidth);
  for (float& a : s.path.alphas) a = onGrid(a, kFraction);
  s.style.color = onGrid(s.style.color);
  if (s.style.fill) s.style.fill = onGrid(*s.style.fill);
  PressureCurve& pc = s.style.pressure;
  pc.minWidth = onGrid(pc.minWidth, kWidth);
  pc.maxWidth = onGrid(pc.maxWidth, kWidth);
  pc.gamma = onGrid(pc.gamma, kGamma);
  pc.minOpacity = onGrid(pc.minOpacity, kFraction);
  s.style.brush = io::onGrid(s.style.brush);
  s.flow = flowOnGrid(s.flow);
  s.lean = leanOnGrid(s.lean);
  return s;
}

std::string nameOnFile(const std::string& name) { return validUtf8Prefix(name, kMaxNameBytes); }

glm::dvec3 onGrid(glm::dvec3 v, Quantity q) { return {onGrid(v.x, q), onGrid(v.y, q), onGrid(v.z, q)}; }

Orientation onGrid(Orientation o) {
  return {onGrid(o.yaw, kDegrees), onGrid(o.pitch, kDegrees), onGrid(o.roll, kDegrees)};
}

DocumentModel onGrid(DocumentModel m) {
  m.name = nameOnFile(m.name);
  for (Channel& c : m.channels) {
    c.name = nameOnFile(c.name);
    c.min = onGrid(c.min, kChannelValue);
    c.max = onGrid(c.max, kChannelValue);
    c.defaultValue = onGrid(c.defaultValue, kChannelValue);
  }
  for (Part& p : m.parts) p.name = nameOnFile(p.name);
  static const std::vector<Stroke> kNoCurves;
  m.groups = groupsOnFile(m.groups, m.extremes.empty() ? kNoCurves : m.extremes[0].curves);  // every extreme has the same curves
  m.skeleton = io::onGrid(m.skeleton, m.channels);
  m.tree = treeOnFile(m.tree);
  if (m.tree.isTree) m.treeRole = TreeRole::None;  // not written: a tree is no repository element
  m.gas = gasOnFile(m.gas);
  for (EmotionGroup& g : m.emotionGroups) {
    g.name = nameOnFile(g.name);
    for (EmotionDegree& d : g.members) d.degree = onGrid(d.degree, kEmotionDegree);
  }
  for (Extreme& e : m.extremes) {
    for (double& c : e.coords) c = onGrid(c, kChannelValue);
    e.partCoords = partCoordsOnGrid(e.partCoords);
    for (Stroke& s : e.curves) s = onGrid(std::move(s));
  }
  return m;
}

Scene onGrid(Scene s) {
  for (Instance& i : s.instances) {
    i.position = onGrid(i.position, kPosition);
    i.orientation = onGrid(i.orientation);
    InstanceFields f = fieldsOf(i);
    for (auto& [id, v] : f.channels) v = onGrid(v, kChannelValue);
    for (auto& [id, v] : f.groupAngles) v = onGrid(v, kDegrees);
    f.bonePoses = bonePosesOnGrid(f.bonePoses);
    setFields(i, f);
  }
  s.camera.position = onGrid(s.camera.position, kPosition);
  s.camera.orientation = onGrid(s.camera.orientation);
  s.camera.zoom = onGrid(s.camera.zoom, kZoom);
  return s;
}

Timeline onGrid(Timeline t) {
  if (t.fps != 12 && t.fps != 25 && t.fps != 30) t.fps = 24;
  t.frameCount = std::clamp(t.frameCount, 1, kMaxFrameCount);
  for (Track& track : t.tracks) {
    track.keys = keysInFileOrder(track.keys);
    for (Key& k : track.keys) {
      k.frame = onGrid(k.frame, kFrame);
      k.value = onGrid(k.value, kKeyValue);
      k.tension = onGrid(k.tension, kTcb);
      k.continuity = onGrid(k.continuity, kTcb);
      k.bias = onGrid(k.bias, kTcb);
    }
  }
  for (MotionPath& m : t.motionPaths)
    for (std::vector<Vec2>* points : {&m.drawn, &m.curve})
      for (Vec2& p : *points) p = {onGrid(p.x, kPosition), onGrid(p.y, kPosition)};
  return t;
}
}  // namespace

Document onFileGrid(const Document& doc) {
  Document out;
  out.name = nameOnFile(doc.name);
  out.paper = onGrid(doc.paper);
  out.nextId = safeNextId(doc, doc.nextId);
  out.strokes.reserve(doc.strokes.size());
  for (const Stroke& s : doc.strokes) out.strokes.push_back(onGrid(s));
  out.models.reserve(doc.models.size());
  for (const DocumentModel& m : doc.models) out.models.push_back(onGrid(m));
  out.scene = onGrid(doc.scene);
  out.timeline = onGrid(doc.timeline);
  out.groups = groupsOnFile(doc.groups, doc.strokes);
  out.deform = onGrid(doc.deform);
  out.tips = doc.tips;
  for (BrushTip& t : out.tips) t.name = nameOnFile(t.name);
  return out;
}

}  // namespace ink::io
