#include "core/commands/model_soundness.hpp"

#include "core/approx/approx_checks.hpp"

#include <map>
#include <type_traits>
#include <unordered_map>
#include <unordered_set>

#include "core/face/emotion_checks.hpp"
#include "core/model/channel_values.hpp"
#include "core/rig/skeleton_checks.hpp"

namespace ink {

namespace {

/// Names of parts and bones by id, from the model after the edit and then before it.
struct Names {
  std::unordered_map<std::string, std::string> parts, bones, channels;
  void add(const DocumentModel& m) {
    for (const Part& p : m.parts) parts.emplace(p.id, p.name.empty() ? p.id : p.name);
    for (const Bone& b : m.skeleton.bones) bones.emplace(b.id, b.name.empty() ? b.id : b.name);
    for (const Channel& c : m.channels) channels.emplace(c.id, c.name.empty() ? c.id : c.name);
  }
  static std::string of(const std::unordered_map<std::string, std::string>& names, const std::string& id) {
    auto it = names.find(id);
    return "'" + (it == names.end() ? id : it->second) + "'";
  }
  std::string part(const std::string& id) const { return of(parts, id); }
  std::string bone(const std::string& id) const { return of(bones, id); }
  std::string channel(const std::string& id) const { return of(channels, id); }
};

std::optional<std::string> bindingProblem(const DocumentModel& m, const Names& n, const std::unordered_set<std::string>& parts,
                                          const std::unordered_set<std::string>& curves) {
  for (const BoneBinding& b : m.skeleton.bindings) {
    if (!b.partId.empty() && !parts.count(b.partId))
      return "Part " + n.part(b.partId) + " is bound to bone " + n.bone(b.boneId) + ": unbind it first";
    if (b.partId.empty() && !b.curveId.empty() && !curves.count(b.curveId))
      return "Curve '" + b.curveId + "' is bound to bone " + n.bone(b.boneId) + ": unbind it first";
  }
  return std::nullopt;
}

std::optional<std::string> overrideProblem(const DocumentModel& m, const Names& n, const std::unordered_set<std::string>& parts) {
  std::unordered_set<std::string> extremes, channels;
  for (const Extreme& e : m.extremes) extremes.insert(e.id);
  for (const Channel& c : m.channels) channels.insert(c.id);
  for (const OrderOverride& o : m.skeleton.overrides) {
    if (o.kind == OrderOverrideKind::ExtremeOrder && !extremes.count(o.extremeId))
      return "Extreme " + o.extremeId + " is used by order override " + o.id + ": remove the override first";
    if (o.kind == OrderOverrideKind::InFront)
      for (const std::string* p : {&o.frontPart, &o.backPart})
        if (!parts.count(*p))
          return "Part " + n.part(*p) + " is named by order override " + o.id + ": remove the override first";
    if (!o.rangeChannel.empty() && !channels.count(o.rangeChannel))
      return "Channel " + n.channel(o.rangeChannel) + " is the range of order override " + o.id +
             ": remove the override first";
  }
  return std::nullopt;
}

std::optional<std::string> partCoordsProblem(const DocumentModel& m, const Names& n, const std::unordered_set<std::string>& parts) {
  std::unordered_set<std::string> bound;
  for (const BoneBinding& b : m.skeleton.bindings)
    if (!b.partId.empty()) bound.insert(b.partId);
  std::map<std::pair<std::string, std::vector<std::int64_t>>, std::string> places;
  for (const Extreme& e : m.extremes)
    for (const PartCoords& pc : e.partCoords) {
      if (!parts.count(pc.partId) || !bound.count(pc.partId))
        return "Part " + n.part(pc.partId) + " has extremes drawn for it (" + e.id +
               "), which follow its bone: delete them first";
      if (pc.coords.size() != m.channels.size())
        return "Extreme " + e.id + " holds part " + n.part(pc.partId) + " at " + std::to_string(pc.coords.size()) +
               " values for " + std::to_string(m.channels.size()) + " channels";
      std::vector<std::int64_t> steps;
      for (std::size_t c = 0; c < pc.coords.size(); ++c) steps.push_back(coordinateStep(m.channels[c], pc.coords[c]));
      if (auto [it, fresh] = places.emplace(std::pair{pc.partId, std::move(steps)}, e.id); !fresh)
        return "Part " + n.part(pc.partId) + " would have two extremes at the same coordinates (" + it->second +
               " and " + e.id + ")";
    }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> modelProblem(const DocumentModel* before, const DocumentModel& m) {
  if (m.tree.isTree && m.treeRole != TreeRole::None)
    return "a tree cannot be an element of the tree repository: draw a branch or foliage as a model of its own";
  Names n;
  n.add(m);
  if (before) n.add(*before);
  std::unordered_set<std::string> parts, curves;
  for (const Part& p : m.parts) parts.insert(p.id);
  if (!m.extremes.empty())
    for (const Stroke& s : m.extremes.front().curves) curves.insert(s.id);
  if (auto e = bindingProblem(m, n, parts, curves)) return e;
  if (auto e = overrideProblem(m, n, parts)) return e;
  if (auto e = partCoordsProblem(m, n, parts)) return e;
  if (auto e = emotionProblem(m, m.emotionGroups)) return e->subject + ": " + e->message;
  if (!m.approx.empty())
    if (auto e = checkApprox(m.approx, m)) return "the 3D objects: approx." + e->path() + ": " + e->why;
  if (m.skeleton.bones.empty() && m.skeleton.bindings.empty() && m.skeleton.overrides.empty()) return std::nullopt;
  SkeletonContext ctx;
  ctx.partIds.assign(parts.begin(), parts.end());
  ctx.curveIds.assign(curves.begin(), curves.end());
  for (const Extreme& e : m.extremes) ctx.extremeIds.push_back(e.id);
  for (const Channel& c : m.channels) ctx.channelIds.push_back(c.id);
  return checkSkeleton(m.skeleton, ctx);
}

std::optional<std::string> modelsStaySound(const Document& doc, const Edit& edit) {
  if (edit.modelSteps.empty()) return std::nullopt;
  std::unordered_set<std::string> touched;
  for (const ModelStep& s : edit.modelSteps)
    std::visit(
        [&](const auto& x) {
          if constexpr (std::is_same_v<std::decay_t<decltype(x.model)>, DocumentModel>) touched.insert(x.model.id);
          else touched.insert(x.model);
        },
        s);
  std::vector<DocumentModel> models = doc.models;
  if (!applySteps(models, edit.modelSteps)) return std::nullopt;  // applyEdit refuses it anyway
  for (const DocumentModel& m : models) {
    if (!touched.count(m.id)) continue;
    auto was = modelIndex(doc.models, m.id);
    if (auto why = modelProblem(was ? &doc.models[*was] : nullptr, m)) return why;
  }
  return std::nullopt;
}

}  // namespace ink
