// Saving format 4: a model's skeleton (written only when it has bones), the part coords of an
// extreme drawn for bound parts and an instance's bone pose (each only when there is one), as
// skeleton_quantities.cpp puts them on the file: what this writes, the reader accepts.
#include "core/io/file_quantities.hpp"
#include "core/io/load_limits.hpp"
#include "core/io/project_writer_parts.hpp"
#include "core/io/utf8.hpp"

namespace ink::io {

namespace {
void pair(TextOut& out, double lo, double hi, Quantity q) {
  out.raw("[");
  out.quantity(lo, q);
  out.raw(",");
  out.quantity(hi, q);
  out.raw("]");
}

void bone(TextOut& out, const Bone& b) {
  out.raw("{\"id\":");
  out.string(b.id);
  out.raw(",\"name\":");
  out.string(validUtf8Prefix(b.name, kMaxNameBytes));
  if (!b.parentId.empty()) {  // none: a root
    out.raw(",\"parent\":");
    out.string(b.parentId);
  }
  out.raw(",\"head\":[");
  out.quantity(b.head.x, kPosition);
  out.raw(",");
  out.quantity(b.head.y, kPosition);
  out.raw(",");
  out.quantity(b.head.z, kPosition);
  const glm::dquat q = restOnFile(b.rest);
  out.raw("],\"rest\":[");
  out.exact(q.w);
  out.raw(",");
  out.exact(q.x);
  out.raw(",");
  out.exact(q.y);
  out.raw(",");
  out.exact(q.z);
  out.raw("],\"length\":");
  out.quantity(b.length, kBoneLength);
  if (b.limits.on) {
    const JointLimits l = limitsOnFile(b.limits);
    out.raw(",\"limits\":{\"yaw\":");
    pair(out, l.minYaw, l.maxYaw, kDegrees);
    out.raw(",\"pitch\":");
    pair(out, l.minPitch, l.maxPitch, kDegrees);
    out.raw(",\"roll\":");
    pair(out, l.minRoll, l.maxRoll, kDegrees);
    out.raw("}");
  }
  out.raw("}");
}

void binding(TextOut& out, const BoneBinding& b) {
  out.raw(b.partId.empty() ? "{\"curve\":" : "{\"part\":");
  out.string(b.partId.empty() ? b.curveId : b.partId);
  out.raw(",\"bone\":");
  out.string(b.boneId);
  if (!b.secondBoneId.empty()) {
    out.raw(",\"secondBone\":");
    out.string(b.secondBoneId);
    out.raw(",\"weights\":[");
    const std::vector<WeightKnot> knots = weightsOnFile(b.weights);
    for (std::size_t k = 0; k < knots.size(); ++k) {
      if (k) out.raw(",");
      out.raw("[");
      out.quantity(knots[k].at, kBonePlace);
      out.raw(",");
      out.quantity(knots[k].first, kWeight);
      out.raw(",");
      out.quantity(knots[k].second, kWeight);
      out.raw("]");
    }
    out.raw("]");
  }
  out.raw("}");
}

void orderOverride(TextOut& out, const OrderOverride& o, const std::vector<Channel>& channels) {
  out.raw("{\"id\":");
  out.string(o.id);
  if (o.kind == OrderOverrideKind::ExtremeOrder) {
    out.raw(",\"kind\":\"extremeOrder\",\"extreme\":");
    out.string(o.extremeId);
    out.raw("}");
    return;
  }
  out.raw(",\"kind\":\"inFront\",\"front\":");
  out.string(o.frontPart);
  out.raw(",\"back\":");
  out.string(o.backPart);
  out.raw(",\"range\":{");
  if (!o.rangeChannel.empty()) {  // none: animation frames
    out.raw("\"channel\":");
    out.string(o.rangeChannel);
    out.raw(",");
  }
  const auto [from, to] = rangeOnFile(o, channels);
  out.raw("\"from\":");
  out.quantity(from, kOverrideRange);
  out.raw(",\"to\":");
  out.quantity(to, kOverrideRange);
  out.raw("}}");
}

template <class T, class F>
void list(TextOut& out, const std::vector<T>& items, F&& write) {
  out.raw("[");
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i) out.raw(",\n");
    write(out, items[i]);
  }
  out.raw("]");
}
}  // namespace

void writeSkeleton(TextOut& out, const Skeleton& s, const std::vector<Channel>& channels) {
  if (s.bones.empty()) return;
  out.raw(",\n\"skeleton\":{\"bones\":");
  list(out, s.bones, bone);
  out.raw(",\n\"bindings\":");
  list(out, s.bindings, binding);
  out.raw(",\n\"overrides\":");
  list(out, s.overrides, [&](TextOut& o, const OrderOverride& item) { orderOverride(o, item, channels); });
  out.raw("}");
}

void writePartCoords(TextOut& out, const std::vector<PartCoords>& parts) {
  if (parts.empty()) return;
  out.raw(",\"partCoords\":[");
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (i) out.raw(",");
    out.raw("{\"part\":");
    out.string(parts[i].partId);
    out.raw(",\"coords\":[");
    for (std::size_t c = 0; c < parts[i].coords.size(); ++c) {
      if (c) out.raw(",");
      out.quantity(parts[i].coords[c], kChannelValue);
    }
    out.raw("]}");
  }
  out.raw("]");
}

void writeBonePoses(TextOut& out, const std::vector<BonePose>& poses) {
  if (poses.empty()) return;
  out.raw(",\"bonePoses\":[");
  for (std::size_t i = 0; i < poses.size(); ++i) {
    if (i) out.raw(",");
    out.raw("{\"bone\":");
    out.string(poses[i].boneId);
    out.raw(",\"yaw\":");
    out.quantity(poses[i].yaw, kDegrees);
    out.raw(",\"pitch\":");
    out.quantity(poses[i].pitch, kDegrees);
    out.raw(",\"roll\":");
    out.quantity(poses[i].roll, kDegrees);
    out.raw("}");
  }
  out.raw("]");
}

}  // namespace ink::io
