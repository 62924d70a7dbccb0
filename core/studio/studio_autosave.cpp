// The autosave's records: which changed, from the edits the history takes (never by comparing
// the document), and their texts written by the file's own writer.
#include "core/io/project_records.hpp"
#include "core/io/records_touched.hpp"
#include "core/studio/studio.hpp"

namespace ink {

void Studio::journalEdits() {
  editor_.observeSteps([this](const Edit& edit) {
    touchedKeys_.clear();
    io::recordsTouchedBy(edit, {document().strokes.size(), !document().groups.empty()}, touchedKeys_);
    for (std::string& key : touchedKeys_) journal_.touch(std::move(key));
  });
}

AutosaveChanges Studio::autosaveChanges(std::uint64_t since) const {
  AutosaveChanges out;
  out.stamp = journal_.stamp();
  if (journal_.replacedSince(since)) {
    out.replaceAll = true;
    out.records = io::projectRecords(document());
    return out;
  }
  io::RecordWriter writer(document());
  for (std::string_view key : journal_.touchedSince(since)) {
    if (std::optional<std::string> text = writer.text(key)) out.records.push_back({std::string(key), std::move(*text)});
    else out.removed.emplace_back(key);
  }
  return out;
}

Result<std::string> Studio::assembleAutosave(const std::vector<io::ProjectRecord>& records) {
  return io::assembleProject(records);
}

}  // namespace ink
