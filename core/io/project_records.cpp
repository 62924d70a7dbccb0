#include "core/io/project_records.hpp"

#include <algorithm>

#include "core/io/json_cursor.hpp"
#include "core/io/load_limits.hpp"
#include "core/io/project_layout.hpp"
#include "core/io/project_writer_parts.hpp"
#include "core/io/text_out.hpp"

namespace ink::io {

namespace {
// Lookups by scanning before an index of every stroke id pays for itself.
constexpr std::size_t kScansBeforeIndex = 4;

// Ids of items [from, to) as a JSON list.
std::string idList(const auto& items, std::size_t from, std::size_t to) {
  TextOut out;
  out.reserve((to - from) * 10 + 2);
  out.raw("[");
  for (std::size_t i = from; i < to; ++i) {
    if (i > from) out.raw(",");
    out.string(items[i].id);
  }
  out.raw("]");
  return out.take();
}

// The chunk number of a "strokes:<k>" key, if it is one.
std::optional<std::size_t> chunkNumber(std::string_view digits) {
  if (digits.empty() || digits.size() > 9) return std::nullopt;
  std::size_t k = 0;
  for (char c : digits) {
    if (c < '0' || c > '9') return std::nullopt;
    k = k * 10 + std::size_t(c - '0');
  }
  return k;
}

template <class Write>
std::string piece(Write&& write) {
  TextOut out;
  write(out);
  return out.take();
}
}  // namespace

const Stroke* RecordWriter::strokeById(std::string_view id) {
  const std::vector<Stroke>& strokes = doc_.strokes;
  if (++lookups_ <= kScansBeforeIndex) {
    for (const Stroke& s : strokes)
      if (s.id == id) return &s;
    return nullptr;
  }
  if (strokeIndex_.empty()) {
    strokeIndex_.reserve(strokes.size());
    for (std::size_t i = 0; i < strokes.size(); ++i) strokeIndex_.emplace(strokes[i].id, i);
  }
  auto it = strokeIndex_.find(id);
  return it == strokeIndex_.end() ? nullptr : &strokes[it->second];
}

const DocumentModel* RecordWriter::modelById(std::string_view id) const {
  for (const DocumentModel& m : doc_.models)
    if (m.id == id) return &m;
  return nullptr;
}

std::optional<std::string> RecordWriter::text(std::string_view key) {
  namespace k = record_key;
  const Document& d = doc_;
  if (key.starts_with(k::kStroke)) {
    const Stroke* s = strokeById(key.substr(k::kStroke.size()));
    if (!s) return std::nullopt;
    return piece([&](TextOut& out) { writeStroke(out, *s); });
  }
  if (key.starts_with(k::kModel)) {
    const DocumentModel* m = modelById(key.substr(k::kModel.size()));
    if (!m) return std::nullopt;
    return piece([&](TextOut& out) { writeModel(out, *m); });
  }
  if (key.starts_with(k::kStrokeOrderChunk)) {
    std::optional<std::size_t> chunk = chunkNumber(key.substr(k::kStrokeOrderChunk.size()));
    if (!chunk || *chunk >= orderChunks(d.strokes.size())) return std::nullopt;
    const std::size_t from = *chunk * kOrderChunk;
    return idList(d.strokes, from, std::min(d.strokes.size(), from + kOrderChunk));
  }
  if (key == k::kHead) return piece([&](TextOut& out) { writeHead(out, d); });
  if (key == k::kStrokeOrder) return std::to_string(orderChunks(d.strokes.size()));
  if (key == k::kModelOrder) return idList(d.models, 0, d.models.size());
  if (key == k::kScene) return piece([&](TextOut& out) { writeScene(out, d.scene); });
  if (key == k::kTimeline) return piece([&](TextOut& out) { writeTimeline(out, d.timeline); });
  if (key == k::kGroups) return piece([&](TextOut& out) { writeGroups(out, d.groups, d.strokes); });
  if (key == k::kDeform) return piece([&](TextOut& out) { writeDeform(out, d.deform); });
  if (key == k::kTips) return piece([&](TextOut& out) { writeTips(out, d.tips); });
  return std::nullopt;
}

std::vector<std::string> recordKeys(const Document& doc) {
  namespace k = record_key;
  std::vector<std::string> keys;
  keys.reserve(8 + doc.strokes.size() + doc.models.size());
  for (std::string_view fixed : {k::kHead, k::kStrokeOrder, k::kModelOrder, k::kScene, k::kTimeline, k::kGroups,
                                 k::kDeform, k::kTips})
    keys.emplace_back(fixed);
  for (std::size_t c = 0; c < orderChunks(doc.strokes.size()); ++c) keys.push_back(k::orderChunk(c));
  for (const Stroke& s : doc.strokes) keys.push_back(k::stroke(s.id));
  for (const DocumentModel& m : doc.models) keys.push_back(k::model(m.id));
  return keys;
}

std::vector<ProjectRecord> projectRecords(const Document& doc) {
  RecordWriter writer(doc);
  std::vector<ProjectRecord> records;
  for (std::string& key : recordKeys(doc)) {
    std::optional<std::string> text = writer.text(key);
    if (text) records.push_back({std::move(key), std::move(*text)});
  }
  return records;
}

namespace {
// A record set's pieces, found by key: what project_layout.hpp writes, from the records' texts.
struct RecordPieces {
  std::unordered_map<std::string_view, std::string_view> byKey;
  std::vector<std::string_view> strokes, models;  // the orders' record texts, in order
  std::string_view at(std::string_view key) const { return byKey.at(key); }

  void head(TextOut& out) const { out.raw(at(record_key::kHead)); }
  std::size_t strokeCount() const { return strokes.size(); }
  void stroke(TextOut& out, std::size_t i) const { out.raw(strokes[i]); }
  std::size_t modelCount() const { return models.size(); }
  void model(TextOut& out, std::size_t i) const { out.raw(models[i]); }
  void scene(TextOut& out) const { out.raw(at(record_key::kScene)); }
  void timeline(TextOut& out) const { out.raw(at(record_key::kTimeline)); }
  void groups(TextOut& out) const { out.raw(at(record_key::kGroups)); }
  void deform(TextOut& out) const { out.raw(at(record_key::kDeform)); }
  void tips(TextOut& out) const { out.raw(at(record_key::kTips)); }
};

// Appends the texts of the records a list of ids in `listKey`'s record names (`prefix` + id), or why not.
Result<> appendNamed(const RecordPieces& p, std::string_view listKey, std::string_view prefix,
                     std::vector<std::string_view>& texts) {
  auto list = p.byKey.find(listKey);
  if (list == p.byKey.end()) return refuse("the record \"" + std::string(listKey) + "\" is missing");
  JsonCursor cursor(list->second, 2);
  std::string id, missing;
  const bool listed = cursor.elements([&](std::size_t) {
    if (!cursor.readString(&id)) return false;
    auto it = p.byKey.find(std::string(prefix) + id);
    if (it == p.byKey.end()) {
      missing = id;
      return false;
    }
    texts.push_back(it->second);
    return true;
  });
  if (!missing.empty()) return refuse("the record \"" + std::string(listKey) + "\" names " + missing + ", which has no record");
  if (!listed || !cursor.atEnd()) return refuse("the record \"" + std::string(listKey) + "\" is not a list of ids");
  return {};
}

// The strokes' texts in drawing order: the chunks the order record counts, each a list of ids.
Result<std::vector<std::string_view>> strokesInOrder(const RecordPieces& p) {
  const std::string_view count = p.at(record_key::kStrokeOrder);
  std::optional<std::size_t> chunks = chunkNumber(count);
  if (!chunks || *chunks > orderChunks(LoadLimits{}.maxStrokes))
    return refuse("the record \"strokes\" is not a number of chunks");
  std::vector<std::string_view> texts;
  for (std::size_t c = 0; c < *chunks; ++c)
    if (Result<> r = appendNamed(p, record_key::orderChunk(c), record_key::kStroke, texts); !r) return r.refusal();
  return texts;
}
}  // namespace

Result<std::string> assembleProject(const std::vector<ProjectRecord>& records) {
  namespace k = record_key;
  RecordPieces p;
  std::size_t bytes = 64;
  for (const ProjectRecord& r : records) {
    p.byKey[r.key] = r.text;
    bytes += r.text.size() + 2;
  }
  for (std::string_view key : {k::kHead, k::kStrokeOrder, k::kModelOrder, k::kScene, k::kTimeline, k::kGroups,
                               k::kDeform, k::kTips})
    if (!p.byKey.contains(key)) return refuse("the record \"" + std::string(key) + "\" is missing");
  auto strokes = strokesInOrder(p);
  if (!strokes) return strokes.refusal();
  p.strokes = std::move(strokes).value();
  if (Result<> models = appendNamed(p, k::kModelOrder, k::kModel, p.models); !models) return models.refusal();
  TextOut out;
  out.reserve(bytes);
  writeProjectLayout(out, p);
  return out.take();
}

}  // namespace ink::io
