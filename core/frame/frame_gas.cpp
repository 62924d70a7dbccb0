// The frame evaluation's gaseous phenomena (dissertation chapter 9, Listings 9.1-9.2): a
// phenomenon model's components resolved to the per-model caches, and per block of
// consecutive phenomenon instances (in depth order) each one's path in-betweened at its coords
// (view angles from the camera, its age channel) and inflated, its particles at the frame's
// time, then all of them sorted and drawn together by core/gas's pass (docs/gas.md, "Drawing
// a frame"). Nothing is carried from one frame to the next but memoised in-betweens, which
// are pure functions of their key: a frame scrubbed to is the frame played to.
#include <algorithm>
#include <unordered_map>
#include <unordered_set>

#include "core/frame/frame_evaluator.hpp"
#include "core/gas/gas_path.hpp"

namespace ink {

namespace {

// The curves of `model`'s part `partId`, in the part's order (none when there is no such part).
std::vector<std::string> curvesOfPart(const Model& model, const std::string& partId) {
  for (const Part& p : model.parts)
    if (p.id == partId) return p.curveIds;
  return {};
}

// The first of `curves` the in-between holds with a shape, or null.
const Stroke* firstCurve(const std::vector<Stroke>& drawing, const std::vector<std::string>& curves) {
  for (const std::string& id : curves)
    for (const Stroke& s : drawing)
      if (s.id == id && s.path.points.size() >= 2) return &s;
  return nullptr;
}

}  // namespace

void FrameEvaluator::setGas(const std::vector<DocumentModel>& models) {
  gasDrawing_.forgetInbetweens();  // the caches were rebuilt
  gasRepository_.clear();
  gas_.clear();
  std::unordered_map<std::string_view, const DocumentModel*> byId;
  for (const DocumentModel& m : models) byId.emplace(m.id, &m);  // the first model with an id wins
  std::unordered_map<std::string_view, std::int32_t> repositoryIndex;
  // A listed model is a component when it is an ordinary model: not a phenomenon, not a tree,
  // not the phenomenon itself (the checks refuse those; the frame only leaves them out).
  const auto resolve = [&](const DocumentModel& gas, const std::vector<std::string>& ids) {
    std::vector<std::int32_t> out;
    for (const std::string& id : ids) {
      auto m = byId.find(id);
      if (m == byId.end() || m->second->gas.isGas || m->second->tree.isTree || id == gas.id) {
        out.push_back(-1);
        continue;
      }
      auto [it, fresh] = repositoryIndex.try_emplace(m->first, std::int32_t(gasRepository_.size()));
      if (fresh) gasRepository_.push_back(gasComponent(*m->second, models_[modelIndex_.at(id)]->cache.base()));
      out.push_back(it->second);
    }
    return out;
  };
  for (const DocumentModel& m : models) {
    if (!m.gas.isGas || m.tree.isTree || byId.at(m.id) != &m) continue;
    auto e = std::make_unique<GasEntry>();
    e->spec = m.gas;
    for (std::size_t c = 0; c < m.channels.size(); ++c) {
      if (m.channels[c].kind == ChannelKind::Yaw && e->yaw < 0) e->yaw = int(c);
      if (m.channels[c].kind == ChannelKind::Pitch && e->pitch < 0) e->pitch = int(c);
    }
    e->boundaryA = curvesOfPart(m, m.gas.boundaryA);
    e->boundaryB = curvesOfPart(m, m.gas.boundaryB);
    e->acceleration = curvesOfPart(m, m.gas.acceleration);
    e->components = resolve(m, m.gas.components);
    e->speedlines = resolve(m, m.gas.speedlines);
    e->afterPhysics = resolve(m, m.gas.afterPhysics);
    gas_[m.id] = std::move(e);
  }
}

std::size_t FrameEvaluator::drawGasBlock(std::size_t first, std::size_t last, const Scene& animated, double seconds,
                                         std::size_t at) {
  if (gasParticles_.size() < last - first) gasParticles_.resize(last - first);
  gasBlock_.clear();
  GasEntry* head = nullptr;
  for (std::size_t k = first; k < last; ++k) {
    // The block's first instance is in place already; the others are still where they were seen.
    EvaluatedInstance& one = k == first ? frame_.instances[k] : seen_[order_[k]];
    const ModelEntry& model = *models_[seenModel_[order_[k]]];
    GasEntry& gas = *gas_.at(animated.instances[seenInstance_[order_[k]]].modelId);
    if (!head) head = &gas;
    std::vector<GasParticle>& particles = gasParticles_[k - first];
    particles.clear();
    // The path: the phenomenon's in-between at the instance's coords, inflated (9.3.1).
    model.cache.evaluate(one.coords, gasPath_);
    const Stroke* a = firstCurve(gasPath_, gas.boundaryA);
    const Stroke* b = firstCurve(gasPath_, gas.boundaryB);
    if (a && b) {
      auto path = GasPath::make(*a, *b, firstCurve(gasPath_, gas.acceleration), gas.spec);
      if (path.ok())
        particlesAt(gas.spec, path.value(), seconds, std::uint32_t(gas.components.size()),
                    std::uint32_t(gas.speedlines.size()), std::uint32_t(gas.afterPhysics.size()), particles);
    }
    one.particles = particles.size();
    GasInstanceToDraw d;
    d.spec = &gas.spec;
    d.particles = particles;
    d.components = gas.components;
    d.speedlines = gas.speedlines;
    d.afterPhysics = gas.afterPhysics;
    d.placement = one.placement;
    d.yaw = gas.yaw >= 0 && std::size_t(gas.yaw) < one.coords.size() ? one.coords[std::size_t(gas.yaw)] : 0;
    d.pitch = gas.pitch >= 0 && std::size_t(gas.pitch) < one.coords.size() ? one.coords[std::size_t(gas.pitch)] : 0;
    gasBlock_.push_back(d);
  }
  const std::size_t n = gasDrawing_.drawInto(gasBlock_, gasRepository_, frame_.drawing, at);
  if (head) head->lastStrokes = std::max(head->lastStrokes, n);
  return n;
}

}  // namespace ink
