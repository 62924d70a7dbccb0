// Format 9's faces in the file: emotion channels' parts, generated marks and emotion groups saved
// and read back (left out when empty); broken and hostile ones refused with the path of what is
// wrong.
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/io/file_quantities.hpp"
#include "core/io/project_json.hpp"
#include "face_fixtures.hpp"
#include "tree_fixtures.hpp"

namespace ink {

namespace {
using nlohmann::json;

json faceFile() { return json::parse(saveProject(test::formatNineDocument())); }
json& face(json& p) { return p["models"][3]; }
json& smile(json& p) { return face(p)["channels"][2]; }
json& cheeky(json& p) { return face(p)["emotionGroups"][0]; }
json& generated(json& p) { return face(p)["extremes"][3]["generated"]; }

struct BadFaceFile {
  const char* what;
  std::function<void(json&)> change;
  std::string error;
};

std::vector<BadFaceFile> badFaceFiles() {
  return {
      {"an emotion channel of a part the model lacks", [](json& p) { smile(p)["parts"][0] = "p999"; },
       "models[3].channels[2].parts[0]: no part \"p999\" in this model"},
      {"a part listed twice", [](json& p) { smile(p)["parts"].push_back("p965"); },
       "models[3].channels[2].parts[1]: part \"p965\" is listed twice (also parts[0])"},
      {"an empty part id", [](json& p) { smile(p)["parts"][0] = ""; }, "models[3].channels[2].parts[0]: an id must not be empty"},
      {"parts that are no array", [](json& p) { smile(p)["parts"] = "p965"; },
       "models[3].channels[2].parts: expected an array of part ids, got a string"},
      {"an emotion channel running 0..1", [](json& p) { smile(p)["max"] = 1; },
       "models[3].channels[2].max: an emotion channel runs 0..100 (%), got 0..1"},
      {"an emotion channel from -100", [](json& p) { smile(p)["min"] = -100; },
       "models[3].channels[2].min: an emotion channel runs 0..100 (%), got -100..100"},
      {"an emotion channel not neutral by default", [](json& p) { smile(p)["default"] = 50; },
       "models[3].channels[2].default: an emotion channel is neutral at 0 (its default), got 50"},
      {"the yaw channel as an emotion channel", [](json& p) { face(p)["channels"][0]["parts"] = json::array({"p965"}); },
       "models[3].channels[0].parts: the yaw and pitch channels cannot be emotion channels (of parts)"},
      {"a group member that is no channel", [](json& p) { cheeky(p)["members"][1]["channel"] = "c999"; },
       "models[3].emotionGroups[0].members[1].channel: no channel \"c999\" in this model"},
      {"a group member that is the yaw", [](json& p) { cheeky(p)["members"][1]["channel"] = "yaw"; },
       "models[3].emotionGroups[0].members[1].channel: channel \"yaw\" is not an emotion channel (it lists no parts)"},
      {"a channel twice in a group", [](json& p) { cheeky(p)["members"][1]["channel"] = "c964"; },
       "models[3].emotionGroups[0].members[1].channel: channel \"c964\" is in the group twice (also members[0])"},
      {"a degree of 150", [](json& p) { cheeky(p)["members"][0]["degree"] = 150; },
       "models[3].emotionGroups[0].members[0].degree: 150 is outside 0..100"},
      {"a degree of 1e308", [](json& p) { cheeky(p)["members"][0]["degree"] = 1e308; },
       "models[3].emotionGroups[0].members[0].degree: 1e+308 is outside 0..100"},
      {"a member without a degree", [](json& p) { cheeky(p)["members"][0].erase("degree"); },
       "models[3].emotionGroups[0].members[0].degree: required field is missing"},
      {"two groups of one id", [](json& p) { face(p)["emotionGroups"].push_back(cheeky(p)); },
       "models[3].emotionGroups[1].id: duplicate id \"g972\" (also emotionGroups[0].id)"},
      {"a group without members", [](json& p) { cheeky(p).erase("members"); },
       "models[3].emotionGroups[0].members: required field is missing"},
      {"groups that are no array", [](json& p) { face(p)["emotionGroups"] = 5; },
       "models[3].emotionGroups: expected an array of emotion groups, got a number"},
      {"a million members", [](json& p) { cheeky(p)["members"] = json::array(); for (int i = 0; i < 200; ++i) cheeky(p)["members"].push_back({{"channel", "c964"}, {"degree", 1}}); },
       "models[3].emotionGroups[0].members: more than 100 members (the limit)"},
      {"a generated mark of no channel", [](json& p) { generated(p)["channel"] = "c999"; },
       "models[3].extremes[3].generated.channel: no channel \"c999\" in this model"},
      {"a generated mark of a model-wide channel", [](json& p) { generated(p)["channel"] = "pitch"; },
       "models[3].extremes[3].generated.channel: channel \"pitch\" is not an emotion channel (it lists no parts)"},
      {"a fingerprint of 15 digits", [](json& p) { generated(p)["fingerprint"] = "123456789abcdef"; },
       "models[3].extremes[3].generated.fingerprint: expected 16 hex digits, got \"123456789abcdef\""},
      {"a fingerprint that is no hex", [](json& p) { generated(p)["fingerprint"] = "0123456789abcdeg"; },
       "models[3].extremes[3].generated.fingerprint: expected 16 hex digits, got \"0123456789abcdeg\""},
      {"a fingerprint as a number", [](json& p) { generated(p)["fingerprint"] = 12; },
       "models[3].extremes[3].generated.fingerprint: expected a string, got a number"},
      {"a mark without a fingerprint", [](json& p) { generated(p).erase("fingerprint"); },
       "models[3].extremes[3].generated.fingerprint: required field is missing"},
  };
}
}  // namespace

TEST(FaceFile, every_field_of_a_face_round_trips) {
  const Document d = test::formatNineDocument();
  const std::string text = saveProject(d);
  LoadResult r = loadProject(text);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r.value(), d) << "every value of the fixture is on its grid already";
  const DocumentModel& m = r.value().models[3];
  EXPECT_EQ(m.channels[2].partIds, std::vector<std::string>{"p965"});
  ASSERT_TRUE(m.extremes[3].generated.has_value());
  EXPECT_EQ(m.extremes[3].generated->fingerprint, 0x0123456789abcdefull);
  EXPECT_EQ(m.emotionGroups, test::faceModel().emotionGroups);
  EXPECT_EQ(saveProject(r.value()), text);
}

TEST(FaceFile, a_model_without_faces_writes_none_of_the_fields) {
  const json p = faceFile();
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_FALSE(p["models"][i].contains("emotionGroups")) << i;
    for (const json& c : p["models"][i]["channels"]) EXPECT_FALSE(c.contains("parts")) << i;
    for (const json& e : p["models"][i]["extremes"]) EXPECT_FALSE(e.contains("generated")) << i;
  }
  EXPECT_FALSE(p["models"][3]["extremes"][0].contains("generated")) << "a drawn extreme has no mark";
  EXPECT_FALSE(p["models"][3]["channels"][1].contains("parts")) << "pitch";
  EXPECT_EQ(p["models"][3]["extremes"][3]["generated"]["fingerprint"], "0123456789abcdef");
}

TEST(FaceFile, an_empty_parts_list_is_a_channel_of_the_whole_model) {
  json p = faceFile();
  face(p)["channels"][3]["parts"] = json::array();
  face(p)["emotionGroups"][0]["members"].erase(1);  // squint is no emotion channel now
  face(p)["channels"][3]["max"] = 1;  // so it may run 0..1
  for (json& e : face(p)["extremes"]) e["coords"][3] = 0;
  LoadResult r = loadProject(p.dump());
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_FALSE(r.value().models[3].channels[3].emotion());
}

TEST(FaceFile, degrees_off_their_grid_or_range_are_saved_as_the_reader_takes_them) {
  Document d = test::formatNineDocument();
  d.models[3].emotionGroups[0].members[0].degree = 33.333333;
  d.models[3].emotionGroups[0].members[1].degree = std::nan("");
  LoadResult r = loadProject(saveProject(d));
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r.value(), io::onFileGrid(d));
  EXPECT_EQ(r.value().models[3].emotionGroups[0].members[0].degree, 33.3333);
  EXPECT_EQ(r.value().models[3].emotionGroups[0].members[1].degree, 0);
}

TEST(FaceFile, broken_and_hostile_faces_are_refused_with_their_path) {
  for (const BadFaceFile& bad : badFaceFiles()) {
    json p = faceFile();
    bad.change(p);
    LoadResult r = loadProject(p.dump());
    ASSERT_FALSE(r.ok()) << bad.what;
    EXPECT_EQ(r.error(), bad.error) << bad.what;
  }
}

}  // namespace ink
