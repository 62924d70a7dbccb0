#pragma once
// The project file cut into records, for an autosave that writes only what changed: the
// head (format, name, paper, nextId), the sketch layer's drawing order and one record per
// stroke, the models' order and one record per model, then the scene, the timeline, the
// sketch layer's groups, the deformation settings and the brush tips. Each record's text is the
// file's own piece (project_writer_parts.hpp); the models' order is a JSON list of ids, and the
// sketch layer's is cut into chunks of kOrderChunk ids (a JSON list each) with the number of
// chunks in its own record, so a pen-up on a 10,000-stroke sheet rewrites the last chunk, not
// every id. Assembling a whole record set gives exactly saveProject's text of the document it was
// taken from (both follow project_layout.hpp), which then opens through the ordinary loader.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "core/base/result.hpp"
#include "core/doc/document.hpp"

namespace ink::io {

struct ProjectRecord {
  std::string key, text;
  bool operator==(const ProjectRecord&) const = default;
};

/// Record keys: stable, never reused for a new meaning (an older page's records must read the same).
namespace record_key {
inline constexpr std::string_view kHead = "head";
inline constexpr std::string_view kStrokeOrder = "strokes";         // how many chunks the order has
inline constexpr std::string_view kStrokeOrderChunk = "strokes:";  // + the chunk's number from 0
inline constexpr std::string_view kModelOrder = "models";
inline constexpr std::string_view kScene = "scene";
inline constexpr std::string_view kTimeline = "timeline";
inline constexpr std::string_view kGroups = "groups";
inline constexpr std::string_view kDeform = "deform";
inline constexpr std::string_view kTips = "tips";
inline constexpr std::string_view kStroke = "stroke:";  // + the stroke's id
inline constexpr std::string_view kModel = "model:";    // + the model's id
inline std::string stroke(std::string_view id) { return std::string(kStroke) + std::string(id); }
inline std::string model(std::string_view id) { return std::string(kModel) + std::string(id); }
inline std::string orderChunk(std::size_t k) { return std::string(kStrokeOrderChunk) + std::to_string(k); }
}  // namespace record_key

/// Ids of the sketch layer's drawing order per chunk record: 1,000 ids are about 9 KB.
inline constexpr std::size_t kOrderChunk = 1000;
/// Chunks of an order of n ids.
inline constexpr std::size_t orderChunks(std::size_t n) { return (n + kOrderChunk - 1) / kOrderChunk; }

/// Writes the records of one document, finding strokes and models by id (an index is built
/// once more than a few are asked for: a 10,000-stroke sheet is not searched per key).
class RecordWriter {
 public:
  explicit RecordWriter(const Document& doc) : doc_(doc) {}
  /// The record's text as the document holds it now, or nothing when it has no such record
  /// (a stroke or model that is gone, or a key that is not a record's).
  std::optional<std::string> text(std::string_view key);

 private:
  const Stroke* strokeById(std::string_view id);
  const DocumentModel* modelById(std::string_view id) const;

  const Document& doc_;
  std::size_t lookups_ = 0;
  std::unordered_map<std::string_view, std::size_t> strokeIndex_;
};

/// Every key of the document's records: the fixed ones, its strokes in drawing order, its models.
std::vector<std::string> recordKeys(const Document& doc);
/// Every record of the document.
std::vector<ProjectRecord> projectRecords(const Document& doc);

/// The project text a record set stands for (in any order; unknown keys are ignored). Refused,
/// naming the record, when one the file needs is missing or an order is not a list of ids.
Result<std::string> assembleProject(const std::vector<ProjectRecord>& records);

}  // namespace ink::io
