// Format 4's values as the file holds them: the writer writes these, onFileGrid returns them.
#include <algorithm>
#include <cmath>
#include <tuple>

#include "core/io/file_quantities.hpp"
#include "core/io/load_limits.hpp"
#include "core/io/utf8.hpp"

namespace ink::io {

glm::dquat restOnFile(const glm::dquat& q) {
  const double norm = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  if (std::abs(norm - 1) <= 1e-6) return q;  // kept bit for bit: the file holds it exactly
  if (!std::isfinite(norm) || norm == 0) return glm::dquat(1, 0, 0, 0);
  return glm::dquat(q.w / norm, q.x / norm, q.y / norm, q.z / norm);
}

JointLimits limitsOnFile(const JointLimits& l) {
  JointLimits out = l;
  auto pair = [](double& lo, double& hi) {
    lo = onGrid(lo, kDegrees);
    hi = onGrid(hi, kDegrees);
    if (lo > hi) std::swap(lo, hi);
  };
  pair(out.minYaw, out.maxYaw);
  pair(out.minPitch, out.maxPitch);
  pair(out.minRoll, out.maxRoll);
  return out;
}

std::vector<WeightKnot> weightsOnFile(const std::vector<WeightKnot>& knots) {
  std::vector<WeightKnot> out;
  out.reserve(knots.size());
  const double scale = gridScale(kWeight.decimals);
  for (const WeightKnot& k : knots) {
    const std::int64_t first = gridSteps(k.first, kWeight);
    out.push_back({onGrid(k.at, kBonePlace), double(first) / scale, double(std::int64_t(scale) - first) / scale});
  }
  std::stable_sort(out.begin(), out.end(), [](const WeightKnot& a, const WeightKnot& b) { return a.at < b.at; });
  return out;
}

bool rangeMayWrap(const std::vector<Channel>& channels, const std::string& channelId) {
  for (const Channel& c : channels)
    if (c.id == channelId) return c.kind == ChannelKind::Yaw;
  return false;
}

std::pair<double, double> rangeOnFile(const OrderOverride& o, const std::vector<Channel>& channels) {
  double from = onGrid(o.from, kOverrideRange), to = onGrid(o.to, kOverrideRange);
  if (from > to && !rangeMayWrap(channels, o.rangeChannel)) std::swap(from, to);
  return {from, to};
}

Skeleton onGrid(const Skeleton& s, const std::vector<Channel>& channels) {
  if (s.bones.empty()) return {};  // the writer leaves out a skeleton without bones
  Skeleton out = s;
  for (Bone& b : out.bones) {
    b.name = validUtf8Prefix(b.name, kMaxNameBytes);
    b.head = {onGrid(b.head.x, kPosition), onGrid(b.head.y, kPosition), onGrid(b.head.z, kPosition)};
    b.rest = restOnFile(b.rest);
    b.length = onGrid(b.length, kBoneLength);
    if (b.limits.on) b.limits = limitsOnFile(b.limits);
    else b.limits = JointLimits{};  // written only when on
  }
  for (BoneBinding& b : out.bindings) {
    if (!b.partId.empty()) b.curveId.clear();  // the writer writes the part
    b.weights = b.secondBoneId.empty() ? std::vector<WeightKnot>{} : weightsOnFile(b.weights);
  }
  for (OrderOverride& o : out.overrides) {
    if (o.kind == OrderOverrideKind::ExtremeOrder) {
      OrderOverride kept;  // only its extreme is written
      kept.id = o.id;
      kept.kind = o.kind;
      kept.extremeId = o.extremeId;
      o = kept;
      continue;
    }
    o.extremeId.clear();
    std::tie(o.from, o.to) = rangeOnFile(o, channels);
  }
  return out;
}

std::vector<PartCoords> partCoordsOnGrid(const std::vector<PartCoords>& parts) {
  std::vector<PartCoords> out = parts;
  for (PartCoords& p : out)
    for (double& c : p.coords) c = onGrid(c, kChannelValue);
  return out;
}

std::vector<BonePose> bonePosesOnGrid(const std::vector<BonePose>& poses) {
  std::vector<BonePose> out = poses;
  for (BonePose& p : out) p = {p.boneId, onGrid(p.yaw, kDegrees), onGrid(p.pitch, kDegrees), onGrid(p.roll, kDegrees)};
  return out;
}

}  // namespace ink::io
