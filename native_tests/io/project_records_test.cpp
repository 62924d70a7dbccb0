// The project file cut into autosave records and assembled again.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "core/io/project_json.hpp"
#include "core/io/project_records.hpp"
#include "native_tests/io/io_fixtures.hpp"

namespace ink {

using io::ProjectRecord;

namespace {
std::vector<ProjectRecord> without(std::vector<ProjectRecord> records, std::string_view key) {
  std::erase_if(records, [&](const ProjectRecord& r) { return r.key == key; });
  return records;
}
}  // namespace

TEST(ProjectRecords, a_document_of_every_level_assembles_into_exactly_its_saved_text) {
  for (const Document& doc : {test::everyFieldDocument(), test::modelDocument(), test::levelThreeDocument(),
                              test::syntheticDocument(30, 40), Document{}}) {
    Result<std::string> text = io::assembleProject(io::projectRecords(doc));
    ASSERT_TRUE(text.ok()) << text.error();
    EXPECT_EQ(text.value(), saveProject(doc));
  }
}

TEST(ProjectRecords, records_are_keyed_by_stroke_and_model_id_and_their_order_does_not_matter) {
  const Document doc = test::levelThreeDocument();
  ASSERT_FALSE(doc.strokes.empty());
  ASSERT_FALSE(doc.models.empty());
  std::vector<ProjectRecord> records = io::projectRecords(doc);
  ASSERT_EQ(records.size(), 8 + io::orderChunks(doc.strokes.size()) + doc.strokes.size() + doc.models.size());
  EXPECT_EQ(records[8].key, "strokes:0");
  EXPECT_EQ(records[9].key, "stroke:" + doc.strokes[0].id);
  EXPECT_EQ(records.back().key, "model:" + doc.models.back().id);
  std::shuffle(records.begin(), records.end(), std::mt19937(7));
  records.push_back({"from a later page", "whatever it holds"});
  EXPECT_EQ(io::assembleProject(records).value(), saveProject(doc));
}

TEST(ProjectRecords, a_record_set_missing_a_record_the_file_needs_is_refused_naming_it) {
  const Document doc = test::syntheticDocument(3, 10);
  const std::vector<ProjectRecord> records = io::projectRecords(doc);
  for (const char* key : {"head", "strokes", "strokes:0", "models", "scene", "timeline", "groups", "deform", "tips"}) {
    Result<std::string> r = io::assembleProject(without(records, key));
    ASSERT_FALSE(r.ok()) << key;
    EXPECT_NE(r.error().find(key), std::string::npos) << r.error();
  }
  const std::string id = doc.strokes[1].id;
  Result<std::string> r = io::assembleProject(without(records, "stroke:" + id));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error(), "the record \"strokes:0\" names " + id + ", which has no record");
}

TEST(ProjectRecords, an_order_that_is_not_a_list_of_ids_or_a_count_that_is_not_a_number_is_refused) {
  const Document doc = test::syntheticDocument(3, 10);
  for (const char* order : {"", "[", "{}", "[1]", "[\"s1\"] trailing", "[[\"s1\"]]"}) {
    std::vector<ProjectRecord> records = io::projectRecords(doc);
    for (ProjectRecord& r : records)
      if (r.key == "strokes:0" || r.key == "models") r.text = order;
    EXPECT_FALSE(io::assembleProject(records).ok()) << order;
  }
  for (const char* count : {"", "-1", "x", "1.5", "99999999"}) {
    std::vector<ProjectRecord> records = io::projectRecords(doc);
    for (ProjectRecord& r : records)
      if (r.key == "strokes") r.text = count;
    EXPECT_FALSE(io::assembleProject(records).ok()) << count;
  }
}

TEST(ProjectRecords, a_long_drawing_order_is_cut_into_chunks_of_a_thousand_ids) {
  const Document doc = test::syntheticDocument(2500, 3);
  io::RecordWriter writer(doc);
  EXPECT_EQ(writer.text("strokes"), "3");
  EXPECT_TRUE(writer.text("strokes:2"));
  EXPECT_FALSE(writer.text("strokes:3"));
  EXPECT_FALSE(writer.text("strokes:x"));
  EXPECT_EQ(io::assembleProject(io::projectRecords(doc)).value(), saveProject(doc));
}

TEST(ProjectRecords, a_writer_answers_nothing_for_what_the_document_lacks) {
  const Document doc = test::syntheticDocument(20, 5);
  io::RecordWriter writer(doc);
  EXPECT_FALSE(writer.text("stroke:s99999"));
  EXPECT_FALSE(writer.text("model:m1"));
  EXPECT_FALSE(writer.text("no such record"));
  for (const Stroke& s : doc.strokes) EXPECT_TRUE(writer.text("stroke:" + s.id)) << "found with and without the index";
}

}  // namespace ink
