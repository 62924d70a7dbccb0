// Broken format-2 files: each is the valid fixture (io_fixtures modelDocument) with one thing
// changed, refused with the path of what is wrong and no document handed back.
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/io/project_json.hpp"
#include "io_fixtures.hpp"

namespace ink {

namespace {
using nlohmann::json;

json validModelFile() { return json::parse(saveProject(test::modelDocument())); }

struct BadModelFile {
  const char* what;
  std::function<void(json&)> change;
  std::string errorStart;
};

std::vector<BadModelFile> badModelFiles() {
  auto head = [](json& p) -> json& { return p["models"][0]; };
  auto extreme = [=](json& p, int i) -> json& { return head(p)["extremes"][i]; };
  auto instance = [](json& p, int i) -> json& { return p["scene"]["instances"][i]; };
  auto track = [](json& p, int i) -> json& { return p["timeline"]["tracks"][i]; };
  return {
      // ids
      {"two models with one id", [](json& p) { p["models"][1]["id"] = "m2"; },
       R"(models[1].id: duplicate model id "m2" (also models[0].id))"},
      {"two extremes with one id", [=](json& p) { extreme(p, 2)["id"] = "e7"; },
       R"(models[0].extremes[2].id: duplicate extreme id "e7" (also models[0].extremes[0].id))"},
      {"an extreme id reused in another model", [](json& p) { p["models"][1]["extremes"][0]["id"] = "e8"; },
       R"(models[1].extremes[0].id: duplicate extreme id "e8" (also models[0].extremes[1].id))"},
      {"two parts with one id", [=](json& p) { head(p)["parts"][1]["id"] = "p5"; },
       R"(models[0].parts[1].id: duplicate part id "p5" (also models[0].parts[0].id))"},
      {"two channels with one id", [=](json& p) { head(p)["channels"][3]["id"] = "c3"; },
       R"(models[0].channels[3].id: duplicate id "c3" (also channels[2].id))"},
      {"a curve twice in one extreme", [=](json& p) { extreme(p, 1)["curves"][2]["id"] = "s12"; },
       R"(models[0].extremes[1].curves[2].id: duplicate id "s12" (also curves[0].id))"},
      {"a model curve with a sketch stroke's id", [](json& p) {
         for (json& e : p["models"][1]["extremes"]) e["curves"][0]["id"] = "s1";
       }, R"(models[1].extremes[0].curves[0].id: id "s1" is also a sketch-layer stroke, strokes[0])"},
      {"a curve id shared by two models", [](json& p) {
         for (json& e : p["models"][1]["extremes"]) e["curves"][0]["id"] = "s11";
       }, R"(models[1].extremes[0].curves[0].id: id "s11" is also a curve of models[0])"},
      {"an empty model id", [=](json& p) { head(p)["id"] = ""; }, "models[0].id: an id must not be empty"},
      {"an instance called camera", [=](json& p) { instance(p, 1)["id"] = "camera"; },
       "scene.instances[1].id: \"camera\" names the camera"},
      {"two instances with one id", [=](json& p) { instance(p, 1)["id"] = "i16"; },
       R"(scene.instances[1].id: duplicate instance id "i16" (also scene.instances[0].id))"},
      // correspondence of curves across extremes
      {"a curve missing from an extreme", [=](json& p) { extreme(p, 1)["curves"].erase(1); },
       R"(models[0].extremes[1]: curve "s10" is missing (extremes[0] has it))"},
      {"a curve only one extreme has", [=](json& p) {
         json extra = extreme(p, 2)["curves"][0];
         extra["id"] = "s99";
         extreme(p, 2)["curves"].push_back(extra);
       }, R"(models[0].extremes[2]: has curve "s99" that no other extreme of the model has)"},
      {"a curve the first extreme lacks", [=](json& p) {
         json extra = extreme(p, 1)["curves"][0];
         extra["id"] = "s99";
         extreme(p, 1)["curves"].push_back(extra);
         extreme(p, 2)["curves"].push_back(extra);
       }, R"(models[0].extremes[0]: curve "s99" is missing (extremes[1] has it))"},
      // parts
      {"a part naming no curve of the model", [=](json& p) { head(p)["parts"][0]["curves"][1] = "s15"; },
       R"(models[0].parts[0].curves[1]: no curve "s15" in this model's extremes)"},
      {"a curve in two parts", [=](json& p) { head(p)["parts"][1]["curves"].push_back("s10"); },
       R"(models[0].parts[1].curves[1]: curve "s10" is already in parts[0])"},
      // channels
      {"channel 0 not yaw", [=](json& p) { head(p)["channels"][0]["kind"] = "custom"; },
       R"(models[0].channels[0].kind: channel 0 must be "yaw", got "custom")"},
      {"channel 1 not pitch", [=](json& p) { std::swap(head(p)["channels"][1], head(p)["channels"][2]); },
       R"(models[0].channels[1].kind: channel 1 must be "pitch", got "custom")"},
      {"a third yaw channel", [=](json& p) { head(p)["channels"][3]["kind"] = "yaw"; },
       R"(models[0].channels[3].kind: channels after the first two must be "custom", got "yaw")"},
      {"an unknown channel kind", [=](json& p) { head(p)["channels"][3]["kind"] = "roll"; },
       R"(models[0].channels[3].kind: expected "yaw", "pitch" or "custom", got "roll")"},
      {"no channels", [=](json& p) { head(p)["channels"] = json::array(); },
       "models[0].channels: expected the yaw and pitch channels first, got 0 channels"},
      {"yaw not 0..360", [=](json& p) { head(p)["channels"][0]["max"] = 180; },
       "models[0].channels[0]: the yaw channel spans 0..360 (degrees, wrapping), got 0..180"},
      {"pitch beyond 90", [=](json& p) { head(p)["channels"][1]["min"] = -120; },
       "models[0].channels[1]: the pitch channel must lie within -90..90 degrees, got -120..90"},
      {"min not below max", [=](json& p) { head(p)["channels"][2]["max"] = 0; },
       "models[0].channels[2]: min 0 is not below max 0"},
      {"default outside the range", [=](json& p) { head(p)["channels"][3]["default"] = 1.5; },
       "models[0].channels[3].default: 1.5 is outside -1..1"},
      {"channel min absurd", [=](json& p) { head(p)["channels"][3]["min"] = -1e300; },
       "models[0].channels[3].min: -1e+300 is outside -1000000..1000000"},
      {"missing channel kind", [=](json& p) { head(p)["channels"][2].erase("kind"); },
       "models[0].channels[2].kind: required field is missing"},
      // coordinates
      {"too few coordinates", [=](json& p) { extreme(p, 1)["coords"].erase(3); },
       "models[0].extremes[1].coords: expected one value per channel (4), got 3"},
      {"yaw coordinate beyond 360", [=](json& p) { extreme(p, 1)["coords"][0] = 400; },
       R"(models[0].extremes[1].coords[0]: 400 is outside 0..360 (channel "yaw"))"},
      {"custom coordinate outside its channel", [=](json& p) { extreme(p, 2)["coords"][3] = -2; },
       R"(models[0].extremes[2].coords[3]: -2 is outside -1..1 (channel "c4"))"},
      {"two extremes at one place", [=](json& p) { extreme(p, 2)["coords"] = extreme(p, 0)["coords"]; },
       "models[0].extremes[2].coords: the same coordinates as extremes[0]"},
      {"yaw 360 is yaw 0", [=](json& p) { extreme(p, 2)["coords"] = {360, 0, 0, 0}; },
       "models[0].extremes[2].coords: the same coordinates as extremes[0]"},
      {"a coordinate that is not a number", [=](json& p) { extreme(p, 0)["coords"][1] = "0"; },
       "models[0].extremes[0].coords[1]: expected a number, got a string"},
      {"an unknown blend", [=](json& p) { head(p)["blend"] = "cubic"; },
       R"(models[0].blend: expected "linear" or "smooth", got "cubic")"},
      {"a hidden flag that is not a boolean", [=](json& p) { extreme(p, 0)["curves"][2]["visible"] = 0; },
       "models[0].extremes[0].curves[2].visible: expected true or false, got a number"},
      {"a bad curve inside an extreme", [=](json& p) { extreme(p, 2)["curves"][1]["path"]["widths"].erase(0); },
       "models[0].extremes[2].curves[1].path.widths: expected one value per control point (7), got 6"},
      // scene
      {"an instance of no model", [=](json& p) { instance(p, 0)["model"] = "m99"; },
       R"(scene.instances[0].model: no model "m99" in models)"},
      {"an instance channel the model lacks", [=](json& p) { instance(p, 0)["channels"]["c99"] = 0; },
       R"(scene.instances[0].channels.c99: no channel "c99" in model "m2")"},
      {"an instance value for the yaw channel", [=](json& p) { instance(p, 0)["channels"]["yaw"] = 0; },
       R"(scene.instances[0].channels.yaw: "yaw" is not a custom channel)"},
      {"an instance channel value out of range", [=](json& p) { instance(p, 0)["channels"]["c3"] = 3; },
       "scene.instances[0].channels.c3: 3 is outside 0..1"},
      {"a position of two numbers", [=](json& p) { instance(p, 1)["position"] = {1, 2}; },
       "scene.instances[1].position: expected 3 numbers, got 2"},
      {"a zoom of zero", [](json& p) { p["scene"]["camera"]["zoom"] = 0; },
       "scene.camera.zoom: 0 is outside 0.01..100"},
      // timeline
      {"60 fps", [](json& p) { p["timeline"]["fps"] = 60; },
       "timeline.fps: expected 12, 24, 25 or 30 frames per second, got 60"},
      {"fractional fps", [](json& p) { p["timeline"]["fps"] = 24.5; },
       "timeline.fps: expected an integer from 1 to 1000, got 24.5"},
      {"no frames", [](json& p) { p["timeline"]["frameCount"] = 0; },
       "timeline.frameCount: expected an integer from 1 to 100000, got 0"},
      {"too many frames", [](json& p) { p["timeline"]["frameCount"] = 100001; },
       "timeline.frameCount: expected an integer from 1 to 100000, got 100001"},
      {"a track of no instance", [=](json& p) { track(p, 0)["object"] = "i99"; },
       R"(timeline.tracks[0].object: no instance "i99" in the scene (expected "camera" or an instance id))"},
      {"an unknown property", [=](json& p) { track(p, 0)["property"] = "scale"; },
       R"(timeline.tracks[0].property: unknown property "scale")"},
      {"zoom of an instance", [=](json& p) { track(p, 0)["property"] = "zoom"; },
       R"(timeline.tracks[0].property: "zoom" is a property of the camera only)"},
      {"a channel of the camera", [=](json& p) { track(p, 2)["property"] = "channel:c3"; },
       "timeline.tracks[2].property: the camera has no channels"},
      {"a track of a built-in channel", [=](json& p) { track(p, 1)["property"] = "channel:yaw"; },
       R"(timeline.tracks[1].property: no custom channel "yaw" in model "m2" of instance "i16")"},
      {"a channel of another model", [=](json& p) { track(p, 4)["property"] = "channel:c3"; },
       R"(timeline.tracks[4].property: no custom channel "c3" in model "m13" of instance "i17")"},
      {"two tracks for one property", [=](json& p) { track(p, 3)["property"] = "zoom"; },
       R"(timeline.tracks[3]: another track animates "camera" zoom (tracks[2]))"},
      {"keys out of order", [=](json& p) { std::swap(track(p, 0)["keys"][1], track(p, 0)["keys"][2]); },
       "timeline.tracks[0].keys[2].frame: 12 is not after the previous key's frame 24 (keys are in frame order, one per frame)"},
      {"two keys on one frame", [=](json& p) { track(p, 0)["keys"][2]["frame"] = 12; },
       "timeline.tracks[0].keys[2].frame: 12 is not after the previous key's frame 12"},
      {"tension beyond 1", [=](json& p) { track(p, 0)["keys"][3]["tension"] = 1.5; },
       "timeline.tracks[0].keys[3].tension: 1.5 is outside -1..1"},
      {"bias below -1", [=](json& p) { track(p, 1)["keys"][0]["bias"] = -2; },
       "timeline.tracks[1].keys[0].bias: -2 is outside -1..1"},
      {"an unknown interpolation", [=](json& p) { track(p, 0)["keys"][0]["interpolation"] = "bezier"; },
       R"(timeline.tracks[0].keys[0].interpolation: expected "hold", "linear", "ease" or "tcb", got "bezier")"},
      {"a channel key outside the channel", [=](json& p) { track(p, 1)["keys"][1]["value"] = 2; },
       "timeline.tracks[1].keys[1].value: 2 is outside 0..1 (channel:c3)"},
      {"a zoom key of zero", [=](json& p) { track(p, 2)["keys"][0]["value"] = 0; },
       "timeline.tracks[2].keys[0].value: 0 is outside 0.01..100 (zoom)"},
      {"an absurd key frame", [=](json& p) { track(p, 3)["keys"][0]["frame"] = 1e12; },
       "timeline.tracks[3].keys[0].frame: 1000000000000.0 is outside -1000000..1000000"},
      {"a key without a frame", [=](json& p) { track(p, 3)["keys"][0].erase("frame"); },
       "timeline.tracks[3].keys[0].frame: required field is missing"},
      {"a model that is not an object", [](json& p) { p["models"][1] = 7; },
       "models[1]: expected a model object, got a number"},
  };
}

std::string withInfinity(std::string text, const std::string& what, const std::string& by) {
  text.replace(text.find(what), what.size(), by);
  return text;
}
}  // namespace

TEST(BadModelFiles, each_is_refused_with_its_path_and_problem) {
  auto cases = badModelFiles();
  ASSERT_GE(cases.size(), 40u);
  for (const BadModelFile& c : cases) {
    SCOPED_TRACE(c.what);
    json p = validModelFile();
    c.change(p);
    LoadResult r = loadProject(p.dump());
    EXPECT_FALSE(r.ok());
    EXPECT_EQ(r.error().substr(0, c.errorStart.size()), c.errorStart) << "full error: " << r.error();
  }
}

TEST(BadModelFiles, the_unchanged_fixture_loads) {
  LoadResult r = loadProject(validModelFile().dump());
  EXPECT_TRUE(r.ok()) << r.error();
}

TEST(BadModelFiles, infinities_are_refused_where_they_stand) {
  std::string text = saveProject(test::modelDocument());
  LoadResult zoom = loadProject(withInfinity(text, "\"zoom\":1.5", "\"zoom\":1e999"));
  EXPECT_EQ(zoom.error(), "scene.camera.zoom: 1e999 is not a finite number");
  LoadResult coord = loadProject(withInfinity(text, "\"coords\":[90,", "\"coords\":[-1e999,"));
  EXPECT_EQ(coord.error(), "models[0].extremes[1].coords[0]: -1e999 is not a finite number");
}

TEST(BadModelFiles, counts_beyond_the_limits_are_refused) {
  std::string text = saveProject(test::modelDocument());
  auto limited = [&](auto set) {
    LoadOptions o;
    set(o.limits);
    return loadProject(text, o).error();
  };
  EXPECT_EQ(limited([](io::LoadLimits& l) { l.maxModels = 1; }), "models: more than 1 models (the limit)");
  EXPECT_EQ(limited([](io::LoadLimits& l) { l.maxExtremesPerModel = 2; }),
            "models[0].extremes: more than 2 extremes (the limit)");
  EXPECT_EQ(limited([](io::LoadLimits& l) { l.maxChannelsPerModel = 3; }),
            "models[0].channels: more than 3 channels (the limit)");
  EXPECT_EQ(limited([](io::LoadLimits& l) { l.maxInstances = 1; }), "scene.instances: more than 1 instances (the limit)");
  EXPECT_EQ(limited([](io::LoadLimits& l) { l.maxTracks = 4; }), "timeline.tracks: more than 4 tracks (the limit)");
  EXPECT_EQ(limited([](io::LoadLimits& l) { l.maxKeys = 6; }),
            "timeline.tracks[1].keys[1]: more than 6 keys in the timeline (the limit)");
  // One stroke limit for the sketch layer and every extreme: 1 + 3 x 3 + 1 strokes in all.
  EXPECT_EQ(limited([](io::LoadLimits& l) { l.maxStrokes = 10; }),
            "models[1].extremes[0].curves: more than 10 strokes (the limit)");
  EXPECT_EQ(limited([](io::LoadLimits& l) { l.maxStrokes = 11; }), "");
}

TEST(BadModelFiles, unknown_fields_in_models_scene_and_timeline_are_ignored) {
  json p = validModelFile();
  p["models"][0]["rig"] = {{"bones", json::array()}};
  p["models"][0]["channels"][2]["curve"] = "smoothstep";
  p["models"][0]["extremes"][0]["thumbnail"] = "data:";
  p["scene"]["lights"] = json::array();
  p["scene"]["instances"][0]["scale"] = 2;
  p["timeline"]["tracks"][0]["keys"][0]["easeIn"] = 0.3;
  LoadResult r = loadProject(p.dump());
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r.value(), test::modelDocument());
}

}  // namespace ink
