// Format 4: a model's skeleton (bones, bindings, order overrides), an extreme's part coords and
// an instance's bone poses. Each value is checked as it is read; what the values refer to is
// checked once the model (skeleton_file_checks.cpp, part_coords_checks.cpp) or the whole
// document (document_checks.cpp) is read.
#include <cmath>

#include "core/io/project_reader.hpp"

namespace ink::io {

namespace {
// Any finite number: a rest component is judged by the quaternion's norm, and a weight by its
// own rule (negative, above 1), not by a range message.
constexpr Quantity kAnyComponent{-1e9, 1e9, 0};
}  // namespace

bool ProjectReader::readSkeleton(Skeleton& out) {
  static constexpr std::string_view kNames[] = {"bones", "bindings", "overrides"};
  if (!expectKind(JsonKind::Object, "a skeleton object {bones, bindings, overrides}")) return false;
  std::uint32_t seen = 0;
  auto onField = [&](int field) {
    switch (field) {
      case 0:
        return readList(limits_.maxBonesPerModel, "bones", "an array of bones", [&](std::size_t) {
          out.bones.emplace_back();
          return readBone(out.bones.back());
        });
      case 1:
        return readList(limits_.maxBindingsPerModel, "bindings", "an array of bindings", [&](std::size_t) {
          out.bindings.emplace_back();
          return readBinding(out.bindings.back());
        });
      default:
        return readList(limits_.maxOverridesPerModel, "order overrides", "an array of order overrides", [&](std::size_t) {
          out.overrides.emplace_back();
          return readOverride(out.overrides.back());
        });
    }
  };
  if (!readFields(kNames, seen, onField)) return false;
  return (seen & 1u) || missing("bones");
}

bool ProjectReader::readBone(Bone& out) {
  static constexpr std::string_view kNames[] = {"id", "name", "parent", "head", "rest", "length", "limits"};
  if (!expectKind(JsonKind::Object, "a bone object")) return false;
  std::uint32_t seen = 0;
  auto onField = [&](int field) {
    switch (field) {
      case 0: return readIdText(out.id);
      case 1: return readText(out.name, kMaxNameBytes);
      case 2: return readIdText(out.parentId);
      case 3: return readVec3(out.head, kPosition);
      case 4: return readRest(out.rest);
      case 5: return readScalar(out.length, kBoneLength);
      default: return readLimits(out.limits);
    }
  };
  if (!readFields(kNames, seen, onField)) return false;
  for (int f : {0, 3, 4, 5})
    if (!(seen & (1u << f))) return missing(kNames[f].data());
  return true;
}

bool ProjectReader::readRest(glm::dquat& out) {
  const char* expected = "a rotation [w, x, y, z] of 4 numbers (a unit quaternion)";
  if (!expectKind(JsonKind::Array, expected)) return false;
  double v[4];
  std::size_t count = 0;
  bool ok = in_.elements([&](std::size_t i) {
    if (i >= 4) return fail("expected 4 numbers [w, x, y, z], got more");
    JsonNumber n;
    count = i + 1;
    return expectElementNumber(i) && check(in_.readNumber(n)) && value(n, kAnyComponent, v[i], i);
  });
  if (!check(ok)) return false;
  if (count != 4) return fail("expected 4 numbers [w, x, y, z], got " + std::to_string(count));
  // Refused rather than normalised: a rotation that is not one was damaged, and guessing would
  // pose the bone somewhere the animator never put it.
  const double norm = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2] + v[3] * v[3]);
  if (!(std::abs(norm - 1) <= 1e-6))
    return fail("not a unit quaternion (its norm is " + shownNumber(norm) + ", expected 1 within 1e-6)");
  out = glm::dquat(v[0], v[1], v[2], v[3]);  // glm's constructor takes w first
  return true;
}

bool ProjectReader::readLimits(JointLimits& out) {
  static constexpr std::string_view kNames[] = {"yaw", "pitch", "roll"};
  if (!expectKind(JsonKind::Object, "an object {yaw, pitch, roll} of [min, max] pairs")) return false;
  std::uint32_t seen = 0;
  auto onField = [&](int field) {
    switch (field) {
      case 0: return readLimitPair(out.minYaw, out.maxYaw);
      case 1: return readLimitPair(out.minPitch, out.maxPitch);
      default: return readLimitPair(out.minRoll, out.maxRoll);
    }
  };
  if (!readFields(kNames, seen, onField)) return false;
  for (int f = 0; f < 3; ++f)
    if (!(seen & (1u << f))) return missing(kNames[f].data());
  out.on = true;  // written only when on
  return true;
}

bool ProjectReader::readLimitPair(double& lo, double& hi) {
  std::vector<double> pair;
  if (!readNumbers(pair, kDegrees, 2, "numbers [min, max]")) return false;
  if (pair.size() != 2) return fail("expected 2 numbers [min, max], got " + std::to_string(pair.size()));
  if (pair[0] > pair[1])
    return fail("the least angle " + shownNumber(pair[0]) + " is above the greatest " + shownNumber(pair[1]));
  lo = pair[0], hi = pair[1];
  return true;
}

bool ProjectReader::readBinding(BoneBinding& out) {
  static constexpr std::string_view kNames[] = {"part", "curve", "bone", "secondBone", "weights"};
  if (!expectKind(JsonKind::Object, "a binding object")) return false;
  std::uint32_t seen = 0;
  auto onField = [&](int field) {
    switch (field) {
      case 0: return readIdText(out.partId);
      case 1: return readIdText(out.curveId);
      case 2: return readIdText(out.boneId);
      case 3: return readIdText(out.secondBoneId);
      default:
        return readList(limits_.maxWeightKnotsPerBinding, "weight knots", "an array of [at, first, second]",
                        [&](std::size_t) {
                          out.weights.emplace_back();
                          return readWeightKnot(out.weights.back());
                        });
    }
  };
  if (!readFields(kNames, seen, onField)) return false;
  if ((seen & 1u) == bool(seen & 2u))
    return fail(seen & 1u ? "a binding holds a part or a curve, not both" : "a binding needs a \"part\" or a \"curve\"");
  if (!(seen & 4u)) return missing("bone");
  if (!out.weights.empty() && out.secondBoneId.empty()) {
    Scope s(*this, "weights");
    return fail("weights share a point between two bones, but the binding has no secondBone");
  }
  return true;
}

bool ProjectReader::readWeightKnot(WeightKnot& out) {
  std::vector<double> v;
  if (!expectKind(JsonKind::Array, "a weight knot [at, first, second]")) return false;
  // Read as plain numbers first, so a negative weight is named as such.
  if (!readNumbers(v, kAnyComponent, 3, "numbers [at, first, second]")) return false;
  if (v.size() != 3) return fail("expected 3 numbers [at, first, second], got " + std::to_string(v.size()));
  if (v[0] < kBonePlace.lo || v[0] > kBonePlace.hi) {
    Scope s(*this, std::size_t(0));
    return failRange(v[0], kBonePlace.lo, kBonePlace.hi, "a place along the bone, head 0 to tail 1");
  }
  for (std::size_t k : {1u, 2u}) {
    if (v[k] >= 0 && v[k] <= 1) continue;
    Scope s(*this, k);
    return fail(std::string(v[k] < 0 ? "a negative weight " : "a weight above 1: ") + shownNumber(v[k]));
  }
  if (!(std::abs(v[1] + v[2] - 1) <= 1e-6))
    return fail("the weights " + shownNumber(v[1]) + " and " + shownNumber(v[2]) + " sum to " +
                shownNumber(v[1] + v[2]) + ", not 1");
  out = {v[0], v[1], v[2]};
  return true;
}

bool ProjectReader::readOverride(OrderOverride& out) {
  static constexpr std::string_view kNames[] = {"id", "kind", "extreme", "front", "back", "range"};
  if (!expectKind(JsonKind::Object, "an order override object")) return false;
  std::uint32_t seen = 0;
  auto onField = [&](int field) {
    switch (field) {
      case 0: return readIdText(out.id);
      case 1: {
        static constexpr std::string_view kKinds[] = {"extremeOrder", "inFront"};
        int k = 0;
        if (!readChoice(k, kKinds, 2)) return false;
        out.kind = k == 0 ? OrderOverrideKind::ExtremeOrder : OrderOverrideKind::InFront;
        return true;
      }
      case 2: return readIdText(out.extremeId);
      case 3: return readIdText(out.frontPart);
      case 4: return readIdText(out.backPart);
      default: return readOverrideRange(out);
    }
  };
  if (!readFields(kNames, seen, onField)) return false;
  if (!(seen & 1u)) return missing("id");
  if (!(seen & 2u)) return missing("kind");
  if (out.kind == OrderOverrideKind::ExtremeOrder) return (seen & 4u) || missing("extreme");
  for (int f : {3, 4, 5})
    if (!(seen & (1u << f))) return missing(kNames[f].data());
  return true;
}

bool ProjectReader::readOverrideRange(OrderOverride& out) {
  static constexpr std::string_view kNames[] = {"channel", "from", "to"};
  if (!expectKind(JsonKind::Object, "a range object {channel, from, to}")) return false;
  std::uint32_t seen = 0;
  auto onField = [&](int field) {
    switch (field) {
      case 0: return readIdText(out.rangeChannel);
      case 1: return readScalar(out.from, kOverrideRange);
      default: return readScalar(out.to, kOverrideRange);
    }
  };
  if (!readFields(kNames, seen, onField)) return false;
  for (int f : {1, 2})
    if (!(seen & (1u << f))) return missing(kNames[f].data());
  return true;
}

bool ProjectReader::readPartCoords(std::vector<PartCoords>& out) {
  return readList(limits_.maxPartsPerModel, "parts", "an array of {part, coords}", [&](std::size_t) {
    static constexpr std::string_view kNames[] = {"part", "coords"};
    if (!expectKind(JsonKind::Object, "an object {part, coords}")) return false;
    out.emplace_back();
    PartCoords& pc = out.back();
    std::uint32_t seen = 0;
    auto onField = [&](int field) {
      if (field == 0) return readIdText(pc.partId);
      return readNumbers(pc.coords, kChannelValue, limits_.maxChannelsPerModel, "coordinates");
    };
    if (!readFields(kNames, seen, onField)) return false;
    if (!(seen & 1u)) return missing("part");
    return (seen & 2u) || missing("coords");
  });
}

bool ProjectReader::readBonePoses(std::vector<BonePose>& out) {
  return readList(limits_.maxBonesPerModel, "bones", "an array of bone poses", [&](std::size_t) {
    static constexpr std::string_view kNames[] = {"bone", "yaw", "pitch", "roll"};
    if (!expectKind(JsonKind::Object, "a bone pose {bone, yaw, pitch, roll}")) return false;
    out.emplace_back();
    BonePose& pose = out.back();
    std::uint32_t seen = 0;
    auto onField = [&](int field) {
      switch (field) {
        case 0: return readIdText(pose.boneId);
        case 1: return readScalar(pose.yaw, kDegrees);
        case 2: return readScalar(pose.pitch, kDegrees);
        default: return readScalar(pose.roll, kDegrees);
      }
    };
    if (!readFields(kNames, seen, onField)) return false;
    for (int f = 0; f < 4; ++f)
      if (!(seen & (1u << f))) return missing(kNames[f].data());
    return true;
  });
}

}  // namespace ink::io
