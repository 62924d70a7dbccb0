#pragma once
// What the autosave stores after a change: the records that changed since the stamp it last
// stored (core/io/project_records.hpp), the keys of records that are gone, and the stamp to ask
// from next time; or, after New or Open, every record, replacing what is stored.
#include <cstdint>
#include <string>
#include <tuple>
#include <vector>

#include "core/base/fields.hpp"
#include "core/io/project_records.hpp"

namespace ink {

namespace io {
constexpr auto fieldsOf(const ProjectRecord*) {
  return std::tuple{field("key", &ProjectRecord::key), field("text", &ProjectRecord::text)};
}
}  // namespace io

struct AutosaveChanges {
  std::uint64_t stamp = 0;                 // what is stored once these are: ask from it next time
  bool replaceAll = false;                 // these are every record: drop the stored ones first
  std::vector<io::ProjectRecord> records;  // changed records (every record when replaceAll)
  std::vector<std::string> removed;        // keys of records the project no longer has
  bool empty() const { return !replaceAll && records.empty() && removed.empty(); }
  static constexpr auto fields() {
    return std::tuple{field("stamp", &AutosaveChanges::stamp), field("replaceAll", &AutosaveChanges::replaceAll),
                      field("records", &AutosaveChanges::records), field("removed", &AutosaveChanges::removed)};
  }
};

}  // namespace ink
