// What a rigged model needs at every frame, computed once per model edit: its views (bound
// parts, curves bound on their own, the unbound rest), each with an in-between cache of the
// extremes drawn for it, and the overrides resolved to indices.
#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>

#include "core/rig/rigged_parts.hpp"

namespace ink {

namespace {

bool isWhole(const Extreme& e) { return e.partCoords.empty(); }

// The extremes of the whole model: those with no partCoords, or every extreme when none is
// (the rule level-1 in-betweening follows).
std::vector<const Extreme*> wholeExtremes(const Model& model) {
  std::vector<const Extreme*> out;
  for (const Extreme& e : model.extremes)
    if (isWhole(e)) out.push_back(&e);
  if (out.empty())
    for (const Extreme& e : model.extremes) out.push_back(&e);
  return out;
}

// The model restricted to one view's curves, over the given extremes at the given coords.
Model subModel(const Model& model, const std::vector<std::pair<const Extreme*, const std::vector<double>*>>& extremes,
               const std::unordered_map<std::string, std::size_t>& viewOf, std::size_t view) {
  Model sub;
  sub.id = model.id;
  sub.channels = model.channels;
  sub.blend = model.blend;
  for (const auto& [e, coords] : extremes) {
    Extreme x;
    x.id = e->id;
    x.coords = *coords;
    for (const Stroke& s : e->curves) {
      auto it = viewOf.find(s.id);
      if (it != viewOf.end() && it->second == view) x.curves.push_back(s);
    }
    sub.extremes.push_back(std::move(x));
  }
  return sub;
}

// The view an extreme at `coords` is drawn in: its values on the model's yaw and pitch channels
// (missing or NaN: the channel's default, as the in-between cache reads them).
glm::dmat3 axesOfExtreme(const std::vector<Channel>& channels, const std::vector<double>& coords) {
  double yaw = 0, pitch = 0;
  bool sawYaw = false, sawPitch = false;
  for (std::size_t k = 0; k < channels.size(); ++k) {
    const double v = k < coords.size() && !std::isnan(coords[k]) ? coords[k] : channels[k].defaultValue;
    if (channels[k].kind == ChannelKind::Yaw && !sawYaw) yaw = v, sawYaw = true;
    if (channels[k].kind == ChannelKind::Pitch && !sawPitch) pitch = v, sawPitch = true;
  }
  return drawingAxesAt(yaw, pitch);
}

ResolvedOverride resolve(const OrderOverride& o, const RiggedParts& parts, const std::vector<const Extreme*>& whole) {
  ResolvedOverride r;
  r.kind = o.kind;
  r.from = o.from, r.to = o.to;
  auto viewIndex = [&](const std::string& id) {
    if (id.empty()) return kNoBone;
    auto it = std::find(parts.ids.begin(), parts.ids.end(), id);
    return it == parts.ids.end() ? kNoBone : std::size_t(it - parts.ids.begin());
  };
  r.front = viewIndex(o.frontPart);
  r.back = viewIndex(o.backPart);
  for (std::size_t e = 0; e < whole.size(); ++e)
    if (whole[e]->id == o.extremeId) r.extreme = e;
  for (std::size_t c = 0; c < parts.channels.size(); ++c)
    if (!o.rangeChannel.empty() && parts.channels[c].id == o.rangeChannel) {
      r.channel = c;
      r.periodic = parts.channels[c].periodic();
    }
  // A range on a channel the model lacks never applies.
  if (!o.rangeChannel.empty() && r.channel == kNoBone) r.from = 1, r.to = 0;
  return r;
}

}  // namespace

void buildParts(const Model& model, const Skeleton& skeleton, RiggedParts& parts) {
  parts = RiggedParts{};
  parts.channels = model.channels;
  parts.skeleton = skeleton;
  const Skeleton& sk = parts.skeleton;
  for (const Bone& b : sk.bones) parts.parents.push_back(b.parentId.empty() ? kNoBone : sk.boneIndex(b.parentId));
  parts.rest = restFrames(sk);

  // Views: bound parts in the model's part order, then curves bound on their own.
  std::unordered_map<std::string, std::size_t> viewOf;  // curve id -> view
  auto addView = [&](const std::string& id, const BoneBinding& b) {
    RiggedView v;
    v.id = id;
    v.bone = sk.boneIndex(b.boneId);
    v.second = b.secondBoneId.empty() ? kNoBone : sk.boneIndex(b.secondBoneId);
    v.weights = b.weights;
    if (v.second == kNoBone) v.weights.clear();
    parts.views.push_back(std::move(v));
    return parts.views.size() - 1;
  };
  for (const Part& p : model.parts) {
    auto b = std::find_if(sk.bindings.begin(), sk.bindings.end(),
                          [&](const BoneBinding& x) { return x.partId == p.id && sk.boneIndex(x.boneId) != kNoBone; });
    if (b == sk.bindings.end()) continue;
    const std::size_t v = addView(p.id, *b);
    for (const std::string& c : p.curveIds) viewOf[c] = v;
  }
  for (const BoneBinding& b : sk.bindings)
    if (!b.curveId.empty() && b.partId.empty() && sk.boneIndex(b.boneId) != kNoBone) viewOf[b.curveId] = addView(b.curveId, b);

  const std::vector<const Extreme*> whole = wholeExtremes(model);
  // Every curve of the drawing belongs to a view; the unbound ones to "" (last).
  bool unbound = false;
  for (const Extreme* e : whole)
    for (const Stroke& s : e->curves)
      if (!viewOf.count(s.id)) viewOf[s.id] = parts.views.size(), unbound = true;
  if (unbound) parts.views.emplace_back();
  for (const RiggedView& v : parts.views) parts.ids.push_back(v.id);

  std::vector<std::pair<const Extreme*, const std::vector<double>*>> wholeAt;
  for (const Extreme* e : whole) wholeAt.emplace_back(e, &e->coords);
  for (std::size_t v = 0; v < parts.views.size(); ++v) {
    // A part's own extremes (listed in partCoords, at the coords given there), else the whole ones.
    std::vector<std::pair<const Extreme*, const std::vector<double>*>> own;
    for (const Extreme& e : model.extremes)
      for (const PartCoords& pc : e.partCoords)
        if (pc.partId == parts.views[v].id && !pc.partId.empty()) own.emplace_back(&e, &pc.coords);
    RiggedView& view = parts.views[v];
    view.own = !own.empty();
    view.smooth = model.blend == BlendMode::Smooth;
    view.cache.build(subModel(model, view.own ? own : wholeAt, viewOf, v));
    parts.curveCount += view.cache.curveCount();
    if (view.bone == kNoBone) continue;
    // Where each extreme's drawing has the bones' rest heads: an extreme drawn for the part is
    // drawn in place (the part turned about its own bone's head, which stays where the front has
    // it); a whole-model extreme is the front turned about the model's origin by its view.
    const glm::dvec3 head = parts.rest[view.bone].head;
    const glm::dvec3 second = view.second == kNoBone ? head : parts.rest[view.second].head;
    for (const auto& [e, coords] : view.own ? own : wholeAt) {
      const glm::dmat3 axes = axesOfExtreme(model.channels, *coords);
      const glm::dvec3 h = view.own ? head : axes * head;
      const glm::dvec3 h2 = view.own ? head + axes * (second - head) : axes * second;
      view.heads.push_back({h.x, h.y});
      view.secondHeads.push_back({h2.x, h2.y});
    }
  }

  // The level-1 drawing of the whole model, and each whole extreme's order of views.
  Model all;
  all.channels = model.channels;
  all.blend = model.blend;
  for (const Extreme* e : whole) {
    Extreme x = *e;
    x.partCoords.clear();
    all.extremes.push_back(std::move(x));
  }
  parts.whole.build(all);
  parts.curveCount = std::max(parts.curveCount, parts.whole.curveCount());
  for (const Extreme* e : whole) {
    std::vector<std::size_t> first(parts.views.size(), e->curves.size());
    for (std::size_t k = e->curves.size(); k-- > 0;) first[viewOf.at(e->curves[k].id)] = k;
    std::vector<std::size_t> order(parts.views.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return first[a] < first[b]; });
    parts.extremeOrder.push_back(std::move(order));
  }
  for (const OrderOverride& o : sk.overrides) parts.overrides.push_back(resolve(o, parts, whole));
}

}  // namespace ink
