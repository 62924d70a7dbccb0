// Format 2: the scene (instances of models placed in 3D) and its camera; format 3 adds each
// instance's group angles, format 4 its bone poses. References to models are checked once the whole file is read
// (document_checks.cpp). Format 5 adds the camera's output.
#include "core/io/instance_fields.hpp"
#include "core/io/project_reader.hpp"

namespace ink::io {

bool ProjectReader::readScene(Scene& out) {
  static constexpr std::string_view kNames[] = {"instances", "camera"};
  if (!expectKind(JsonKind::Object, "an object {instances, camera}")) return false;
  std::uint32_t seen = 0;
  auto onField = [&](int field) {
    if (field == 1) return readCamera(out.camera);
    return readList(limits_.maxInstances, "instances", "an array of instances", [&](std::size_t) {
      out.instances.emplace_back();
      instanceFields_.emplace_back();
      return readInstance(out.instances.back(), instanceFields_.back());
    });
  };
  return readFields(kNames, seen, onField);
}

bool ProjectReader::readInstance(Instance& out, InstanceFields& fields) {
  static constexpr std::string_view kNames[] = {"id", "model", "position", "orientation", "channels", "groupAngles", "bonePoses"};
  if (!expectKind(JsonKind::Object, "an instance object")) return false;
  std::uint32_t seen = 0;
  auto onField = [&](int field) {
    switch (field) {
      case 0:
        if (!readIdText(out.id)) return false;
        return out.id != "camera" || fail("\"camera\" names the camera in tracks; an instance cannot have it as id");
      case 1: return readIdText(out.modelId);
      case 2: return readVec3(out.position, kPosition);
      case 3: return readOrientation(out.orientation);
      case 4: return readIdValues(fields.channels, limits_.maxChannelsPerModel, "channel", kChannelValue);
      case 5: return readIdValues(fields.groupAngles, limits_.maxGroups, "group", kDegrees);
      default: return readBonePoses(fields.bonePoses);
    }
  };
  const std::uint32_t unknown =
      unknownBit(FormatField::InstanceGroupAngles, 5) | unknownBit(FormatField::InstanceBonePoses, 6);
  if (!readFields(kNames, seen, onField, unknown)) return false;
  setFields(out, fields);
  if (!(seen & 1u)) return missing("id");
  if (!(seen & 2u)) return missing("model");
  return true;
}

bool ProjectReader::readVec3(glm::dvec3& out, Quantity q) {
  if (!expectKind(JsonKind::Array, "an array of 3 numbers")) return false;
  double v[3];
  std::size_t count = 0;
  bool ok = in_.elements([&](std::size_t i) {
    if (i >= 3) return fail("expected 3 numbers, got more");
    JsonNumber n;
    count = i + 1;
    return expectElementNumber(i) && check(in_.readNumber(n)) && value(n, q, v[i], i);
  });
  if (!check(ok)) return false;
  if (count != 3) return fail("expected 3 numbers, got " + std::to_string(count));
  out = {v[0], v[1], v[2]};
  return true;
}

bool ProjectReader::readOrientation(Orientation& out) {
  glm::dvec3 v;
  if (!readVec3(v, kDegrees)) return false;
  out = {v.x, v.y, v.z};
  return true;
}

bool ProjectReader::readIdValues(std::vector<std::pair<std::string, double>>& out, std::size_t limit,
                                 const char* kind, Quantity q) {
  if (!expectKind(JsonKind::Object, (std::string("an object {") + kind + "Id: value}").c_str())) return false;
  std::unordered_map<std::string, std::size_t> met;  // a hundred groups posed: no quadratic scan
  return check(in_.members([&](const std::string& key) {
    Scope s(*this, key);
    if (out.size() >= limit) return fail("more than " + std::to_string(limit) + " " + kind + "s (the limit)");
    if (!met.emplace(key, out.size()).second) return fail("appears twice in the same object");
    if (key.empty() || key.size() > kMaxIdBytes)
      return fail(std::string("a ") + kind + " id is 1.." + std::to_string(kMaxIdBytes) + " bytes");
    double v;
    if (!readScalar(v, q)) return false;
    out.emplace_back(key, v);
    return true;
  }));
}

bool ProjectReader::readCamera(Camera& out) {
  static constexpr std::string_view kNames[] = {"position", "orientation", "zoom", "output"};
  if (!expectKind(JsonKind::Object, "an object {position, orientation, zoom, output}")) return false;
  std::uint32_t seen = 0;
  auto onField = [&](int field) {
    switch (field) {
      case 0: return readVec3(out.position, kPosition);
      case 1: return readOrientation(out.orientation);
      case 2: return readScalar(out.zoom, kZoom);
      default: return readOutput(out.output);
    }
  };
  return readFields(kNames, seen, onField, unknownBit(FormatField::CameraOutput, 3));
}

// Format 5: the picture the camera hands in.
bool ProjectReader::readOutput(CameraOutput& out) {
  static constexpr std::string_view kNames[] = {"width", "height", "background", "safeArea"};
  static constexpr OutputBackground kBackgrounds[] = {OutputBackground::Paper, OutputBackground::Transparent};
  if (!expectKind(JsonKind::Object, "an object {width, height, background, safeArea}")) return false;
  std::uint32_t seen = 0;
  auto onField = [&](int field) {
    std::int64_t v;
    switch (field) {
      case 0: return readInteger(v, kMinOutputSide, kMaxOutputSide) && (out.width = int(v), true);
      case 1: return readInteger(v, kMinOutputSide, kMaxOutputSide) && (out.height = int(v), true);
      case 2: return readName(out.background, kBackgrounds);
      default: return readBool(out.safeArea);
    }
  };
  if (!readFields(kNames, seen, onField)) return false;
  if (!(seen & 1u)) return missing("width");
  if (!(seen & 2u)) return missing("height");
  return true;
}

}  // namespace ink::io
