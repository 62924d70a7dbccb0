#include "core/face/expression_generation.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <unordered_map>
#include <unordered_set>

#include "core/base/number_text.hpp"
#include "core/face/expression_fingerprint.hpp"
#include "core/face/expression_sources.hpp"
#include "core/face/viewpoint_transfer.hpp"
#include "core/model/channel_values.hpp"
#include "core/model/common_segments.hpp"

namespace ink {

namespace {

const Part* partNamed(const Model& m, const std::string& id) {
  for (const Part& p : m.parts)
    if (p.id == id) return &p;
  return nullptr;
}

// Where each curve sits in an extreme's drawing order, by id: built once per extreme asked about.
class CurveIndex {
 public:
  explicit CurveIndex(const Model& m) : m_(m) {}
  std::optional<std::size_t> find(std::size_t extreme, const std::string& id) {
    auto it = byExtreme_.find(extreme);
    if (it == byExtreme_.end()) {
      std::unordered_map<std::string, std::size_t> byId;
      const Extreme& e = m_.extremes[extreme];
      for (std::size_t i = 0; i < e.curves.size(); ++i) byId.emplace(e.curves[i].id, i);
      it = byExtreme_.emplace(extreme, std::move(byId)).first;
    }
    auto at = it->second.find(id);
    if (at == it->second.end()) return std::nullopt;
    return at->second;
  }

 private:
  const Model& m_;
  std::unordered_map<std::size_t, std::unordered_map<std::string, std::size_t>> byExtreme_;
};

// The channel's parts that the model has, in the channel's order.
std::vector<const Part*> partsOf(const Model& m, const Channel& c) {
  std::vector<const Part*> out;
  for (const std::string& id : c.partIds)
    if (const Part* p = partNamed(m, id)) out.push_back(p);
  return out;
}

std::vector<std::size_t> extremesRead(const EmotionSources& s) {
  std::vector<std::size_t> out{s.neutral};
  for (const DrawnVersion& d : s.drawn) out.push_back(d.extreme);
  out.insert(out.end(), s.hints.begin(), s.hints.end());
  return out;
}

bool finitePath(const StrokePath& p) {
  for (Vec2 v : p.points)
    if (!std::isfinite(v.x) || !std::isfinite(v.y)) return false;
  for (float w : p.widths)
    if (!std::isfinite(w)) return false;
  for (float a : p.alphas)
    if (!std::isfinite(a)) return false;
  return true;
}

// Why the channel's parts cannot be read from every extreme its generation reads ("" if they can).
std::string unreadable(const Model& m, const EmotionSources& s, CurveIndex& index) {
  const Channel& ch = m.channels[s.channel];
  for (const Part* p : partsOf(m, ch)) {
    if (p->curveIds.empty()) return ch.name + ": part " + p->name + " has no curves";
    for (std::size_t x : extremesRead(s)) {
      const Extreme& e = m.extremes[x];
      for (const std::string& id : p->curveIds) {
        auto i = index.find(x, id);
        const std::string where = "curve " + id + " of " + p->name + " in extreme " + e.id;
        if (!i) return ch.name + ": " + where + " is missing (each extreme holds every curve)";
        const StrokePath& path = e.curves[*i].path;
        if (path.empty()) return ch.name + ": " + where + " is empty";
        if (!finitePath(path)) return ch.name + ": " + where + " has points that are not numbers";
        if ((path.points.size() - 1) % 3 != 0) return ch.name + ": " + where + " is not a chain of cubic segments";
      }
    }
  }
  return {};
}

// One curve refined to a common segment structure across the extremes that read it.
struct RefinedCurve {
  std::vector<std::size_t> extremes;  // ascending
  std::vector<StrokePath> paths;      // one per extreme
  const StrokePath& at(std::size_t extreme) const {
    return paths[std::lower_bound(extremes.begin(), extremes.end(), extreme) - extremes.begin()];
  }
};
using RefinedCurves = std::unordered_map<std::string, RefinedCurve>;

RefinedCurves refine(const Model& m, const std::vector<EmotionSources>& jobs, CurveIndex& index) {
  RefinedCurves out;
  for (const EmotionSources& s : jobs)
    for (const Part* p : partsOf(m, m.channels[s.channel]))
      for (const std::string& id : p->curveIds)
        for (std::size_t x : extremesRead(s)) out[id].extremes.push_back(x);
  for (auto& [id, r] : out) {
    std::sort(r.extremes.begin(), r.extremes.end());
    r.extremes.erase(std::unique(r.extremes.begin(), r.extremes.end()), r.extremes.end());
    std::vector<const StrokePath*> versions;
    for (std::size_t x : r.extremes) versions.push_back(&m.extremes[x].curves[*index.find(x, id)].path);
    r.paths = commonSegments(versions);
  }
  return out;
}

// A part's control points in one extreme: its curves' refined points, in the part's curve order.
std::vector<Vec2> partPoints(const Part& p, const RefinedCurves& refined, std::size_t extreme) {
  std::vector<Vec2> out;
  for (const std::string& id : p.curveIds) {
    const StrokePath& path = refined.at(id).at(extreme);
    out.insert(out.end(), path.points.begin(), path.points.end());
  }
  return out;
}

Rgba plus(const Rgba& hint, const Rgba& emotional, const Rgba& neutral) {
  auto c = [](float h, float e, float n) { return std::clamp(h + (e - n), 0.0f, 1.0f); };
  return {c(hint.r, emotional.r, neutral.r), c(hint.g, emotional.g, neutral.g), c(hint.b, emotional.b, neutral.b),
          c(hint.a, emotional.a, neutral.a)};
}

// The hint's pen samples moved with its curve onto the generated one: each by the change of the
// curve at its place along it (its arc fraction among the samples, as a segment and parameter
// of the common structure both curves share), so oversketching and erasing work on it as on a
// drawn curve, at a fraction of samplesAlong's cost.
std::vector<Sample> carriedSamples(const std::vector<Sample>& samples, const StrokePath& from, const StrokePath& to) {
  std::vector<Sample> out = samples;
  const std::size_t n = to.segmentCount();
  if (samples.empty() || n == 0 || from.points.size() != to.points.size()) return out;
  std::vector<double> along(samples.size(), 0.0);
  for (std::size_t k = 1; k < samples.size(); ++k)
    along[k] = along[k - 1] + glm::length(Vec2{samples[k].x - samples[k - 1].x, samples[k].y - samples[k - 1].y});
  const double total = along.back();
  for (std::size_t k = 0; k < out.size(); ++k) {
    const double u = total > 0 ? along[k] / total * double(n) : 0.0;
    const std::size_t seg = std::min(std::size_t(u), n - 1);
    const double t = std::clamp(u - double(seg), 0.0, 1.0), r = 1 - t;
    const double b[4] = {r * r * r, 3 * r * r * t, 3 * r * t * t, t * t * t};
    Vec2 d{0};
    for (int q = 0; q < 4; ++q) d += b[q] * (to.points[3 * seg + q] - from.points[3 * seg + q]);
    out[k].x += d.x, out[k].y += d.y;
  }
  return out;
}

// The hint's curve with the emotional version's shape carried over: points from the transfer,
// widths and opacities as the hint's plus the emotion's change, the colours likewise; shown or
// hidden as the hint, unless the emotion shows or hides it.
Stroke generatedCurve(const Stroke& hint, const Stroke& neutral, const Stroke& emotional, const StrokePath& n0,
                      const StrokePath& e0, const StrokePath& nk, std::vector<Vec2> points) {
  Stroke s;
  s.id = hint.id, s.device = hint.device, s.fit = hint.fit, s.style = hint.style, s.closed = hint.closed;
  s.visible = hint.visible, s.flow = hint.flow, s.lean = hint.lean;
  StrokePath& path = s.path;
  path.points = std::move(points);
  path.widths.resize(path.points.size());
  path.alphas.resize(path.points.size());
  for (std::size_t i = 0; i < path.points.size(); ++i) {
    path.widths[i] = std::max(0.0f, nk.widths[i] + (e0.widths[i] - n0.widths[i]));
    path.alphas[i] = std::clamp(nk.alphas[i] + (e0.alphas[i] - n0.alphas[i]), 0.0f, 1.0f);
  }
  s.samples = path == hint.path ? hint.samples : carriedSamples(hint.samples, nk, path);
  s.style.color = plus(hint.style.color, emotional.style.color, neutral.style.color);
  if (hint.style.fill && emotional.style.fill && neutral.style.fill)
    s.style.fill = plus(*hint.style.fill, *emotional.style.fill, *neutral.style.fill);
  else if (emotional.style.fill.has_value() != neutral.style.fill.has_value())
    s.style.fill = emotional.style.fill;
  if (emotional.visible != neutral.visible) s.visible = emotional.visible;
  return s;
}

std::string versionName(const Model& m, const Channel& c, double degree, const Extreme& at) {
  std::string parts;
  for (const Part* p : partsOf(m, c)) parts += (parts.empty() ? "" : " and ") + p->name;
  return parts + " " + c.name + " " + numberText(degree, 6) + " % at " + viewpointText(m, at);
}

// Where the version goes: the whole-model extreme at those coords, if any.
std::optional<std::size_t> extremeAt(const Model& m, const std::vector<double>& coords) {
  for (std::size_t i = 0; i < m.extremes.size(); ++i)
    if (m.extremes[i].partCoords.empty() && m.extremes[i].coords.size() == coords.size() &&
        sameChannelCoords(m.channels, m.extremes[i].coords, coords))
      return i;
  return std::nullopt;
}

// Whether a version made again is the one already there, as the file keeps it: the channel's
// parts by their fingerprint (on the file's grid: a saved and reopened version is not moved by
// rounding), everything else exactly.
bool sameVersion(const Model& m, const Channel& ch, const Extreme& made, const Extreme& there) {
  if (!there.generated || made.generated->fingerprint != there.generated->fingerprint || made.curves.size() != there.curves.size())
    return false;
  std::unordered_set<std::string> inParts;
  for (const Part* p : partsOf(m, ch)) inParts.insert(p->curveIds.begin(), p->curveIds.end());
  for (std::size_t i = 0; i < made.curves.size(); ++i) {
    if (made.curves[i].id != there.curves[i].id) return false;
    if (!inParts.count(made.curves[i].id) && !(made.curves[i] == there.curves[i])) return false;
  }
  return made.partCoords == there.partCoords;
}

class Generator {
 public:
  Generator(const Model& m, ExpressionMethod method, const RefinedCurves& refined, CurveIndex& curves)
      : m_(m), method_(method), refined_(refined), curves_(curves) {}

  // The version of channel s.channel at degree `drawn.degree` at the hint's viewpoint.
  Extreme version(const EmotionSources& s, const DrawnVersion& drawn, std::size_t hint) {
    const Channel& ch = m_.channels[s.channel];
    const Extreme &n0 = m_.extremes[s.neutral], &e0 = m_.extremes[drawn.extreme], &hk = m_.extremes[hint];
    // Each of the channel's curves as generated, by id.
    std::unordered_map<std::string, Stroke> made;
    for (const Part* p : partsOf(m_, ch)) {
      const ViewpointTransfer& t = transfer(*p, s.neutral, hint);
      const std::vector<Vec2> carried = t.carry(partPoints(*p, refined_, drawn.extreme));
      std::size_t offset = 0;
      for (const std::string& id : p->curveIds) {
        const RefinedCurve& r = refined_.at(id);
        const StrokePath &pn = r.at(s.neutral), &pe = r.at(drawn.extreme), &pk = r.at(hint);
        std::vector<Vec2> points(carried.begin() + long(offset), carried.begin() + long(offset + pn.points.size()));
        offset += pn.points.size();
        made.emplace(id, generatedCurve(hk.curves[index(hint, id)], n0.curves[index(s.neutral, id)],
                                        e0.curves[index(drawn.extreme, id)], pn, pe, pk, std::move(points)));
      }
    }
    Extreme out;
    out.coords = hk.coords;
    out.coords[s.channel] = drawn.degree;
    out.partCoords = hk.partCoords;
    out.curves.reserve(hk.curves.size());
    for (const Stroke& c : hk.curves) {
      auto g = made.find(c.id);
      out.curves.push_back(g == made.end() ? c : std::move(g->second));
    }
    out.generated = GeneratedExpression{ch.id, expressionFingerprint(m_, out, ch.partIds)};
    return out;
  }

 private:
  // Where curve `id` sits in extreme x's drawing order (every extreme read has it: checked).
  std::size_t index(std::size_t x, const std::string& id) { return *curves_.find(x, id); }

  const ViewpointTransfer& transfer(const Part& p, std::size_t neutral, std::size_t hint) {
    auto key = std::make_tuple(p.id, neutral, hint);
    auto it = transfers_.find(key);
    if (it == transfers_.end()) {
      const std::vector<Vec2> from = partPoints(p, refined_, neutral);
      const Neighbourhoods* around = nullptr;
      if (method_ == ExpressionMethod::Robust) {
        auto n = neighbourhoods_.find({p.id, neutral});
        if (n == neighbourhoods_.end()) n = neighbourhoods_.emplace(std::make_pair(p.id, neutral), std::make_unique<Neighbourhoods>(from)).first;
        around = n->second.get();
      }
      auto t = std::make_unique<ViewpointTransfer>(method_, from, partPoints(p, refined_, hint), around);
      it = transfers_.emplace(key, std::move(t)).first;
    }
    return *it->second;
  }

  const Model& m_;
  ExpressionMethod method_;
  const RefinedCurves& refined_;
  CurveIndex& curves_;
  std::map<std::pair<std::string, std::size_t>, std::unique_ptr<Neighbourhoods>> neighbourhoods_;
  std::map<std::tuple<std::string, std::size_t, std::size_t>, std::unique_ptr<ViewpointTransfer>> transfers_;
};

}  // namespace

ExpressionGeneration generateExpressions(const Model& m, ExpressionMethod method) {
  ExpressionGeneration out;
  CurveIndex index(m);
  std::vector<EmotionSources> jobs;
  for (Result<EmotionSources>& s : emotionSources(m)) {
    if (!s) {
      out.problems.push_back(s.error());
      continue;
    }
    if (std::string why = unreadable(m, s.value(), index); !why.empty()) {
      out.problems.push_back(why + "; nothing generated for it");
      continue;
    }
    jobs.push_back(std::move(s).value());
  }
  const RefinedCurves refined = refine(m, jobs, index);
  Generator generate(m, method, refined, index);
  for (const EmotionSources& s : jobs) {
    const Channel& ch = m.channels[s.channel];
    for (std::size_t hint : s.hints) {
      for (const DrawnVersion& drawn : s.drawn) {
        std::vector<double> coords = m.extremes[hint].coords;
        coords[s.channel] = drawn.degree;
        const std::string name = versionName(m, ch, drawn.degree, m.extremes[hint]);
        const std::optional<std::size_t> there = extremeAt(m, coords);
        if (there) {
          const Extreme& e = m.extremes[*there];
          if (!e.generated || e.generated->channelId != ch.id) {
            out.keptDrawn.push_back(name);
            continue;
          }
          if (e.generated->fingerprint != expressionFingerprint(m, e, ch.partIds)) {
            out.keptEdited.push_back(name);
            continue;
          }
        }
        GeneratedVersion v{name, generate.version(s, drawn, hint), there, false};
        if (there) {
          v.extreme.id = m.extremes[*there].id;
          v.unchanged = sameVersion(m, ch, v.extreme, m.extremes[*there]);
          out.replaced.push_back(std::move(v));
        } else {
          out.made.push_back(std::move(v));
        }
      }
    }
  }
  return out;
}

}  // namespace ink
