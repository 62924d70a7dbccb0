// A hostile project file with a broken face (format 9) is refused by the studio with its reason,
// and the project open before stays exactly as it was.
#include <gtest/gtest.h>

#include "native_tests/studio/studio_script.hpp"

namespace ink {

namespace {
std::string replaced(std::string text, const std::string& what, const std::string& with) {
  const std::size_t at = text.find(what);
  if (at == std::string::npos) return "(not found: " + what + ")";
  return text.replace(at, what.size(), with);
}
}  // namespace

TEST(StudioFacesFile, a_broken_emotion_channel_group_or_mark_is_refused_and_the_open_project_stays) {
  Studio s;
  test::makeTwoExtremes(s);
  ASSERT_TRUE(s.setChannel("yaw", 30).ok());
  const std::string before = s.saveProject();
  const std::uint64_t revision = s.documentRevision();
  const std::string pitch = R"("kind":"pitch","min":-90,"max":90,"default":0})";
  struct Case {
    std::string text, error;
  };
  const Case cases[] = {
      {replaced(before, pitch, pitch + R"(,{"id":"c900","name":"smile","kind":"custom","min":0,"max":100,"default":0,"parts":["p404"]})"),
       "models[0].channels[2].parts[0]: no part \"p404\" in this model"},
      {replaced(before, R"("groups":[])", R"("groups":[],"emotionGroups":[{"id":"g1","name":"cheeky","members":[{"channel":"yaw","degree":50}]}])"),
       "models[0].emotionGroups[0].members[0].channel: channel \"yaw\" is not an emotion channel (it lists no parts)"},
      {replaced(before, R"("coords":[0,0])", R"("coords":[0,0],"generated":{"channel":"c404","fingerprint":"00000000000000ff"})"),
       "models[0].extremes[0].generated.channel: no channel \"c404\" in this model"},
  };
  for (const Case& c : cases) {
    Result<> r = s.openProject(c.text);
    ASSERT_FALSE(r.ok()) << c.text.substr(0, 200);
    EXPECT_EQ(r.error(), c.error);
  }
  EXPECT_EQ(s.saveProject(), before);
  EXPECT_EQ(s.documentRevision(), revision);
  EXPECT_EQ(s.sliders().coords.at(0), 30);
}

}  // namespace ink
