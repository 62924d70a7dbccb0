// Broken format-3 files: each is the valid fixture (io_fixtures levelThreeDocument) with one
// thing changed, refused with the path of what is wrong and no document handed back. Values
// JSON cannot hold (NaN, infinity) are written into the text where the change left a marker.
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "bad_file_cases.hpp"
#include "core/io/base64.hpp"
#include "core/io/project_json.hpp"
#include "io_fixtures.hpp"
#include "test_png.hpp"

namespace ink {

namespace {
using nlohmann::json;
using test::BadFile;
using test::kMarker;

json validLevelThreeFile() { return json::parse(saveProject(test::levelThreeDocument())); }

std::string base64Png(const std::string& png) { return io::toBase64(png); }

std::vector<BadFile> levelThreeBadFiles() {
  auto group = [](json& p, int i) -> json& { return p["groups"][i]; };
  auto modelGroup = [](json& p, int i) -> json& { return p["models"][0]["groups"][i]; };
  auto span = [=](json& p, int g, int s) -> json& { return group(p, g)["spans"][s]; };
  auto deform = [](json& p) -> json& { return p["deform"]; };
  auto brush = [](json& p, int s) -> json& { return p["strokes"][s]["style"]["brush"]; };
  auto flow = [](json& p) -> json& { return p["strokes"][2]["flow"]; };
  auto angles = [](json& p, int i) -> json& { return p["scene"]["instances"][i]["groupAngles"]; };
  auto groupTrack = [](json& p) -> json& { return p["timeline"]["tracks"][5]; };
  auto png = [](json& p, int t) -> json& { return p["tips"][t]["png"]; };
  return {
      // the hierarchy
      {"a parent that does not exist", [=](json& p) { group(p, 1)["parent"] = "g99"; },
       R"(groups[1].parent: no group "g99" among these groups)"},
      {"two groups each the other's parent", [=](json& p) { group(p, 0)["parent"] = "g25"; },
       "groups[0].parent: the parents make a loop (g24 -> g25 -> g24)"},
      {"a loop of three", [=](json& p) { group(p, 0)["parent"] = "g26"; },
       "groups[0].parent: the parents make a loop (g24 -> g26 -> g25 -> g24)"},
      {"a group its own parent", [=](json& p) { group(p, 2)["parent"] = "g26"; },
       "groups[2].parent: the parents make a loop (g26 -> g26)"},
      {"a loop in a model's groups", [=](json& p) { modelGroup(p, 0)["parent"] = "g28"; },
       "models[0].groups[0].parent: the parents make a loop (g27 -> g28 -> g27)"},
      {"a model group hanging from a sketch group", [=](json& p) { modelGroup(p, 1)["parent"] = "g24"; },
       R"(models[0].groups[1].parent: no group "g24" among these groups)"},
      {"an empty parent", [=](json& p) { group(p, 1)["parent"] = ""; }, "groups[1].parent: an id must not be empty"},
      {"two groups with one id", [=](json& p) { group(p, 2)["id"] = "g24"; },
       R"(groups[2].id: duplicate group id "g24" (also groups[0].id))"},
      {"two model groups with one id", [=](json& p) { modelGroup(p, 1)["id"] = "g27"; },
       R"(models[0].groups[1].id: duplicate group id "g27" (also groups[0].id))"},
      {"a group without an id", [=](json& p) { group(p, 0).erase("id"); }, "groups[0].id: required field is missing"},
      // spans
      {"a span running backwards", [=](json& p) { span(p, 0, 0)["from"] = 0.75, span(p, 0, 0)["to"] = 0.25; },
       "groups[0].spans[0]: from 0.75 is after to 0.25 (a span runs forwards along its curve)"},
      {"a span beyond the curve's end", [=](json& p) { span(p, 0, 0)["to"] = 1.5; },
       "groups[0].spans[0].to: 1.5 is outside 0..1"},
      {"a span before the curve's start", [=](json& p) { span(p, 1, 0)["from"] = -0.1; },
       "groups[1].spans[0].from: -0.1 is outside 0..1"},
      {"a span from NaN", [=](json& p) { span(p, 0, 0)["from"] = kMarker; },
       "groups[0].spans[0].from: malformed JSON at byte", "NaN"},
      {"a span to infinity", [=](json& p) { span(p, 0, 1)["to"] = kMarker; },
       "groups[0].spans[1].to: 1e999 is not a finite number", "1e999"},
      {"a span on a stroke that does not exist", [=](json& p) { span(p, 0, 1)["curve"] = "s99"; },
       R"(groups[0].spans[1].curve: no curve "s99" in the sketch layer)"},
      {"a sketch group on a model's curve", [=](json& p) { span(p, 1, 0)["curve"] = "s10"; },
       R"(groups[1].spans[0].curve: no curve "s10" in the sketch layer)"},
      {"a model group on a sketch stroke", [=](json& p) { modelGroup(p, 0)["spans"][1]["curve"] = "s1"; },
       R"(models[0].groups[0].spans[1].curve: no curve "s1" in this model's extremes)"},
      {"a model group on another model's curve", [=](json& p) { modelGroup(p, 1)["spans"][0]["curve"] = "s15"; },
       R"(models[0].groups[1].spans[0].curve: no curve "s15" in this model's extremes)"},
      {"a span without its end", [=](json& p) { span(p, 0, 0).erase("to"); }, "groups[0].spans[0].to: required field is missing"},
      // anchors
      {"a NaN anchor", [=](json& p) { group(p, 1)["anchor"][0] = kMarker; }, "groups[1].anchor: malformed JSON at byte", "NaN"},
      {"an infinite anchor", [=](json& p) { group(p, 1)["anchor"][1] = kMarker; },
       "groups[1].anchor[1]: 1e999 is not a finite number", "1e999"},
      {"a NaN model anchor", [=](json& p) { modelGroup(p, 0)["anchor"][1] = kMarker; },
       "models[0].groups[0].anchor: malformed JSON at byte", "NaN"},
      {"an anchor of three numbers", [=](json& p) { group(p, 0)["anchor"] = {1, 2, 3}; },
       "groups[0].anchor: expected 2 numbers [x, y], got more"},
      {"an anchor of one number", [=](json& p) { group(p, 0)["anchor"] = {1}; }, "groups[0].anchor: expected 2 numbers [x, y], got 1"},
      // deformation settings
      {"no cells across", [=](json& p) { deform(p)["cellsX"] = 0; }, "deform.cellsX: expected an integer from 1 to 32, got 0"},
      {"too many cells down", [=](json& p) { deform(p)["cellsY"] = 33; }, "deform.cellsY: expected an integer from 1 to 32, got 33"},
      {"fractional cells", [=](json& p) { deform(p)["cellsX"] = 2.5; }, "deform.cellsX: expected an integer from 1 to 32, got 2.5"},
      {"no segments", [=](json& p) { deform(p)["segments"] = 0; }, "deform.segments: expected an integer from 1 to 64, got 0"},
      {"too many segments", [=](json& p) { deform(p)["segments"] = 65; }, "deform.segments: expected an integer from 1 to 64, got 65"},
      {"a negative reach", [=](json& p) { deform(p)["reach"] = -5; }, "deform.reach: -5 is outside 0..1000000000"},
      {"a NaN reach", [=](json& p) { deform(p)["reach"] = kMarker; }, "deform.reach: malformed JSON at byte", "NaN"},
      {"an infinite reach", [=](json& p) { deform(p)["reach"] = kMarker; }, "deform.reach: 1e999 is not a finite number", "1e999"},
      {"local not a boolean", [=](json& p) { deform(p)["local"] = "yes"; }, "deform.local: expected true or false, got a string"},
      {"deform not an object", [=](json& p) { deform(p) = 8; }, "deform: expected an object {cellsX, cellsY, segments, local, reach}, got a number"},
      // group angles and tracks
      {"a NaN group angle", [=](json& p) { angles(p, 0)["g27"] = kMarker; },
       "scene.instances[0].groupAngles.g27: malformed JSON at byte", "NaN"},
      {"an infinite group angle", [=](json& p) { angles(p, 0)["g28"] = kMarker; },
       "scene.instances[0].groupAngles.g28: -1e999 is not a finite number", "-1e999"},
      {"an angle for no group", [=](json& p) { angles(p, 0)["g99"] = 5; },
       R"(scene.instances[0].groupAngles.g99: no group "g99" in model "m2")"},
      {"an angle for a sketch-layer group", [=](json& p) { angles(p, 0)["g24"] = 5; },
       R"(scene.instances[0].groupAngles.g24: no group "g24" in model "m2")"},
      {"an angle for another model's group", [=](json& p) { angles(p, 1)["g27"] = 5; },
       R"(scene.instances[1].groupAngles.g27: no group "g27" in model "m13")"},
      {"an angle beyond the degree range", [=](json& p) { angles(p, 0)["g27"] = 2000000; },
       "scene.instances[0].groupAngles.g27: 2000000 is outside -1000000..1000000"},
      {"group angles not an object", [=](json& p) { p["scene"]["instances"][0]["groupAngles"] = {1, 2}; },
       "scene.instances[0].groupAngles: expected an object {groupId: value}, got an array"},
      {"a track of no group", [=](json& p) { groupTrack(p)["property"] = "group:g99"; },
       R"(timeline.tracks[5].property: no group "g99" in model "m2" of instance "i16")"},
      {"a group track of the camera", [=](json& p) { groupTrack(p)["object"] = "camera"; },
       "timeline.tracks[5].property: the camera has no groups"},
      {"a group track of an instance whose model has none", [=](json& p) { groupTrack(p)["object"] = "i17"; },
       R"(timeline.tracks[5].property: no group "g28" in model "m13" of instance "i17")"},
      {"a group track without a group id", [=](json& p) { groupTrack(p)["property"] = "group:"; },
       R"(timeline.tracks[5].property: unknown property "group:")"},
      {"a group key beyond the degree range", [=](json& p) { groupTrack(p)["keys"][1]["value"] = 1e7; },
       "timeline.tracks[5].keys[1].value: 10000000 is outside -1000000..1000000 (group:g28)"},
      // brushes
      {"an unknown brush kind", [=](json& p) { brush(p, 1)["kind"] = "oil"; },
       R"(strokes[1].style.brush.kind: expected "solid", "paint" or "air", got "oil")"},
      {"softness above 1", [=](json& p) { brush(p, 1)["softness"] = 1.5; }, "strokes[1].style.brush.softness: 1.5 is outside 0..1"},
      {"negative softness", [=](json& p) { brush(p, 2)["softness"] = -0.5; }, "strokes[2].style.brush.softness: -0.5 is outside 0..1"},
      {"NaN softness", [=](json& p) { brush(p, 1)["softness"] = kMarker; }, "strokes[1].style.brush.softness: malformed JSON at byte", "NaN"},
      {"no spacing", [=](json& p) { brush(p, 1)["spacing"] = 0; }, "strokes[1].style.brush.spacing: 0 is outside 0.005..10"},
      {"spacing beyond 10", [=](json& p) { brush(p, 1)["spacing"] = 11; }, "strokes[1].style.brush.spacing: 11 is outside 0.005..10"},
      {"infinite spacing", [=](json& p) { brush(p, 1)["spacing"] = kMarker; }, "strokes[1].style.brush.spacing: 1e999 is not a finite number", "1e999"},
      {"a negative flow rate", [=](json& p) { brush(p, 2)["flowRate"] = -1; }, "strokes[2].style.brush.flowRate: -1 is outside 0..1000"},
      {"a NaN flow rate", [=](json& p) { brush(p, 2)["flowRate"] = kMarker; }, "strokes[2].style.brush.flowRate: malformed JSON at byte", "NaN"},
      {"jitter beyond 1", [=](json& p) { brush(p, 1)["jitter"] = 2; }, "strokes[1].style.brush.jitter: 2 is outside 0..1"},
      {"NaN jitter", [=](json& p) { brush(p, 1)["jitter"] = kMarker; }, "strokes[1].style.brush.jitter: malformed JSON at byte", "NaN"},
      {"a negative seed", [=](json& p) { brush(p, 1)["seed"] = -1; }, "strokes[1].style.brush.seed: expected an integer from 0 to 4294967295, got -1"},
      {"a seed beyond 32 bits", [=](json& p) { brush(p, 1)["seed"] = 4294967296LL; },
       "strokes[1].style.brush.seed: expected an integer from 0 to 4294967295, got 4294967296"},
      {"a brush that is not an object", [=](json& p) { p["strokes"][0]["style"]["brush"] = "paint"; },
       "strokes[0].style.brush: expected a brush object, got a string"},
      {"a brush kind on a model curve", [](json& p) { p["models"][0]["extremes"][1]["curves"][1]["style"]["brush"]["kind"] = "wax"; },
       R"(models[0].extremes[1].curves[1].style.brush.kind: expected "solid", "paint" or "air", got "wax")"},
      // flow
      {"flow out of order", [=](json& p) { flow(p) = {0, 0.5, 0.25}; },
       "strokes[2].flow[2]: 0.25 is before the previous place 0.5 (flow places ascend along the curve)"},
      {"flow beyond the curve's end", [=](json& p) { flow(p)[1] = 1.5; }, "strokes[2].flow[1]: 1.5 is outside 0..1"},
      {"flow before the curve's start", [=](json& p) { flow(p)[0] = -0.25; }, "strokes[2].flow[0]: -0.25 is outside 0..1"},
      {"NaN flow", [=](json& p) { flow(p)[3] = kMarker; }, "strokes[2].flow: malformed JSON at byte", "NaN"},
      {"infinite flow", [=](json& p) { flow(p)[3] = kMarker; }, "strokes[2].flow[3]: 1e999 is not a finite number", "1e999"},
      {"flow not an array", [=](json& p) { flow(p) = 0.5; }, "strokes[2].flow: expected an array of places along the curve"},
      // tips
      {"a stroke naming no tip", [=](json& p) { brush(p, 1)["tip"] = "t99"; }, R"(strokes[1].style.brush.tip: no brush tip "t99" in tips)"},
      {"a model curve naming no tip", [](json& p) { p["models"][0]["extremes"][1]["curves"][1]["style"]["brush"]["tip"] = "t99"; },
       R"(models[0].extremes[1].curves[1].style.brush.tip: no brush tip "t99" in tips)"},
      {"the tips left out", [](json& p) { p.erase("tips"); }, R"(strokes[1].style.brush.tip: no brush tip "t19" in tips)"},
      {"two tips with one id", [](json& p) { p["tips"][1]["id"] = "t19"; }, R"(tips[1].id: duplicate tip id "t19" (also tips[0].id))"},
      {"a tip without its png", [](json& p) { p["tips"][0].erase("png"); }, "tips[0].png: required field is missing"},
      {"a tip without an id", [](json& p) { p["tips"][1].erase("id"); }, "tips[1].id: required field is missing"},
      {"a tip without a name", [](json& p) { p["tips"][1].erase("name"); }, "tips[1].name: required field is missing"},
      {"a tip with an empty name", [](json& p) { p["tips"][0]["name"] = ""; }, "tips[0].name: a brush tip needs a name"},
      {"a tip that is not base64", [=](json& p) { png(p, 0) = "!!!!"; }, R"(tips[0].png: not base64: character 0 is "!")"},
      {"base64 broken in the middle", [=](json& p) { png(p, 1) = png(p, 1).get<std::string>().replace(8, 1, "*"); },
       R"(tips[1].png: not base64: character 8 is "*")"},
      {"base64 cut short", [=](json& p) { png(p, 0) = png(p, 0).get<std::string>().substr(0, 41); },
       "tips[0].png: not base64: 41 characters is not a multiple of 4"},
      {"a tip that is not a PNG", [=](json& p) { png(p, 0) = base64Png("GIF89a\x01\x00\x01\x00\x80\x00\x00"); },
       "tips[0].png: not a usable brush tip: not a PNG file"},
      {"an empty tip", [=](json& p) { png(p, 0) = ""; }, "tips[0].png: not a usable brush tip: "},
      {"a tip file over 2 MiB", [=](json& p) { png(p, 0) = base64Png(test::dotPng(4, 4) + std::string(2u << 20, '\0')); },
       "tips[0].png: the PNG is " + std::to_string(test::dotPng(4, 4).size() + (2u << 20)) +
           " bytes, more than the limit of 2097152 (2 MiB)"},
      {"a tip wider than 512 px", [=](json& p) { png(p, 1) = base64Png(test::dotPng(600, 4)); },
       "tips[1].png: not a usable brush tip: a brush tip can be at most 512 x 512 px (this image is 600 x 4)"},
      {"a corrupt tip", [=](json& p) {
         std::string bytes = test::dotPng(6, 6);
         bytes[bytes.find("IDAT") + 20] ^= 0x40;  // inside the image data: its CRC no longer holds
         png(p, 0) = base64Png(bytes);
       }, "tips[0].png: not a usable brush tip: corrupt PNG: bad CRC in chunk IDAT"},
      {"a truncated tip", [=](json& p) { png(p, 0) = base64Png(test::dotPng(6, 6).substr(0, 50)); },
       "tips[0].png: not a usable brush tip: "},
      {"65 tips", [](json& p) {
         json tip = p["tips"][0];
         for (int i = 0; i < 63; ++i) {
           tip["id"] = "t" + std::to_string(1000 + i);
           p["tips"].push_back(tip);
         }
       }, "tips: more than 64 brush tips (the limit)"},
      {"tips not an array", [](json& p) { p["tips"] = json::object(); }, "tips: expected an array of brush tips, got an object"},
  };
}
}  // namespace

TEST(BadLevel3Files, each_is_refused_with_its_path_and_problem) {
  auto cases = levelThreeBadFiles();
  ASSERT_GE(cases.size(), 60u);
  test::expectEachRefused(validLevelThreeFile(), cases);
}

TEST(BadLevel3Files, the_unchanged_fixture_loads_and_so_do_its_limits) {
  LoadResult r = loadProject(validLevelThreeFile().dump());
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r.value(), test::levelThreeDocument());
  // 64 tips are allowed; a span of one place (from == to) and equal flow places too.
  json p = validLevelThreeFile();
  json tip = p["tips"][0];
  for (int i = 0; i < 62; ++i) {
    tip["id"] = "t" + std::to_string(1000 + i);
    p["tips"].push_back(tip);
  }
  p["groups"][0]["spans"][0] = {{"curve", "s1"}, {"from", 0.5}, {"to", 0.5}};
  p["strokes"][2]["flow"] = {0.25, 0.25, 0.25};
  LoadResult many = loadProject(p.dump());
  ASSERT_TRUE(many.ok()) << many.error();
  EXPECT_EQ(many.value().tips.size(), 64u);
}

TEST(BadLevel3Files, a_file_at_exactly_2_MiB_of_png_is_judged_by_its_pixels_not_its_size) {
  json p = validLevelThreeFile();
  std::string bytes = test::dotPng(4, 4);
  bytes.resize(2u << 20, '\0');  // padding after IEND: within the limit, so the decoder decides
  p["tips"][0]["png"] = base64Png(bytes);
  LoadResult r = loadProject(p.dump());
  EXPECT_EQ(r.error().find("more than the limit"), std::string::npos) << r.error();
}

TEST(BadLevel3Files, group_and_tip_counts_beyond_the_limits_are_refused) {
  std::string text = saveProject(test::levelThreeDocument());
  auto limited = [&](auto set) {
    LoadOptions o;
    set(o.limits);
    return loadProject(text, o).error();
  };
  EXPECT_EQ(limited([](io::LoadLimits& l) { l.maxGroups = 2; }), "groups: more than 2 groups (the limit)");
  EXPECT_EQ(limited([](io::LoadLimits& l) { l.maxSpansPerGroup = 1; }), "models[0].groups[0].spans: more than 1 spans (the limit)");
  EXPECT_EQ(limited([](io::LoadLimits& l) { l.maxFlowPerStroke = 4; }), "strokes[2].flow: more than 4 flow dabs (the limit)");
  EXPECT_EQ(limited([](io::LoadLimits& l) { l.maxTips = 1; }), "tips: more than 1 brush tips (the limit)");
  EXPECT_EQ(limited([](io::LoadLimits&) {}), "");
}

TEST(BadLevel3Files, unknown_fields_in_brushes_groups_tips_and_deform_are_ignored) {
  json p = validLevelThreeFile();
  p["strokes"][1]["style"]["brush"]["grain"] = 0.3;
  p["groups"][0]["colour"] = "red";
  p["groups"][0]["spans"][0]["weight"] = 1;
  p["deform"]["falloff"] = "smooth";
  p["tips"][0]["thumbnail"] = "";
  LoadResult r = loadProject(p.dump());
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r.value(), test::levelThreeDocument());
}

}  // namespace ink
