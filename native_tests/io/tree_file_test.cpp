// Format 8's trees in the file: every field of a tree model and a repository element saved and
// read back; broken and hostile trees refused with the path of what is wrong; a tree model's
// extremes kept (undrawn); tree:* tracks only on instances of trees, within their ranges.
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/io/file_quantities.hpp"
#include "core/io/project_json.hpp"
#include "io_fixtures.hpp"
#include "tree_fixtures.hpp"

namespace ink {

namespace {
using nlohmann::json;

json treeFile() { return json::parse(saveProject(test::formatEightDocument())); }
json& treeOf(json& p) { return p["models"][p["models"].size() - 1]["tree"]; }

struct BadTreeFile {
  const char* what;
  std::function<void(json&)> change;
  std::string error;  // the whole message, or its start when it ends with "..."
};

std::vector<BadTreeFile> badTreeFiles() {
  return {
      {"rules that do not read", [](json& p) { treeOf(p)["rules"] = "axiom: F\np1: F -> F(1,2,3)"; },
       "models[2].tree.rules: the rules do not read: line 2, column 10: ..."},
      {"no rules", [](json& p) { treeOf(p).erase("rules"); }, "models[2].tree.rules: required field is missing"},
      {"a million characters of rules", [](json& p) { treeOf(p)["rules"] = std::string(1'000'000, '#'); },
       "models[2].tree.rules: longer than 200000 bytes"},
      {"a seed that is no number", [](json& p) { treeOf(p)["seed"] = "abc"; },
       "models[2].tree.seed: a seed is a whole number from 0 to 18446744073709551615, not \"abc\""},
      {"a seed of 2^64", [](json& p) { treeOf(p)["seed"] = "18446744073709551616"; },
       "models[2].tree.seed: a seed is a whole number from 0 to 18446744073709551615, not \"18446744073709551616\""},
      {"a seed as a JSON number", [](json& p) { treeOf(p)["seed"] = 12; }, "models[2].tree.seed: expected a string, got a number"},
      {"a negative depth", [](json& p) { treeOf(p)["depth"] = -2; }, "models[2].tree.depth: expected an integer from -1 to 100, got -2"},
      {"a depth of 1e308", [](json& p) { treeOf(p)["depth"] = 1e308; }, "models[2].tree.depth: expected an integer from -1 to 100, got ..."},
      {"an open value the rules lack", [](json& p) { treeOf(p)["open"]["width"] = 3; },
       "models[2].tree.open.width: the rules have no open value width (they have spread)"},
      {"an open value of 1e308", [](json& p) { treeOf(p)["open"]["spread"] = 1e308; },
       "models[2].tree.open.spread: 1e+308 is outside -1000000000..1000000000"},
      {"a foliage level of -1", [](json& p) { treeOf(p)["foliageOrder"] = -1; },
       "models[2].tree.foliageOrder: expected an integer from 0 to 1000, got -1"},
      {"a trunk 1e308 wide", [](json& p) { treeOf(p)["widths"]["trunk"] = 1e308; },
       "models[2].tree.widths.trunk: 1e+308 is outside 0..10000"},
      {"a width exponent of 0", [](json& p) { treeOf(p)["widths"]["exponent"] = 0; },
       "models[2].tree.widths.exponent: 0 is outside 0.1..10"},
      {"foliage of no size", [](json& p) { treeOf(p)["foliageScale"] = 0; }, "models[2].tree.foliageScale: 0 is outside 0.01..100"},
      {"an unknown level of detail", [](json& p) { treeOf(p)["detail"] = "some"; },
       "models[2].tree.detail: expected \"global\", \"branches\" or \"every\", got \"some\""},
      {"wind of 100 degrees", [](json& p) { treeOf(p)["wind"]["strength"] = 100; }, "models[2].tree.wind.strength: 100 is outside 0..90"},
      {"negative gusts", [](json& p) { treeOf(p)["wind"]["gusts"] = -1; }, "models[2].tree.wind.gusts: -1 is outside 0..10"},
      {"an assignment with fewer foliage entries", [](json& p) { treeOf(p)["assignment"]["foliage"].erase(0); },
       "models[2].tree.assignment.foliage: expected one entry per branch (...), got ..."},
      {"a branch element beyond the repository", [](json& p) { treeOf(p)["assignment"]["branches"][3] = 1; },
       "models[2].tree.assignment.branches[3]: branch element 1 is not below forBranches (1)"},
      {"a foliage element beyond the repository", [](json& p) { treeOf(p)["assignment"]["forFoliage"] = 0; },
       "models[2].tree.assignment.foliage[...]: foliage element 0 is not below forFoliage (0)"},
      {"a repository claimed beyond the model limit", [](json& p) { treeOf(p)["assignment"]["forBranches"] = 5000; },
       "models[2].tree.assignment.forBranches: expected an integer from 0 to 1000, got 5000"},
      {"a tree that is a repository element", [](json& p) { p["models"][2]["treeRole"] = "branch"; },
       "models[2].treeRole: a tree cannot be an element of the tree repository (it is grown from its rules, not drawn)"},
      {"an unknown role", [](json& p) { p["models"][0]["treeRole"] = "trunk"; },
       "models[0].treeRole: expected \"branch\" or \"foliage\", got \"trunk\""},
      {"a tree key on a model that is no tree", [](json& p) { p["timeline"]["tracks"].back()["object"] = p["scene"]["instances"][0]["id"]; },
       "timeline.tracks[...].property: \"tree:wind.strength\" keys a tree's look, and model ... is not a tree"},
      {"a level of detail keyed at 3", [](json& p) {
         for (json& t : p["timeline"]["tracks"])
           if (t["property"] == "tree:detail") t["keys"][1]["value"] = 3;
       }, "timeline.tracks[...].keys[1].value: 3 is outside 0..2 (tree:detail)"},
  };
}

bool matches(const std::string& error, const std::string& expected) {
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

TEST(TreeFile, every_field_of_a_tree_and_of_the_repository_round_trips) {
  const Document d = test::formatEightDocument();
  ASSERT_TRUE(d.models.back().tree.isTree);
  ASSERT_FALSE(d.models.back().tree.assignment.branchElement.empty()) << "the fixture's tree has an assignment";
  const std::string text = saveProject(d);
  LoadResult r = loadProject(text);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r.value(), io::onFileGrid(d));
  EXPECT_EQ(r.value().models.back().tree, d.models.back().tree) << "every value of the fixture is on its grid already";
  EXPECT_EQ(r.value().models[0].treeRole, TreeRole::Foliage);
  EXPECT_EQ(r.value().models[1].treeRole, TreeRole::Branch);
  EXPECT_EQ(r.value().models.back().tree.seed, 18'446'744'073'709'551'615ull);
  EXPECT_EQ(saveProject(r.value()), text);
}

TEST(TreeFile, a_model_that_is_no_tree_writes_neither_field) {
  Document d = test::formatEightDocument();
  d.models[0].treeRole = TreeRole::None;
  const json p = json::parse(saveProject(d));
  EXPECT_FALSE(p["models"][0].contains("treeRole"));
  EXPECT_FALSE(p["models"][0].contains("tree"));
  EXPECT_EQ(p["models"][1]["treeRole"], "branch");
  EXPECT_FALSE(p["models"][2].contains("treeRole"));
  EXPECT_EQ(p["models"][2]["tree"]["seed"], "18446744073709551615");
}

TEST(TreeFile, values_off_their_grid_or_range_are_saved_as_the_reader_takes_them) {
  Document d = test::formatEightDocument();
  TreeSpec& t = d.models.back().tree;
  t.widths.trunk = 1e308;
  t.foliageScale = std::nan("");
  t.wind.strength = -5;
  t.wind.gusts = 0.123456;
  t.depth = 500;
  d.models[0].treeRole = TreeRole::Foliage;
  LoadResult r = loadProject(saveProject(d));
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r.value(), io::onFileGrid(d));
  const TreeSpec& back = r.value().models.back().tree;
  EXPECT_EQ(back.widths.trunk, 10'000);
  EXPECT_EQ(back.foliageScale, 0.01);
  EXPECT_EQ(back.wind.strength, 0);
  EXPECT_EQ(back.wind.gusts, 0.1235);
  EXPECT_EQ(back.depth, 100);
}

TEST(TreeFile, a_tree_model_with_extremes_keeps_them) {
  // Decided: kept and not drawn (a tree grows from its rules), so nothing an animator made is lost.
  json p = treeFile();
  json extreme = p["models"][0]["extremes"][0];
  extreme["id"] = "e999";
  extreme["coords"] = json::array({0, 0});
  extreme.erase("partCoords");
  for (json& c : extreme["curves"]) c["id"] = "t" + c["id"].get<std::string>();
  p["models"][2]["extremes"] = json::array({extreme});
  LoadResult r = loadProject(p.dump());
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_TRUE(r.value().models[2].tree.isTree);
  ASSERT_EQ(r.value().models[2].extremes.size(), 1u);
  EXPECT_EQ(r.value().models[2].extremes[0].curves.size(), extreme["curves"].size());
}

TEST(TreeFile, broken_and_hostile_trees_are_refused_with_their_path) {
  for (const BadTreeFile& bad : badTreeFiles()) {
    json p = treeFile();
    bad.change(p);
    LoadResult r = loadProject(p.dump());
    ASSERT_FALSE(r.ok()) << bad.what;
    EXPECT_TRUE(matches(r.error(), bad.error)) << bad.what << ": " << r.error();
  }
}

TEST(TreeFile, nan_in_a_tree_is_not_json_and_is_refused) {
  std::string text = saveProject(test::formatEightDocument());
  const std::size_t at = text.find("\"foliageScale\":");
  ASSERT_NE(at, std::string::npos);
  text.replace(at + 15, 4, "NaN,");
  LoadResult r = loadProject(text);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().find("models[2].tree.foliageScale"), std::string::npos) << r.error();
}

TEST(TreeFile, tree_keys_read_back_on_the_tree_instance) {
  LoadResult r = loadProject(saveProject(test::formatEightDocument()));
  ASSERT_TRUE(r.ok()) << r.error();
  const Track* t = r.value().timeline.find({"i901", "tree:wind.strength"});
  ASSERT_NE(t, nullptr);
  ASSERT_EQ(t->keys.size(), 2u);
  EXPECT_EQ(t->keys[1].value, 20);
}

}  // namespace ink
