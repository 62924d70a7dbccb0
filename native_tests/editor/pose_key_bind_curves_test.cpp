// "Bind selected curves": the selected curves of the edited extreme bound to one bone in one
// undoable edit, or none of them when any cannot be.
#include <gtest/gtest.h>

#include "core/editor/editor.hpp"
#include "native_tests/editor/pointer_script.hpp"

namespace ink {

using namespace ink::test;

namespace {

struct TwoCurves {
  Editor ed;
  std::string model, bone;
  TwoCurves() {
    model = ed.createModel("arm", false).value();
    ed.setTool(Tool::Pen);
    draw(ed, line({100, 100}, {200, 100}));
    draw(ed, line({100, 140}, {200, 140}));
    bone = ed.addBone(model, "", {100, 120}, {200, 120}, "upper").value();
    ed.selectAll();
  }
  const Skeleton& skeleton() const { return ed.document().models.at(0).skeleton; }
};

}  // namespace

TEST(BindCurves, binds_every_selected_curve_to_the_bone_as_one_undo_step) {
  TwoCurves t;
  const std::vector<std::string> curves = t.ed.selection();
  ASSERT_EQ(curves.size(), 2u);
  const Document before = t.ed.document();
  auto r = t.ed.bindCurvesToBone(t.model, curves, t.bone);
  ASSERT_TRUE(r.ok()) << r.error();
  ASSERT_EQ(t.skeleton().bindings.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(t.skeleton().bindings[k].curveId, curves[k]);
    EXPECT_EQ(t.skeleton().bindings[k].boneId, t.bone);
    EXPECT_EQ(t.skeleton().bindings[k].partId, "");
  }
  ASSERT_TRUE(t.ed.undo());
  EXPECT_EQ(t.ed.document(), before);
}

TEST(BindCurves, binding_again_replaces_the_curve_binding_instead_of_adding_one) {
  TwoCurves t;
  const std::string other = t.ed.addBone(t.model, "", {100, 200}, {200, 200}, "other").value();
  const std::vector<std::string> curves = t.ed.selection();
  ASSERT_TRUE(t.ed.bindCurvesToBone(t.model, curves, t.bone).ok());
  ASSERT_TRUE(t.ed.bindCurvesToBone(t.model, {curves[0]}, other).ok());
  ASSERT_EQ(t.skeleton().bindings.size(), 2u);
  EXPECT_EQ(t.skeleton().bindings[0].boneId, other);
  EXPECT_EQ(t.skeleton().bindings[1].boneId, t.bone);
}

TEST(BindCurves, refused_with_nothing_bound_for_no_curves_an_unknown_curve_or_bone) {
  TwoCurves t;
  const std::vector<std::string> curves = t.ed.selection();
  const Document before = t.ed.document();
  for (Result<> r : {t.ed.bindCurvesToBone(t.model, {}, t.bone), t.ed.bindCurvesToBone(t.model, curves, "b999"),
                       t.ed.bindCurvesToBone(t.model, {curves[0], "s999"}, t.bone),
                       t.ed.bindCurvesToBone(t.model, {curves[0], ""}, t.bone),
                       t.ed.bindCurvesToBone("m999", curves, t.bone)}) {
    EXPECT_FALSE(r.ok());
    EXPECT_FALSE(r.error().empty());
  }
  EXPECT_EQ(t.ed.document(), before);
}

}  // namespace ink
