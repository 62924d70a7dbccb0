#include "core/face/expression_generation.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <unordered_map>

#include "core/base/number_text.hpp"
#include "core/face/expression_fingerprint.hpp"
#include "core/face/expression_sources.hpp"
#include "core/face/viewpoint_transfer.hpp"
#include "core/model/channel_values.hpp"
#include "core/model/common_segments.hpp"
#include "core/stroke/samples_along.hpp"

namespace ink {

namespace {

const Part* partNamed(const Model& m, const std::string& id) {
  for (const Part& p : m.parts)
    if (p.id == id) return &p;
  return nullptr;
}

std::optional<std::size_t> curveAt(const Extreme& e, const std::string& curveId) {
  for (std::size_t i = 0; i < e.curves.size(); ++i)
    if (e.curves[i].id == curveId) return i;
  return std::nullopt;
}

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
std::string unreadable(const Model& m, const EmotionSources& s) {
  const Channel& ch = m.channels[s.channel];
  for (const Part* p : partsOf(m, ch)) {
    if (p->curveIds.empty()) return ch.name + ": part " + p->name + " has no curves";
    for (std::size_t x : extremesRead(s)) {
      const Extreme& e = m.extremes[x];
      for (const std::string& id : p->curveIds) {
        auto i = curveAt(e, id);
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

RefinedCurves refine(const Model& m, const std::vector<EmotionSources>& jobs) {
  RefinedCurves out;
  for (const EmotionSources& s : jobs)
    for (const Part* p : partsOf(m, m.channels[s.channel]))
      for (const std::string& id : p->curveIds)
        for (std::size_t x : extremesRead(s)) out[id].extremes.push_back(x);
  for (auto& [id, r] : out) {
    std::sort(r.extremes.begin(), r.extremes.end());
    r.extremes.erase(std::unique(r.extremes.begin(), r.extremes.end()), r.extremes.end());
    std::vector<const StrokePath*> versions;
    for (std::size_t x : r.extremes) versions.push_back(&m.extremes[x].curves[*curveAt(m.extremes[x], id)].path);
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

// The hint's curve with the emotional version's shape carried over: points from the transfer,
// widths and opacities as the hint's plus the emotion's change, the colours likewise; shown or
// hidden as the hint, unless the emotion shows or hides it.
Stroke generatedCurve(const Stroke& hint, const Stroke& neutral, const Stroke& emotional, const StrokePath& n0,
                      const StrokePath& e0, const StrokePath& nk, std::vector<Vec2> points) {
  Stroke s = hint;
  StrokePath path;
  path.points = std::move(points);
  path.widths.resize(path.points.size());
  path.alphas.resize(path.points.size());
  for (std::size_t i = 0; i < path.points.size(); ++i) {
    path.widths[i] = std::max(0.0f, nk.widths[i] + (e0.widths[i] - n0.widths[i]));
    path.alphas[i] = std::clamp(nk.alphas[i] + (e0.alphas[i] - n0.alphas[i]), 0.0f, 1.0f);
  }
  s.samples = path == hint.path ? hint.samples : samplesAlong(hint.samples, path);
  s.path = std::move(path);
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

class Generator {
 public:
  Generator(const Model& m, ExpressionMethod method, const RefinedCurves& refined)
      : m_(m), method_(method), refined_(refined) {}

  // The version of channel s.channel at degree `drawn.degree` at the hint's viewpoint.
  Extreme version(const EmotionSources& s, const DrawnVersion& drawn, std::size_t hint) {
    const Channel& ch = m_.channels[s.channel];
    const Extreme &n0 = m_.extremes[s.neutral], &e0 = m_.extremes[drawn.extreme], &hk = m_.extremes[hint];
    Extreme out = hk;
    out.id.clear();
    out.coords[s.channel] = drawn.degree;
    for (const Part* p : partsOf(m_, ch)) {
      const ViewpointTransfer& t = transfer(*p, s.neutral, hint);
      const std::vector<Vec2> carried = t.carry(partPoints(*p, refined_, drawn.extreme));
      std::size_t offset = 0;
      for (const std::string& id : p->curveIds) {
        const RefinedCurve& r = refined_.at(id);
        const StrokePath &pn = r.at(s.neutral), &pe = r.at(drawn.extreme), &pk = r.at(hint);
        const std::size_t ci = *curveAt(out, id);
        std::vector<Vec2> points(carried.begin() + long(offset), carried.begin() + long(offset + pn.points.size()));
        offset += pn.points.size();
        out.curves[ci] = generatedCurve(hk.curves[ci], n0.curves[*curveAt(n0, id)], e0.curves[*curveAt(e0, id)], pn, pe, pk,
                                        std::move(points));
      }
    }
    out.generated = GeneratedExpression{ch.id, expressionFingerprint(m_, out, ch.partIds)};
    return out;
  }

 private:
  const ViewpointTransfer& transfer(const Part& p, std::size_t neutral, std::size_t hint) {
    auto key = std::make_tuple(p.id, neutral, hint);
    auto it = transfers_.find(key);
    if (it == transfers_.end()) {
      auto t = std::make_unique<ViewpointTransfer>(method_, partPoints(p, refined_, neutral), partPoints(p, refined_, hint));
      it = transfers_.emplace(key, std::move(t)).first;
    }
    return *it->second;
  }

  const Model& m_;
  ExpressionMethod method_;
  const RefinedCurves& refined_;
  std::map<std::tuple<std::string, std::size_t, std::size_t>, std::unique_ptr<ViewpointTransfer>> transfers_;
};

}  // namespace

ExpressionGeneration generateExpressions(const Model& m, ExpressionMethod method) {
  ExpressionGeneration out;
  std::vector<EmotionSources> jobs;
  for (Result<EmotionSources>& s : emotionSources(m)) {
    if (!s) {
      out.problems.push_back(s.error());
      continue;
    }
    if (std::string why = unreadable(m, s.value()); !why.empty()) {
      out.problems.push_back(why + "; nothing generated for it");
      continue;
    }
    jobs.push_back(std::move(s).value());
  }
  const RefinedCurves refined = refine(m, jobs);
  Generator generate(m, method, refined);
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
          v.unchanged = v.extreme == m.extremes[*there];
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
