// Format 11's approximate 3D models in the file: every field of a model's "approx" saved and
// read back exactly; nothing written for a model without objects; normals renormalised on
// read; broken and hostile specs refused with the path of what is wrong (one rule set with the
// commands: core/approx/approx_checks.hpp).
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "approx_fixtures.hpp"
#include "core/approx/approx_checks.hpp"
#include "core/io/project_json.hpp"
#include "io_fixtures.hpp"

namespace ink {

namespace {
using nlohmann::json;

constexpr std::size_t kHead = 7;  // the approx model's index in formatElevenDocument()

json approxFile() { return json::parse(saveProject(test::formatElevenDocument())); }
json& approxOf(json& p) { return p["models"][kHead]["approx"]; }
json& particlesOf(json& p, int stroke = 0) { return approxOf(p)["paint"][stroke]["particles"]; }

struct BadApproxCase {
  const char* what;
  std::function<void(json&)> change;
  std::string path;      // the message's start: the JSON path of the bad field
  std::string contains;  // and what it says
};

std::vector<BadApproxCase> badApproxCases() {
  const std::string at = "models[7].approx";
  return {
      {"approx that is no object", [](json& p) { approxOf(p) = 3; }, at + ": ", "expected an approx object"},
      {"no objects", [](json& p) { approxOf(p)["objects"] = json::array(); }, at + ".objects: ", "missing"},
      {"a depth of 5", [](json& p) { approxOf(p)["objects"][0]["depth"] = 5; }, at + ".objects[0].depth: ", "5 is outside 0.05..4"},
      {"a depth of 0", [](json& p) { approxOf(p)["objects"][0]["depth"] = 0; }, at + ".objects[0].depth: ", "outside 0.05..4"},
      {"a depth as text", [](json& p) { approxOf(p)["objects"][0]["depth"] = "deep"; }, at + ".objects[0].depth: ", "expected a number"},
      {"an unknown shape", [](json& p) { approxOf(p)["objects"][0]["shape"] = "cube"; }, at + ".objects[0].shape: ",
       "expected \"auto\", \"ellipsoid\" or \"inflated\""},
      {"two objects of one id", [](json& p) { approxOf(p)["objects"][1]["id"] = "o1006"; }, at + ".objects[1].id: ", "duplicate object id"},
      {"an empty object id", [](json& p) { approxOf(p)["objects"][1]["id"] = ""; }, at + ".objects[1].id: ", "must not be empty"},
      {"an open outline", [](json& p) { approxOf(p)["objects"][0]["source"]["closed"] = false; }, at + ".objects[0].source: ", "closed"},
      {"an outline of one point",
       [](json& p) {
         json& path = approxOf(p)["objects"][0]["source"]["path"];
         path["points"] = {100, 100}, path["widths"] = {2}, path["alphas"] = {1};
       },
       at + ".objects[0].source: ", "at least 3 points"},
      {"no source", [](json& p) { approxOf(p)["objects"][0].erase("source"); }, at + ".objects[0].source: ", "missing"},
      {"65 objects",
       [](json& p) {
         json one = approxOf(p)["objects"][0];
         for (int k = 0; k < 65; ++k) one["id"] = "o" + std::to_string(2000 + k), approxOf(p)["objects"].push_back(one);
       },
       at + ".objects: ", "more than 64 objects"},
      {"a pose of no extreme", [](json& p) { approxOf(p)["poses"][0]["extreme"] = "e9"; }, at + ".poses[0].extreme: ", "no extreme \"e9\""},
      {"two poses of one extreme", [](json& p) { approxOf(p)["poses"].push_back(approxOf(p)["poses"][0]); },
       at + ".poses[1].extreme: ", "has two poses"},
      {"a transform short of an object", [](json& p) { approxOf(p)["poses"][0]["objects"].erase(1); }, at + ".poses[0].objects: ",
       "one transform per object (2), got 1"},
      {"a scale of 0", [](json& p) { approxOf(p)["poses"][0]["model"]["scale"][0] = 0; }, at + ".poses[0].model.scale[0]: ",
       "0 is outside 0.01..100"},
      {"a scale of 1000", [](json& p) { approxOf(p)["poses"][0]["objects"][1]["scale"][2] = 1000; },
       at + ".poses[0].objects[1].scale[2]: ", "outside 0.01..100"},
      {"a translation of 2e6", [](json& p) { approxOf(p)["poses"][0]["objects"][1]["translate"][2] = 2e6; },
       at + ".poses[0].objects[1].translate[2]: ", "outside -1000000..1000000"},
      {"a rotation of 1e300", [](json& p) { approxOf(p)["poses"][0]["model"]["rotate"][1] = 1e300; },
       at + ".poses[0].model.rotate[1]: ", "outside"},
      {"a rotation of two numbers", [](json& p) { approxOf(p)["poses"][0]["model"]["rotate"] = {1, 2}; },
       at + ".poses[0].model.rotate: ", "expected 3 numbers, got 2"},
      {"a pivot far away", [](json& p) { approxOf(p)["pivot"][1] = -3e6; }, at + ".pivot[1]: ", "outside"},
      {"a position short of a number", [](json& p) { particlesOf(p)["position"].erase(8); }, at + ".paint[0].particles.position: ",
       "expected 9 numbers (3 per particle, 3 particles), got 8"},
      {"a radius short of a particle", [](json& p) { particlesOf(p)["radius"].erase(0); }, at + ".paint[0].particles.radius: ",
       "expected 3 numbers"},
      {"no normals", [](json& p) { particlesOf(p).erase("normal"); }, at + ".paint[0].particles.normal: ", "missing"},
      {"a particle on a third object", [](json& p) { particlesOf(p)["object"][2] = 2; }, at + ".paint[0].particles.object[2]: ",
       "names object 2; the model has 2"},
      {"an object index of 1.5", [](json& p) { particlesOf(p)["object"][2] = 1.5; }, at + ".paint[0].particles.object[2]: ",
       "whole number"},
      {"an object index of -1", [](json& p) { particlesOf(p)["object"][0] = -1; }, at + ".paint[0].particles.object[0]: ", "outside"},
      {"a zero normal", [](json& p) { particlesOf(p)["normal"][3] = 0, particlesOf(p)["normal"][4] = 0, particlesOf(p)["normal"][5] = 0; },
       at + ".paint[0].particles.normal[3]: ", "normal is zero"},
      {"a radius of 2000", [](json& p) { particlesOf(p)["radius"][1] = 2000; }, at + ".paint[0].particles.radius[1]: ",
       "2000 is outside 0..1000"},
      {"an opacity of 2", [](json& p) { particlesOf(p, 1)["opacity"][0] = 2; }, at + ".paint[1].particles.opacity[0]: ", "outside 0..1"},
      {"a position of 1e7", [](json& p) { particlesOf(p)["position"][4] = 1e7; }, at + ".paint[0].particles.position[4]: ", "outside"},
      {"a primitive of no curve", [](json& p) { approxOf(p)["paint"][0]["primitive"] = "s1"; }, at + ".paint[0].primitive: ",
       "no curve \"s1\""},
      {"paint named as a curve", [](json& p) { approxOf(p)["paint"][1]["id"] = "s1004"; }, at + ".paint[1].id: ", "a curve of the model too"},
      {"two paint strokes of one id", [](json& p) { approxOf(p)["paint"][1]["id"] = "s1010"; }, at + ".paint[1].id: ", "duplicate paint stroke id"},
      {"paint with no particles field", [](json& p) { approxOf(p)["paint"][0].erase("particles"); }, at + ".paint[0].particles: ", "missing"},
      {"a silhouette of no object", [](json& p) { approxOf(p)["silhouettes"][0]["object"] = "o1"; }, at + ".silhouettes[0].object: ",
       "no object \"o1\""},
      {"a silhouette of no curve", [](json& p) { approxOf(p)["silhouettes"][0]["curve"] = "s1"; }, at + ".silhouettes[0].curve: ",
       "no curve \"s1\""},
      {"a silhouette rank of -1", [](json& p) { approxOf(p)["silhouettes"][0]["rank"] = -1; }, at + ".silhouettes[0].rank: ",
       "expected an integer"},
      {"one rank twice", [](json& p) {
         approxOf(p)["silhouettes"].push_back({{"object", "o1006"}, {"rank", 0}, {"curve", "s1004"}});
       },
       at + ".silhouettes[1].rank: ", "has two curves"},
      {"objects on a phenomenon", [](json& p) { p["models"][6]["approx"] = approxOf(p); }, "models[6].approx: ", "cannot hold"},
  };
}

}  // namespace

TEST(ApproxFile, every_field_round_trips_exactly) {
  const Document d = test::formatElevenDocument();
  const std::string text = saveProject(d);
  LoadResult r = loadProject(text);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r.value().models[kHead].approx, d.models[kHead].approx);
  EXPECT_EQ(r.value(), d);
  EXPECT_EQ(saveProject(r.value()), text);
}

TEST(ApproxFile, approx_is_written_only_for_a_model_with_objects) {
  const json p = approxFile();
  for (std::size_t i = 0; i < p["models"].size(); ++i) EXPECT_EQ(p["models"][i].contains("approx"), i == kHead) << i;
  const json& a = p["models"][kHead]["approx"];
  EXPECT_EQ(a["objects"][1]["shape"], "inflated");
  EXPECT_EQ(a["paint"][0]["particles"]["position"].size(), 9u);
  EXPECT_EQ(a["paint"][0]["particles"]["object"], json({0, 0, 1}));
  EXPECT_EQ(a["silhouettes"][0]["curve"], "s1003");
}

TEST(ApproxFile, normals_are_renormalised_on_read) {
  json p = approxFile();
  particlesOf(p)["normal"] = {0, 0, -2, 3, 0, 4, 0, -0.5, 0};
  LoadResult r = loadProject(p.dump());
  ASSERT_TRUE(r.ok()) << r.error();
  const std::vector<SurfaceParticle>& ps = r.value().models[kHead].approx.paint[0].particles;
  EXPECT_EQ(ps[0].normal, glm::vec3(0, 0, -1));
  EXPECT_NEAR(ps[1].normal.x, 0.6f, 1e-6);
  EXPECT_NEAR(ps[1].normal.z, 0.8f, 1e-6);
  EXPECT_EQ(ps[2].normal, glm::vec3(0, -1, 0));
}

TEST(ApproxFile, every_field_but_the_objects_may_be_left_out) {
  json p = approxFile();
  json& a = approxOf(p);
  a.erase("poses"), a.erase("paint"), a.erase("silhouettes"), a.erase("pivot");
  a["objects"][0].erase("shape"), a["objects"][0].erase("depth"), a["objects"][0].erase("name");
  LoadResult r = loadProject(p.dump());
  ASSERT_TRUE(r.ok()) << r.error();
  const ApproxSpec& s = r.value().models[kHead].approx;
  EXPECT_EQ(s.objects.size(), 2u);
  EXPECT_TRUE(s.poses.empty() && s.paint.empty() && s.silhouettes.empty());
  EXPECT_EQ(s.objects[0].shape, ApproxShape::Auto);
  EXPECT_EQ(s.objects[0].depth, 1.0);
}

TEST(ApproxFile, broken_and_hostile_specs_are_refused_with_the_path) {
  for (const BadApproxCase& c : badApproxCases()) {
    SCOPED_TRACE(c.what);
    json p = approxFile();
    c.change(p);
    LoadResult r = loadProject(p.dump());
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().substr(0, c.path.size()), c.path) << r.error();
    EXPECT_NE(r.error().find(c.contains), std::string::npos) << r.error();
  }
}

TEST(ApproxFile, the_commands_rule_set_refuses_what_the_reader_refuses) {
  // The same spec, broken in memory: checkApprox names the path the reader would.
  DocumentModel m = test::approxModel();
  m.approx.paint[0].particles[1].radius = 2000;
  std::optional<ApproxProblem> p = checkApprox(m.approx, m);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->path(), "paint[0].particles.radius[1]");
  m = test::approxModel();
  m.approx.poses[0].objects[0].scale.y = std::numeric_limits<double>::quiet_NaN();
  p = checkApprox(m.approx, m);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->path(), "poses[0].objects[0].scale[1]");
  EXPECT_NE(p->why.find("finite"), std::string::npos);
  EXPECT_FALSE(checkApprox(test::approxModel().approx, test::approxModel()));
}

}  // namespace ink
