// Format 2: the timeline (frame rate, length) and its tracks of keys. What a track targets is
// checked once the whole file is read (document_checks.cpp); key order is checked here.
#include "core/io/project_reader.hpp"

namespace ink::io {

bool ProjectReader::readTimeline(Timeline& out) {
  static constexpr std::string_view kNames[] = {"fps", "frameCount", "tracks", "motionPaths"};
  if (!expectKind(JsonKind::Object, "an object {fps, frameCount, tracks}")) return false;
  std::uint32_t seen = 0;
  auto onField = [&](int field) {
    std::int64_t v;
    switch (field) {
      case 0:
        if (!readInteger(v, 1, 1000)) return false;
        if (!isFrameRate(int(v)))
          return fail("expected " + frameRateChoices() + " frames per second, got " + std::to_string(v));
        out.fps = int(v);
        return true;
      case 1:
        if (!readInteger(v, 1, kMaxFrameCount)) return false;
        out.frameCount = int(v);
        return true;
      case 2:
        return readList(limits_.maxTracks, "tracks", "an array of tracks", [&](std::size_t) {
          out.tracks.emplace_back();
          return readTrack(out.tracks.back());
        });
      default:  // format 7
        return readList(limits_.maxTracks, "motionPaths", "an array of motion paths", [&](std::size_t) {
          out.motionPaths.emplace_back();
          return readMotionPath(out.motionPaths.back());
        });
    }
  };
  return readFields(kNames, seen, onField, unknownBit(FormatField::MotionPaths, 3));
}

bool ProjectReader::readTrack(Track& out) {
  static constexpr std::string_view kNames[] = {"object", "property", "keys"};
  if (!expectKind(JsonKind::Object, "a track object")) return false;
  std::uint32_t seen = 0;
  auto onField = [&](int field) {
    switch (field) {
      case 0: return readIdText(out.target.object);
      case 1: return readText(out.target.property, kMaxIdBytes + 8);
      default:
        return readList(limits_.maxKeys, "keys", "an array of keys", [&](std::size_t i) {
          if (++keysRead_ > limits_.maxKeys)
            return fail("more than " + std::to_string(limits_.maxKeys) + " keys in the timeline (the limit)");
          out.keys.emplace_back();
          if (!readKey(out.keys.back())) return false;
          if (i == 0) return true;
          const double before = out.keys[i - 1].frame, at = out.keys[i].frame;
          if (gridSteps(at, kFrame) > gridSteps(before, kFrame)) return true;
          Scope s(*this, "frame");
          return fail(shownNumber(at) + " is not after the previous key's frame " + shownNumber(before) +
                      " (keys are in frame order, one per frame)");
        });
    }
  };
  if (!readFields(kNames, seen, onField)) return false;
  if (!(seen & 1u)) return missing("object");
  if (!(seen & 2u)) return missing("property");
  return true;
}

bool ProjectReader::readKey(Key& out) {
  static constexpr std::string_view kNames[] = {"frame", "value", "interpolation", "tension",
                                                "continuity", "bias"};
  if (!expectKind(JsonKind::Object, "a key object {frame, value, ...}")) return false;
  std::uint32_t seen = 0;
  auto onField = [&](int field) {
    switch (field) {
      case 0: return readScalar(out.frame, kFrame);
      case 1: return readScalar(out.value, kKeyValue);
      case 2: {
        static constexpr KeyInterpolation kKinds[] = {KeyInterpolation::Hold, KeyInterpolation::Linear,
                                                      KeyInterpolation::EaseInOut, KeyInterpolation::KochanekBartels};
        return readName(out.interpolation, kKinds);
      }
      case 3: return readScalar(out.tension, kTcb);
      case 4: return readScalar(out.continuity, kTcb);
      default: return readScalar(out.bias, kTcb);
    }
  };
  if (!readFields(kNames, seen, onField)) return false;
  if (!(seen & 1u)) return missing("frame");
  if (!(seen & 2u)) return missing("value");
  return true;
}

}  // namespace ink::io
