#include "migration_cases.hpp"

#include <vector>

#include "core/io/migrations.hpp"
#include "core/io/project_reader.hpp"

namespace ink::test {

namespace {
std::vector<MigrationCase>& cases() {
  static std::vector<MigrationCase> all;
  return all;
}
}  // namespace

bool registerMigrationCase(MigrationCase c) {
  cases().push_back(std::move(c));
  return true;
}

const MigrationCase* migrationCase(int from) {
  for (const MigrationCase& c : cases())
    if (c.from == from) return &c;
  return nullptr;
}

Result<Document> throughStep(int from, const std::string& text) {
  const io::Migrations& real = io::projectMigrations();
  if (from < real.oldest || from >= real.current()) return refuse("no step from format " + std::to_string(from));
  const io::Migrations one{from, {real.steps[std::size_t(from - real.oldest)]}};
  io::ProjectReader reader(text, io::LoadLimits{}, one);
  Result<Document> read = reader.read();
  if (!read) return read;
  if (reader.fileVersion() != from) return refuse("the case is format " + std::to_string(reader.fileVersion()));
  Document doc = std::move(read).value();
  if (Result<> m = io::migrate(doc, from, one); !m) return m.refusal();
  return doc;
}

}  // namespace ink::test
