// The phenomena's edits (core/commands/gas_edits.hpp): each one undo step that applies and
// reverts exactly; refusals change nothing and say why with the field's path; a phenomenon's
// lists follow a deleted component in the same step; its path parts cannot be deleted.
#include <gtest/gtest.h>

#include "core/anim/camera_output.hpp"
#include "core/anim/projection.hpp"
#include "core/commands/gas_edits.hpp"
#include "core/commands/model_edits.hpp"
#include "core/commands/part_ops.hpp"
#include "core/commands/tree_edits.hpp"
#include "core/doc/history.hpp"
#include "native_tests/commands/undo_check.hpp"

namespace ink {

namespace {

Stroke gasLine(const std::string& id, double x) {
  Stroke s;
  s.id = id;
  s.path.points = {{x, 0}, {x, -10}, {x, -20}, {x, -30}};
  s.path.widths = {2, 2, 2, 2};
  s.path.alphas = {1, 1, 1, 1};
  return s;
}

/// Two drawn models (a puff and a drop) and nothing else.
Document gasComponentDocument() {
  Document doc;
  for (const char* id : {"m1", "m2"}) {
    DocumentModel m = makeDocumentModel(id, id == std::string("m1") ? "puff" : "drop");
    m.extremes.push_back({std::string("e") + id, {0, 0}, {gasLine(std::string("s") + id, 0)}});
    doc.models.push_back(m);
  }
  doc.nextId = 10;
  return doc;
}

const DocumentModel& gasModelOf(const Document& doc, const std::string& id) { return doc.models[*modelIndex(doc.models, id)]; }

std::string committedPhenomenon(Document& doc, History& h) {
  EditPlan p = planNewPhenomenon(doc);
  EXPECT_TRUE(p.ok()) << p.error();
  if (!p) return {};
  test::commitAndCheckUndo(doc, h, p);
  return p.value().id;
}

/// The phenomenon's spec with `change` applied, as the edit to commit.
template <class F>
EditPlan withGasSpec(const Document& doc, const std::string& id, F&& change) {
  GasSpec g = gasModelOf(doc, id).gas;
  change(g);
  return planSetGasSpec(doc, id, g);
}

}  // namespace

TEST(GasEdits, a_new_phenomenon_is_a_model_ready_for_the_pen_and_an_instance_in_the_field) {
  Document doc = gasComponentDocument();
  History h;
  const std::string id = committedPhenomenon(doc, h);
  const DocumentModel& m = gasModelOf(doc, id);
  EXPECT_EQ(m.name, "Phenomenon 1");
  ASSERT_TRUE(m.gas.isGas);
  ASSERT_EQ(m.parts.size(), 3u);
  EXPECT_EQ(m.parts[0].name, "Boundary A");
  EXPECT_EQ(m.parts[1].name, "Boundary B");
  EXPECT_EQ(m.parts[2].name, "Acceleration");
  EXPECT_EQ(m.gas.boundaryA, m.parts[0].id);
  EXPECT_EQ(m.gas.boundaryB, m.parts[1].id);
  EXPECT_EQ(m.gas.acceleration, m.parts[2].id);
  for (const Part& p : m.parts) EXPECT_TRUE(p.curveIds.empty()) << p.name;
  ASSERT_EQ(m.channels.size(), 3u);
  EXPECT_EQ(m.channels[2].id, "age");
  EXPECT_EQ(m.channels[2].name, "Age");
  EXPECT_EQ(m.channels[2].min, 0);
  EXPECT_EQ(m.channels[2].max, 100);
  ASSERT_EQ(m.extremes.size(), 1u);
  EXPECT_EQ(m.extremes[0].coords, (std::vector<double>{0, 0, 0}));
  EXPECT_TRUE(m.extremes[0].curves.empty());
  ASSERT_EQ(doc.scene.instances.size(), 1u);
  const Instance& in = doc.scene.instances[0];
  EXPECT_EQ(in.modelId, id);
  // Where the camera sees it: the field's middle, at its own size.
  const CameraView view = cameraView(doc.scene.camera);
  const ProjectedPoint at = project(view, in.position);
  ASSERT_TRUE(at.inFront);
  EXPECT_NEAR(at.picture.x, kFieldCentre.x, 1e-6);
  EXPECT_NEAR(at.picture.y, kFieldCentre.y, 1e-6);
  EXPECT_NEAR(at.scale, 1, 1e-9);
  EXPECT_NEAR(in.position.z - doc.scene.camera.position.z, view.focalLength, 1e-6);
  EXPECT_EQ(committedPhenomenon(doc, h).empty(), false);
  EXPECT_EQ(doc.models.back().name, "Phenomenon 2");
}

TEST(GasEdits, the_spec_is_set_in_one_step_and_refused_with_the_fields_path) {
  Document doc = gasComponentDocument();
  History h;
  const std::string id = committedPhenomenon(doc, h);
  test::commitAndCheckUndo(doc, h, withGasSpec(doc, id, [](GasSpec& g) {
    g.rate = 40;
    g.components = {"m1"};
    g.afterPhysics = {"m2"};
    g.physics.enabled = true;
  }));
  EXPECT_EQ(gasModelOf(doc, id).gas.rate, 40);
  EXPECT_EQ(gasModelOf(doc, id).gas.components, std::vector<std::string>{"m1"});
  const Document before = doc;
  struct Case {
    std::function<void(GasSpec&)> change;
    const char* error;
  };
  const Case cases[] = {
      {[](GasSpec& g) { g.rate = 1001; }, "rate: the rate (particles per second) must be from 0 to 1000, not 1001"},
      {[](GasSpec& g) { g.rate = std::nan(""); }, "rate: the rate (particles per second) must be a finite number"},
      {[](GasSpec& g) { g.size = 0; }, "size: the size (of the component's drawing) must be from 0.001 to 100, not 0"},
      {[](GasSpec& g) { g.count = -1; }, "count: the count (particles) must be from 0 to 100000, not -1"},
      {[](GasSpec& g) { g.physics.bounce = 1.5; }, "physics.bounce: the bounce (share of speed kept) must be from 0 to 1, not 1.5"},
      {[](GasSpec& g) { g.physics.seconds = INFINITY; }, "physics.seconds: the physics time (seconds) must be a finite number"},
      {[](GasSpec& g) { g.orientationDeviation = 181; }, "orientationDeviation: the orientation deviation (degrees) must be from 0 to 180, not 181"},
      {[](GasSpec& g) { g.startSeconds = 5, g.stopSeconds = 2; }, "stopSeconds: the stop (2 s) is before the start (5 s); -1 never stops"},
      {[](GasSpec& g) { g.components = {"m9"}; }, "components[0]: no model m9"},
      {[&](GasSpec& g) { g.speedlines = {id}; }, "speedlines[0]: a phenomenon cannot be its own component"},
      {[](GasSpec& g) { g.components = {"m1", "m1"}; }, "components[1]: model m1 is listed twice"},
      {[](GasSpec& g) { g.boundaryB = "p999"; }, "boundaryB: the phenomenon has no part p999"},
  };
  for (const Case& c : cases) {
    EditPlan p = withGasSpec(doc, id, c.change);
    ASSERT_FALSE(p.ok()) << c.error;
    EXPECT_EQ(p.error(), c.error);
  }
  EXPECT_EQ(doc, before) << "planning changes nothing";
  EXPECT_FALSE(planSetGasSpec(doc, "m1", GasSpec{}).ok()) << "m1 is no phenomenon";
  EXPECT_FALSE(planSetGasSpec(doc, "m404", GasSpec{}).ok());
  EXPECT_EQ(planSetGasSpec(doc, id, gasModelOf(doc, id).gas).error(), "the phenomenon already has these settings");
}

TEST(GasEdits, a_component_cannot_be_a_tree_or_another_phenomenon) {
  Document doc = gasComponentDocument();
  History h;
  const std::string a = committedPhenomenon(doc, h);
  const std::string b = committedPhenomenon(doc, h);
  EXPECT_EQ(withGasSpec(doc, a, [&](GasSpec& g) { g.components = {b}; }).error(),
            "components[0]: model " + b + " is a phenomenon; a component is an ordinary drawn model");
  EditPlan tree = planAddTree(doc, "bush");
  ASSERT_TRUE(tree.ok()) << tree.error();
  test::commitAndCheckUndo(doc, h, tree);
  EXPECT_EQ(withGasSpec(doc, a, [&](GasSpec& g) { g.afterPhysics = {tree.value().id}; }).error(),
            "afterPhysics[0]: model " + tree.value().id + " is a tree; a component is an ordinary drawn model");
  EXPECT_FALSE(planSetTreeRole(doc, a, TreeRole::Branch).ok()) << "a phenomenon is no repository element";
}

TEST(GasEdits, deleting_a_listed_model_cleans_every_list_in_the_same_step) {
  Document doc = gasComponentDocument();
  History h;
  const std::string a = committedPhenomenon(doc, h);
  const std::string b = committedPhenomenon(doc, h);
  test::commitAndCheckUndo(doc, h, withGasSpec(doc, a, [](GasSpec& g) { g.components = {"m1", "m2"}, g.speedlines = {"m1"}; }));
  test::commitAndCheckUndo(doc, h, withGasSpec(doc, b, [](GasSpec& g) { g.afterPhysics = {"m1"}; }));
  EditPlan del = planDeleteModel(doc, "m1");
  test::commitAndCheckUndo(doc, h, del);
  EXPECT_EQ(gasModelOf(doc, a).gas.components, std::vector<std::string>{"m2"});
  EXPECT_TRUE(gasModelOf(doc, a).gas.speedlines.empty());
  EXPECT_TRUE(gasModelOf(doc, b).gas.afterPhysics.empty());
  ASSERT_TRUE(h.undo(doc));
  EXPECT_EQ(gasModelOf(doc, a).gas.components, (std::vector<std::string>{"m1", "m2"})) << "one undo brings all back";
  EXPECT_EQ(gasModelOf(doc, b).gas.afterPhysics, std::vector<std::string>{"m1"});
}

TEST(GasEdits, the_path_parts_cannot_be_deleted_and_clearing_one_takes_its_curves_out_of_every_extreme) {
  Document doc = gasComponentDocument();
  History h;
  const std::string id = committedPhenomenon(doc, h);
  DocumentModel& m = doc.models[*modelIndex(doc.models, id)];
  // Two extremes (rest and age 100), each with the boundary curve and one more curve.
  m.extremes[0].curves = {gasLine("s20", 0), gasLine("s21", 50)};
  m.extremes.push_back({"e30", {0, 0, 100}, {gasLine("s20", 10), gasLine("s21", 60)}});
  m.parts[0].curveIds = {"s20"};
  const std::string boundaryA = m.parts[0].id;
  StepsPlan del = planDeletePart(gasModelOf(doc, id), boundaryA);
  ASSERT_FALSE(del.ok());
  EXPECT_EQ(del.error(), "the part Boundary A holds the phenomenon's path: clear its curves to draw it again");
  test::commitAndCheckUndo(doc, h, planClearGasPart(doc, id, boundaryA));
  const DocumentModel& after = gasModelOf(doc, id);
  EXPECT_TRUE(after.parts[0].curveIds.empty());
  for (const Extreme& e : after.extremes) {
    ASSERT_EQ(e.curves.size(), 1u) << e.id;
    EXPECT_EQ(e.curves[0].id, "s21");
  }
  EXPECT_EQ(planClearGasPart(doc, id, boundaryA).error(), "the part Boundary A has no curve yet: draw it");
  EXPECT_FALSE(planClearGasPart(doc, id, "p404").ok());
  EXPECT_FALSE(planClearGasPart(doc, "m1", boundaryA).ok());
}

}  // namespace ink
