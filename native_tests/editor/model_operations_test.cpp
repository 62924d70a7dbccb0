// Model, channel, part, extreme, sorting-order, scene and timeline operations through the
// editor: each is one undoable edit, undone and redone exactly; refusals are values.
#include <gtest/gtest.h>

#include "core/editor/editor.hpp"
#include "native_tests/editor/pointer_script.hpp"

namespace ink {

using namespace ink::test;

namespace {
std::vector<std::string> order(const Editor& ed, std::size_t extreme = 0) {
  std::vector<std::string> out;
  for (const Stroke& s : ed.document().models.at(0).extremes.at(extreme).curves) out.push_back(s.id);
  return out;
}
}  // namespace

TEST(ModelOperations, a_model_made_from_the_selected_sketch_strokes_takes_them_out_of_the_sketch) {
  Editor ed;
  draw(ed, line({100, 100}, {500, 100}));
  draw(ed, line({100, 300}, {500, 300}));
  draw(ed, line({100, 500}, {500, 500}));
  Document before = ed.document();
  ed.select({before.strokes[0].id, before.strokes[2].id});
  auto r = ed.createModel("walker", true);
  ASSERT_TRUE(r.ok()) << r.error();
  const Document& doc = ed.document();
  ASSERT_EQ(doc.strokes.size(), 1u);
  EXPECT_EQ(doc.strokes[0], before.strokes[1]);
  const DocumentModel& m = doc.models.at(0);
  EXPECT_EQ(m.id, r.value());
  ASSERT_EQ(m.extremes.size(), 1u);
  EXPECT_EQ(m.extremes[0].coords, m.defaultCoords());
  EXPECT_EQ(m.extremes[0].curves, (std::vector<Stroke>{before.strokes[0], before.strokes[2]}));
  EXPECT_EQ(ed.target(), (DrawingRef{m.id, m.extremes[0].id}));
  ASSERT_TRUE(ed.undo());
  EXPECT_EQ(ed.document(), before);
}

TEST(ModelOperations, every_operation_undoes_to_the_exact_document_and_redoes_again) {
  Editor ed;
  std::vector<Document> states{ed.document()};
  std::string model, extremeB, channel, part, instance;
  auto ok = [&](const auto& r) {
    EXPECT_TRUE(r.ok()) << r.error();
    states.push_back(ed.document());
    return r.value();
  };
  auto drawn = [&](auto f) { f(); states.push_back(ed.document()); };
  model = ok(ed.createModel("ball", false));
  std::string a = ed.target().extremeId;
  drawn([&] { draw(ed, line({100, 100}, {500, 100})); });
  drawn([&] { draw(ed, line({100, 300}, {500, 300})); });
  drawn([&] { draw(ed, line({100, 500}, {500, 500})); });
  ok(ed.renameModel(model, "bouncing ball"));
  ok(ed.setModelBlend(model, BlendMode::Smooth));
  channel = ok(ed.addChannel(model, "squash", 0, 1, 0));
  ok(ed.renameChannel(model, channel, "stretch"));
  part = ok(ed.addPart(model, "body"));
  ok(ed.renamePart(model, part, "torso"));
  ed.select(order(ed));
  ed.select({order(ed)[0], order(ed)[1]});
  ok(ed.assignSelectionToPart(part));
  extremeB = ok(ed.createExtreme(model, {90, 0, 0}));
  ok(ed.moveExtreme(model, extremeB, {120, 10, 0}));
  ok(ed.movePartInOrder({model, extremeB}, part, 1));
  ok(ed.moveCurveInOrder({model, extremeB}, order(ed, 1)[0], 2));
  ok(ed.setCurveVisible({model, extremeB}, order(ed, 1)[1], false));
  ok(ed.createExtreme(model, {0, 0, 1}));
  ok(ed.deleteExtreme(model, extremeB));
  instance = ok(ed.addInstance(model, {10, 20, 30}, {45, 10, 0}));
  ok(ed.placeInstance(instance, {0, 0, 0}, {90, 0, 5}));
  ok(ed.setKey({instance, "yaw"}, {0, 0, KeyInterpolation::Linear, 0, 0, 0}));
  ok(ed.setKey({instance, "yaw"}, {24, 180, KeyInterpolation::KochanekBartels, 0.5, 0, -0.5}));
  ok(ed.setKey({instance, "yaw"}, {24, 90, KeyInterpolation::EaseInOut, 0, 0, 0}));  // replaces
  ok(ed.setKey({instance, "channel:" + channel}, {12, 1, KeyInterpolation::Hold, 0, 0, 0}));
  ok(ed.moveKey({instance, "yaw"}, 24, 30));
  ok(ed.deleteKey({instance, "yaw"}, 0));
  ok(ed.setFps(12));
  ok(ed.setFrameCount(96));
  Camera cam;
  cam.zoom = 2;
  ok(ed.setCamera(cam));
  ok(ed.deletePart(model, part));
  ok(ed.removeInstance(instance));
  ok(ed.deleteModel(model));
  for (std::size_t i = 1; i < states.size(); ++i) ASSERT_NE(states[i], states[i - 1]) << "step " << i;
  for (std::size_t i = states.size() - 1; i-- > 0;) {
    ASSERT_TRUE(ed.undo());
    ASSERT_EQ(ed.document(), states[i]) << "undo to state " << i << " (" << ed.redoLabel() << ")";
  }
  EXPECT_FALSE(ed.undo());
  for (std::size_t i = 1; i < states.size(); ++i) {
    ASSERT_TRUE(ed.redo());
    ASSERT_EQ(ed.document(), states[i]) << "redo to state " << i << " (" << ed.undoLabel() << ")";
  }
}

TEST(ModelOperations, the_revision_moves_on_every_model_scene_and_timeline_edit) {
  Editor ed;
  auto r = ed.documentRevision();
  auto moved = [&] { auto now = ed.documentRevision(); bool m = now > r; r = now; return m; };
  std::string m = ed.createModel("ball", false).value();
  EXPECT_TRUE(moved());
  ed.addChannel(m, "smile", -1, 1, 0);
  EXPECT_TRUE(moved());
  std::string i = ed.addInstance(m, {}, {}).value();
  EXPECT_TRUE(moved());
  ed.setKey({i, "yaw"}, {});
  EXPECT_TRUE(moved());
  ed.setFps(30);
  EXPECT_TRUE(moved());
  ed.setFps(31);  // refused
  EXPECT_FALSE(moved());
}

TEST(ModelOperations, refusals_are_values_and_change_nothing) {
  Editor ed;
  std::string m = ed.createModel("ball", false).value();
  std::string first = ed.target().extremeId;
  std::string c = ed.addChannel(m, "smile", 0, 1, 0).value();
  ASSERT_TRUE(ed.createExtreme(m, {0, 0, 1}).ok());
  std::string i = ed.addInstance(m, {}, {}).value();
  ASSERT_TRUE(ed.setKey({i, "yaw"}, {10, 5}).ok());
  Document before = ed.document();
  auto refused = [&](const auto& r) {
    EXPECT_FALSE(r.ok());
    EXPECT_FALSE(r.error().empty());
    EXPECT_EQ(ed.document(), before) << r.error();
  };
  refused(ed.createExtreme(m, {360, 0, 0}));  // yaw 360 is yaw 0: the first extreme's place
  refused(ed.createExtreme(m, {0, 0}));      // one value short
  refused(ed.createExtreme(m, {0, 100, 0}));  // pitch out of range
  refused(ed.createExtreme("nope", {0, 0, 0}));
  refused(ed.moveExtreme(m, first, {0, 0, 1}));
  refused(ed.moveExtreme(m, "nope", {5, 0, 0}));
  refused(ed.removeChannel(m, "yaw"));
  refused(ed.removeChannel(m, "pitch"));
  refused(ed.removeChannel(m, c));  // the extremes differ along it
  refused(ed.addChannel(m, "bad", 1, 0, 0));
  refused(ed.renamePart(m, "nope", "x"));
  refused(ed.deletePart(m, "nope"));
  refused(ed.assignSelectionToPart("nope"));
  refused(ed.movePartInOrder({m, first}, "nope", 0));
  refused(ed.moveCurveInOrder({m, first}, "nope", 0));
  refused(ed.setCurveVisible({m, "nope"}, "x", false));
  refused(ed.renameModel("nope", "x"));
  refused(ed.deleteModel("nope"));
  refused(ed.addInstance("nope", {}, {}));
  refused(ed.setKey({"nope", "yaw"}, {}));
  refused(ed.setKey({i, "channel:yaw"}, {}));
  refused(ed.setKey({"camera", "channel:" + c}, {}));
  refused(ed.moveKey({i, "yaw"}, 3, 4));
  refused(ed.deleteKey({i, "yaw"}, 3));
  refused(ed.setFps(0));
  refused(ed.setFrameCount(0));
  ASSERT_TRUE(ed.deleteExtreme(m, first).ok());
  before = ed.document();
  refused(ed.deleteExtreme(m, ed.document().models[0].extremes[0].id));  // the last one
}

TEST(ModelOperations, a_channel_all_extremes_agree_on_goes_with_its_instance_values_and_tracks) {
  Editor ed;
  std::string m = ed.createModel("face", false).value();
  std::string c = ed.addChannel(m, "smile", 0, 1, 0.5).value();
  ASSERT_TRUE(ed.createExtreme(m, {90, 0, 0.5}).ok());
  std::string i = ed.addInstance(m, {}, {}).value();
  ASSERT_TRUE(ed.setKey({i, "channel:" + c}, {0, 1}).ok());
  ASSERT_TRUE(ed.setKey({i, "yaw"}, {0, 1}).ok());
  auto r = ed.removeChannel(m, c);
  ASSERT_TRUE(r.ok()) << r.error();
  const Document& doc = ed.document();
  EXPECT_EQ(doc.models[0].channels.size(), 2u);
  for (const Extreme& e : doc.models[0].extremes) EXPECT_EQ(e.coords.size(), 2u);
  ASSERT_EQ(doc.timeline.tracks.size(), 1u);
  EXPECT_EQ(doc.timeline.tracks[0].target.property, "yaw");
}

TEST(ModelOperations, moving_a_part_moves_its_curves_as_a_block) {
  Editor ed;
  std::string m = ed.createModel("ball", false).value();
  for (int k = 0; k < 5; ++k) draw(ed, line({100, 100.0 + 60 * k}, {500, 100.0 + 60 * k}));
  std::vector<std::string> o = order(ed);
  std::string p = ed.addPart(m, "eyes").value();
  ed.select({o[0], o[1]});
  ASSERT_TRUE(ed.assignSelectionToPart(p).ok());
  DrawingRef e = ed.target();
  ASSERT_TRUE(ed.movePartInOrder(e, p, 2).ok());
  EXPECT_EQ(order(ed), (std::vector<std::string>{o[2], o[3], o[0], o[1], o[4]}));
  ASSERT_TRUE(ed.movePartInOrder(e, p, 99).ok());  // clamped: to the top
  EXPECT_EQ(order(ed), (std::vector<std::string>{o[2], o[3], o[4], o[0], o[1]}));
  ASSERT_TRUE(ed.moveCurveInOrder(e, o[4], 0).ok());
  EXPECT_EQ(order(ed), (std::vector<std::string>{o[4], o[2], o[3], o[0], o[1]}));
  ASSERT_TRUE(ed.setCurveVisible(e, o[3], false).ok());
  EXPECT_EQ(ed.hiddenCurves(), std::vector<std::string>{o[3]});
  ASSERT_TRUE(ed.setCurveVisible(e, o[3], true).ok());
  EXPECT_TRUE(ed.hiddenCurves().empty());
}

TEST(ModelOperations, undo_memory_per_pen_stroke_in_a_200_curve_8_extreme_model_stays_small) {
  Editor ed;
  draw(ed, line({100, 10}, {300, 10}, 4.0));
  Document doc = ed.document();
  DocumentModel model = makeDocumentModel("m1", "crowd");
  Extreme first{"e1", model.defaultCoords(), {}};
  for (int k = 0; k < 200; ++k) {
    Stroke s = doc.strokes[0];
    s.id = "c" + std::to_string(k);
    first.curves.push_back(s);
  }
  for (int k = 0; k < 8; ++k) {
    Extreme e = first;
    e.id = "e" + std::to_string(k + 1);
    e.coords = {45.0 * k, 0};
    model.extremes.push_back(e);
  }
  doc.strokes.clear();
  doc.models.push_back(model);
  ed.replaceDocument(doc);
  ASSERT_TRUE(ed.setTarget({"m1", "e1"}));
  std::size_t before = ed.undoMemoryBytes();
  const int strokes = 50;
  std::vector<Sample> samples = line({100, 700}, {500, 700}, 2.0);  // 200 samples
  for (int k = 0; k < strokes; ++k) {
    for (Sample& s : samples) s.y += 30;
    draw(ed, samples);
  }
  double perStep = double(ed.undoMemoryBytes() - before) / strokes;
  std::printf("[ figures ] pen stroke (200 samples) in one extreme of a 200-curve x 8-extreme model: "
              "%.0f bytes per undo step; x500 steps = %.1f MB; the stroke alone %zu bytes\n",
              perStep, perStep * 500 / 1e6, samples.size() * sizeof(Sample));
  // One stroke's samples plus small records for the 7 hidden copies, not eight strokes.
  EXPECT_LT(perStep, 2.0 * double(samples.size() * sizeof(Sample)) + 4000);
  EXPECT_EQ(ed.document().models[0].extremes[3].curves.size(), 250u);
}

}  // namespace ink
