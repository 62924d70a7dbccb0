// Bindings of parts and curves to bones, and the overrides of the automatic drawing order:
// each a new skeleton for the model, checked by checkSkeleton (skeleton_edits.cpp).
#include <algorithm>
#include <cmath>

#include "core/commands/skeleton_edits.hpp"

namespace ink {

namespace {

std::string exactlyOne(const std::string& partId, const std::string& curveId) {
  if (partId.empty() == curveId.empty()) return "bind either a part or a curve";
  return {};
}

std::vector<BoneBinding>::iterator bindingOf(Skeleton& sk, const std::string& partId, const std::string& curveId) {
  return std::find_if(sk.bindings.begin(), sk.bindings.end(), [&](const BoneBinding& b) {
    return partId.empty() ? b.curveId == curveId : b.partId == partId;
  });
}

std::string what(const std::string& partId, const std::string& curveId) {
  return partId.empty() ? "curve " + curveId : "part " + partId;
}

}  // namespace

EditPlan planBindToBone(const Document& doc, const std::string& modelId, const std::string& partId,
                        const std::string& curveId, const std::string& boneId) {
  const DocumentModel* m = findModel(doc, modelId);
  if (!m) return refuse("no model " + modelId);
  if (std::string why = exactlyOne(partId, curveId); !why.empty()) return refuse(why);
  Skeleton sk = m->skeleton;
  if (sk.boneIndex(boneId) == kNoBone) return refuse("no bone " + boneId + " in this model");
  BoneBinding b{partId, curveId, boneId, {}, {}};
  if (auto at = bindingOf(sk, partId, curveId); at != sk.bindings.end()) *at = std::move(b);
  else sk.bindings.push_back(std::move(b));
  return planSkeleton(doc, modelId, std::move(sk), "Bind to bone");
}

EditPlan planSetBindingWeights(const Document& doc, const std::string& modelId, const std::string& partId,
                               const std::string& curveId, const std::string& secondBoneId,
                               std::vector<WeightKnot> weights) {
  const DocumentModel* m = findModel(doc, modelId);
  if (!m) return refuse("no model " + modelId);
  if (std::string why = exactlyOne(partId, curveId); !why.empty()) return refuse(why);
  Skeleton sk = m->skeleton;
  auto at = bindingOf(sk, partId, curveId);
  if (at == sk.bindings.end()) return refuse(what(partId, curveId) + " is not bound to a bone");
  if (secondBoneId.empty()) weights.clear();
  else if (weights.empty()) return refuse("weights shared with a second bone need at least one knot");
  at->secondBoneId = secondBoneId;
  at->weights = std::move(weights);
  return planSkeleton(doc, modelId, std::move(sk), "Bone weights");
}

EditPlan planUnbind(const Document& doc, const std::string& modelId, const std::string& partId,
                    const std::string& curveId) {
  const DocumentModel* m = findModel(doc, modelId);
  if (!m) return refuse("no model " + modelId);
  if (std::string why = exactlyOne(partId, curveId); !why.empty()) return refuse(why);
  Skeleton sk = m->skeleton;
  auto at = bindingOf(sk, partId, curveId);
  if (at == sk.bindings.end()) return refuse(what(partId, curveId) + " is not bound to a bone");
  sk.bindings.erase(at);
  return planSkeleton(doc, modelId, std::move(sk), "Unbind");
}

EditPlan planAddOrderOverride(const Document& doc, const std::string& modelId, OrderOverride override) {
  const DocumentModel* m = findModel(doc, modelId);
  if (!m) return refuse("no model " + modelId);
  if (override.kind == OrderOverrideKind::InFront && override.frontPart == override.backPart)
    return refuse("a part cannot be in front of itself");
  if (override.kind == OrderOverrideKind::InFront) {
    if (!std::isfinite(override.from) || !std::isfinite(override.to))
      return refuse("an override's range must be numbers");
    const Channel* over = nullptr;
    for (const Channel& c : m->channels)
      if (c.id == override.rangeChannel) over = &c;
    if (over && over->kind == ChannelKind::Yaw) {
      // A yaw range wraps (the rigged order reads from > to as through 360): -30..30 is 330..30.
      auto wrap = [](double v) {
        double w = v - 360 * std::floor(v / 360);
        return w >= 360 ? 0.0 : w;
      };
      if (override.to - override.from >= 360) override.from = 0, override.to = 360;  // all the way round
      else override.from = wrap(override.from), override.to = wrap(override.to);
    } else if (override.from > override.to) {
      return refuse("from must not be after to");
    }
  }
  Document ids;
  ids.nextId = doc.nextId;
  override.id = ids.newId('o');
  Skeleton sk = m->skeleton;
  std::string id = override.id;
  sk.overrides.push_back(std::move(override));
  EditPlan p = planSkeleton(doc, modelId, std::move(sk), "Order override");
  if (!p) return p;
  p.value().id = id;
  p.value().edit.nextIdAfter = ids.nextId;
  return p;
}

EditPlan planRemoveOrderOverride(const Document& doc, const std::string& modelId, const std::string& overrideId) {
  const DocumentModel* m = findModel(doc, modelId);
  if (!m) return refuse("no model " + modelId);
  Skeleton sk = m->skeleton;
  auto n = std::erase_if(sk.overrides, [&](const OrderOverride& o) { return o.id == overrideId; });
  if (n == 0) return refuse("no order override " + overrideId + " in this model");
  return planSkeleton(doc, modelId, std::move(sk), "Remove order override");
}

}  // namespace ink
