// Broken format-4 files: each is the rigged fixture (skeleton_fixtures riggedDocument) with one
// thing changed, refused with the path of what is wrong and no document handed back. Values
// JSON cannot hold (NaN, infinity) are written into the text where the change left a marker.
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "bad_file_cases.hpp"
#include "core/io/project_json.hpp"
#include "skeleton_fixtures.hpp"

namespace ink {

namespace {
using nlohmann::json;
using test::BadFile;
using test::kMarker;

json validRiggedFile() { return json::parse(saveProject(test::riggedDocument())); }

std::vector<BadFile> skeletonBadFiles() {
  auto skeleton = [](json& p) -> json& { return p["models"][0]["skeleton"]; };
  auto bone = [=](json& p, int b) -> json& { return skeleton(p)["bones"][b]; };
  auto binding = [=](json& p, int b) -> json& { return skeleton(p)["bindings"][b]; };
  auto override_ = [=](json& p, int o) -> json& { return skeleton(p)["overrides"][o]; };
  auto partCoords = [](json& p, int k) -> json& { return p["models"][0]["extremes"][3]["partCoords"][k]; };
  auto pose = [](json& p, int i, int k) -> json& { return p["scene"]["instances"][i]["bonePoses"][k]; };
  auto track = [](json& p, int t) -> json& { return p["timeline"]["tracks"][t]; };
  const std::string sk = "models[0].skeleton.";
  return {
      // the hierarchy
      {"a loop of three", [=](json& p) { bone(p, 0)["parent"] = "b32"; },
       sk + "bones[0].parent: the parents make a loop (b30 -> b32 -> b31 -> b30)"},
      {"a bone its own parent", [=](json& p) { bone(p, 2)["parent"] = "b32"; },
       sk + "bones[2].parent: the parents make a loop (b32 -> b32)"},
      {"a missing parent", [=](json& p) { bone(p, 1)["parent"] = "b99"; },
       sk + R"(bones[1].parent: no bone "b99" in this skeleton)"},
      {"two bones with one id", [=](json& p) { bone(p, 2)["id"] = "b30"; },
       sk + R"(bones[2].id: duplicate bone id "b30" (also bones[0].id))"},
      {"an empty bone id", [=](json& p) { bone(p, 1)["id"] = ""; }, sk + "bones[1].id: an id must not be empty"},
      {"a bone without rest", [=](json& p) { bone(p, 0).erase("rest"); }, sk + "bones[0].rest: required field is missing"},
      {"no bones field", [=](json& p) { skeleton(p).erase("bones"); }, sk + "bones: required field is missing"},
      {"bones not an array", [=](json& p) { skeleton(p)["bones"] = 3; }, sk + "bones: expected an array of bones, got a number"},
      // numbers of a bone
      {"a rest that is not a unit quaternion", [=](json& p) { bone(p, 2)["rest"] = {1, 0.1, 0, 0}; },
       sk + "bones[2].rest: not a unit quaternion (its norm is 1.004987562, expected 1 within 1e-6)"},
      {"a rest of zeros", [=](json& p) { bone(p, 2)["rest"] = {0, 0, 0, 0}; },
       sk + "bones[2].rest: not a unit quaternion (its norm is 0"},
      {"a rest of 3 numbers", [=](json& p) { bone(p, 2)["rest"] = {1, 0, 0}; },
       sk + "bones[2].rest: expected 4 numbers [w, x, y, z], got 3"},
      {"a rest with an infinite component", [=](json& p) { bone(p, 0)["rest"][1] = kMarker; },
       sk + "bones[0].rest[1]: 1e999 is not a finite number", "1e999"},
      {"a rest with NaN", [=](json& p) { bone(p, 0)["rest"][1] = kMarker; }, sk + "bones[0].rest: malformed JSON", "NaN"},
      {"a head at infinity", [=](json& p) { bone(p, 0)["head"][2] = kMarker; },
       sk + "bones[0].head[2]: 1e999 is not a finite number", "1e999"},
      {"a bone of no length", [=](json& p) { bone(p, 1)["length"] = 0; }, sk + "bones[1].length: 0 is outside 1..100000"},
      {"limits the wrong way round", [=](json& p) { bone(p, 1)["limits"]["yaw"] = {60, -45}; },
       sk + "bones[1].limits.yaw: the least angle 60 is above the greatest -45"},
      {"limits without roll", [=](json& p) { bone(p, 1)["limits"].erase("roll"); },
       sk + "bones[1].limits.roll: required field is missing"},
      // bindings
      {"a binding to a missing bone", [=](json& p) { binding(p, 0)["bone"] = "b99"; },
       sk + R"(bindings[0].bone: no bone "b99" in this skeleton)"},
      {"a binding of a missing part", [=](json& p) { binding(p, 0)["part"] = "p99"; },
       sk + R"(bindings[0].part: no part "p99" in this model)"},
      {"a binding of a missing curve", [=](json& p) { binding(p, 2)["curve"] = "s99"; },
       sk + R"(bindings[2].curve: no curve "s99" in this model's extremes)"},
      {"a binding of a part and a curve", [=](json& p) { binding(p, 0)["curve"] = "s33"; },
       sk + "bindings[0]: a binding holds a part or a curve, not both"},
      {"a binding of nothing", [=](json& p) { binding(p, 0).erase("part"); },
       sk + R"(bindings[0]: a binding needs a "part" or a "curve")"},
      {"a part bound twice", [=](json& p) { binding(p, 1)["part"] = "p5"; },
       sk + R"(bindings[1].part: part "p5" is already bound (bindings[0]))"},
      {"a missing second bone", [=](json& p) { binding(p, 1)["secondBone"] = "b99"; },
       sk + R"(bindings[1].secondBone: no bone "b99" in this skeleton)"},
      {"a second bone away from the joint", [=](json& p) { binding(p, 1)["bone"] = "b30"; },
       sk + R"(bindings[1].secondBone: bone "b32" is neither the parent nor a child of "b30")"},
      {"a negative weight", [=](json& p) { binding(p, 1)["weights"][1] = {0.5, -0.25, 1.25}; },
       sk + "bindings[1].weights[1][1]: a negative weight -0.25"},
      {"weights not summing to one", [=](json& p) { binding(p, 1)["weights"][1] = {0.5, 0.5, 0.25}; },
       sk + "bindings[1].weights[1]: the weights 0.5 and 0.25 sum to 0.75, not 1"},
      {"weights without a second bone", [=](json& p) { binding(p, 1).erase("secondBone"); },
       sk + "bindings[1].weights: weights share a point between two bones, but the binding has no secondBone"},
      {"weight knots out of order", [=](json& p) { binding(p, 1)["weights"][2][0] = 0.25; },
       sk + "bindings[1].weights[2][0]: weight knots go from head to tail: 0.25 comes after 0.5"},
      {"a weight knot of two numbers", [=](json& p) { binding(p, 1)["weights"][0] = {0, 1}; },
       sk + "bindings[1].weights[0]: expected 3 numbers [at, first, second], got 2"},
      {"a knot beyond the tail", [=](json& p) { binding(p, 1)["weights"][3][0] = 1.5; },
       sk + "bindings[1].weights[3][0]: 1.5 is outside 0..1"},
      {"a weight of NaN", [=](json& p) { binding(p, 1)["weights"][1][1] = kMarker; },
       sk + "bindings[1].weights[1]: malformed JSON", "NaN"},
      // overrides
      {"an override of a missing extreme", [=](json& p) { override_(p, 0)["extreme"] = "e99"; },
       sk + R"(overrides[0].extreme: no extreme "e99" in this model)"},
      {"an override of a missing part", [=](json& p) { override_(p, 1)["front"] = "p99"; },
       sk + R"(overrides[1].front: no part "p99" in this model)"},
      {"a part in front of itself", [=](json& p) { override_(p, 1)["back"] = "p6"; },
       sk + R"(overrides[1].back: part "p6" cannot be drawn in front of itself)"},
      {"a range over a missing channel", [=](json& p) { override_(p, 1)["range"]["channel"] = "c99"; },
       sk + R"(overrides[1].range.channel: no channel "c99" in this model)"},
      {"frames the wrong way round", [=](json& p) { override_(p, 2)["range"]["from"] = 30; },
       sk + "overrides[2].range: the range starts at 30, after its end 20.5"},
      {"a custom channel range the wrong way round", [=](json& p) { override_(p, 2)["range"] = {{"channel", "c3"}, {"from", 1}, {"to", 0}}; },
       sk + "overrides[2].range: the range starts at 1, after its end 0"},
      {"an unknown override kind", [=](json& p) { override_(p, 1)["kind"] = "behind"; },
       sk + R"(overrides[1].kind: expected "extremeOrder" or "inFront", got "behind")"},
      {"in front without a range", [=](json& p) { override_(p, 1).erase("range"); },
       sk + "overrides[1].range: required field is missing"},
      {"two overrides with one id", [=](json& p) { override_(p, 2)["id"] = "o34"; },
       sk + R"(overrides[2].id: duplicate override id "o34" (also overrides[0].id))"},
      // extremes drawn for parts
      {"part coords of an unbound part", [=](json& p) { binding(p, 0) = {{"curve", "s10"}, {"bone", "b31"}}; },
       R"(models[0].extremes[3].partCoords[0].part: part "p5" is not bound to a bone)"},
      {"part coords of a missing part", [=](json& p) { partCoords(p, 0)["part"] = "p99"; },
       R"(models[0].extremes[3].partCoords[0].part: no part "p99" in this model)"},
      {"a part listed twice", [=](json& p) { partCoords(p, 1)["part"] = "p5"; },
       R"(models[0].extremes[3].partCoords[1].part: part "p5" is listed twice (also partCoords[0]))"},
      {"part coords short of a channel", [=](json& p) { partCoords(p, 1)["coords"].erase(3); },
       "models[0].extremes[3].partCoords[1].coords: expected one value per channel (4), got 3"},
      {"part coords outside the channel", [=](json& p) { partCoords(p, 0)["coords"][0] = 400; },
       R"(models[0].extremes[3].partCoords[0].coords[0]: 400 is outside 0..360 (channel "yaw"))"},
      {"a part with two extremes at one place", [=](json& p) {
         json copy = p["models"][0]["extremes"][3];
         copy["id"] = "e50";
         copy["partCoords"][1]["coords"][2] = 1;  // p6 elsewhere, p5 where it was
         p["models"][0]["extremes"].push_back(copy);
       }, R"(models[0].extremes[4].partCoords[0].coords: part "p5" already has an extreme at these coordinates (extremes[3].partCoords[0]))"},
      {"a part extreme at yaw 360 is where yaw 0 is", [=](json& p) {
         partCoords(p, 0)["coords"][0] = 0;
         json copy = p["models"][0]["extremes"][3];
         copy["id"] = "e50";
         copy["partCoords"].erase(1);
         copy["partCoords"][0]["coords"][0] = 360;
         p["models"][0]["extremes"].push_back(copy);
       }, R"(models[0].extremes[4].partCoords[0].coords: part "p5" already has an extreme at these coordinates (extremes[3].partCoords[0]))"},
      // poses and tracks
      {"a pose at infinity", [=](json& p) { pose(p, 0, 0)["yaw"] = kMarker; },
       "scene.instances[0].bonePoses[0].yaw: 1e999 is not a finite number", "1e999"},
      {"a pose of NaN", [=](json& p) { pose(p, 0, 1)["pitch"] = kMarker; },
       "scene.instances[0].bonePoses[1].pitch: malformed JSON", "NaN"},
      {"a pose of a missing bone", [=](json& p) { pose(p, 0, 0)["bone"] = "b99"; },
       R"(scene.instances[0].bonePoses[0].bone: no bone "b99" in model "m2")"},
      {"a bone posed twice", [=](json& p) { pose(p, 0, 1)["bone"] = "b31"; },
       R"(scene.instances[0].bonePoses[1].bone: bone "b31" is posed twice (also bonePoses[0]))"},
      {"a pose on an unrigged model", [](json& p) { p["scene"]["instances"][1]["bonePoses"] = json::parse(R"([{"bone":"b30","yaw":1,"pitch":0,"roll":0}])"); },
       R"(scene.instances[1].bonePoses[0].bone: no bone "b30" in model "m13")"},
      {"a pose without roll", [=](json& p) { pose(p, 0, 0).erase("roll"); },
       "scene.instances[0].bonePoses[0].roll: required field is missing"},
      {"a track of a missing bone", [=](json& p) { track(p, 6)["property"] = "bone:b99.yaw"; },
       R"(timeline.tracks[6].property: no bone "b99" in model "m2" of instance "i16")"},
      {"a bone track on the camera", [=](json& p) { track(p, 6)["object"] = "camera"; },
       "timeline.tracks[6].property: the camera has no bones"},
      {"a bone track of an unknown axis", [=](json& p) { track(p, 6)["property"] = "bone:b31.twist"; },
       R"(timeline.tracks[6].property: unknown property "bone:b31.twist")"},
      {"a bone track on an unrigged model", [=](json& p) { track(p, 7)["object"] = "i17"; },
       R"(timeline.tracks[7].property: no bone "b32" in model "m13" of instance "i17")"},
      {"two tracks of one bone axis", [=](json& p) { track(p, 7)["property"] = "bone:b31.yaw"; },
       R"(timeline.tracks[7]: another track animates "i16" bone:b31.yaw (tracks[6]))"},
  };
}
}  // namespace

TEST(BadSkeletonFiles, each_is_refused_with_its_path_and_problem) {
  auto cases = skeletonBadFiles();
  test::expectEachRefused(validRiggedFile(), cases);
}

TEST(BadSkeletonFiles, the_unchanged_fixture_loads_and_so_do_its_edges) {
  LoadResult r = loadProject(validRiggedFile().dump());
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r.value(), test::riggedDocument());
  // A rest off unit by less than 1e-6 is kept as written; weights summing to 1 within 1e-6 too.
  json p = validRiggedFile();
  p["models"][0]["skeleton"]["bones"][2]["rest"] = {1.0000009, 0, 0, 0};
  p["models"][0]["skeleton"]["bindings"][1]["weights"][1] = {0.5, 0.7500004, 0.25};
  LoadResult edge = loadProject(p.dump());
  ASSERT_TRUE(edge.ok()) << edge.error();
  EXPECT_EQ(edge.value().models[0].skeleton.bones[2].rest.w, 1.0000009);
}

TEST(BadSkeletonFiles, unknown_fields_in_skeletons_and_poses_are_ignored) {
  json p = validRiggedFile();
  p["models"][0]["skeleton"]["ikChains"] = json::array();
  p["models"][0]["skeleton"]["bones"][0]["colour"] = "red";
  p["models"][0]["skeleton"]["bindings"][0]["falloff"] = 2;
  p["models"][0]["skeleton"]["overrides"][1]["note"] = "hand over face";
  p["scene"]["instances"][0]["bonePoses"][0]["ik"] = true;
  LoadResult r = loadProject(p.dump());
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r.value(), test::riggedDocument());
}

TEST(BadSkeletonFiles, counts_beyond_the_limits_are_refused) {
  std::string text = saveProject(test::riggedDocument());
  auto limited = [&](auto set) {
    LoadOptions o;
    set(o.limits);
    return loadProject(text, o).error();
  };
  EXPECT_EQ(limited([](io::LoadLimits& l) { l.maxBonesPerModel = 2; }), "models[0].skeleton.bones: more than 2 bones (the limit)");
  EXPECT_EQ(limited([](io::LoadLimits& l) { l.maxBindingsPerModel = 2; }), "models[0].skeleton.bindings: more than 2 bindings (the limit)");
  EXPECT_EQ(limited([](io::LoadLimits& l) { l.maxWeightKnotsPerBinding = 3; }),
            "models[0].skeleton.bindings[1].weights: more than 3 weight knots (the limit)");
  EXPECT_EQ(limited([](io::LoadLimits& l) { l.maxOverridesPerModel = 1; }),
            "models[0].skeleton.overrides: more than 1 order overrides (the limit)");
  EXPECT_EQ(limited([](io::LoadLimits&) {}), "");
}

}  // namespace ink
