// Edits keep a model's facial emotion channels, emotion groups and generated marks sound
// (core/face/emotion_checks.hpp through model_soundness.hpp): an edit that would leave a broken
// one is refused with what is wrong, named for the animator.
#include <gtest/gtest.h>

#include <cmath>

#include "core/commands/model_soundness.hpp"
#include "core/doc/model_step.hpp"
#include "core/face/emotion_channels.hpp"

namespace ink {

namespace {

Stroke line(const std::string& id, double x) {
  Stroke s;
  s.id = id;
  s.path.points = {{x, 0}, {x, -10}, {x, -20}, {x, -30}};
  s.path.widths = {2, 2, 2, 2};
  s.path.alphas = {1, 1, 1, 1};
  return s;
}

DocumentModel face() {
  DocumentModel m = makeDocumentModel("m1", "Face");
  m.parts = {{"p2", "Mouth", {"s4"}}, {"p3", "Eyes", {"s5"}}};
  m.channels.push_back({"c6", "smile", ChannelKind::Custom, kNeutralDegree, kFullDegree, kNeutralDegree, {"p2"}});
  m.extremes.push_back({"e7", {0, 0, 0}, {line("s4", 0), line("s5", 10)}, {}, {}});
  m.extremes.push_back({"e8", {0, 0, 100}, {line("s4", 2), line("s5", 10)}, {}, {}});
  m.emotionGroups.push_back({"g9", "cheeky", {{"c6", 70}}});
  return m;
}

}  // namespace

TEST(EmotionSoundness, a_sound_face_has_no_problem) { EXPECT_EQ(modelProblem(nullptr, face()), std::nullopt); }

TEST(EmotionSoundness, each_broken_rule_is_named_for_the_animator) {
  struct Case {
    const char* what;
    void (*breakIt)(DocumentModel&);
    const char* message;
  };
  const Case cases[] = {
      {"a part the model lacks", [](DocumentModel& m) { m.channels[2].partIds = {"p404"}; },
       "Emotion channel 'smile': no part \"p404\" in this model"},
      {"a part twice", [](DocumentModel& m) { m.channels[2].partIds = {"p2", "p2"}; },
       "Emotion channel 'smile': part \"p2\" is listed twice (also parts[0])"},
      {"a 0..1 range", [](DocumentModel& m) { m.channels[2].max = 1; },
       "Emotion channel 'smile': an emotion channel runs 0..100 (%), got 0..1"},
      {"a default of 50", [](DocumentModel& m) { m.channels[2].defaultValue = 50; },
       "Emotion channel 'smile': an emotion channel is neutral at 0 (its default), got 50"},
      {"the pitch as an emotion", [](DocumentModel& m) { m.channels[1].partIds = {"p3"}; },
       "Emotion channel 'X rotation': the yaw and pitch channels cannot be emotion channels (of parts)"},
      {"a member that is gone", [](DocumentModel& m) { m.emotionGroups[0].members[0].channelId = "c404"; },
       "Emotion group 'cheeky': no channel \"c404\" in this model"},
      {"a member twice", [](DocumentModel& m) { m.emotionGroups[0].members.push_back({"c6", 10}); },
       "Emotion group 'cheeky': channel \"c6\" is in the group twice (also members[0])"},
      {"a NaN degree", [](DocumentModel& m) { m.emotionGroups[0].members[0].degree = std::nan(""); },
       "Emotion group 'cheeky': a degree runs 0..100 (%), got nan"},
      {"a degree of 101", [](DocumentModel& m) { m.emotionGroups[0].members[0].degree = 101; },
       "Emotion group 'cheeky': a degree runs 0..100 (%), got 101"},
      {"two groups of one id", [](DocumentModel& m) { m.emotionGroups.push_back(m.emotionGroups[0]); },
       "Emotion group 'cheeky': duplicate id \"g9\" (also emotionGroups[0].id)"},
      {"a mark of a model-wide channel", [](DocumentModel& m) { m.extremes[1].generated = GeneratedExpression{"yaw", 1}; },
       "Extreme e8: channel \"yaw\" is not an emotion channel (it lists no parts)"},
  };
  for (const Case& c : cases) {
    DocumentModel m = face();
    c.breakIt(m);
    std::optional<std::string> why = modelProblem(nullptr, m);
    ASSERT_TRUE(why.has_value()) << c.what;
    EXPECT_EQ(*why, c.message) << c.what;
  }
}

TEST(EmotionSoundness, an_edit_that_breaks_an_emotion_channel_is_refused_and_changes_nothing) {
  Document doc;
  doc.models.push_back(face());
  const Document before = doc;
  DocumentModel broken = face();
  broken.parts.erase(broken.parts.begin());  // the mouth goes, the smile still names it
  Edit edit;
  edit.modelSteps.push_back(step::SetHeader{"m1", headerOf(doc.models[0]), headerOf(broken)});
  std::optional<std::string> why = modelsStaySound(doc, edit);
  ASSERT_TRUE(why.has_value());
  EXPECT_EQ(*why, "Emotion channel 'smile': no part \"p2\" in this model");
  EXPECT_EQ(doc, before);
}

}  // namespace ink
