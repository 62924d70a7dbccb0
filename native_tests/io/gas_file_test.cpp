// Format 10's phenomena in the file: every field of a phenomenon's "gas" saved and read back;
// every field optional (its default); broken and hostile specs refused with the path of what is
// wrong; the Gas panel's settings text read by the same rules (core/io/gas_settings.hpp).
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/io/file_quantities.hpp"
#include "core/io/gas_settings.hpp"
#include "core/io/project_json.hpp"
#include "gas_fixtures.hpp"
#include "io_fixtures.hpp"

namespace ink {

namespace {
using nlohmann::json;

constexpr std::size_t kGasModel = 6;  // the phenomenon's index in formatTenDocument()

json gasFile() { return json::parse(saveProject(test::formatTenDocument())); }
json& gasOf(json& p) { return p["models"][kGasModel]["gas"]; }

struct BadGasCase {
  const char* what;
  std::function<void(json&)> change;
  std::string error;  // the whole message, or its start when it ends with "..."
};

std::vector<BadGasCase> badGasCases() {
  return {
      {"gas that is no object", [](json& p) { gasOf(p) = 3; },
       "models[6].gas: expected a gas object {boundaryA, boundaryB, acceleration, emission, ...}, got a number"},
      {"a rate of 5000", [](json& p) { gasOf(p)["rate"] = 5000; }, "models[6].gas.rate: 5000 is outside 0..1000"},
      {"a negative rate", [](json& p) { gasOf(p)["rate"] = -1; }, "models[6].gas.rate: -1 is outside 0..1000"},
      {"a rate of 1e308", [](json& p) { gasOf(p)["rate"] = 1e308; }, "models[6].gas.rate: 1e+308 is outside 0..1000"},
      {"a count of 100001", [](json& p) { gasOf(p)["count"] = 100001; },
       "models[6].gas.count: expected an integer from 0 to 100000, got 100001"},
      {"a count of 2.5", [](json& p) { gasOf(p)["count"] = 2.5; }, "models[6].gas.count: expected an integer from 0 to 100000, got 2.5"},
      {"a count as text", [](json& p) { gasOf(p)["count"] = "40"; }, "models[6].gas.count: expected an integer, got a string"},
      {"an unknown emission", [](json& p) { gasOf(p)["emission"] = "burst"; },
       "models[6].gas.emission: expected \"rate\" or \"count\", got \"burst\""},
      {"a speed of a million", [](json& p) { gasOf(p)["speed"] = 1e6; }, "models[6].gas.speed: 1000000... is outside 0..100000"},
      {"no acceleration height", [](json& p) { gasOf(p)["accelerationHeight"] = 0; },
       "models[6].gas.accelerationHeight: 0 is outside 0.001..100000"},
      {"a size of 0", [](json& p) { gasOf(p)["size"] = 0; }, "models[6].gas.size: 0 is outside 0.001..100"},
      {"a size of 101", [](json& p) { gasOf(p)["size"] = 101; }, "models[6].gas.size: 101 is outside 0.001..100"},
      {"a share of speedlines over 1", [](json& p) { gasOf(p)["speedlineShare"] = 1.5; },
       "models[6].gas.speedlineShare: 1.5 is outside 0..1"},
      {"a negative speed deviation", [](json& p) { gasOf(p)["speedDeviation"] = -0.1; },
       "models[6].gas.speedDeviation: -0.1 is outside 0..1"},
      {"an orientation deviation of 200 degrees", [](json& p) { gasOf(p)["orientationDeviation"] = 200; },
       "models[6].gas.orientationDeviation: 200 is outside 0..180"},
      {"a bucket of no depth", [](json& p) { gasOf(p)["bucketDepth"] = 0; }, "models[6].gas.bucketDepth: 0 is outside 0.001..1000000"},
      {"an unknown outline", [](json& p) { gasOf(p)["outlines"] = "some"; },
       "models[6].gas.outlines: expected \"each\" or \"common\", got \"some\""},
      {"a seed of 2^64", [](json& p) { gasOf(p)["seed"] = "18446744073709551616"; },
       "models[6].gas.seed: a seed is a whole number from 0 to 18446744073709551615, not \"18446744073709551616\""},
      {"a seed as a JSON number", [](json& p) { gasOf(p)["seed"] = 5; }, "models[6].gas.seed: expected a string, got a number"},
      {"align to flow as a number", [](json& p) { gasOf(p)["alignToFlow"] = 1; }, "models[6].gas.alignToFlow: expected true or false, got a number"},
      {"gravity of 1e6", [](json& p) { gasOf(p)["physics"]["gravity"] = 1e6; },
       "models[6].gas.physics.gravity: 1000000... is outside -100000..100000"},
      {"a bounce of 2", [](json& p) { gasOf(p)["physics"]["bounce"] = 2; }, "models[6].gas.physics.bounce: 2 is outside 0..1"},
      {"friction below 0", [](json& p) { gasOf(p)["physics"]["friction"] = -0.5; },
       "models[6].gas.physics.friction: -0.5 is outside 0..1"},
      {"physics for an hour", [](json& p) { gasOf(p)["physics"]["seconds"] = 3600; },
       "models[6].gas.physics.seconds: 3600 is outside 0..600"},
      {"physics as a list", [](json& p) { gasOf(p)["physics"] = json::array(); },
       "models[6].gas.physics: expected an object {enabled, gravity, groundY, bounce, friction, seconds}, got an array"},
      {"a stop before the start", [](json& p) { gasOf(p)["startSeconds"] = 10, gasOf(p)["stopSeconds"] = 5; },
       "models[6].gas.stopSeconds: the stop (5 s) is before the start (10 s); -1 never stops"},
      {"a boundary naming no part", [](json& p) { gasOf(p)["boundaryA"] = "p1"; },
       "models[6].gas.boundaryA: the phenomenon has no part p1"},
      {"an acceleration part of another model", [](json& p) { gasOf(p)["acceleration"] = p["models"][3]["parts"][0]["id"]; },
       "models[6].gas.acceleration: the phenomenon has no part p965"},
      {"a component that is no model", [](json& p) { gasOf(p)["components"] = {"m975", "m1"}; },
       "models[6].gas.components[1]: no model m1"},
      {"a component that is the phenomenon itself", [](json& p) { gasOf(p)["speedlines"] = {"m980"}; },
       "models[6].gas.speedlines[0]: a phenomenon cannot be its own component"},
      {"a component that is a tree", [](json& p) { gasOf(p)["afterPhysics"] = {"m900"}; },
       "models[6].gas.afterPhysics[0]: model m900 is a tree; a component is an ordinary drawn model"},
      {"a component that is a phenomenon", [](json& p) {
         json other = p["models"][4];
         other["gas"] = json::object();
         p["models"][4] = other;
       }, "models[6].gas.components[0]: model m975 is a phenomenon; a component is an ordinary drawn model"},
      {"a component listed twice", [](json& p) { gasOf(p)["components"] = {"m975", "m975"}; },
       "models[6].gas.components[1]: model m975 is listed twice"},
      {"components that are no list", [](json& p) { gasOf(p)["components"] = "m975"; },
       "models[6].gas.components: expected an array of model ids, got a string"},
      {"two thousand components", [](json& p) { gasOf(p)["components"] = std::vector<std::string>(2000, "m975"); },
       "models[6].gas.components: more than 1000 components (the limit)"},
      {"a phenomenon that is a tree", [](json& p) { p["models"][kGasModel]["tree"] = p["models"][2]["tree"]; },
       "models[6].tree: a phenomenon cannot be a tree or an element of the tree repository (its extremes are its path, not drawn)"},
      {"a phenomenon in the tree repository", [](json& p) { p["models"][kGasModel]["treeRole"] = "branch"; },
       "models[6].treeRole: a phenomenon cannot be a tree or an element of the tree repository (its extremes are its path, not drawn)"},
  };
}

bool matchesGasError(const std::string& error, const std::string& expected) {
  // "..." stands for any text: the parts around each must appear in order.
  std::size_t at = 0, from = 0;
  while (true) {
    std::size_t dots = expected.find("...", from);
    std::string part = expected.substr(from, dots == std::string::npos ? std::string::npos : dots - from);
    std::size_t found = error.find(part, at);
    if (found == std::string::npos || (from == 0 && found != 0)) return false;
    at = found + part.size();
    if (dots == std::string::npos) return part.empty() || at == error.size();
    from = dots + 3;
  }
}
}  // namespace

TEST(GasFile, every_field_of_a_phenomenon_round_trips) {
  const Document d = test::formatTenDocument();
  ASSERT_TRUE(d.models[kGasModel].gas.isGas);
  const std::string text = saveProject(d);
  LoadResult r = loadProject(text);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r.value(), io::onFileGrid(d));
  // Every value of the fixture is on its grid already (the v10 example is the fixture itself).
  const Document grid = io::onFileGrid(d);
  for (std::size_t i = 0; i < d.models.size(); ++i) EXPECT_EQ(grid.models[i], d.models[i]) << d.models[i].id;
  EXPECT_EQ(grid.scene, d.scene);
  EXPECT_EQ(grid.timeline, d.timeline);
  EXPECT_EQ(grid.nextId, d.nextId);
  EXPECT_EQ(r.value().models[kGasModel].gas.seed, 18'446'744'073'709'551'615ull);
  EXPECT_EQ(saveProject(r.value()), text);
  // The file holds every field, named as docs/file-format.md names them.
  const json gas = json::parse(text)["models"][kGasModel]["gas"];
  for (const char* f : {"boundaryA", "boundaryB", "acceleration", "emission", "rate", "count", "replaceFinished",
                        "startSeconds", "stopSeconds", "speed", "accelerationHeight", "depthScale", "speedDeviation",
                        "orientationDeviation", "massDeviation", "massInfluence", "size", "alignToFlow", "components",
                        "speedlines", "speedlineShare", "afterPhysics", "outlines", "bucketDepth", "seed", "physics"})
    EXPECT_TRUE(gas.contains(f)) << f;
  for (const char* f : {"enabled", "gravity", "groundY", "bounce", "friction", "seconds"}) EXPECT_TRUE(gas["physics"].contains(f)) << f;
  EXPECT_EQ(gas["emission"], "count");
  EXPECT_EQ(gas["outlines"], "each");
  EXPECT_EQ(gas["physics"]["groundY"], 120.25);
}

TEST(GasFile, a_model_that_is_no_phenomenon_writes_no_gas) {
  const json p = gasFile();
  for (std::size_t i = 0; i < p["models"].size(); ++i)
    EXPECT_EQ(p["models"][i].contains("gas"), i == kGasModel) << i;
}

TEST(GasFile, every_field_is_optional_and_takes_its_default) {
  json p = gasFile();
  gasOf(p) = json::object();
  LoadResult r = loadProject(p.dump());
  ASSERT_TRUE(r.ok()) << r.error();
  GasSpec expected;
  expected.isGas = true;
  EXPECT_EQ(r.value().models[kGasModel].gas, expected) << "no parts named: the phenomenon draws nothing until they are";
  gasOf(p) = {{"rate", 7}, {"physics", {{"bounce", 0.25}}}};
  r = loadProject(p.dump());
  ASSERT_TRUE(r.ok()) << r.error();
  expected.rate = 7;
  expected.physics.bounce = 0.25;
  EXPECT_EQ(r.value().models[kGasModel].gas, expected);
}

TEST(GasFile, values_off_their_grid_or_range_are_saved_as_the_reader_takes_them) {
  Document d = test::formatTenDocument();
  GasSpec& g = d.models[kGasModel].gas;
  g.rate = 1e308;
  g.size = std::nan("");
  g.speedDeviation = -5;
  g.bucketDepth = 0.123456;
  g.physics.gravity = -1e9;
  g.startSeconds = 50, g.stopSeconds = 40;
  LoadResult r = loadProject(saveProject(d));
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r.value(), io::onFileGrid(d));
  const GasSpec& back = r.value().models[kGasModel].gas;
  EXPECT_EQ(back.rate, 1000);
  EXPECT_EQ(back.size, 0.001);
  EXPECT_EQ(back.speedDeviation, 0);
  EXPECT_EQ(back.bucketDepth, 0.123);
  EXPECT_EQ(back.physics.gravity, -100000);
  EXPECT_EQ(back.stopSeconds, 50) << "a stop before the start is saved at the start";
}

TEST(GasFile, broken_and_hostile_specs_are_refused_with_their_path) {
  for (const BadGasCase& bad : badGasCases()) {
    json p = gasFile();
    bad.change(p);
    LoadResult r = loadProject(p.dump());
    ASSERT_FALSE(r.ok()) << bad.what;
    EXPECT_TRUE(matchesGasError(r.error(), bad.error)) << bad.what << ": " << r.error();
  }
}

TEST(GasFile, nan_in_a_spec_is_not_json_and_is_refused) {
  std::string text = saveProject(test::formatTenDocument());
  const std::size_t at = text.find("\"speedDeviation\":");
  ASSERT_NE(at, std::string::npos);
  text.replace(at + 17, 4, "NaN,");
  LoadResult r = loadProject(text);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().find("models[6].gas.speedDeviation"), std::string::npos) << r.error();
}

TEST(GasSettings, a_patch_changes_only_its_fields) {
  const GasSpec base = test::phenomenonModel().gas;
  Result<GasSpec> r = io::readGasSettings(R"({"rate": 30, "physics": {"enabled": false}, "components": []})", base);
  ASSERT_TRUE(r.ok()) << r.error();
  GasSpec expected = base;
  expected.rate = 30;
  expected.physics.enabled = false;
  expected.components.clear();
  EXPECT_EQ(r.value(), expected);
}

TEST(GasSettings, the_settings_text_is_the_files_gas_object) {
  const GasSpec g = test::phenomenonModel().gas;
  const json written = json::parse(io::gasSettingsText(g));
  const json saved = json::parse(saveProject(test::formatTenDocument()))["models"][kGasModel]["gas"];
  EXPECT_EQ(written, saved);
  Result<GasSpec> back = io::readGasSettings(io::gasSettingsText(g), GasSpec{});
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(back.value(), g);
}

TEST(GasSettings, bad_settings_are_refused_with_the_fields_path) {
  const GasSpec base = test::phenomenonModel().gas;
  struct Case {
    const char* text;
    const char* error;
  };
  const Case cases[] = {
      {"", "top level: the settings are empty"},
      {"[]", "top level: expected a gas object {boundaryA, boundaryB, acceleration, emission, ...}, got an array"},
      {R"({"rate": 1e400})", "rate: ..."},
      {R"({"rate": "fast"})", "rate: expected a number, got a string"},
      {R"({"physics": {"bounce": -1}})", "physics.bounce: -1 is outside 0..1"},
      {R"({"rate": 3} {"rate": 4})", "top level: text after the settings object"},
      {R"({"rate": NaN})", "rate: ..."},
      {R"({"emission": null})", "emission: expected a string, got null"},
  };
  for (const Case& c : cases) {
    Result<GasSpec> r = io::readGasSettings(c.text, base);
    ASSERT_FALSE(r.ok()) << c.text;
    EXPECT_TRUE(matchesGasError(r.error(), c.error)) << c.text << ": " << r.error();
  }
  EXPECT_FALSE(io::readGasSettings(std::string(2'000'000, ' '), base).ok()) << "absurd sizes are refused at once";
}

}  // namespace ink
