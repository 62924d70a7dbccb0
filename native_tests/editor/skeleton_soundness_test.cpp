// The model operations that predate skeletons keep the model loadable: an edit that would leave
// a binding, an order override or an extreme drawn for a part naming what the model no longer
// has is refused with what to do first (nothing changed), or carries the skeleton along when
// that is natural (a curve leaving the model takes its binding, a channel its part coords).
#include <gtest/gtest.h>

#include "core/rig/bone_property.hpp"
#include "core/editor/editor.hpp"
#include "core/io/project_json.hpp"
#include "native_tests/frame/rig_fixtures.hpp"

namespace ink {
namespace {

// The test character (torso and arm parts bound to b1 and b2, curve u0 unbound), its
// instance i1 posing the arm out of the picture plane, and a custom channel "smile".
struct Rigged {
  Editor ed;
  Rigged() {
    Document d;
    DocumentModel m = test::character();
    m.channels.push_back({"smile", "smile", ChannelKind::Custom, 0, 1, 0});
    for (Extreme& e : m.extremes) e.coords.push_back(0);
    d.models = {m};
    Instance inst = test::instanceOf("m");
    setBonePoses(inst, {{"b2", 40, 10, 20}});
    d.scene.instances = {inst};
    d.nextId = 100;
    ed.replaceDocument(d);
  }
  const DocumentModel& model() const { return ed.document().models.at(0); }
  void expectLoads() const {
    LoadResult back = loadProject(saveProject(ed.document()));
    EXPECT_TRUE(back.ok()) << back.error();
  }
  template <class R>
  void expectRefused(const R& r, const std::string& says) {
    EXPECT_FALSE(r.ok());
    EXPECT_NE(r.error().find(says), std::string::npos) << r.error();
  }
};

}  // namespace

TEST(SkeletonSoundness, deleting_a_bound_part_is_refused_until_it_is_unbound) {
  Rigged r;
  Document before = r.ed.document();
  r.expectRefused(r.ed.deletePart("m", "torso"), "Part 'torso' is bound to bone 'b1': unbind it first");
  EXPECT_EQ(r.ed.document(), before);
  ASSERT_TRUE(r.ed.unbind("m", "torso", "").ok());
  ASSERT_TRUE(r.ed.deletePart("m", "torso").ok());
  r.expectLoads();
}

TEST(SkeletonSoundness, deleting_a_part_an_in_front_override_names_is_refused) {
  Rigged r;
  ASSERT_TRUE(r.ed.unbind("m", "torso", "").ok());
  OrderOverride o;
  o.kind = OrderOverrideKind::InFront;
  o.frontPart = "arm";
  o.backPart = "torso";
  auto added = r.ed.addOrderOverride("m", o);
  ASSERT_TRUE(added.ok()) << added.error();
  Document before = r.ed.document();
  r.expectRefused(r.ed.deletePart("m", "torso"), "is named by order override " + added.value() + ": remove the override first");
  EXPECT_EQ(r.ed.document(), before);
}

TEST(SkeletonSoundness, a_curve_bound_on_its_own_takes_its_binding_when_it_leaves_the_model) {
  Rigged r;
  ASSERT_TRUE(r.ed.bindToBone("m", "", "u0", "b1").ok());
  ASSERT_TRUE(r.ed.deleteExtreme("m", "e90").ok());  // one extreme: a deleted curve leaves the model
  r.ed.setTarget(DrawingRef{"m", "e0"});
  r.ed.select({"u0"});
  r.ed.deleteSelection();
  for (const BoneBinding& b : r.model().skeleton.bindings) EXPECT_NE(b.curveId, "u0");
  r.expectLoads();
  EXPECT_TRUE(r.ed.addBone("m", "", {0, 0}, {50, 0}, "tail").ok()) << "later skeleton edits still go through";
  ASSERT_TRUE(r.ed.undo());
  ASSERT_TRUE(r.ed.undo());
  EXPECT_EQ(r.model().skeleton.bindings.back().curveId, "u0") << "undo gives the binding back";
}

TEST(SkeletonSoundness, channels_come_and_go_from_part_coords_too) {
  Rigged r;
  auto made = r.ed.createPartExtreme("i1", "arm", 0);
  ASSERT_TRUE(made.ok()) << made.error();
  auto added = r.ed.addChannel("m", "blink", 0, 1, 0.5);
  ASSERT_TRUE(added.ok()) << added.error();
  for (const PartCoords& pc : r.model().extremes.back().partCoords) EXPECT_EQ(pc.coords.size(), r.model().channels.size());
  r.expectLoads();
  ASSERT_TRUE(r.ed.removeChannel("m", "smile").ok());
  const DocumentModel& m = r.model();
  for (const PartCoords& pc : m.extremes.back().partCoords) {
    ASSERT_EQ(pc.coords.size(), m.channels.size());
    EXPECT_EQ(pc.coords.back(), 0.5) << "the blink value stays, the smile value went";
  }
  r.expectLoads();
}

TEST(SkeletonSoundness, a_channel_an_override_range_uses_stays_until_the_override_goes) {
  Rigged r;
  OrderOverride o;
  o.kind = OrderOverrideKind::InFront;
  o.frontPart = "arm";
  o.backPart = "torso";
  o.rangeChannel = "smile";
  o.from = 0.2;
  o.to = 0.8;
  ASSERT_TRUE(r.ed.addOrderOverride("m", o).ok());
  Document before = r.ed.document();
  r.expectRefused(r.ed.removeChannel("m", "smile"), "remove the override first");
  EXPECT_EQ(r.ed.document(), before);
}

TEST(SkeletonSoundness, an_extreme_an_order_override_keeps_is_not_deleted) {
  Rigged r;
  OrderOverride o;
  o.kind = OrderOverrideKind::ExtremeOrder;
  o.extremeId = "e90";
  ASSERT_TRUE(r.ed.addOrderOverride("m", o).ok());
  Document before = r.ed.document();
  r.expectRefused(r.ed.deleteExtreme("m", "e90"), "Extreme e90 is used by order override");
  EXPECT_EQ(r.ed.document(), before);
}

TEST(SkeletonSoundness, a_part_with_its_own_extremes_keeps_its_bone) {
  Rigged r;
  auto made = r.ed.createPartExtreme("i1", "arm", 0);
  ASSERT_TRUE(made.ok()) << made.error();
  Document before = r.ed.document();
  r.expectRefused(r.ed.unbind("m", "arm", ""), "Part 'arm' has extremes drawn for it (" + made.value());
  r.expectRefused(r.ed.deleteBone("m", "b2"), "delete them first");
  EXPECT_EQ(r.ed.document(), before);
  ASSERT_TRUE(r.ed.deleteExtreme("m", made.value()).ok());
  ASSERT_TRUE(r.ed.deleteBone("m", "b2").ok());
  r.expectLoads();
}

TEST(SkeletonSoundness, a_new_whole_model_extreme_is_not_drawn_for_parts) {
  Rigged r;
  auto made = r.ed.createPartExtreme("i1", "arm", 0);
  ASSERT_TRUE(made.ok()) << made.error();
  std::vector<double> near = r.model().extremes.back().coords;
  near[0] += 1;  // nearest to the part extreme
  auto whole = r.ed.createExtreme("m", near);
  ASSERT_TRUE(whole.ok()) << whole.error();
  EXPECT_TRUE(r.model().extremes.back().partCoords.empty());
  r.expectLoads();
}

}  // namespace ink
