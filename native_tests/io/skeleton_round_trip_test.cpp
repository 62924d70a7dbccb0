// Format 4 round trips: a rigged model's skeleton (bones, limits, bindings rigid and weighted,
// both override kinds), extremes drawn for bound parts, bone poses and bone tracks come back as
// saved; rest rotations bit for bit.
#include <cstring>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/io/file_quantities.hpp"
#include "core/io/project_json.hpp"
#include "io_fixtures.hpp"
#include "skeleton_fixtures.hpp"

namespace ink {

namespace {
using nlohmann::json;

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
}  // namespace

TEST(SkeletonRoundTrip, a_rigged_document_comes_back_equal) {
  Document doc = test::riggedDocument();
  LoadResult back = loadProject(saveProject(doc));
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(back.value(), doc);
}

TEST(SkeletonRoundTrip, the_fixture_really_holds_what_format_4_adds) {
  const Document doc = test::riggedDocument();
  const Skeleton& s = doc.models[0].skeleton;
  ASSERT_EQ(s.bones.size(), 3u);
  // Out of the drawing plane: the rest turns about an axis with x and y parts.
  EXPECT_TRUE(s.bones[0].rest.x != 0 && s.bones[0].rest.y != 0);
  EXPECT_TRUE(s.bones[1].limits.on);
  bool rigid = false, weighted = false, curve = false;
  for (const BoneBinding& b : s.bindings) {
    rigid |= !b.partId.empty() && b.secondBoneId.empty();
    weighted |= !b.secondBoneId.empty() && b.weights.size() > 2;
    curve |= !b.curveId.empty();
  }
  EXPECT_TRUE(rigid && weighted && curve);
  bool extremeOrder = false, inFront = false;
  for (const OrderOverride& o : s.overrides) (o.kind == OrderOverrideKind::ExtremeOrder ? extremeOrder : inFront) = true;
  EXPECT_TRUE(extremeOrder && inFront);
  EXPECT_FALSE(doc.models[0].extremes.back().partCoords.empty());
  EXPECT_FALSE(bonePosesOf(doc.scene.instances[0]).empty());
  int boneTracks = 0;
  for (const Track& t : doc.timeline.tracks) boneTracks += t.target.property.rfind("bone:", 0) == 0;
  EXPECT_EQ(boneTracks, 3);
}

TEST(SkeletonRoundTrip, rest_rotations_are_written_w_first_at_full_precision) {
  const Document doc = test::riggedDocument();
  json saved = json::parse(saveProject(doc));
  const json& bones = saved["models"][0]["skeleton"]["bones"];
  for (std::size_t b = 0; b < 3; ++b) {
    const glm::dquat& q = doc.models[0].skeleton.bones[b].rest;
    const double expected[] = {q.w, q.x, q.y, q.z};
    for (std::size_t k = 0; k < 4; ++k)
      EXPECT_TRUE(sameBits(bones[b]["rest"][k].get<double>(), expected[k])) << "bone " << b << " component " << k;
  }
  EXPECT_EQ(bones[2]["rest"], json::parse("[1,0,0,0]"));  // the identity stays short
}

TEST(SkeletonRoundTrip, only_what_is_there_is_written) {
  const std::string unrigged = saveProject(test::levelThreeDocument());
  for (const char* key : {"\"skeleton\"", "\"partCoords\"", "\"bonePoses\""}) EXPECT_EQ(unrigged.find(key), std::string::npos) << key;
  json saved = json::parse(saveProject(test::riggedDocument()));
  const json& s = saved["models"][0]["skeleton"];
  EXPECT_FALSE(s["bones"][0].contains("parent"));  // a root
  EXPECT_FALSE(s["bones"][0].contains("limits"));  // off
  EXPECT_TRUE(s["bones"][1].contains("limits"));
  EXPECT_FALSE(s["bindings"][0].contains("secondBone"));
  EXPECT_FALSE(s["bindings"][0].contains("weights"));
  EXPECT_EQ(s["overrides"][0], json::parse(R"({"id":"o34","kind":"extremeOrder","extreme":"e8"})"));
  EXPECT_FALSE(s["overrides"][2]["range"].contains("channel"));  // a range of frames
  EXPECT_FALSE(saved["models"][0]["extremes"][0].contains("partCoords"));
  EXPECT_FALSE(saved["scene"]["instances"][1].contains("bonePoses"));
  // A model whose skeleton lost its last bone writes none at all.
  Document doc = test::riggedDocument();
  doc.models[0].skeleton.bones.clear();
  doc.models[0].skeleton.bindings.clear();
  EXPECT_EQ(saveProject(doc).find("\"skeleton\""), std::string::npos);
}

TEST(SkeletonRoundTrip, bones_listed_children_first_load_parents_first) {
  json p = json::parse(saveProject(test::riggedDocument()));
  json& bones = p["models"][0]["skeleton"]["bones"];
  bones = json::array({bones[2], bones[1], bones[0]});  // jaw, neck, spine
  LoadResult r = loadProject(p.dump());
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r.value(), test::riggedDocument());
  // Two roots, each with a child listed before it: each child right after its parent.
  json q = json::parse(saveProject(test::riggedDocument()));
  json& b = q["models"][0]["skeleton"]["bones"];
  json root2 = b[0];
  root2["id"] = "b40";
  json child2 = b[1];
  child2["id"] = "b41";
  child2["parent"] = "b40";
  b = json::array({child2, b[2], root2, b[1], b[0]});
  LoadResult two = loadProject(q.dump());
  ASSERT_TRUE(two.ok()) << two.error();
  std::vector<std::string> order;
  for (const Bone& bone : two.value().models[0].skeleton.bones) order.push_back(bone.id);
  EXPECT_EQ(order, (std::vector<std::string>{"b40", "b41", "b30", "b31", "b32"}));
}

TEST(SkeletonRoundTrip, a_chain_of_a_thousand_bones_listed_tip_first_loads_root_first) {
  Document doc = test::riggedDocument();
  Skeleton& s = doc.models[0].skeleton;
  for (int i = 0; i < 997; ++i) {
    Bone b = s.bones.back();
    b.parentId = b.id;
    b.id = "b" + std::to_string(1000 + i);
    s.bones.push_back(b);
  }
  ASSERT_EQ(s.bones.size(), 1000u);  // the limit
  doc.nextId = 1997;                 // past b1996
  json p = json::parse(saveProject(doc));
  json& bones = p["models"][0]["skeleton"]["bones"];
  bones = json(std::vector<json>(bones.rbegin(), bones.rend()));
  LoadResult r = loadProject(p.dump());
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r.value(), doc);
  bones.push_back(bones[0]);
  bones.back()["id"] = "b5000";
  EXPECT_EQ(loadProject(p.dump()).error(), "models[0].skeleton.bones: more than 1000 bones (the limit)");
}

TEST(SkeletonRoundTrip, values_off_the_grid_come_back_as_the_file_holds_them) {
  Document doc = test::riggedDocument();
  Skeleton& s = doc.models[0].skeleton;
  s.bones[0].head.x = 100.00049;
  s.bones[0].length = 0.25;                       // below 1 px: clamped
  s.bones[1].limits.minYaw = 70;                  // above its max: swapped
  s.bones[2].rest = glm::dquat(2, 0, 0, 0);       // not unit: normalised on save
  s.bindings[1].weights[1] = {0.5, 0.3333333, 0.6666667};
  s.overrides[2].from = 30;                       // frames the wrong way round: swapped
  setInstanceValue(doc.scene.instances[0], boneTrackProperty(bonePosesOf(doc.scene.instances[0])[0].boneId, BoneAxis::Yaw), 12.50049);
  doc.models[0].extremes.back().partCoords[0].coords[2] = 0.123456;
  LoadResult back = loadProject(saveProject(doc));
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(back.value(), io::onFileGrid(doc));
  const Skeleton& b = back.value().models[0].skeleton;
  EXPECT_EQ(b.bones[0].head.x, 100.0);
  EXPECT_EQ(b.bones[0].length, 1.0);
  EXPECT_EQ(b.bones[1].limits.minYaw, 60.0);
  EXPECT_EQ(b.bones[1].limits.maxYaw, 70.0);
  EXPECT_EQ(b.bones[2].rest, glm::dquat(1, 0, 0, 0));
  EXPECT_EQ(b.bindings[1].weights[1].first, 0.333333);
  EXPECT_EQ(b.bindings[1].weights[1].second, 0.666667);  // 1 - first on the grid, not its own rounding
  EXPECT_EQ(b.overrides[2].from, 20.5);
  EXPECT_EQ(b.overrides[1].from, 300.0);  // a yaw range keeps wrapping
  EXPECT_EQ(bonePosesOf(back.value().scene.instances[0])[0].yaw, 12.5);
}

TEST(SkeletonRoundTrip, saving_a_loaded_rigged_file_gives_the_same_text) {
  std::string text = saveProject(test::riggedDocument());
  EXPECT_EQ(text.rfind(test::currentHeader(), 0), 0u) << text.substr(0, 40);
  LoadResult back = loadProject(text);
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(saveProject(back.value()), text);
}

TEST(SkeletonRoundTrip, next_id_is_raised_past_bone_and_override_ids) {
  Document doc = test::riggedDocument();
  doc.nextId = 1;
  doc.models[0].skeleton.overrides[0].id = "o700";
  LoadResult back = loadProject(saveProject(doc));
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(back.value().nextId, 701u);
}

}  // namespace ink
