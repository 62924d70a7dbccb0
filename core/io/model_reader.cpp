// Format 2: the models, with their channels, parts and extremes (whose curves are strokes read
// exactly as the sketch layer's), from format 3 their point groups, from format 4 their skeletons
// from format 8 their trees (tree_reader.cpp) and from format 9 their emotion channels' parts,
// generated marks and emotion groups (face_reader.cpp), from format 10 their gaseous phenomena
// (gas_reader.cpp), from format 11 their approximate 3D objects (approx_reader.cpp). Each model is checked as a whole once read
// (model_checks.cpp): its fields may come in any order.
#include "core/io/project_reader.hpp"

namespace ink::io {

bool ProjectReader::readChoice(int& out, const std::string_view* names, std::size_t count) {
  std::string name;
  if (!expectKind(JsonKind::String, "a string") || !check(in_.readString(&name))) return false;
  for (std::size_t i = 0; i < count; ++i)
    if (name == names[i]) return out = int(i), true;
  std::string expected;
  for (std::size_t i = 0; i < count; ++i) {
    if (i) expected += i + 1 == count ? " or " : ", ";
    expected += "\"" + std::string(names[i]) + "\"";
  }
  return fail("expected " + expected + ", got \"" + shown(name) + "\"");
}

bool ProjectReader::readInteger(std::int64_t& out, std::int64_t lo, std::int64_t hi) {
  if (!expectKind(JsonKind::Number, "an integer")) return false;
  JsonNumber n;
  if (!check(in_.readNumber(n))) return false;
  if (!toInteger(n, out) || out < lo || out > hi)
    return fail("expected an integer from " + std::to_string(lo) + " to " + std::to_string(hi) +
                ", got " + shown(n.text));
  return true;
}

bool ProjectReader::readNumbers(std::vector<double>& out, Quantity q, std::size_t limit, const char* what) {
  if (!expectKind(JsonKind::Array, "an array of numbers")) return false;
  return check(in_.elements([&](std::size_t i) {
    if (i >= limit) return fail("more than " + std::to_string(limit) + " " + what + " (the limit)");
    JsonNumber n;
    double v;
    if (!expectElementNumber(i) || !check(in_.readNumber(n)) || !value(n, q, v, i)) return false;
    out.push_back(v);
    return true;
  }));
}

bool ProjectReader::readModels(std::vector<DocumentModel>& out) {
  return readList(limits_.maxModels, "models", "an array of models", [&](std::size_t) {
    out.emplace_back();
    return readModel(out.back());
  });
}

bool ProjectReader::readModel(DocumentModel& m) {
  static constexpr std::string_view kNames[] = {"id",     "name",     "blend",    "channels", "parts",
                                                "extremes", "groups", "skeleton", "tree",     "treeRole", "emotionGroups", "gas", "approx"};
  if (!expectKind(JsonKind::Object, "a model object")) return false;
  std::uint32_t seen = 0;
  auto onField = [&](int field) {
    switch (field) {
      case 0: return readIdText(m.id);
      case 1: return readText(m.name, kMaxNameBytes);
      case 2: {
        static constexpr BlendMode kBlends[] = {BlendMode::Linear, BlendMode::Smooth};
        return readName(m.blend, kBlends);
      }
      case 3:
        return readList(limits_.maxChannelsPerModel, "channels", "an array of channels", [&](std::size_t) {
          m.channels.emplace_back();
          return readChannel(m.channels.back());
        });
      case 4:
        return readList(limits_.maxPartsPerModel, "parts", "an array of parts", [&](std::size_t) {
          m.parts.emplace_back();
          return readPart(m.parts.back());
        });
      case 5:
        return readList(limits_.maxExtremesPerModel, "extremes", "an array of extremes", [&](std::size_t) {
          m.extremes.emplace_back();
          return readExtreme(m.extremes.back());
        });
      case 6: return readGroups(m.groups);
      case 7: return readSkeleton(m.skeleton);
      case 8: return readTree(m.tree);
      case 9: return readTreeRole(m.treeRole);
      case 10: return readEmotionGroups(m.emotionGroups);
      case 11: return readGas(m.gas);
      default: return readApprox(m.approx);
    }
  };
  const std::uint32_t unknown = unknownBit(FormatField::ModelGroups, 6) | unknownBit(FormatField::ModelSkeleton, 7) |
                                unknownBit(FormatField::ModelTree, 8) | unknownBit(FormatField::ModelTreeRole, 9) |
                                unknownBit(FormatField::ModelEmotionGroups, 10) |
                                unknownBit(FormatField::ModelGas, 11) | unknownBit(FormatField::ModelApprox, 12);
  if (!readFields(kNames, seen, onField, unknown)) return false;
  if (!(seen & 1u)) return missing("id");
  if (!(seen & (1u << 3))) return missing("channels");
  if (m.tree.isTree && m.treeRole != TreeRole::None) {
    Scope s(*this, "treeRole");
    return fail("a tree cannot be an element of the tree repository (it is grown from its rules, not drawn)");
  }
  if (m.gas.isGas && (m.tree.isTree || m.treeRole != TreeRole::None)) {
    Scope s(*this, m.tree.isTree ? "tree" : "treeRole");
    return fail("a phenomenon cannot be a tree or an element of the tree repository (its extremes are its path, not drawn)");
  }
  if (!checkModel(m) || !checkModelApprox(m)) return false;
  // A file may list bones in any order; the model keeps parents first (checkModel found no
  // missing parent and no loop, so the sort cannot fail).
  return sortBonesParentsFirst(m.skeleton.bones);
}

bool ProjectReader::readChannel(Channel& c) {
  static constexpr std::string_view kNames[] = {"id", "name", "kind", "min", "max", "default", "parts"};
  if (!expectKind(JsonKind::Object, "a channel object")) return false;
  std::uint32_t seen = 0;
  auto onField = [&](int field) {
    switch (field) {
      case 0: return readIdText(c.id);
      case 1: return readText(c.name, kMaxNameBytes);
      case 2: {
        static constexpr ChannelKind kKinds[] = {ChannelKind::Yaw, ChannelKind::Pitch, ChannelKind::Custom};
        return readName(c.kind, kKinds);
      }
      case 3: return readScalar(c.min, kChannelValue);
      case 4: return readScalar(c.max, kChannelValue);
      case 5: return readScalar(c.defaultValue, kChannelValue);
      default: return readChannelParts(c.partIds);
    }
  };
  if (!readFields(kNames, seen, onField, unknownBit(FormatField::ChannelParts, 6))) return false;
  for (int f : {0, 2, 3, 4, 5})
    if (!(seen & (1u << f))) return missing(kNames[f].data());
  return true;
}

bool ProjectReader::readPart(Part& p) {
  static constexpr std::string_view kNames[] = {"id", "name", "curves"};
  if (!expectKind(JsonKind::Object, "a part object")) return false;
  std::uint32_t seen = 0;
  auto onField = [&](int field) {
    switch (field) {
      case 0: return readIdText(p.id);
      case 1: return readText(p.name, kMaxNameBytes);
      default:
        return readList(limits_.maxStrokes, "curves", "an array of curve ids", [&](std::size_t) {
          p.curveIds.emplace_back();
          return readIdText(p.curveIds.back());
        });
    }
  };
  if (!readFields(kNames, seen, onField)) return false;
  return (seen & 1u) || missing("id");
}

bool ProjectReader::readExtreme(Extreme& e) {
  static constexpr std::string_view kNames[] = {"id", "coords", "curves", "partCoords", "generated"};
  if (!expectKind(JsonKind::Object, "an extreme object")) return false;
  std::uint32_t seen = 0;
  auto onField = [&](int field) {
    switch (field) {
      case 0: return readIdText(e.id);
      case 1: return readNumbers(e.coords, kChannelValue, limits_.maxChannelsPerModel, "coordinates");
      case 3: return readPartCoords(e.partCoords);
      case 4: return readGenerated(e.generated);
      default: {
        extremeIds_.clear();
        if (!expectKind(JsonKind::Array, "an array of strokes")) return false;
        return check(in_.elements([&](std::size_t i) {
          if (!countStroke()) return false;
          Scope s(*this, i);
          e.curves.emplace_back();
          return readStroke(e.curves.back(), i, extremeIds_, "curves");
        }));
      }
    }
  };
  const std::uint32_t unknown =
      unknownBit(FormatField::ExtremePartCoords, 3) | unknownBit(FormatField::ExtremeGenerated, 4);
  if (!readFields(kNames, seen, onField, unknown)) return false;
  if (!(seen & 1u)) return missing("id");
  if (!(seen & 2u)) return missing("coords");
  return true;
}

}  // namespace ink::io
