// The autosave's records: what each edit marks as changed, and that a store kept up to date
// from autosaveChanges alone always assembles into the project as saveProject writes it.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <map>

#include "core/io/project_json.hpp"
#include "native_tests/studio/studio_script.hpp"

namespace ink {

namespace {
// What the page's IndexedDB store holds: the records as they were written, by key.
struct Store {
  std::map<std::string, std::string> records;
  std::uint64_t stamp = 0;

  AutosaveChanges write(const Studio& s) {
    AutosaveChanges c = s.autosaveChanges(stamp);
    if (c.replaceAll) records.clear();
    for (const io::ProjectRecord& r : c.records) records[r.key] = r.text;
    for (const std::string& key : c.removed) records.erase(key);
    stamp = c.stamp;
    return c;
  }
  std::string project() const {
    std::vector<io::ProjectRecord> list;
    for (const auto& [key, text] : records) list.push_back({key, text});
    Result<std::string> r = Studio::assembleAutosave(list);
    return r.ok() ? r.value() : "refused: " + r.error();
  }
};

std::vector<std::string> keysOf(const AutosaveChanges& c) {
  std::vector<std::string> keys;
  for (const io::ProjectRecord& r : c.records) keys.push_back(r.key);
  std::sort(keys.begin(), keys.end());
  return keys;
}

// Sketch strokes one above the other, 40 px apart.
void drawRows(Studio& s, int n) {
  (void)s.resize(800, 600, 1);
  for (int i = 0; i < n; ++i) ASSERT_TRUE(test::drawLine(s, {100, 40.0 + 40 * i}, {300, 40.0 + 40 * i}).ok());
}

void send(Studio& s, int phase, Vec2 p, double t) {
  const double r[] = {double(phase), double(int(Device::Mouse)), 0, p.x, p.y, 0.5, 0, 0, t};
  ASSERT_TRUE(s.pointer(r, 1).ok());
  s.frame();
}
}  // namespace

TEST(StudioAutosave, nothing_stored_yet_asks_for_every_record_to_replace_the_store) {
  Studio s;
  drawRows(s, 3);
  const AutosaveChanges c = s.autosaveChanges(0);
  EXPECT_TRUE(c.replaceAll);
  EXPECT_EQ(c.records.size(), 8u + 1u + 3u) << "the fixed records, one chunk of the order, the strokes";
  EXPECT_EQ(c.stamp, s.autosaveStamp());
  EXPECT_TRUE(s.autosaveChanges(c.stamp).empty()) << "asked again from what is stored: nothing";
}

TEST(StudioAutosave, a_pen_stroke_changes_its_own_record_the_order_and_the_head_not_the_other_strokes) {
  Studio s;
  drawRows(s, 20);
  Store store;
  store.write(s);
  ASSERT_TRUE(test::drawLine(s, {400, 100}, {600, 140}).ok());
  const AutosaveChanges c = store.write(s);
  EXPECT_FALSE(c.replaceAll);
  EXPECT_EQ(keysOf(c), (std::vector<std::string>{"head", "stroke:" + s.document().strokes.back().id, "strokes:0"}))
      << "the sketch has no groups, and the order still has one chunk";
  EXPECT_TRUE(c.removed.empty());
  EXPECT_EQ(store.project(), s.saveProject());
}

TEST(StudioAutosave, a_recolour_rewrites_the_stroke_but_not_the_drawing_order) {
  Studio s;
  drawRows(s, 5);
  Store store;
  store.write(s);
  ASSERT_TRUE(s.setTool("select").ok());
  ASSERT_TRUE(test::tap(s, {200, 120}).ok());
  ASSERT_EQ(s.selectionCount(), 1u);
  const std::string id = s.selectedIds()[0];
  ASSERT_TRUE(s.setSelectionColour(1, 0, 0, 1).ok());
  EXPECT_EQ(keysOf(store.write(s)), (std::vector<std::string>{"head", "stroke:" + id}));
  EXPECT_EQ(store.project(), s.saveProject());
}

TEST(StudioAutosave, a_deleted_stroke_is_a_removed_key_and_undo_brings_its_record_back) {
  Studio s;
  drawRows(s, 5);
  Store store;
  store.write(s);
  ASSERT_TRUE(s.setTool("select").ok());
  ASSERT_TRUE(test::tap(s, {200, 80}).ok());
  const std::string id = s.selectedIds().at(0);
  ASSERT_TRUE(s.deleteSelection().ok());
  AutosaveChanges c = store.write(s);
  EXPECT_EQ(c.removed, std::vector<std::string>{"stroke:" + id});
  EXPECT_FALSE(store.records.contains("stroke:" + id));
  EXPECT_EQ(store.project(), s.saveProject());
  ASSERT_TRUE(s.undo().ok());
  c = store.write(s);
  EXPECT_TRUE(c.removed.empty());
  const std::vector<std::string> keys = keysOf(c);
  EXPECT_EQ(std::count(keys.begin(), keys.end(), "stroke:" + id), 1);
  EXPECT_EQ(store.project(), s.saveProject());
}

TEST(StudioAutosave, a_drag_marks_nothing_until_it_is_let_go) {
  Studio s;
  drawRows(s, 3);
  Store store;
  store.write(s);
  ASSERT_TRUE(s.setTool("select").ok());
  ASSERT_TRUE(s.selectAll().ok());
  store.write(s);
  const std::string before = store.project();
  const std::uint64_t revision = s.documentRevision();
  send(s, pointer_record::Down, {200, 40}, 0);
  for (int i = 1; i <= 10; ++i) send(s, pointer_record::Move, {200.0 + 5 * i, 40}, 4.0 * i);
  ASSERT_GT(s.documentRevision(), revision) << "the preview moved the strokes";
  EXPECT_TRUE(store.write(s).empty()) << "a preview is not a committed edit";
  EXPECT_EQ(store.project(), before);
  send(s, pointer_record::Up, {250, 40}, 60);
  EXPECT_EQ(store.write(s).records.size(), 1u + 3u) << "the head and the three strokes moved";
  EXPECT_EQ(store.project(), s.saveProject());
}

TEST(StudioAutosave, new_and_open_replace_every_record) {
  Studio s;
  drawRows(s, 2);
  Store store;
  store.write(s);
  ASSERT_TRUE(s.openProject(test::exampleText("house")).ok());
  AutosaveChanges c = store.write(s);
  EXPECT_TRUE(c.replaceAll);
  EXPECT_EQ(store.project(), s.saveProject());
  s.newProject();
  EXPECT_TRUE(store.write(s).replaceAll);
  EXPECT_EQ(store.project(), s.saveProject());
}

// A sheet of 2,500 strokes: its drawing order in three chunks of 1,000 ids.
TEST(StudioAutosave, the_drawing_order_is_rewritten_from_the_chunk_an_edit_touched_on) {
  Studio s;
  drawRows(s, 1);
  Document doc = s.document();
  const Stroke shape = doc.strokes[0];
  for (int i = 1; i < 2500; ++i) {
    Stroke c = shape;
    c.id = doc.newStrokeId();
    for (Vec2& p : c.path.points) p.y += 300;  // away from the first, which a tap picks alone
    doc.strokes.push_back(std::move(c));
  }
  ASSERT_TRUE(s.openProject(saveProject(doc)).ok());
  Store store;
  EXPECT_EQ(store.write(s).records.size(), 8u + 3u + 2500u);
  EXPECT_EQ(store.records.at("strokes"), "3");

  ASSERT_TRUE(test::drawLine(s, {400, 300}, {600, 340}).ok());
  AutosaveChanges c = store.write(s);
  EXPECT_EQ(keysOf(c), (std::vector<std::string>{"head", "stroke:" + s.document().strokes.back().id, "strokes:2"}))
      << "a pen-up rewrites the last chunk only";
  EXPECT_EQ(store.project(), s.saveProject());

  // Deleting the first stroke moves every later id one place down: every chunk is rewritten.
  ASSERT_TRUE(s.setTool("select").ok());
  ASSERT_TRUE(test::tap(s, {200, 40}).ok());
  ASSERT_EQ(s.selectedIds(), std::vector<std::string>{shape.id});
  ASSERT_TRUE(s.deleteSelection().ok());
  c = store.write(s);
  const std::vector<std::string> keys = keysOf(c);
  for (const char* chunk : {"strokes:0", "strokes:1", "strokes:2"})
    EXPECT_EQ(std::count(keys.begin(), keys.end(), chunk), 1) << chunk;
  EXPECT_EQ(store.project(), s.saveProject());

  // Deleting them all: the chunks past the end go.
  ASSERT_TRUE(s.selectAll().ok());
  ASSERT_TRUE(s.deleteSelection().ok());
  store.write(s);
  EXPECT_EQ(store.records.at("strokes"), "0");
  EXPECT_FALSE(store.records.contains("strokes:0"));
  EXPECT_EQ(store.project(), s.saveProject());
  ASSERT_TRUE(s.undo().ok());
  ASSERT_TRUE(s.undo().ok());
  store.write(s);
  EXPECT_EQ(store.records.at("strokes"), "3");
  EXPECT_EQ(store.project(), s.saveProject());
}

// Every kind of edit the studio makes, one after another, each followed by a write of what
// changed: the store assembles into the project after each.
TEST(StudioAutosave, a_store_kept_from_the_changes_alone_follows_every_kind_of_edit) {
  Studio s;
  Store store;
  std::string model, extreme, instance;
  const std::vector<std::pair<const char*, std::function<void()>>> steps = {
      {"draw", [&] { drawRows(s, 4); }},
      {"select and recolour", [&] { (void)s.setTool("select"); (void)test::tap(s, {200, 80}); (void)s.setSelectionColour(0, 0, 1, 1); }},
      {"drag", [&] { (void)test::drag(s, {150, 80}, {210, 140}); }},
      {"scale width", [&] { (void)s.scaleSelectionWidth(2); }},
      {"move", [&] { (void)s.transformSelection(10, 5, 15, 1.2, 1); }},
      {"duplicate", [&] { (void)s.duplicateSelection(); }},
      {"delete", [&] { (void)s.deleteSelection(); }},
      {"undo", [&] { (void)s.undo(); }},
      {"undo again", [&] { (void)s.undo(); }},
      {"redo", [&] { (void)s.redo(); }},
      {"erase part", [&] { (void)s.setEraser("partial", 8); (void)s.setTool("eraser"); (void)test::drawLine(s, {200, 20}, {200, 200}); }},
      {"erase whole", [&] { (void)s.setEraser("whole", 8); (void)test::drawLine(s, {120, 150}, {130, 170}); }},
      {"group", [&] {
         (void)s.setTool("group"); (void)s.setPickShape("box"); (void)test::drag(s, {20, 20}, {500, 100});
         (void)s.saveGroup("top", false);
       }},
      {"model", [&] { (void)s.setTool("select"); (void)s.selectAll(); model = s.createModel("box", true).value(); }},
      {"extreme", [&] { (void)s.setChannel("yaw", 90); extreme = s.createExtreme().value(); }},
      {"draw in the extreme", [&] { (void)s.setTool("pen"); (void)test::drawLine(s, {100, 400}, {300, 420}); }},
      {"drawing order", [&] { (void)s.moveCurve(s.sortingOrder()->curves.back().id, 0); }},
      {"instance", [&] { instance = s.addInstance(model).value(); }},
      {"key", [&] { (void)s.setKey(instance, "yaw", 12, 45, "linear", 0, 0, 0); }},
      {"fps", [&] { (void)s.setFps(12); }},
      {"sketch again", [&] { (void)s.selectModel(""); (void)test::drawLine(s, {100, 500}, {300, 520}); }},
      {"delete the model", [&] { (void)s.deleteModel(model); }},
      {"undo the deletion", [&] { (void)s.undo(); }},
      {"open", [&] { (void)s.openProject(test::exampleText("runner")); }},
      {"edit the opened", [&] { (void)s.deleteInstance(s.scene().instances.at(0).id); }},
      {"new", [&] { s.newProject(); }},
      {"draw on the new", [&] { drawRows(s, 1); }},
  };
  for (const auto& [name, step] : steps) {
    const std::uint64_t stamp = s.autosaveStamp();
    const std::string before = s.saveProject();
    step();
    EXPECT_NE(s.saveProject(), before) << name << " changed nothing: the step tests nothing";
    store.write(s);
    EXPECT_EQ(store.project(), s.saveProject()) << "after " << name;
    EXPECT_GE(s.autosaveStamp(), stamp) << name;
  }
}

}  // namespace ink
