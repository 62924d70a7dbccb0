// Format 9: a channel's "parts" (a facial emotion channel), an extreme's "generated" mark and a
// model's "emotionGroups" (chapter 6). Values are checked as they are read; the rules across the
// model (parts that exist, members that are emotion channels, ranges 0..100) are core/face's
// emotion_checks, here with the path in the file.
#include <algorithm>

#include "core/face/emotion_checks.hpp"
#include "core/io/project_reader.hpp"

namespace ink::io {

namespace {
bool hexDigit(char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F'); }
}  // namespace

bool ProjectReader::readChannelParts(std::vector<std::string>& out) {
  return readList(limits_.maxPartsPerModel, "parts", "an array of part ids", [&](std::size_t) {
    out.emplace_back();
    return readIdText(out.back());
  });
}

bool ProjectReader::readGenerated(std::optional<GeneratedExpression>& out) {
  static constexpr std::string_view kNames[] = {"channel", "fingerprint"};
  if (!expectKind(JsonKind::Object, "an object {channel, fingerprint}")) return false;
  GeneratedExpression g;
  std::uint32_t seen = 0;
  auto onField = [&](int field) {
    if (field == 0) return readIdText(g.channelId);
    std::string text;
    if (!readText(text, 64)) return false;
    if (text.size() != 16 || !std::all_of(text.begin(), text.end(), hexDigit))
      return fail("expected 16 hex digits, got \"" + shown(text) + "\"");
    g.fingerprint = std::stoull(text, nullptr, 16);
    return true;
  };
  if (!readFields(kNames, seen, onField)) return false;
  if (!(seen & 1u)) return missing("channel");
  if (!(seen & 2u)) return missing("fingerprint");
  out = g;
  return true;
}

bool ProjectReader::readEmotionGroups(std::vector<EmotionGroup>& out) {
  return readList(kMaxEmotionGroupsPerModel, "emotion groups", "an array of emotion groups", [&](std::size_t) {
    out.emplace_back();
    return readEmotionGroup(out.back());
  });
}

bool ProjectReader::readEmotionGroup(EmotionGroup& g) {
  static constexpr std::string_view kNames[] = {"id", "name", "members"};
  if (!expectKind(JsonKind::Object, "an emotion group object {id, name, members}")) return false;
  std::uint32_t seen = 0;
  auto onField = [&](int field) {
    switch (field) {
      case 0: return readIdText(g.id);
      case 1: return readText(g.name, kMaxNameBytes);
      default:
        return readList(limits_.maxChannelsPerModel, "members", "an array of members {channel, degree}",
                        [&](std::size_t) {
                          g.members.emplace_back();
                          return readEmotionDegree(g.members.back());
                        });
    }
  };
  if (!readFields(kNames, seen, onField)) return false;
  if (!(seen & 1u)) return missing("id");
  if (!(seen & 4u)) return missing("members");
  return true;
}

bool ProjectReader::readEmotionDegree(EmotionDegree& d) {
  static constexpr std::string_view kNames[] = {"channel", "degree"};
  if (!expectKind(JsonKind::Object, "a member object {channel, degree}")) return false;
  std::uint32_t seen = 0;
  auto onField = [&](int field) { return field == 0 ? readIdText(d.channelId) : readScalar(d.degree, kEmotionDegree); };
  if (!readFields(kNames, seen, onField)) return false;
  if (!(seen & 1u)) return missing("channel");
  if (!(seen & 2u)) return missing("degree");
  return true;
}

bool ProjectReader::checkEmotions(const DocumentModel& m) {
  std::optional<EmotionProblem> p = emotionProblem(m, m.emotionGroups);
  if (!p) return true;
  Scope list(*this, std::string_view(p->list)), at(*this, p->index), field(*this, std::string_view(p->field));
  if (!p->item) {
    if (!p->itemField) return fail(p->message);
    Scope inner(*this, std::string_view(p->itemField));
    return fail(p->message);
  }
  Scope item(*this, *p->item);
  if (!p->itemField) return fail(p->message);
  Scope inner(*this, std::string_view(p->itemField));
  return fail(p->message);
}

}  // namespace ink::io
