// Skeleton checks: a sound skeleton passes; each way of breaking it is refused with a message
// that names what to fix.
#include <gtest/gtest.h>

#include <functional>

#include "core/rig/bone_rotation.hpp"
#include "core/rig/skeleton_checks.hpp"

namespace ink {
namespace {

Bone bone(const char* id, const char* name, const char* parent) {
  Bone b;
  b.id = id;
  b.name = name;
  b.parentId = parent;
  b.head = parent[0] ? glm::dvec3{50, 0, 0} : glm::dvec3{100, 80, 0};
  b.rest = rotationFromAngles(0, 0, 20);
  return b;
}

// A shoulder, elbow and wrist; the upper arm rigid, the forearm sharing its elbow end with the
// upper arm, a curve on the hand; the extreme's own order kept, the forearm in front over a yaw range.
Skeleton soundArm() {
  Skeleton s;
  s.bones = {bone("b1", "shoulder", ""), bone("b2", "elbow", "b1"), bone("b3", "wrist", "b2")};
  s.bones[1].limits = {true, -90, 90, -10, 10, 0, 150};
  s.bindings = {{"p1", "", "b1", "", {}},
                {"p2", "", "b2", "b1", {{0, 0.5, 0.5}, {0.3, 1, 0}}},
                {"", "c1", "b3", "", {}}};
  s.overrides = {{"o1", OrderOverrideKind::ExtremeOrder, "e1", "", "", "", 0, 0},
                 {"o2", OrderOverrideKind::InFront, "", "p2", "p1", "yaw", 0, 90}};
  return s;
}

const SkeletonContext kContext{{"p1", "p2", "p3"}, {"c1", "c2"}, {"e1"}, {"yaw", "pitch", "wave"}};

TEST(SkeletonChecks, a_sound_skeleton_passes) {
  EXPECT_EQ(checkSkeleton(soundArm(), kContext), std::nullopt);
  EXPECT_EQ(checkSkeleton(Skeleton{}, kContext), std::nullopt) << "no bones at all";
}

struct Broken {
  const char* what;
  std::function<void(Skeleton&)> breakIt;
  const char* message;  // the refusal says (at least) this
};

const Broken kBroken[] = {
    {"empty bone id", [](Skeleton& s) { s.bones[2].id = ""; }, "Bone number 3 (wrist) has no id"},
    {"duplicate id", [](Skeleton& s) { s.bones[2].id = "b2"; }, "Two bones have the id 'b2' (elbow and wrist)"},
    {"missing parent", [](Skeleton& s) { s.bones[2].parentId = "b9"; }, "Bone 'b3' (wrist) hangs from bone 'b9', which does not exist"},
    {"own parent", [](Skeleton& s) { s.bones[1].parentId = "b2"; }, "Bone 'b2' (elbow) is its own ancestor"},
    {"cycle", [](Skeleton& s) { s.bones[0].parentId = "b3"; }, "Bone 'b1' (shoulder) is its own ancestor"},
    {"parent after child", [](Skeleton& s) { std::swap(s.bones[1], s.bones[2]); },
     "Bone 'b3' (wrist) comes before its parent 'b2' (elbow); parents must come first"},
    {"head not a number", [](Skeleton& s) { s.bones[1].head.y = NAN; }, "Bone 'b2' (elbow) has a head position that is not a number"},
    {"zero length", [](Skeleton& s) { s.bones[1].length = 0; }, "Bone 'b2' (elbow) has length 0 px; a bone must be longer than 0"},
    {"length not a number", [](Skeleton& s) { s.bones[1].length = INFINITY; }, "Bone 'b2' (elbow) has length inf px"},
    {"rest not unit", [](Skeleton& s) { s.bones[0].rest = glm::dquat{1, 1, 0, 0}; }, "The rest rotation of bone 'b1' (shoulder) is not a unit quaternion"},
    {"rest not a number", [](Skeleton& s) { s.bones[0].rest.x = NAN; }, "The rest rotation of bone 'b1' (shoulder) is not a unit quaternion"},
    {"limits reversed", [](Skeleton& s) { s.bones[1].limits.minPitch = 30; },
     "Bone 'b2' (elbow) has a pitch limit from 30 to 10 degrees: the minimum is above the maximum"},
    {"limits not numbers", [](Skeleton& s) { s.bones[1].limits.maxRoll = NAN; }, "Bone 'b2' (elbow) has a roll limit that is not a number"},
    {"both part and curve", [](Skeleton& s) { s.bindings[0].curveId = "c2"; }, "A binding names both part 'p1' and curve 'c2'; it must name one"},
    {"neither part nor curve", [](Skeleton& s) { s.bindings[0].partId = ""; }, "A binding to bone 'b1' names neither a part nor a curve"},
    {"missing part", [](Skeleton& s) { s.bindings[0].partId = "p7"; }, "Part 'p7' is bound to a bone but the model has no such part"},
    {"missing curve", [](Skeleton& s) { s.bindings[2].curveId = "c7"; }, "Curve 'c7' is bound to a bone but the model has no such curve"},
    {"part bound twice", [](Skeleton& s) { s.bindings.push_back({"p1", "", "b3", "", {}}); }, "The part 'p1' is bound twice"},
    {"curve bound twice", [](Skeleton& s) { s.bindings.push_back({"", "c1", "b1", "", {}}); }, "The curve 'c1' is bound twice"},
    {"missing bone", [](Skeleton& s) { s.bindings[0].boneId = "b8"; }, "The part 'p1' is bound to bone 'b8', which does not exist"},
    {"missing second bone", [](Skeleton& s) { s.bindings[1].secondBoneId = "b8"; }, "The second bone 'b8' of the binding of part 'p2' does not exist"},
    {"second bone not adjacent", [](Skeleton& s) { s.bindings[2].secondBoneId = "b1"; s.bindings[2].weights = {{0, 1, 0}}; },
     "The second bone 'b1' (shoulder) of the binding of curve 'c1' is neither the parent nor a child of bone 'b3' (wrist)"},
    {"second bone itself", [](Skeleton& s) { s.bindings[1].secondBoneId = "b2"; }, "is neither the parent nor a child of bone 'b2' (elbow)"},
    {"weights without second bone", [](Skeleton& s) { s.bindings[0].weights = {{0, 1, 0}}; },
     "The weights of the binding of part 'p1' are given without a second bone"},
    {"negative weight", [](Skeleton& s) { s.bindings[1].weights[0] = {0, 1.2, -0.2}; },
     "The weights of the binding of part 'p2' are negative at 0 (1.2 and -0.2)"},
    {"weights not summing to 1", [](Skeleton& s) { s.bindings[1].weights[1] = {0.3, 0.5, 0.3}; },
     "The weights of the binding of part 'p2' sum to 0.8 at 0.3, not 1"},
    {"weight not a number", [](Skeleton& s) { s.bindings[1].weights[1].second = NAN; },
     "The weights of the binding of part 'p2' are not numbers at knot 2"},
    {"knots not ascending", [](Skeleton& s) { s.bindings[1].weights[1].at = 0; },
     "The weights of the binding of part 'p2' are not in ascending order along the bone (0 comes after 0)"},
    {"override without id", [](Skeleton& s) { s.overrides[1].id = ""; }, "Order override number 2 has no id"},
    {"override ids twice", [](Skeleton& s) { s.overrides[1].id = "o1"; }, "Two order overrides have the id 'o1'"},
    {"missing extreme", [](Skeleton& s) { s.overrides[0].extremeId = "e4"; },
     "Order override 'o1' keeps the order of extreme 'e4', which the model does not have"},
    {"missing front part", [](Skeleton& s) { s.overrides[1].frontPart = "p9"; },
     "Order override 'o2' puts part 'p9' in front of part 'p1', but the model has no part 'p9'"},
    {"missing back part", [](Skeleton& s) { s.overrides[1].backPart = ""; }, "but the model has no part ''"},
    {"missing channel", [](Skeleton& s) { s.overrides[1].rangeChannel = "tilt"; },
     "Order override 'o2' applies over channel 'tilt', which the model does not have"},
    {"range not a number", [](Skeleton& s) { s.overrides[1].to = NAN; }, "Order override 'o2' has a range that is not a number"},
};

TEST(SkeletonChecks, every_rule_refuses_its_broken_case_naming_what_to_fix) {
  for (const Broken& b : kBroken) {
    Skeleton s = soundArm();
    b.breakIt(s);
    const std::optional<std::string> problem = checkSkeleton(s, kContext);
    ASSERT_TRUE(problem.has_value()) << b.what;
    EXPECT_NE(problem->find(b.message), std::string::npos) << b.what << ": " << *problem;
  }
}

TEST(SkeletonChecks, a_bone_without_a_name_is_named_by_its_id) {
  Skeleton s = soundArm();
  s.bones[1].name = "";
  s.bones[1].length = -2;
  EXPECT_EQ(checkSkeleton(s, kContext), "Bone 'b2' has length -2 px; a bone must be longer than 0");
}

TEST(SkeletonChecks, frames_are_a_range_over_animation_frames_and_a_second_bone_may_be_a_child) {
  Skeleton s = soundArm();
  s.overrides[1].rangeChannel = "";
  s.overrides[1].from = 12;
  s.overrides[1].to = 48;
  s.bindings[0].secondBoneId = "b2";  // the upper arm shares its elbow end with the forearm
  s.bindings[0].weights = {{0.7, 1, 0}, {1, 0.5, 0.5}};
  EXPECT_EQ(checkSkeleton(s, kContext), std::nullopt);
}

std::vector<std::string> idsOf(const std::vector<Bone>& bones) {
  std::vector<std::string> ids;
  for (const Bone& b : bones) ids.push_back(b.id);
  return ids;
}

TEST(SortParentsFirst, puts_parents_first_and_keeps_the_given_order_otherwise) {
  // b4 hangs from b2 and b2 from b1; b3 and b5 are roots.
  std::vector<Bone> bones = {bone("b4", "", "b2"), bone("b3", "", ""), bone("b2", "", "b1"), bone("b1", "", ""),
                             bone("b5", "", "")};
  ASSERT_TRUE(sortParentsFirst(bones));
  EXPECT_EQ(idsOf(bones), (std::vector<std::string>{"b3", "b1", "b2", "b4", "b5"}));
  ASSERT_TRUE(sortParentsFirst(bones));
  EXPECT_EQ(idsOf(bones), (std::vector<std::string>{"b3", "b1", "b2", "b4", "b5"})) << "already sorted: unchanged";
}

TEST(SortParentsFirst, refuses_a_missing_parent_or_a_cycle_and_leaves_the_bones) {
  std::vector<Bone> cycle = {bone("b1", "", "b2"), bone("b2", "", "b1"), bone("b3", "", "")};
  EXPECT_FALSE(sortParentsFirst(cycle));
  EXPECT_EQ(idsOf(cycle), (std::vector<std::string>{"b1", "b2", "b3"}));
  std::vector<Bone> orphan = {bone("b2", "", "b1"), bone("b3", "", "")};
  EXPECT_FALSE(sortParentsFirst(orphan));
  EXPECT_EQ(idsOf(orphan), (std::vector<std::string>{"b2", "b3"}));
}

}  // namespace
}  // namespace ink
