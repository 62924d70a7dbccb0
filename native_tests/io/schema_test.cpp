// docs/file-format.schema.json describes what the writer writes: saved files, the example
// file and the example in docs/file-format.md all validate (valijson, draft 7 semantics: the
// schema keeps to keywords that mean the same in draft 7 and 2020-12), broken ones do not.
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <valijson/adapters/nlohmann_json_adapter.hpp>
#include <valijson/schema.hpp>
#include <valijson/schema_parser.hpp>
#include <valijson/validator.hpp>

#include "core/io/project_json.hpp"
#include "io_fixtures.hpp"
#include "motion_path_fixtures.hpp"
#include "skeleton_fixtures.hpp"
#include "face_fixtures.hpp"
#include "approx_fixtures.hpp"
#include "gas_fixtures.hpp"
#include "tree_fixtures.hpp"

namespace ink {

namespace {
using nlohmann::json;

std::string readDoc(const std::string& name) {
  std::ifstream in(std::string(INK_SOURCE_DIR) + "/docs/" + name, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

json parsed(const std::string& text) { return json::parse(text, nullptr, false); }

class ProjectSchema : public ::testing::Test {
 protected:
  void SetUp() override {
    schemaJson_ = parsed(readDoc("file-format.schema.json"));
    ASSERT_FALSE(schemaJson_.is_discarded()) << "the schema is not valid JSON";
    valijson::SchemaParser parser(valijson::SchemaParser::kDraft7);
    valijson::adapters::NlohmannJsonAdapter adapter(schemaJson_);
    parser.populateSchema(adapter, schema_);
  }
  // Empty when valid, else the validator's first complaints.
  std::string problems(const std::string& text) {
    json doc = parsed(text);
    if (doc.is_discarded()) return "not JSON";
    valijson::Validator validator;
    valijson::ValidationResults results;
    valijson::adapters::NlohmannJsonAdapter target(doc);
    if (validator.validate(schema_, target, &results)) return {};
    std::string out;
    valijson::ValidationResults::Error e;
    for (int i = 0; i < 3 && results.popError(e); ++i) {
      for (const auto& c : e.context) out += c;
      out += ": " + e.description + "\n";
    }
    return out.empty() ? "invalid" : out;
  }
  json schemaJson_;
  valijson::Schema schema_;
};

// The first ```json block of docs/file-format.md.
std::string docExample() {
  std::string md = readDoc("file-format.md");
  std::size_t start = md.find("```json\n");
  if (start == std::string::npos) return {};
  start += 8;
  return md.substr(start, md.find("```", start) - start);
}
}  // namespace

TEST_F(ProjectSchema, saved_files_validate) {
  EXPECT_EQ(problems(saveProject(test::riggedDocument())), "");
  EXPECT_EQ(problems(saveProject(test::levelThreeDocument())), "");
  EXPECT_EQ(problems(saveProject(test::modelDocument())), "");
  EXPECT_EQ(problems(saveProject(test::everyFieldDocument())), "");
  EXPECT_EQ(problems(saveProject(test::tiltDocument())), "");
  EXPECT_EQ(problems(saveProject(test::motionPathDocument())), "");
  EXPECT_EQ(problems(saveProject(test::groupLimitsDocument())), "");
  EXPECT_EQ(problems(saveProject(test::formatSevenDocument())), "");
  EXPECT_EQ(problems(saveProject(test::formatEightDocument())), "");
  EXPECT_EQ(problems(saveProject(test::formatNineDocument())), "");
  EXPECT_EQ(problems(saveProject(test::formatTenDocument())), "");
  EXPECT_EQ(problems(saveProject(test::formatElevenDocument())), "");
  EXPECT_EQ(problems(saveProject(test::syntheticDocument(5, 200))), "");
  EXPECT_EQ(problems(saveProject(Document{})), "");
}

TEST_F(ProjectSchema, the_example_file_and_the_documented_example_validate_and_load) {
  EXPECT_EQ(problems(test::readTestFile("example-v11.inkbetween.json")), "");
  // Older files are not format-11 files: they open through the migrations, not as they stand.
  for (const char* old : {"example.inkbetween.json", "example-v2.inkbetween.json", "example-v3.inkbetween.json",
                          "example-v4.inkbetween.json", "example-v5.inkbetween.json",
                          "example-v6.inkbetween.json", "example-v7.inkbetween.json",
                          "example-v8.inkbetween.json", "example-v9.inkbetween.json",
                          "example-v10.inkbetween.json"}) {
    SCOPED_TRACE(old);
    EXPECT_NE(problems(test::readTestFile(old)), "");
    LoadResult r = loadProject(test::readTestFile(old));
    ASSERT_TRUE(r.ok()) << r.error();
    EXPECT_EQ(problems(saveProject(r.value())), "");
  }
  std::string example = docExample();
  ASSERT_FALSE(example.empty()) << "docs/file-format.md has no ```json example";
  EXPECT_EQ(problems(example), "");
  LoadResult r = loadProject(example);
  EXPECT_TRUE(r.ok()) << r.error();
}

TEST_F(ProjectSchema, files_the_reader_refuses_for_their_shape_fail_the_schema_too) {
  for (const char* file : {"newer-version.inkbetween.json", "not-inkbetween.json", "infinite-fill.inkbetween.json"}) {
    SCOPED_TRACE(file);
    EXPECT_NE(problems(test::readTestFile(file)), "");
  }
  EXPECT_NE(problems(test::currentHeader() + R"("strokes":[{"id":"s1"}]})"), "");
  EXPECT_NE(problems(test::currentHeader() + R"("strokes":[],"paper":[2,0,0,1]})"), "");
  const char* shapes[] = {
      R"("models":[{"id":"m1"}])",                                             // no channels
      R"("models":[{"id":"m1","channels":[],"blend":"cubic"}])",
      R"("scene":{"instances":[{"id":"camera","model":"m1"}]})",
      R"("scene":{"camera":{"zoom":0}})",
      R"("timeline":{"fps":60})",
      R"("timeline":{"tracks":[{"object":"camera","property":"scale"}]})",
      R"("timeline":{"tracks":[{"object":"camera","property":"zoom","keys":[{"frame":0,"value":1,"tension":2}]}]})",
      R"("timeline":{"tracks":[{"object":"camera","property":"zoom","keys":[{"frame":0,"value":1,"interpolation":"bezier"}]}]})",
      // format 3
      R"("groups":[{"id":"g1","spans":[{"curve":"s1","from":0,"to":1.5}]}])",
      R"("groups":[{"id":"g1","spans":[{"curve":"s1","from":0}]}])",
      R"("groups":[{"id":"g1","anchor":[0]}])",
      R"("groups":[{"name":"no id"}])",
      R"("deform":{"cellsX":0})",
      R"("deform":{"segments":65})",
      R"("deform":{"reach":-1})",
      R"("tips":[{"id":"t1","png":"not base64!"}])",
      R"("tips":[{"id":"t1"}])",
      R"("strokes":[{"id":"s1","path":{"points":[0,0],"widths":[1],"alphas":[1]},"style":{"brush":{"kind":"oil"}}}])",
      R"("strokes":[{"id":"s1","path":{"points":[0,0],"widths":[1],"alphas":[1]},"style":{"brush":{"spacing":0}}}])",
      R"("strokes":[{"id":"s1","path":{"points":[0,0],"widths":[1],"alphas":[1]},"style":{"brush":{"seed":-1}}}])",
      R"("strokes":[{"id":"s1","path":{"points":[0,0],"widths":[1],"alphas":[1]},"flow":[0,1.5]}])",
      // format 4
      R"("models":[{"id":"m1","channels":[],"skeleton":{}}])",
      R"("models":[{"id":"m1","channels":[],"skeleton":{"bones":[{"id":"b1","head":[0,0,0],"rest":[1,0,0],"length":5}]}}])",
      R"("models":[{"id":"m1","channels":[],"skeleton":{"bones":[{"id":"b1","head":[0,0,0],"rest":[1,0,0,0],"length":0}]}}])",
      R"("models":[{"id":"m1","channels":[],"skeleton":{"bones":[],"bindings":[{"part":"p1","curve":"s1","bone":"b1"}]}}])",
      R"("models":[{"id":"m1","channels":[],"skeleton":{"bones":[],"bindings":[{"part":"p1","bone":"b1","weights":[[0,-1,2]]}]}}])",
      R"("models":[{"id":"m1","channels":[],"skeleton":{"bones":[],"overrides":[{"id":"o1","kind":"inFront"}]}}])",
      R"("scene":{"instances":[{"id":"i1","model":"m1","bonePoses":[{"bone":"b1","yaw":0}]}]})",
      R"("timeline":{"tracks":[{"object":"i1","property":"bone:b1.twist"}]})",
  };
  for (const char* shape : shapes) {
    SCOPED_TRACE(shape);
    std::string text = test::currentHeader() +
                       (std::string(shape).rfind("\"strokes\"", 0) == 0 ? "" : R"("strokes":[],)") + shape + "}";
    EXPECT_NE(problems(text), "");
    EXPECT_FALSE(loadProject(text).ok());
  }
}

TEST_F(ProjectSchema, every_key_the_writer_writes_is_described) {
  json saved = parsed(saveProject(test::levelThreeDocument()));
  const json& props = schemaJson_["properties"];
  for (auto& [key, value] : saved.items()) EXPECT_TRUE(props.contains(key)) << key;
  for (const auto& key : schemaJson_["required"]) EXPECT_TRUE(saved.contains(key.get<std::string>())) << key;
  const json& defs = schemaJson_["$defs"];
  for (auto& [key, value] : saved["strokes"][0].items())
    EXPECT_TRUE(defs["stroke"]["properties"].contains(key)) << "stroke." << key;
  for (auto& [key, value] : saved["strokes"][0]["style"]["pressure"].items())
    EXPECT_TRUE(defs["style"]["properties"]["pressure"]["properties"].contains(key)) << "pressure." << key;
  for (auto& [key, value] : saved["strokes"][0]["fit"].items())
    EXPECT_TRUE(defs["fit"]["properties"].contains(key)) << "fit." << key;
  // Format 2: every object kind, with the hidden curve's "visible".
  const json& model = saved["models"][0];
  const std::pair<const json*, const char*> objects[] = {
      {&model, "model"}, {&model["channels"][2], "channel"}, {&model["parts"][0], "part"},
      {&model["extremes"][0], "extreme"}, {&model["extremes"][0]["curves"][2], "stroke"},
      {&saved["scene"], "scene"}, {&saved["scene"]["instances"][0], "instance"},
      {&saved["scene"]["camera"], "camera"}, {&saved["timeline"], "timeline"},
      {&saved["timeline"]["tracks"][0], "track"}, {&saved["timeline"]["tracks"][0]["keys"][3], "key"},
      // Format 3: brushes, tips, groups (sketch layer and model), their spans, the deformation.
      {&saved["strokes"][2], "stroke"}, {&saved["strokes"][1]["style"], "style"},
      {&saved["strokes"][1]["style"]["brush"], "brush"}, {&saved["tips"][0], "tip"},
      {&saved["groups"][1], "group"}, {&saved["groups"][0]["spans"][0], "span"},
      {&model["groups"][1], "group"}, {&saved["deform"], "deform"}};
  for (auto [object, def] : objects) {
    ASSERT_TRUE(object->is_object()) << def;
    for (auto& [key, value] : object->items())
      EXPECT_TRUE(defs[def]["properties"].contains(key)) << def << "." << key;
  }
  EXPECT_TRUE(model["extremes"][0]["curves"][2].contains("visible"));
  EXPECT_TRUE(saved["timeline"]["tracks"][0]["keys"][3].contains("bias"));
  EXPECT_TRUE(saved["strokes"][1]["style"]["brush"].contains("tip"));
  EXPECT_TRUE(saved["strokes"][2].contains("flow"));
  EXPECT_TRUE(saved["groups"][1].contains("parent"));
  EXPECT_TRUE(defs["stroke"]["properties"].contains("flow"));
  EXPECT_TRUE(defs["style"]["properties"].contains("brush"));
  EXPECT_TRUE(defs["instance"]["properties"].contains("groupAngles"));
  EXPECT_TRUE(saved["scene"]["instances"][0].contains("groupAngles"));
}

TEST_F(ProjectSchema, every_key_the_writer_writes_for_a_skeleton_is_described) {
  json saved = parsed(saveProject(test::riggedDocument()));
  const json& defs = schemaJson_["$defs"];
  const json& model = saved["models"][0];
  const json& skeleton = model["skeleton"];
  const std::pair<const json*, const char*> objects[] = {
      {&model, "model"}, {&skeleton, "skeleton"}, {&skeleton["bones"][1], "bone"},
      {&skeleton["bindings"][1], "binding"}, {&skeleton["bindings"][2], "binding"},
      {&skeleton["overrides"][0], "override"}, {&skeleton["overrides"][1], "override"},
      {&model["extremes"][3], "extreme"}, {&saved["scene"]["instances"][0], "instance"}};
  for (auto [object, def] : objects) {
    ASSERT_TRUE(object->is_object()) << def;
    for (auto& [key, value] : object->items()) EXPECT_TRUE(defs[def]["properties"].contains(key)) << def << "." << key;
  }
  for (auto& [key, value] : skeleton["overrides"][1]["range"].items())
    EXPECT_TRUE(defs["override"]["properties"]["range"]["properties"].contains(key)) << "range." << key;
  for (auto& [key, value] : model["extremes"][3]["partCoords"][0].items())
    EXPECT_TRUE(defs["extreme"]["properties"]["partCoords"]["items"]["properties"].contains(key)) << "partCoords." << key;
  for (auto& [key, value] : saved["scene"]["instances"][0]["bonePoses"][0].items())
    EXPECT_TRUE(defs["instance"]["properties"]["bonePoses"]["items"]["properties"].contains(key)) << "bonePoses." << key;
  EXPECT_TRUE(skeleton["bones"][1].contains("limits"));
  EXPECT_TRUE(skeleton["bindings"][1].contains("weights"));
}

}  // namespace ink
